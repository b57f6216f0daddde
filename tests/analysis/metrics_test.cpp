#include "zmpkit/analysis/metrics.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDt = 0.001;

// ---------------------------------------------------------------------------------------------
// CompareSeries

TEST(CompareSeriesTest, KnownErrors) {
  // e = a - b = {1, -1, 2, 0}: rms sqrt(6/4), bias 1/2, population variance 6/4 - 1/4.
  const std::vector<double> a = {1.0, 2.0, 5.0, 4.0};
  const std::vector<double> b = {0.0, 3.0, 3.0, 4.0};
  const std::vector<double> t = {0.0, 0.5, 1.0, 1.5};
  const ErrorStats stats = CompareSeries(a, b, t);
  EXPECT_EQ(stats.samples, 4u);
  EXPECT_DOUBLE_EQ(stats.rms, std::sqrt(1.5));
  EXPECT_DOUBLE_EQ(stats.bias, 0.5);
  EXPECT_DOUBLE_EQ(stats.std, std::sqrt(1.25));
  EXPECT_EQ(stats.max_abs, 2.0);
  EXPECT_EQ(stats.max_abs_time_s, 1.0);
}

TEST(CompareSeriesTest, TiedMaximumReportsTheFirstTime) {
  const std::vector<double> a = {0.0, 3.0, 0.0, -3.0};
  const std::vector<double> b = {0.0, 0.0, 0.0, 0.0};
  const std::vector<double> t = {10.0, 10.1, 10.2, 10.3};
  const ErrorStats stats = CompareSeries(a, b, t);
  EXPECT_EQ(stats.max_abs, 3.0);
  EXPECT_EQ(stats.max_abs_time_s, 10.1);
  EXPECT_DOUBLE_EQ(stats.bias, 0.0);
  EXPECT_DOUBLE_EQ(stats.rms, std::sqrt(4.5));
  EXPECT_DOUBLE_EQ(stats.std, std::sqrt(4.5));
}

TEST(CompareSeriesTest, SkipsSamplesWhereEitherIsNotFinite) {
  // Only samples 0 and 3 are used: e = {1, 3}. The huge errors elsewhere must not show.
  const std::vector<double> a = {1.0, kNaN, 100.0, 4.0, -kInf};
  const std::vector<double> b = {0.0, 0.0, kNaN, 1.0, 0.0};
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0, 4.0};
  const ErrorStats stats = CompareSeries(a, b, t);
  EXPECT_EQ(stats.samples, 2u);
  EXPECT_DOUBLE_EQ(stats.rms, std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(stats.bias, 2.0);
  EXPECT_DOUBLE_EQ(stats.std, 1.0);
  EXPECT_EQ(stats.max_abs, 3.0);
  EXPECT_EQ(stats.max_abs_time_s, 3.0);
}

TEST(CompareSeriesTest, MaskSelectsSamples) {
  const std::vector<double> a = {1.0, 50.0, -2.0, 7.0};
  const std::vector<double> b = {0.0, 0.0, 0.0, kNaN};
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0};
  const std::vector<std::uint8_t> use = {1, 0, 2, 1};  // any non-zero counts; sample 3 is NaN anyway
  const ErrorStats stats = CompareSeries(a, b, t, use);
  EXPECT_EQ(stats.samples, 2u);
  EXPECT_DOUBLE_EQ(stats.bias, -0.5);
  EXPECT_DOUBLE_EQ(stats.rms, std::sqrt(2.5));
  EXPECT_EQ(stats.max_abs, 2.0);
  EXPECT_EQ(stats.max_abs_time_s, 2.0);
}

TEST(CompareSeriesTest, NothingToCompareIsUndefinedNotZero) {
  const ErrorStats empty = CompareSeries({}, {}, {});
  EXPECT_EQ(empty.samples, 0u);
  EXPECT_TRUE(std::isnan(empty.rms));
  EXPECT_TRUE(std::isnan(empty.max_abs));
  EXPECT_TRUE(std::isnan(empty.bias));
  EXPECT_TRUE(std::isnan(empty.std));
  EXPECT_TRUE(std::isnan(empty.max_abs_time_s));

  const std::vector<double> a = {kNaN, 1.0};
  const std::vector<double> b = {0.0, kNaN};
  const std::vector<double> t = {0.0, 1.0};
  const ErrorStats none = CompareSeries(a, b, t);
  EXPECT_EQ(none.samples, 0u);
  EXPECT_TRUE(std::isnan(none.rms));

  const std::vector<double> all = {1.0, 2.0};
  const std::vector<std::uint8_t> use_none = {0, 0};
  EXPECT_TRUE(std::isnan(CompareSeries(all, all, t, use_none).bias));
}

