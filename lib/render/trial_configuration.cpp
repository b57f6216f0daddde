#include "render/trial_configuration.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "zmpkit/analysis/motion.h"
#include "zmpkit/core/assert.h"
#include "zmpkit/render/frame_scenes.h"

namespace zmpkit::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Bracket BracketTime(std::span<const double> t, double time) {
  ZMPKIT_DEMAND(!t.empty() && !std::isnan(time));
  // The frames' own locator (frame_scenes.h), so the 3-D view and the 2-D frames agree on an instant.
  const SampleInstant at = LocateInstant(t, time);
  if (at.alpha == 0.0) return {at.k, at.k, 0.0};
  return {at.k, at.k + 1, at.alpha};
}

std::optional<ConfigurationSeries> ReadConfiguration(const Trial& trial, const RobotModel& model,
                                                     DiagnosticSink& sink, const std::string& path) {
  const std::size_t n = trial.size();
  const auto N = static_cast<Eigen::Index>(n);
  const Channel* q_channel = trial.Find(Role::kJointPositions);
  const std::optional<std::vector<int>> component = MapJointComponents(model, q_channel, sink, path);
  if (!component) return std::nullopt;

  ConfigurationSeries series;
  series.valid.assign(n, 1);
  const auto nq = static_cast<Eigen::Index>(component->size());
  series.q.resize(nq, N);
  for (Eigen::Index j = 0; j < nq; ++j) {
    const auto c = static_cast<std::size_t>((*component)[static_cast<std::size_t>(j)]);
    for (std::size_t k = 0; k < n; ++k) {
      const double value = q_channel->series.value(c, k);  // NaN where masked
      series.q(j, static_cast<Eigen::Index>(k)) = value;
      if (!std::isfinite(value)) series.valid[k] = 0;
    }
  }

  series.fixed_base = trial.settings().fixed_base || !model.floating_base();
  if (series.fixed_base) return series;
  const std::optional<BaseChannels> channels = FindBaseChannels(trial, model, sink, path);
  if (!channels) return std::nullopt;
  const Channel* position = channels->position;
  const Channel* rpy = channels->rpy;
  const Channel* quaternion = channels->quaternion;
  series.p_WB.resize(3, N);
  series.quat_WB.resize(4, N);
  Eigen::Quaterniond previous(kNaN, kNaN, kNaN, kNaN);
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    for (std::size_t i = 0; i < 3; ++i) series.p_WB(static_cast<Eigen::Index>(i), K) = position->series.value(i, k);
    Eigen::Quaterniond quat(kNaN, kNaN, kNaN, kNaN);
    if (rpy != nullptr) {
      const Eigen::Vector3d angles(rpy->series.value(0, k), rpy->series.value(1, k), rpy->series.value(2, k));
      if (angles.allFinite()) quat = Eigen::Quaterniond(RpyToRotation(angles));
    } else {
      const Eigen::Vector4d w = quaternion->series.sample(k).head<4>();
      if (w.allFinite() && w.norm() > 0.0) quat = Eigen::Quaterniond(w(0), w(1), w(2), w(3)).normalized();
    }
    // The same rotation with the sign nearest the last sample's, so consecutive samples interpolate
    // the short way (slerp would anyway; a linear blend in a caller would not).
    if (quat.coeffs().allFinite() && previous.coeffs().allFinite() && quat.dot(previous) < 0.0) {
      quat.coeffs() = -quat.coeffs();
    }
    if (quat.coeffs().allFinite()) previous = quat;
    series.quat_WB.col(K) << quat.w(), quat.x(), quat.y(), quat.z();
    if (!series.p_WB.col(K).allFinite() || !quat.coeffs().allFinite()) series.valid[k] = 0;
  }
  return series;
}

bool ConfigurationAt(const ConfigurationSeries& series, const Bracket& bracket, RigidTransform& X_WB,
                     std::vector<double>& q) {
  if (!series.valid[bracket.k0]) return false;
  if (bracket.a > 0.0 && !series.valid[bracket.k1]) return false;
  const Eigen::VectorXd q_t = InterpolateColumns(series.q, bracket);
  q.assign(q_t.data(), q_t.data() + q_t.size());
  if (series.fixed_base) return true;
  const auto k0 = static_cast<Eigen::Index>(bracket.k0), k1 = static_cast<Eigen::Index>(bracket.k1);
  const auto quat = [&](Eigen::Index k) {
    return Eigen::Quaterniond(series.quat_WB(0, k), series.quat_WB(1, k), series.quat_WB(2, k), series.quat_WB(3, k));
  };
  const Eigen::Quaterniond quat_WB = bracket.a > 0.0 ? quat(k0).slerp(bracket.a, quat(k1)) : quat(k0);
  X_WB.R = quat_WB.normalized().toRotationMatrix();
  X_WB.p = InterpolateColumns(series.p_WB, bracket);
  return true;
}

}  // namespace zmpkit::render
