#pragma once
// Template definitions of spikes.h (they take the caller's polygon lookup, so they stay inline).

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace zmpkit {

template <typename PolygonAt>
std::vector<Flag> FlagOutside(std::string_view series, FlagCause cause, const SeriesRows& p, PolygonAt polygons,
                              double tolerance, std::span<const std::uint8_t> use) {
  const auto n = static_cast<std::size_t>(p.cols());
  std::vector<double> signed_distance(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    if ((use.empty() || use[k]) && std::isfinite(p(0, K)) && std::isfinite(p(1, K))) {
      const auto& polygon = polygons(k);
      if (!polygon.empty()) signed_distance[k] = SignedDistance(polygon, Eigen::Vector2d(p(0, K), p(1, K)));
    }
  }
  return FlagOutsideDistance(series, cause, signed_distance, tolerance);
}

template <typename PolygonAt>
std::vector<ThresholdSweepRow> SweepForceThreshold(std::span<const double> fz, const SeriesRows& cop_eq8,
                                                   PolygonAt sole_polygons, std::span<const double> thresholds,
                                                   double dt, double outside_tolerance) {
  const std::size_t n = fz.size();
  // What a sample contributes when kept does not depend on the threshold: whether its CoP is
  // known, its step to the next sample and whether it lies outside the sole are found once, not
  // once per threshold.
  std::vector<std::uint8_t> cop_known(n, 0), outside(n, 0);
  std::vector<double> step(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    cop_known[k] = std::isfinite(fz[k]) && std::isfinite(cop_eq8(0, K)) && std::isfinite(cop_eq8(1, K));
    if (!cop_known[k]) continue;
    if (k + 1 < n) step[k] = std::hypot(cop_eq8(0, K + 1) - cop_eq8(0, K), cop_eq8(1, K + 1) - cop_eq8(1, K));
    const auto& sole = sole_polygons(k);
    outside[k] =
        !sole.empty() && -SignedDistance(sole, Eigen::Vector2d(cop_eq8(0, K), cop_eq8(1, K))) > outside_tolerance;
  }
  std::vector<ThresholdSweepRow> rows;
  for (double threshold : thresholds) {
    ThresholdSweepRow row;
    row.threshold_N = threshold;
    auto kept = [&](std::size_t k) { return cop_known[k] && fz[k] >= threshold; };
    for (std::size_t k = 0; k < n; ++k) {
      if (!kept(k)) {
        ++row.masked_samples;
        continue;
      }
      if (k + 1 < n && kept(k + 1)) row.max_cop_speed_mps = std::max(row.max_cop_speed_mps, step[k] / dt);
      if (outside[k]) ++row.outside_sole_samples;
    }
    row.masked_time_s = static_cast<double>(row.masked_samples) * dt;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace zmpkit
