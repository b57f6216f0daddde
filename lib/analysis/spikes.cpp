#include "zmpkit/analysis/spikes.h"

#include <algorithm>
#include <cmath>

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
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    const double dx = p(0, K + 1) - p(0, K), dy = p(1, K + 1) - p(1, K);
    const double speed = std::sqrt(dx * dx + dy * dy) / dt;  // hypot's overflow care costs 5x here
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

}  // namespace zmpkit
