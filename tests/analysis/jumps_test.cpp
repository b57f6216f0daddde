// FlagJumps settles most steps by their squared length and leaves the rest to the speed itself:
// held here to the rule "a step is a jump when sqrt(dx² + dy²) / dt > max_speed", one step at a
// time, on random steps crowded around the limit and on every limit that is not a plain positive
// number.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "zmpkit/analysis/spikes.h"

namespace zmpkit {
namespace {

// The flags, by the rule, one step at a time: both ends of a jump are flagged, runs join.
std::vector<Flag> JumpsByTheRule(const SeriesRows& p, double dt, double max_speed) {
  std::vector<Flag> flags;
  for (Eigen::Index k = 0; k + 1 < p.cols(); ++k) {
    const double dx = p(0, k + 1) - p(0, k), dy = p(1, k + 1) - p(1, k);
    const double speed = std::sqrt(dx * dx + dy * dy) / dt;
    if (!(speed > max_speed)) continue;
    const auto K = static_cast<std::size_t>(k);
    if (!flags.empty() && flags.back().samples.end >= K) {
      flags.back().samples.end = K + 2;
      flags.back().worst = std::max(flags.back().worst, speed);
    } else {
      flags.push_back({"s", FlagCause::kJump, {K, K + 2}, speed});
    }
  }
  return flags;
}

TEST(FlagJumpsTest, FlagsTheStepsFasterThanTheLimitAndNoOthers) {
  const double kInf = std::numeric_limits<double>::infinity(), kNaN = std::numeric_limits<double>::quiet_NaN();
  const double dt = 0.001;
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n = 4000;
  SeriesRows p(2, static_cast<Eigen::Index>(n));
  p(0, 0) = p(1, 0) = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    // Steps of length within 1e-12 of 1 m/s · dt in a random direction, some much shorter or
    // longer, some unknown or infinite.
    const double angle = 3.2 * unit(random);
    double length = 0.001 * (1.0 + 1e-12 * unit(random));
    if (k % 5 == 0) length *= 0.01;
    if (k % 7 == 0) length *= 100.0;
    const auto K = static_cast<Eigen::Index>(k);
    p(0, K) = p(0, K - 1) + length * std::cos(angle);
    p(1, K) = p(1, K - 1) + length * std::sin(angle);
  }
  for (Eigen::Index k = 97; k < p.cols(); k += 97) p(0, k) = kNaN;
  for (Eigen::Index k = 389; k < p.cols(); k += 389) p(1, k) = kInf;
  std::size_t compared = 0;
  for (const double limit : {1.0, 0.5, 2.0, 1e-300, 0.0, -1.0, kNaN, kInf, 1e300}) {
    SCOPED_TRACE(limit);
    const std::vector<Flag> flags = FlagJumps("s", p, dt, limit);
    const std::vector<Flag> expected = JumpsByTheRule(p, dt, limit);
    ASSERT_EQ(flags.size(), expected.size());
    for (std::size_t i = 0; i < flags.size(); ++i) {
      EXPECT_EQ(flags[i].samples.begin, expected[i].samples.begin);
      EXPECT_EQ(flags[i].samples.end, expected[i].samples.end);
      EXPECT_EQ(flags[i].worst, expected[i].worst);
      EXPECT_EQ(flags[i].cause, FlagCause::kJump);
    }
    compared += flags.size();
  }
  EXPECT_GT(compared, 20u);
  // The boundary was exercised: many steps lie within 1e-9 of 1 m/s, on either side.
  std::size_t just_above = 0, just_below = 0;
  for (Eigen::Index k = 0; k + 1 < p.cols(); ++k) {
    const double dx = p(0, k + 1) - p(0, k), dy = p(1, k + 1) - p(1, k);
    const double speed = std::sqrt(dx * dx + dy * dy) / dt;
    if (std::abs(speed - 1.0) > 1e-9) continue;
    (speed > 1.0 ? just_above : just_below) += 1;
  }
  EXPECT_GT(just_above, 500u);
  EXPECT_GT(just_below, 500u);
}

}  // namespace
}  // namespace zmpkit