TEST(CompareSeriesTest, OneSample) {
  const std::vector<double> a = {2.5};
  const std::vector<double> b = {3.0};
  const std::vector<double> t = {7.0};
  const ErrorStats stats = CompareSeries(a, b, t);
  EXPECT_EQ(stats.samples, 1u);
  EXPECT_EQ(stats.rms, 0.5);
  EXPECT_EQ(stats.bias, -0.5);
  EXPECT_EQ(stats.std, 0.0);
  EXPECT_EQ(stats.max_abs, 0.5);
  EXPECT_EQ(stats.max_abs_time_s, 7.0);
}

TEST(CompareSeriesTest, SpreadStaysAccurateUnderALargeBias) {
  // e = 1000 ± 0.001 alternating: rms² - bias² would lose the spread to rounding.
  const std::size_t n = 60000;
  std::vector<double> a(n), b(n, 0.0), t(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = 1000.0 + (i % 2 == 0 ? 1e-3 : -1e-3);
    t[i] = static_cast<double>(i) * kDt;
  }
  const ErrorStats stats = CompareSeries(a, b, t);
  EXPECT_NEAR(stats.bias, 1000.0, 1e-9);
  EXPECT_NEAR(stats.std, 1e-3, 1e-12);
  EXPECT_NEAR(stats.rms, std::sqrt(1e6 + 1e-6), 1e-9);
}

TEST(CompareSeriesTest, MismatchedLengthsAreABug) {
  const std::vector<double> three = {1, 2, 3};
  const std::vector<double> two = {1, 2};
  const std::vector<std::uint8_t> use = {1, 1};
  EXPECT_ANY_THROW(CompareSeries(three, two, three));
  EXPECT_ANY_THROW(CompareSeries(three, three, two));
  EXPECT_ANY_THROW(CompareSeries(three, three, three, use));
}

// ---------------------------------------------------------------------------------------------
// CompareSeries2

TEST(CompareSeries2Test, EuclideanErrors) {
  // Errors (3, 4), (0, 0), (-5, 12): distances 5, 0, 13.
  const std::vector<double> ax = {3.0, 1.0, -4.0};
  const std::vector<double> ay = {4.0, 1.0, 12.5};
  const std::vector<double> bx = {0.0, 1.0, 1.0};
  const std::vector<double> by = {0.0, 1.0, 0.5};
  const std::vector<double> t = {0.0, 0.1, 0.2};
  const ErrorStats stats = CompareSeries2(ax, ay, bx, by, t);
  EXPECT_EQ(stats.samples, 3u);
  EXPECT_DOUBLE_EQ(stats.rms, std::sqrt(194.0 / 3.0));
  EXPECT_DOUBLE_EQ(stats.bias, 6.0);
  EXPECT_DOUBLE_EQ(stats.std, std::sqrt(194.0 / 3.0 - 36.0));
  EXPECT_EQ(stats.max_abs, 13.0);
  EXPECT_EQ(stats.max_abs_time_s, 0.2);
}

TEST(CompareSeries2Test, AnyUndefinedComponentDropsTheSample) {
  const std::vector<double> ax = {3.0, kNaN, 3.0, 3.0, 3.0, 6.0};
  const std::vector<double> ay = {4.0, 4.0, kNaN, 4.0, 4.0, 8.0};
  const std::vector<double> bx = {0.0, 0.0, 0.0, kInf, 0.0, 0.0};
  const std::vector<double> by = {0.0, 0.0, 0.0, 0.0, kNaN, 0.0};
  const std::vector<double> t = {0, 1, 2, 3, 4, 5};
  const ErrorStats stats = CompareSeries2(ax, ay, bx, by, t);
  EXPECT_EQ(stats.samples, 2u);  // samples 0 and 5: distances 5 and 10
  EXPECT_DOUBLE_EQ(stats.bias, 7.5);
  EXPECT_DOUBLE_EQ(stats.std, 2.5);
  EXPECT_EQ(stats.max_abs_time_s, 5.0);

  const std::vector<std::uint8_t> use = {1, 1, 1, 1, 1, 0};
  const ErrorStats masked = CompareSeries2(ax, ay, bx, by, t, use);
  EXPECT_EQ(masked.samples, 1u);
  EXPECT_EQ(masked.rms, 5.0);
  EXPECT_EQ(masked.std, 0.0);
}

