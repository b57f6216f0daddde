#pragma once
// The robot's configuration over a trial (lib/render only): the base pose and the joint positions
// in model order, sample by sample, read once from the Trial's channels, and their interpolation at
// any time (scene3d.h states the rule).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/core/trial.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::render {

/// Two samples around a time and the weight of the second: value = (1 − a) · v[k0] + a · v[k1].
/// a is 0 exactly at a sample and outside the trial's span (which shows its end sample).
struct Bracket {
  std::size_t k0{0}, k1{0};
  double a{0.0};
};

/// The bracket of `time` in the increasing times `t`. @pre t is not empty and time is not NaN.
Bracket BracketTime(std::span<const double> t, double time);

/// Row by row, the interpolation of columns k0 and k1 of `rows`; NaN in a row where a value with
/// a weight above zero is NaN (an unknown value is never mixed into a known-looking one).
template <typename Derived>
Eigen::VectorXd InterpolateColumns(const Eigen::DenseBase<Derived>& rows, const Bracket& bracket) {
  const auto k0 = static_cast<Eigen::Index>(bracket.k0), k1 = static_cast<Eigen::Index>(bracket.k1);
  Eigen::VectorXd out(rows.rows());
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    const double v0 = rows(i, k0), v1 = rows(i, k1);
    if (bracket.a <= 0.0) out(i) = v0;
    else if (bracket.a >= 1.0) out(i) = v1;
    else out(i) = (1.0 - bracket.a) * v0 + bracket.a * v1;
  }
  return out;
}

struct ConfigurationSeries {
  bool fixed_base{false};
  Eigen::Matrix3Xd p_WB;          ///< 3 x n base position [m] (empty for a fixed base)
  Eigen::Matrix4Xd quat_WB;       ///< 4 x n base orientation (w, x, y, z), unit
  Eigen::MatrixXd q;              ///< nq x n joint positions in model (q_index) order
  std::vector<std::uint8_t> valid;  ///< 1 where the base pose and every joint position are known
};

/// The configuration series of `trial` for `model`. Errors (a joint of the model not logged, no
/// base pose for a floating base) go to `sink` about `path` and give nullopt.
std::optional<ConfigurationSeries> ReadConfiguration(const Trial& trial, const RobotModel& model,
                                                     DiagnosticSink& sink, const std::string& path);

/// The configuration at `bracket`: X_WB (untouched for a fixed base) and q (resized to nq); false
/// when a sample with a weight above zero is not valid.
bool ConfigurationAt(const ConfigurationSeries& series, const Bracket& bracket, RigidTransform& X_WB,
                     std::vector<double>& q);

}  // namespace zmpkit::render
