#include "sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zmpkit::sim {

TrialMetrics ComputeMetrics(const SimResult& result) {
  TrialMetrics metrics;
  const std::vector<LogSample>& log = result.log;
  if (log.empty()) return metrics;
  metrics.min_base_height = std::numeric_limits<double>::infinity();
  metrics.min_planned_contact_fz = std::numeric_limits<double>::infinity();
  const double walk_start = result.plan.params.initial_stance;
  const double quiet_start = std::max(0.0, walk_start - 0.5);
  double sum_x = 0, sum_y = 0, quiet_sum = 0;
  std::size_t quiet_n = 0;
  for (const LogSample& s : log) {
    metrics.min_base_height = std::min(metrics.min_base_height, s.p_WB.z());
    if (s.t >= walk_start) {
      for (std::size_t f = 0; f < kSides; ++f) {
        if (s.contact_planned[f]) metrics.min_planned_contact_fz = std::min(metrics.min_planned_contact_fz, s.F_S[f].z());
      }
    }
    if (s.t >= quiet_start && s.t < walk_start) {
      quiet_sum += s.F_S[0].z() + s.F_S[1].z();
      ++quiet_n;
    }
    if (s.t >= walk_start && std::isfinite(s.cop_true_both.x())) {
      const double ex = s.cop_true_both.x() - s.zmp_planned.x(), ey = s.cop_true_both.y() - s.zmp_planned.y();
      sum_x += ex * ex;
      sum_y += ey * ey;
      ++metrics.rms_samples;
    }
  }
  for (std::size_t f = 0; f < kSides; ++f) metrics.advance[f] = log.back().p_WAnkle[f].x() - log.front().p_WAnkle[f].x();
  if (metrics.rms_samples > 0) {
    const double n = static_cast<double>(metrics.rms_samples);
    metrics.rms_zmp_x = std::sqrt(sum_x / n);
    metrics.rms_zmp_y = std::sqrt(sum_y / n);
    metrics.rms_zmp = std::sqrt((sum_x + sum_y) / n);
  }
  if (quiet_n > 0) {
    metrics.quiet_sensor_fz = quiet_sum / static_cast<double>(quiet_n);
    metrics.quiet_fz_ratio = metrics.quiet_sensor_fz / (result.total_mass * result.gravity);
  }
  return metrics;
}

}  // namespace zmpkit::sim