TEST(CompareSeries2Test, NothingToCompareIsUndefined) {
  const ErrorStats stats = CompareSeries2({}, {}, {}, {}, {});
  EXPECT_EQ(stats.samples, 0u);
  EXPECT_TRUE(std::isnan(stats.rms));
  const std::vector<double> one = {1.0};
  const std::vector<double> none = {};
  EXPECT_ANY_THROW(CompareSeries2(one, one, one, none, one));
}

// ---------------------------------------------------------------------------------------------
// ComparePlanarByGroup

void ExpectSameStats(const ErrorStats& actual, const ErrorStats& expected, const std::string& what) {
  EXPECT_EQ(actual.samples, expected.samples) << what;
  for (const auto& [a, e, name] : {std::tuple{actual.rms, expected.rms, "rms"},
                                   std::tuple{actual.max_abs, expected.max_abs, "max_abs"},
                                   std::tuple{actual.bias, expected.bias, "bias"},
                                   std::tuple{actual.std, expected.std, "std"},
                                   std::tuple{actual.max_abs_time_s, expected.max_abs_time_s, "max_abs_time_s"}}) {
    if (std::isnan(e)) {
      EXPECT_TRUE(std::isnan(a)) << what << " " << name;
    } else {
      EXPECT_EQ(a, e) << what << " " << name;  // the same sums in the same order: the same bits
    }
  }
}

TEST(ComparePlanarByGroupTest, KnownErrorsPerGroup) {
  // Errors (3, 4) and (6, 8) in group 0, (0, -1) in group 1, (1, 0) in group 7 (no group of its
  // own: counted in "all" only), and a sample with x unknown in group 1 (y counts, planar not).
  const std::vector<double> ax = {3.0, 6.0, 0.0, 1.0, kNaN};
  const std::vector<double> ay = {4.0, 8.0, -1.0, 0.0, 2.0};
  const std::vector<double> bx(5, 0.0), by(5, 0.0);
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.3, 0.4};
  const std::vector<std::uint8_t> group = {0, 0, 1, 7, 1};
  const std::vector<PlanarErrorStats> stats = ComparePlanarByGroup(ax, ay, bx, by, t, group, 3);
  ASSERT_EQ(stats.size(), 4u);
  // all: x errors 3, 6, 0, 1; y errors 4, 8, -1, 0, 2; planar 5, 10, 1, 1.
  EXPECT_EQ(stats[0].x.samples, 4u);
  EXPECT_DOUBLE_EQ(stats[0].x.bias, 2.5);
  EXPECT_EQ(stats[0].y.samples, 5u);
  EXPECT_DOUBLE_EQ(stats[0].y.bias, 13.0 / 5.0);
  EXPECT_EQ(stats[0].planar.samples, 4u);
  EXPECT_DOUBLE_EQ(stats[0].planar.rms, std::sqrt(127.0 / 4.0));
  EXPECT_EQ(stats[0].planar.max_abs, 10.0);
  EXPECT_EQ(stats[0].planar.max_abs_time_s, 0.1);
  // group 0: planar 5 and 10.
  EXPECT_EQ(stats[1].planar.samples, 2u);
  EXPECT_DOUBLE_EQ(stats[1].planar.bias, 7.5);
  EXPECT_DOUBLE_EQ(stats[1].planar.std, 2.5);
  // group 1: x error 0 (one sample), y errors -1 and 2, planar 1.
  EXPECT_EQ(stats[2].x.samples, 1u);
  EXPECT_EQ(stats[2].x.rms, 0.0);
  EXPECT_EQ(stats[2].y.samples, 2u);
  EXPECT_DOUBLE_EQ(stats[2].y.bias, 0.5);
  EXPECT_EQ(stats[2].y.max_abs, 2.0);
  EXPECT_EQ(stats[2].y.max_abs_time_s, 0.4);
  EXPECT_EQ(stats[2].planar.samples, 1u);
  EXPECT_EQ(stats[2].planar.rms, 1.0);
  // group 2 has no sample: undefined, not zero.
  EXPECT_EQ(stats[3].planar.samples, 0u);
  EXPECT_TRUE(std::isnan(stats[3].x.rms));
  EXPECT_TRUE(std::isnan(stats[3].planar.bias));
}

