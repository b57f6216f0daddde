#pragma once
// Template definitions of spikes.h (they take the caller's polygon lookup, so they stay inline).

#include <algorithm>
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
  const auto n = static_cast<std::size_t>(cop_eq8.cols());
  std::vector<double> sole_distance(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    if (!std::isfinite(cop_eq8(0, K)) || !std::isfinite(cop_eq8(1, K))) continue;
    const auto& sole = sole_polygons(k);
    if (!sole.empty()) sole_distance[k] = SignedDistance(sole, Eigen::Vector2d(cop_eq8(0, K), cop_eq8(1, K)));
  }
  return SweepForceThresholdOfDistances(fz, cop_eq8, sole_distance, thresholds, dt, outside_tolerance);
}

}  // namespace zmpkit
