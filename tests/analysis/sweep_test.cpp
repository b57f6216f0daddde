// The force-threshold sweep (spikes.h) against a pass per threshold written out here, on random
// forces and CoPs with unknown samples, forces equal to a threshold, feet without a sole, and
// thresholds unsorted, repeated and NaN; and one case counted by hand.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "zmpkit/analysis/spikes.h"

namespace zmpkit {
namespace {

// What the sweep means, threshold by threshold: a sample is kept when its force and CoP are known
// and F_z ≥ threshold; the fastest step is between two kept neighbours.
std::vector<ThresholdSweepRow> SweepOneThresholdAtATime(std::span<const double> fz, const SeriesRows& cop,
                                                        const std::vector<Polygon2>& soles,
                                                        std::span<const double> thresholds, double dt, double tolerance) {
  const std::size_t n = fz.size();
  auto known = [&](std::size_t k) { return std::isfinite(fz[k]) && std::isfinite(cop(0, k)) && std::isfinite(cop(1, k)); };
  std::vector<ThresholdSweepRow> rows;
  for (double threshold : thresholds) {
    ThresholdSweepRow row;
    row.threshold_N = threshold;
    auto kept = [&](std::size_t k) { return known(k) && fz[k] >= threshold; };
    for (std::size_t k = 0; k < n; ++k) {
      if (!kept(k)) {
        ++row.masked_samples;
        continue;
      }
      if (k + 1 < n && kept(k + 1)) {
        const double dx = cop(0, k + 1) - cop(0, k), dy = cop(1, k + 1) - cop(1, k);
        row.max_cop_speed_mps = std::max(row.max_cop_speed_mps, std::sqrt(dx * dx + dy * dy) / dt);
      }
      if (!soles[k].empty() && -SignedDistance(soles[k], Eigen::Vector2d(cop(0, k), cop(1, k))) > tolerance) {
        ++row.outside_sole_samples;
      }
    }
    row.masked_time_s = static_cast<double>(row.masked_samples) * dt;
    rows.push_back(row);
  }
  return rows;
}

void ExpectSameRows(const std::vector<ThresholdSweepRow>& got, const std::vector<ThresholdSweepRow>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "threshold " << want[i].threshold_N);
    EXPECT_TRUE(got[i].threshold_N == want[i].threshold_N || (std::isnan(got[i].threshold_N) && std::isnan(want[i].threshold_N)));
    EXPECT_EQ(got[i].masked_samples, want[i].masked_samples);
    EXPECT_EQ(got[i].masked_time_s, want[i].masked_time_s);
    EXPECT_EQ(got[i].max_cop_speed_mps, want[i].max_cop_speed_mps);
    EXPECT_EQ(got[i].outside_sole_samples, want[i].outside_sole_samples);
  }
}

TEST(ForceThresholdSweep, MatchesAPassPerThresholdOnRandomFeet) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<double> thresholds{30, 5, 100, 5, std::nan(""), 0, 20, 75};
  const Polygon2 sole{{-0.05, -0.03}, {0.05, -0.03}, {0.05, 0.03}, {-0.05, 0.03}};
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 500;
    std::vector<double> fz(n);
    SeriesRows cop(2, static_cast<Eigen::Index>(n));
    std::vector<Polygon2> soles(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double r = u(rng);
      // Forces on the thresholds themselves, inside the range, negative, and unknown.
      fz[k] = r < 0.1 ? std::nan("") : r < 0.3 ? thresholds[static_cast<std::size_t>(u(rng) * 8) % 8] : 150.0 * u(rng) - 20.0;
      cop(0, k) = u(rng) < 0.05 ? std::nan("") : 0.12 * (u(rng) - 0.5);
      cop(1, k) = 0.08 * (u(rng) - 0.5);
      if (u(rng) < 0.9) soles[k] = sole;
    }
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    auto sole_at = [&soles](std::size_t k) -> const Polygon2& { return soles[k]; };
    ExpectSameRows(SweepForceThreshold(fz, cop, sole_at, thresholds, 0.001, 0.01),
                   SweepOneThresholdAtATime(fz, cop, soles, thresholds, 0.001, 0.01));
  }
}

TEST(ForceThresholdSweep, SmallCaseCountedByHand) {
  // F_z 10, 40, 40, unknown, 60; CoP steps of 1 mm, the last sample 20 cm outside its sole.
  const std::vector<double> fz{10.0, 40.0, 40.0, std::nan(""), 60.0};
  SeriesRows cop(2, 5);
  cop << 0.000, 0.001, 0.002, 0.003, 0.200,
         0.000, 0.000, 0.000, 0.000, 0.000;
  const Polygon2 sole{{-0.05, -0.03}, {0.05, -0.03}, {0.05, 0.03}, {-0.05, 0.03}};
  auto sole_at = [&sole](std::size_t) -> const Polygon2& { return sole; };
  const std::vector<double> thresholds{50.0, 5.0, 40.0};
  const std::vector<ThresholdSweepRow> rows = SweepForceThreshold(fz, cop, sole_at, thresholds, 0.01, 0.01);
  ASSERT_EQ(rows.size(), 3u);
  // 50 N keeps the last sample alone: no step, and it lies outside.
  EXPECT_EQ(rows[0].masked_samples, 4u);
  EXPECT_EQ(rows[0].max_cop_speed_mps, 0.0);
  EXPECT_EQ(rows[0].outside_sole_samples, 1u);
  // 5 N keeps all but the unknown one: steps 0-1 and 1-2 of 1 mm in 0.01 s.
  EXPECT_EQ(rows[1].masked_samples, 1u);
  EXPECT_NEAR(rows[1].max_cop_speed_mps, 0.1, 1e-12);
  EXPECT_EQ(rows[1].outside_sole_samples, 1u);
  // 40 N (F_z equal to it counts as kept): samples 1, 2 and 4.
  EXPECT_EQ(rows[2].masked_samples, 2u);
  EXPECT_NEAR(rows[2].max_cop_speed_mps, 0.1, 1e-12);
  EXPECT_NEAR(rows[2].masked_time_s, 0.02, 1e-15);
}

}  // namespace
}  // namespace zmpkit