// "All" merges the groups' sums (and the rest's), so its sums are formed in another order than one
// pass over every sample: the same numbers to rounding, the same count and maximum exactly.
void ExpectCloseStats(const ErrorStats& actual, const ErrorStats& expected, const std::string& what) {
  EXPECT_EQ(actual.samples, expected.samples) << what;
  EXPECT_EQ(actual.max_abs, expected.max_abs) << what;
  EXPECT_EQ(actual.max_abs_time_s, expected.max_abs_time_s) << what;
  for (const auto& [a, e, name] : {std::tuple{actual.rms, expected.rms, "rms"},
                                   std::tuple{actual.bias, expected.bias, "bias"},
                                   std::tuple{actual.std, expected.std, "std"}}) {
    EXPECT_NEAR(a, e, 1e-14 * std::abs(e)) << what << " " << name;
    EXPECT_NE(a, 0.0) << what << " " << name;  // the data make each of them nonzero
  }
}

TEST(ComparePlanarByGroupTest, EqualsCompareSeriesWithTheGroupsMasksToTheLastBit) {
  // The oracle: CompareSeries and CompareSeries2 over each group's mask; over every sample, to
  // rounding (ExpectCloseStats).
  const std::size_t n = 5000;
  std::vector<double> ax(n), ay(n), bx(n), by(n), t(n);
  std::vector<std::uint8_t> group(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = 0.001 * static_cast<double>(i);
    t[i] = s;
    ax[i] = 0.03 + 0.1 * std::sin(3.0 * s);
    ay[i] = -0.02 + 0.05 * std::cos(5.0 * s);
    bx[i] = 0.1 * std::sin(3.0 * s + 0.01) + 0.001 * std::sin(97.0 * s);
    by[i] = 0.05 * std::cos(5.0 * s - 0.02);
    group[i] = static_cast<std::uint8_t>((i / 37) % 5);  // 3 and 4: beyond the 3 groups
  }
  for (std::size_t i = 0; i < n; i += 101) ax[i] = kNaN;
  for (std::size_t i = 50; i < n; i += 173) by[i] = kInf;
  const std::size_t groups = 3;
  const std::vector<PlanarErrorStats> stats = ComparePlanarByGroup(ax, ay, bx, by, t, group, groups);
  ASSERT_EQ(stats.size(), groups + 1);
  for (std::size_t g = 0; g <= groups; ++g) {
    std::vector<std::uint8_t> use;
    if (g > 0) {
      use.resize(n);
      for (std::size_t i = 0; i < n; ++i) use[i] = group[i] == g - 1 ? 1 : 0;
    }
    const std::string what = "entry " + std::to_string(g);
    const auto expect = g == 0 ? ExpectCloseStats : ExpectSameStats;
    expect(stats[g].x, CompareSeries(ax, bx, t, use), what + " x");
    expect(stats[g].y, CompareSeries(ay, by, t, use), what + " y");
    expect(stats[g].planar, CompareSeries2(ax, ay, bx, by, t, use), what + " planar");
  }
  // No groups: the overall entry alone, one pass over every sample, as CompareSeries makes it.
  const std::vector<PlanarErrorStats> overall = ComparePlanarByGroup(ax, ay, bx, by, t, group, 0);
  ASSERT_EQ(overall.size(), 1u);
  ExpectSameStats(overall[0].x, CompareSeries(ax, bx, t), "groups = 0 x");
  ExpectSameStats(overall[0].planar, CompareSeries2(ax, ay, bx, by, t), "groups = 0 planar");
  ExpectCloseStats(overall[0].planar, stats[0].planar, "groups = 0 against 3 groups");
}

