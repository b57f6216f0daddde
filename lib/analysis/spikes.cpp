#include "zmpkit/analysis/spikes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "zmpkit/core/assert.h"

namespace zmpkit {

std::string_view ToString(FlagCause cause) {
  switch (cause) {
    case FlagCause::kNearZeroForce: return "near_zero_force";
    case FlagCause::kJump: return "jump";
    case FlagCause::kOutsideSole: return "outside_sole";
    case FlagCause::kOutsideSupport: return "outside_support";
  }
  return "jump";
}

std::vector<Flag> FlagJumps(std::string_view series, const SeriesRows& p, double dt, double max_speed_mps) {
  std::vector<Flag> flags;
  const auto n = static_cast<std::size_t>(p.cols());
  // Most steps are far below the limit: their squared length against a squared limit a little
  // below the true one settles them without the square root and the division; the few left are
  // decided by the speed itself, so the flags are what the speed alone would give.
  // (A limit of 0 or below, or one whose square overflows, settles nothing this way.)
  const double limit_sq = (max_speed_mps * dt) * (max_speed_mps * dt);
  const double settled_below = max_speed_mps > 0 && std::isfinite(limit_sq) ? limit_sq * (1.0 - 1e-9) : -1.0;
  const double* const x = p.row(0).data();
  const double* const y = p.row(1).data();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double dx = x[k + 1] - x[k], dy = y[k + 1] - y[k];
    const double step_sq = dx * dx + dy * dy;
    if (step_sq <= settled_below) continue;  // false for NaN and ∞: the speed decides those
    const double speed = std::sqrt(step_sq) / dt;  // hypot's overflow care costs 5x here
    if (!(speed > max_speed_mps)) continue;  // NaN steps are masked samples, not jumps
    // Both ends of a jump are suspect: the spike's sample and the one it leaves from.
    if (!flags.empty() && flags.back().samples.end >= k) {
      flags.back().samples.end = k + 2;
      flags.back().worst = std::max(flags.back().worst, speed);
    } else {
      flags.push_back({std::string(series), FlagCause::kJump, {k, k + 2}, speed});
    }
  }
  return flags;
}

std::vector<Flag> FlagOutsideDistance(std::string_view series, FlagCause cause, std::span<const double> signed_distance,
                                      double tolerance) {
  std::vector<Flag> flags;
  for (std::size_t k = 0; k < signed_distance.size(); ++k) {
    const double outside = -signed_distance[k];
    if (!(outside > tolerance)) continue;  // NaN: not checked
    if (!flags.empty() && flags.back().samples.end == k) {
      flags.back().samples.end = k + 1;
      flags.back().worst = std::max(flags.back().worst, outside);
    } else {
      flags.push_back({std::string(series), cause, {k, k + 1}, outside});
    }
  }
  return flags;
}

std::vector<Flag> FlagNearZeroForce(std::string_view foot, std::span<const double> fz,
                                    std::span<const std::uint8_t> in_contact) {
  std::vector<Flag> flags;
  for (std::size_t k = 0; k < fz.size(); ++k) {
    if (in_contact[k] || !std::isfinite(fz[k])) continue;
    if (!flags.empty() && flags.back().samples.end == k) {
      flags.back().samples.end = k + 1;
      flags.back().worst = std::min(flags.back().worst, std::abs(fz[k]));
    } else {
      flags.push_back({std::string(foot), FlagCause::kNearZeroForce, {k, k + 1}, std::abs(fz[k])});
    }
  }
  return flags;
}

std::vector<ThresholdSweepRow> SweepForceThresholdOfDistances(std::span<const double> fz, const SeriesRows& cop_eq8,
                                                              std::span<const double> sole_signed_distance,
                                                              std::span<const double> thresholds, double dt,
                                                              double outside_tolerance) {
  const std::size_t n = fz.size();
  ZMPKIT_DEMAND(static_cast<std::size_t>(cop_eq8.cols()) == n && sole_signed_distance.size() == n);
  // A sample is kept at threshold t when its CoP is known and F_z ≥ t: at every threshold up to its
  // F_z. So one pass over the samples finds each one's level, the number of (sorted) thresholds it
  // passes, and a histogram by level gives every threshold's counts; a step between two samples is
  // kept at the thresholds both pass, up to the lower level. The counts and maxima are exact, as
  // a pass per threshold would find them.
  std::vector<double> sorted;
  for (double t : thresholds) {
    if (!std::isnan(t)) sorted.push_back(t);  // a NaN threshold keeps nothing
  }
  std::sort(sorted.begin(), sorted.end());
  const std::size_t levels = sorted.size() + 1;
  std::vector<std::size_t> kept_at_level(levels, 0), outside_at_level(levels, 0);
  std::vector<double> fastest_at_level(levels, 0.0);
  constexpr std::size_t kUnknown = std::numeric_limits<std::size_t>::max();
  std::size_t level_before = kUnknown;
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    const bool cop_known = std::isfinite(fz[k]) && std::isfinite(cop_eq8(0, K)) && std::isfinite(cop_eq8(1, K));
    if (!cop_known) {
      level_before = kUnknown;
      continue;
    }
    const auto level = static_cast<std::size_t>(std::upper_bound(sorted.begin(), sorted.end(), fz[k]) - sorted.begin());
    ++kept_at_level[level];
    if (-sole_signed_distance[k] > outside_tolerance) ++outside_at_level[level];  // NaN: no sole
    if (level_before != kUnknown) {
      // hypot's overflow care costs several times the rest here; CoP steps are metres.
      const double dx = cop_eq8(0, K) - cop_eq8(0, K - 1), dy = cop_eq8(1, K) - cop_eq8(1, K - 1);
      const std::size_t both = std::min(level, level_before);
      fastest_at_level[both] = std::max(fastest_at_level[both], std::sqrt(dx * dx + dy * dy) / dt);
    }
    level_before = level;
  }
  // Sorted threshold j keeps the samples and steps of every level above j.
  std::vector<std::size_t> kept(sorted.size()), outside(sorted.size());
  std::vector<double> fastest(sorted.size());
  std::size_t kept_sum = 0, outside_sum = 0;
  double fastest_above = 0.0;
  for (std::size_t j = sorted.size(); j-- > 0;) {
    kept_sum += kept_at_level[j + 1];
    outside_sum += outside_at_level[j + 1];
    fastest_above = std::max(fastest_above, fastest_at_level[j + 1]);
    kept[j] = kept_sum;
    outside[j] = outside_sum;
    fastest[j] = fastest_above;
  }
  std::vector<ThresholdSweepRow> rows;
  for (double threshold : thresholds) {
    ThresholdSweepRow row;
    row.threshold_N = threshold;
    if (std::isnan(threshold)) {
      row.masked_samples = n;
    } else {
      // The first of equal thresholds: every one of them keeps the same samples.
      const auto j = static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), threshold) - sorted.begin());
      row.masked_samples = n - kept[j];
      row.max_cop_speed_mps = fastest[j];
      row.outside_sole_samples = outside[j];
    }
    row.masked_time_s = static_cast<double>(row.masked_samples) * dt;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace zmpkit
