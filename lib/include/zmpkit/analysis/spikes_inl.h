#pragma once
// Template definitions of spikes.h (they take the caller's polygon lookup, so they stay inline).

#include <cmath>

namespace zmpkit {

template <typename PolygonAt>
std::vector<Flag> FlagOutside(std::string_view series, FlagCause cause, const SeriesRows& p, PolygonAt polygons,
                              double tolerance, std::span<const std::uint8_t> use) {
  std::vector<Flag> flags;
  const auto n = static_cast<std::size_t>(p.cols());
  Flag* open = nullptr;
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    double outside = 0.0;
    if ((use.empty() || use[k]) && std::isfinite(p(0, K)) && std::isfinite(p(1, K))) {
      const Polygon2& polygon = polygons(k);
      if (!polygon.empty()) outside = -SignedDistance(polygon, Eigen::Vector2d(p(0, K), p(1, K)));
    }
    if (outside > tolerance) {
      if (open == nullptr || open->samples.end != k) {
        flags.push_back({std::string(series), cause, {k, k + 1}, outside});
        open = &flags.back();
      } else {
        open->samples.end = k + 1;
        open->worst = std::max(open->worst, outside);
      }
    }
  }
  return flags;
}

template <typename PolygonAt>
std::vector<ThresholdSweepRow> SweepForceThreshold(std::span<const double> fz, const SeriesRows& cop_eq8,
                                                   PolygonAt sole_polygons, std::span<const double> thresholds,
                                                   double dt, double outside_tolerance) {
  std::vector<ThresholdSweepRow> rows;
  const std::size_t n = fz.size();
  for (double threshold : thresholds) {
    ThresholdSweepRow row;
    row.threshold_N = threshold;
    auto kept = [&](std::size_t k) {
      const auto K = static_cast<Eigen::Index>(k);
      return std::isfinite(fz[k]) && fz[k] >= threshold && std::isfinite(cop_eq8(0, K)) && std::isfinite(cop_eq8(1, K));
    };
    for (std::size_t k = 0; k < n; ++k) {
      const auto K = static_cast<Eigen::Index>(k);
      if (!kept(k)) {
        ++row.masked_samples;
        continue;
      }
      if (k + 1 < n && kept(k + 1)) {
        const double step = std::hypot(cop_eq8(0, K + 1) - cop_eq8(0, K), cop_eq8(1, K + 1) - cop_eq8(1, K));
        row.max_cop_speed_mps = std::max(row.max_cop_speed_mps, step / dt);
      }
      const Polygon2& sole = sole_polygons(k);
      if (!sole.empty() &&
          -SignedDistance(sole, Eigen::Vector2d(cop_eq8(0, K), cop_eq8(1, K))) > outside_tolerance) {
        ++row.outside_sole_samples;
      }
    }
    row.masked_time_s = static_cast<double>(row.masked_samples) * dt;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace zmpkit