TEST(ComparePlanarByGroupTest, MergedGroupsKeepTheSpreadUnderALargeBias) {
  // x errors 1000 ± 0.001 alternating, in runs of 250 samples per group (and some in none): "all"
  // merges the groups' running sums, which must keep the spread as one pass does.
  const std::size_t n = 60000;
  std::vector<double> ax(n), zero(n, 0.0), t(n);
  std::vector<std::uint8_t> group(n);
  for (std::size_t i = 0; i < n; ++i) {
    ax[i] = 1000.0 + (i % 2 == 0 ? 1e-3 : -1e-3);
    t[i] = static_cast<double>(i) * kDt;
    group[i] = static_cast<std::uint8_t>((i / 250) % 4);  // 3: no group of its own
  }
  const std::vector<PlanarErrorStats> stats = ComparePlanarByGroup(ax, zero, zero, zero, t, group, 3);
  EXPECT_EQ(stats[0].x.samples, n);
  EXPECT_NEAR(stats[0].x.bias, 1000.0, 1e-9);
  EXPECT_NEAR(stats[0].x.std, 1e-3, 1e-12);
  EXPECT_NEAR(stats[0].x.rms, std::sqrt(1e6 + 1e-6), 1e-9);
  for (std::size_t g = 1; g <= 3; ++g) {
    EXPECT_EQ(stats[g].x.samples, n / 4) << g;
    EXPECT_NEAR(stats[g].x.std, 1e-3, 1e-12) << g;
  }
}

TEST(ComparePlanarByGroupTest, EmptyInputAndMismatchedLengths) {
  const std::vector<PlanarErrorStats> none = ComparePlanarByGroup({}, {}, {}, {}, {}, {}, 2);
  ASSERT_EQ(none.size(), 3u);
  for (const PlanarErrorStats& s : none) {
    EXPECT_EQ(s.planar.samples, 0u);
    EXPECT_TRUE(std::isnan(s.planar.rms));
  }
  const std::vector<double> two = {1.0, 2.0};
  const std::vector<std::uint8_t> one_group = {0};
  EXPECT_ANY_THROW(ComparePlanarByGroup(two, two, two, two, two, one_group, 1));
}

// ---------------------------------------------------------------------------------------------
// EstimateLag

/// A noise-like burst sampled at x = i - shift: three incommensurate sines under a Hann window
/// over the middle 80 % of n samples, exactly zero outside it, with the sines' offset removed so
/// the unshifted samples sum to zero. Being zero (not a constant) at both ends, the burst makes
/// the correlations at lags k - 1 and k + 1 of an exact k-sample shift equal, so the parabola
/// must return k itself; the sub-sample tests sample the same function off the grid.
std::vector<double> Burst(std::size_t n, double shift) {
  const double centre = 0.5 * static_cast<double>(n);
  const double half_width = 0.4 * static_cast<double>(n);
  const auto window = [&](double x) {
    const double u = (x - centre) / half_width;
    return std::abs(u) < 1.0 ? 0.5 * (1.0 + std::cos(std::numbers::pi * u)) : 0.0;
  };
  const auto sines = [](double x) {
    return std::sin(2.0 * std::numbers::pi * x / 23.0) + 0.6 * std::sin(2.0 * std::numbers::pi * x / 9.7 + 1.0) +
           0.3 * std::sin(2.0 * std::numbers::pi * x / 5.3 + 2.0);
  };
  double weighted = 0.0;
  double weights = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i);
    weighted += window(x) * sines(x);
    weights += window(x);
  }
  const double offset = weighted / weights;
  std::vector<double> samples(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) - shift;
    samples[i] = window(x) * (sines(x) - offset);
  }
  return samples;
}

/// A Gaussian bump of 20 samples' width: its correlation falls monotonically with |lag|.
std::vector<double> Bump(std::size_t n, double shift) {
  std::vector<double> samples(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = (static_cast<double>(i) - shift - 0.5 * static_cast<double>(n)) / 20.0;
    samples[i] = std::exp(-0.5 * u * u);
  }
  return samples;
}

TEST(EstimateLagTest, WholeSampleShiftIsExact) {
  const std::size_t n = 2000;
  const LagEstimate estimate = EstimateLag(Burst(n, 3.0), Burst(n, 0.0), kDt, 0.05);
  EXPECT_NEAR(estimate.lag_s, 3.0 * kDt, 1e-9 * kDt);
  EXPECT_NEAR(estimate.correlation, 1.0, 1e-12);
  EXPECT_EQ(estimate.samples, n - 3);
}

