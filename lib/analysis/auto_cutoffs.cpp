#include "analysis/auto_cutoffs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "zmpkit/core/frames.h"

namespace zmpkit {
namespace {

using Rows = std::vector<std::vector<double>>;

ResidualAnalysis Analyze(const Rows& rows, double rate_hz, int order) {
  std::vector<std::span<const double>> spans(rows.begin(), rows.end());
  ResidualAnalysisOptions options;
  options.order = order;
  return AnalyzeResiduals(spans, rate_hz, options);
}

// The model joints' logged angles, in model order, one row each.
Rows JointRows(const Trial& trial) {
  Rows rows;
  const Channel* q = trial.Find(Role::kJointPositions);
  if (q == nullptr || !trial.model()) return rows;
  const std::vector<std::string>& logged = q->series.component_names();
  for (const std::string& name : trial.model()->CoordinateNames()) {
    const auto it = std::find(logged.begin(), logged.end(), name);
    if (it == logged.end()) continue;  // the motion's error says so
    const auto c = static_cast<std::size_t>(it - logged.begin());
    std::vector<double>& row = rows.emplace_back(q->series.size());
    for (std::size_t k = 0; k < row.size(); ++k) row[k] = q->series.value(c, k);
  }
  return rows;
}

// The base position and its angles as the motion reads them (motion.cpp's ReadBase).
void BaseRows(const Trial& trial, Rows& position, Rows& angles) {
  const Channel* p = trial.Find(Role::kBasePosition);
  const Channel* rpy = trial.Find(Role::kBaseRpy);
  const Channel* quaternion = rpy == nullptr ? trial.Find(Role::kBaseQuaternion) : nullptr;
  if (p == nullptr || (rpy == nullptr && quaternion == nullptr)) return;
  const std::size_t n = p->series.size();
  position.assign(3, std::vector<double>(n));
  angles.assign(3, std::vector<double>(n));
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < 3; ++i) position[i][k] = p->series.value(i, k);
    if (rpy != nullptr) {
      for (std::size_t i = 0; i < 3; ++i) angles[i][k] = rpy->series.value(i, k);
    } else {
      const Eigen::VectorXd w = quaternion->series.sample(k);
      const Eigen::Vector3d a = w.allFinite() ? RotationToRpy(QuaternionWxyzToRotation(w(0), w(1), w(2), w(3)))
                                              : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
      for (int i = 0; i < 3; ++i) angles[static_cast<std::size_t>(i)][k] = a(i);
    }
  }
  for (std::vector<double>& row : angles) UnwrapAngles(row);
}

}  // namespace

std::vector<CutoffChoice> ChooseCutoffs(const Trial& trial, double dt, DerivativeOptions& options) {
  std::vector<CutoffChoice> choices;
  const double rate = 1.0 / dt;
  if (options.lowpass_auto && options.lowpass.enabled) {
    CutoffChoice choice{"joints", Analyze(JointRows(trial), rate, options.lowpass.order), options.lowpass.cutoff_hz};
    if (choice.result.found) options.lowpass.cutoff_hz = choice.used_hz = choice.result.cutoff_hz;
    choices.push_back(choice);
  }
  const bool floating = trial.model() && !trial.model()->links.empty() &&
                        trial.model()->links[0].joint.type == JointType::kFree && !trial.settings().fixed_base;
  if (options.base_lowpass_auto && floating && (!options.base_lowpass || options.base_lowpass->enabled)) {
    Rows position, angles;
    BaseRows(trial, position, angles);
    const ButterworthOptions before = options.base_lowpass.value_or(options.lowpass);
    CutoffChoice p{"base_position", Analyze(position, rate, before.order), before.cutoff_hz};
    CutoffChoice a{"base_angles", Analyze(angles, rate, before.order), before.cutoff_hz};
    if (p.result.found || a.result.found) {
      const double fc = std::max(p.result.found ? p.result.cutoff_hz : 0.0, a.result.found ? a.result.cutoff_hz : 0.0);
      options.base_lowpass = ButterworthOptions{true, fc, before.order};
      p.used_hz = a.used_hz = fc;
    }
    choices.push_back(p);
    choices.push_back(a);
  }
  return choices;
}

}  // namespace zmpkit