TEST(EstimateLagTest, NegativeLagWhenALeads) {
  const std::size_t n = 2000;
  const LagEstimate estimate = EstimateLag(Burst(n, -5.0), Burst(n, 0.0), kDt, 0.05);
  EXPECT_NEAR(estimate.lag_s, -5.0 * kDt, 1e-9 * kDt);
  EXPECT_NEAR(estimate.correlation, 1.0, 1e-12);
  // Swapping the roles swaps the sign.
  EXPECT_NEAR(EstimateLag(Burst(n, 0.0), Burst(n, -5.0), kDt, 0.05).lag_s, 5.0 * kDt, 1e-9 * kDt);
}

TEST(EstimateLagTest, OffsetAndScaleDoNotMatter) {
  const std::size_t n = 2000;
  std::vector<double> a = Burst(n, 3.0);
  for (double& v : a) v = 0.2 + 0.5 * v;  // a ZMP 20 cm forward, half the swing
  const LagEstimate estimate = EstimateLag(a, Burst(n, 0.0), kDt, 0.05);
  EXPECT_NEAR(estimate.lag_s, 3.0 * kDt, 1e-9 * kDt);
  EXPECT_NEAR(estimate.correlation, 1.0, 1e-9);
}

TEST(EstimateLagTest, SubSampleShift) {
  const std::size_t n = 2000;
  for (const double shift : {2.4, 0.5, -1.7, 12.25}) {
    const LagEstimate estimate = EstimateLag(Burst(n, shift), Burst(n, 0.0), kDt, 0.05);
    EXPECT_NEAR(estimate.lag_s, shift * kDt, 0.05 * kDt) << shift;
    EXPECT_GT(estimate.correlation, 0.8) << shift;
  }
}

TEST(EstimateLagTest, GapsCostOnlySamples) {
  const std::size_t n = 2000;
  std::vector<double> a = Burst(n, 3.0);
  std::vector<double> b = Burst(n, 0.0);
  for (std::size_t i = 500; i < 600; ++i) a[i] = kNaN;
  for (std::size_t i = 1200; i < 1250; ++i) b[i] = kNaN;
  const LagEstimate estimate = EstimateLag(a, b, kDt, 0.05);
  EXPECT_NEAR(estimate.lag_s, 3.0 * kDt, 0.05 * kDt);
  EXPECT_GT(estimate.correlation, 0.999);
  // Pairs (a[i], b[i - 3]), i in [3, n): a's gap removes i in [500, 600), b's i in [1203, 1253).
  EXPECT_EQ(estimate.samples, n - 3 - 100 - 50);
}

TEST(EstimateLagTest, LongLogAtTheDesignSize) {
  const std::size_t n = 60000;
  const LagEstimate estimate = EstimateLag(Burst(n, 7.0), Burst(n, 0.0), kDt, 0.05);
  EXPECT_NEAR(estimate.lag_s, 7.0 * kDt, 1e-9 * kDt);
  EXPECT_EQ(estimate.samples, n - 7);
}

TEST(EstimateLagTest, PeakOnTheEdgeOfTheRangeIsNoEstimate) {
  const std::size_t n = 400;
  const LagEstimate beyond = EstimateLag(Bump(n, 10.0), Bump(n, 0.0), kDt, 0.005);
  EXPECT_TRUE(std::isnan(beyond.lag_s));
  EXPECT_GT(beyond.correlation, 0.0);  // the best there was, at +5 samples
  EXPECT_LT(beyond.correlation, 1.0);
  EXPECT_EQ(beyond.samples, n - 5);
  // With room to find it, the same pair gives the lag.
  EXPECT_NEAR(EstimateLag(Bump(n, 10.0), Bump(n, 0.0), kDt, 0.02).lag_s, 10.0 * kDt, 0.05 * kDt);
}

TEST(EstimateLagTest, TooFewSamplesIsUndefined) {
  const std::vector<double> nine = {0, 1, 0, -1, 0, 1, 0, -1, 0};
  const LagEstimate short_log = EstimateLag(nine, nine, kDt, 0.005);
  EXPECT_TRUE(std::isnan(short_log.lag_s));
  EXPECT_TRUE(std::isnan(short_log.correlation));
  EXPECT_EQ(short_log.samples, 9u);  // the largest overlap, at lag 0

  // Plenty of samples, but only 8 finite in a.
  std::vector<double> a = Burst(200, 0.0);
  const std::vector<double> b = a;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i < 96 || i >= 104) a[i] = kNaN;
  }
  EXPECT_TRUE(std::isnan(EstimateLag(a, b, kDt, 0.005).lag_s));

  const LagEstimate empty = EstimateLag({}, {}, kDt, 0.005);
  EXPECT_TRUE(std::isnan(empty.lag_s));
  EXPECT_EQ(empty.samples, 0u);
}

TEST(EstimateLagTest, ConstantSignalHasNoLag) {
  const std::vector<double> flat(500, 0.1);
  const LagEstimate estimate = EstimateLag(flat, Burst(500, 0.0), kDt, 0.01);
  EXPECT_TRUE(std::isnan(estimate.lag_s));
  EXPECT_TRUE(std::isnan(estimate.correlation));
}

TEST(EstimateLagTest, MeaninglessSettingsAreUndefined) {
  const std::vector<double> b = Burst(500, 0.0);
  const std::vector<double> a = Burst(500, 2.0);
  EXPECT_TRUE(std::isnan(EstimateLag(a, b, 0.0, 0.01).lag_s));
  EXPECT_TRUE(std::isnan(EstimateLag(a, b, -kDt, 0.01).lag_s));
  EXPECT_TRUE(std::isnan(EstimateLag(a, b, kNaN, 0.01).lag_s));
  EXPECT_TRUE(std::isnan(EstimateLag(a, b, kDt, kInf).lag_s));
  EXPECT_TRUE(std::isnan(EstimateLag(a, b, kDt, 0.5 * kDt).lag_s));  // not one sample either side
  EXPECT_NEAR(EstimateLag(a, b, kDt, 0.01).lag_s, 2.0 * kDt, 1e-9 * kDt);
  const std::vector<double> shorter(499, 0.0);
  EXPECT_ANY_THROW(EstimateLag(shorter, b, kDt, 0.01));
}

// EstimateLagAround searches around a shift without making the shifted copy: the same estimate
// as EstimateLag on the copy (b moved by `shift`, NaN where it has no sample), to the bit, plus
// the shift; with gaps in both signals and shifts either way. b is undefined near its ends, so
// that the copy loses no sample the search around the shift would pair (it pairs every sample of
// b there is).
TEST(EstimateLagTest, AroundAShiftIsTheSearchOnTheShiftedCopy) {
  const std::size_t n = 1500;
  std::vector<double> a = Burst(n, 2.3), b = Burst(n, 0.0);
  for (std::size_t i = 300; i < 320; ++i) a[i] = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 700; i < 705; ++i) b[i] = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 100; ++i) b[i] = b[n - 1 - i] = std::numeric_limits<double>::quiet_NaN();
  for (const std::ptrdiff_t shift : {-40, -3, 0, 2, 5, 41}) {
    std::vector<double> shifted(n, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < n; ++k) {
      const auto from = static_cast<std::ptrdiff_t>(k) - shift;
      if (from >= 0 && from < static_cast<std::ptrdiff_t>(n)) shifted[k] = b[static_cast<std::size_t>(from)];
    }
    for (const double range : {3.5 * kDt, 0.05}) {
      SCOPED_TRACE(::testing::Message() << "shift " << shift << ", range " << range);
      const LagEstimate on_copy = EstimateLag(a, shifted, kDt, range);
      const LagEstimate around = EstimateLagAround(a, b, shift, kDt, range);
      EXPECT_EQ(around.correlation, on_copy.correlation);
      EXPECT_EQ(around.samples, on_copy.samples);
      if (std::isnan(on_copy.lag_s)) {
        EXPECT_TRUE(std::isnan(around.lag_s));
      } else {
        EXPECT_EQ(around.lag_s, on_copy.lag_s + static_cast<double>(shift) * kDt);
      }
    }
  }
  // The shift that the burst's 2.3 samples round to leaves the remainder for the fine search.
  EXPECT_NEAR(EstimateLagAround(a, b, 2, kDt, 3.5 * kDt).lag_s, 2.3 * kDt, 0.05 * kDt);
}

}  // namespace
}  // namespace zmpkit
