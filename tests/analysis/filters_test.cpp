#include "zmpkit/analysis/filters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "zmpkit/analysis/differentiation.h"
#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

// A polynomial sum_j c[j] t^j and its first two derivatives.
struct Polynomial {
  std::vector<double> c;
  double Derivative(int d, double t) const {
    double value = 0.0;
    for (int j = static_cast<int>(c.size()) - 1; j >= d; --j) {
      double falling = 1.0;
      for (int m = 0; m < d; ++m) falling *= j - m;
      value = value * t + c[j] * falling;
    }
    return value;
  }
};

std::vector<double> Sampled(const Polynomial& p, int derivative, double t0, double dt, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = p.Derivative(derivative, t0 + dt * static_cast<double>(i));
  return v;
}

double MaxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Every sample equal to `expected` within tolerance * (largest |expected|): relative to the
// signal's scale, since a pointwise relative error means nothing at a zero crossing.
void ExpectCloseEverywhere(const std::vector<double>& actual, const std::vector<double>& expected, double tolerance) {
  ASSERT_EQ(actual.size(), expected.size());
  const double scale = std::max(MaxAbs(expected), 1e-300);
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_NEAR(actual[i], expected[i], tolerance * scale) << "sample " << i << " of " << actual.size();
  }
}

std::vector<double> Apply(const SavitzkyGolay& sg, const std::vector<double>& x, double dt, int derivative) {
  std::vector<double> out(x.size(), 12345.0);
  sg.Apply(x, dt, derivative, out);
  return out;
}

std::vector<double> Differences(const std::vector<double>& x, double dt, int derivative) {
  std::vector<double> out(x.size(), 12345.0);
  FiniteDifference(x, dt, derivative, out);
  return out;
}

std::vector<double> Smoothed(std::span<const SecondOrderSection> sections, const std::vector<double>& x) {
  std::vector<double> out(x.size(), 12345.0);
  FiltFilt(sections, x, out);
  return out;
}

// --- runs ----------------------------------------------------------------------------------------

TEST(FiniteRunsTest, NaNAndInfinityEndRuns) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> x{kNaN, 1, 2, inf, 3, -inf, kNaN, 4, 5, 6};
  const std::vector<SampleInterval> expected{{1, 3}, {4, 5}, {7, 10}};
  EXPECT_EQ(FiniteRuns(x), expected);
  EXPECT_TRUE(FiniteRuns(std::vector<double>{}).empty());
}

TEST(ApplyPerFiniteRunTest, ShortRunsAndGapsBecomeNaN) {
  const std::vector<double> x{1, 2, kNaN, 3, kNaN, 4, 5, 6};
  std::vector<double> out(x.size(), 0.0);
  std::vector<std::size_t> run_sizes;
  ApplyPerFiniteRun(x, out, 2, [&](std::span<const double> run, std::span<double> run_out) {
    run_sizes.push_back(run.size());
    for (std::size_t i = 0; i < run.size(); ++i) run_out[i] = 10 * run[i];
  });
  EXPECT_EQ(run_sizes, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(out[0], 10);
  EXPECT_EQ(out[1], 20);
  EXPECT_TRUE(std::isnan(out[2]));
  EXPECT_TRUE(std::isnan(out[3]));  // a run of one, below min_run
  EXPECT_TRUE(std::isnan(out[4]));
  EXPECT_EQ(out[7], 60);
}

TEST(ApplyPerFiniteRunTest, OverlappingOrMismatchedBuffersAreBugs) {
  std::vector<double> x{1, 2, 3, 4};
  const auto nothing = [](std::span<const double>, std::span<double>) {};
  EXPECT_THROW(ApplyPerFiniteRun(x, x, 1, nothing), InternalError);
  EXPECT_THROW(ApplyPerFiniteRun(std::span<const double>(x).first(3), std::span<double>(x).last(3), 1, nothing),
               InternalError);
  std::vector<double> short_out(3);
  EXPECT_THROW(ApplyPerFiniteRun(x, short_out, 1, nothing), InternalError);
  std::vector<double> out(4);
  EXPECT_NO_THROW(ApplyPerFiniteRun(x, out, 1, nothing));
}

// --- Savitzky-Golay window rule ------------------------------------------------------------------

TEST(SavitzkyGolayWindowTest, RoundsToOddSamples) {
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.05, 3}, 0.01), 5);    // 5 already odd
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.05, 3}, 0.001), 51);  // 50 -> 51
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.04, 3}, 0.01), 5);    // 4 -> 5
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.064, 2}, 0.01), 7);   // round(6.4) = 6 -> 7
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.066, 2}, 0.01), 7);   // round(6.6) = 7
  EXPECT_EQ(SavitzkyGolayWindowSamples({false, 0.05, 3}, 0.001), 51);  // enabled is not looked at
}

TEST(SavitzkyGolayWindowTest, NeverBelowWhatTheOrderNeeds) {
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.001, 3}, 0.01), 5);  // order + 1 = 4 -> 5
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.001, 4}, 0.01), 5);
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.001, 5}, 0.01), 7);
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.001, 2}, 0.01), 3);
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.001, 0}, 0.01), 3);  // at least 3
  EXPECT_EQ(SavitzkyGolayWindowSamples({true, 0.05, 10}, 0.01), 11);
}

TEST(SavitzkyGolayCheckTest, NamesTheBadValueAndTheRange) {
  EXPECT_EQ(CheckSavitzkyGolay({true, 0.05, 3}, 0.001), "");
  EXPECT_EQ(CheckSavitzkyGolay({false, -1.0, -7}, 0.001), "");  // disabled: unused, unchecked

  const std::string low = CheckSavitzkyGolay({true, 0.05, 1}, 0.001);
  EXPECT_NE(low.find("order 1"), std::string::npos) << low;
  EXPECT_NE(low.find("derivative 2"), std::string::npos) << low;
  EXPECT_EQ(CheckSavitzkyGolay({true, 0.05, 1}, 0.001, 1), "");

  const std::string high = CheckSavitzkyGolay({true, 0.05, 11}, 0.001);
  EXPECT_NE(high.find("order 11"), std::string::npos) << high;
  EXPECT_NE(high.find("2 to 10"), std::string::npos) << high;

  const std::string zero = CheckSavitzkyGolay({true, 0.0, 3}, 0.001);
  EXPECT_NE(zero.find("window 0 s"), std::string::npos) << zero;
  const std::string nan = CheckSavitzkyGolay({true, kNaN, 3}, 0.001);
  EXPECT_NE(nan.find("window nan s"), std::string::npos) << nan;
  const std::string huge = CheckSavitzkyGolay({true, 20.0, 3}, 0.001);  // 20001 samples
  EXPECT_NE(huge.find("10001 samples"), std::string::npos) << huge;
  EXPECT_EQ(CheckSavitzkyGolay({true, 10.0, 3}, 0.001), "");  // exactly the longest window

  const std::string step = CheckSavitzkyGolay({true, 0.05, 3}, 0.0);
  EXPECT_NE(step.find("step 0 s"), std::string::npos) << step;
}

TEST(SavitzkyGolayWindowTest, RejectedOptionsAreBugsThere) {
  EXPECT_THROW(SavitzkyGolayWindowSamples({true, 0.05, 3}, 0.0), InternalError);
  EXPECT_THROW(SavitzkyGolayWindowSamples({true, -0.05, 3}, 0.01), InternalError);
  EXPECT_THROW(SavitzkyGolayWindowSamples({true, 1e300, 3}, 0.01), InternalError);
  EXPECT_THROW(SavitzkyGolayWindowSamples({true, 0.05, -1}, 0.01), InternalError);
}

// --- Savitzky-Golay filter -----------------------------------------------------------------------

TEST(SavitzkyGolayTest, ExactOnPolynomialsUpToItsOrderAtEverySample) {
  struct Case {
    int window, order;
  };
  const Polynomial full{{0.7, -2.0, 3.0, -1.5, 0.8, -0.3, 0.05}};
  for (const Case c : {Case{5, 3}, Case{7, 2}, Case{11, 3}, Case{51, 3}, Case{9, 6}, Case{5, 4}}) {
    SCOPED_TRACE(testing::Message() << "window " << c.window << " order " << c.order);
    const Polynomial p{{full.c.begin(), full.c.begin() + c.order + 1}};  // degree == order
    const double dt = 0.01;
    const double t0 = -0.4;
    const std::size_t n = static_cast<std::size_t>(c.window) + 40;
    const SavitzkyGolay sg(c.window, c.order);
    EXPECT_EQ(sg.window(), c.window);
    EXPECT_EQ(sg.order(), c.order);
    const std::vector<double> x = Sampled(p, 0, t0, dt, n);
    for (int d = 0; d <= 2; ++d) {
      SCOPED_TRACE(testing::Message() << "derivative " << d);
      ExpectCloseEverywhere(Apply(sg, x, dt, d), Sampled(p, d, t0, dt, n), 1e-9);
    }
  }
}

TEST(SavitzkyGolayTest, LowOrdersAndTheShortestRun) {
  // Order 0 is a moving average: exact on constants; order 1 exact on lines.
  const std::vector<double> constant(9, -3.25);
  ExpectCloseEverywhere(Apply(SavitzkyGolay(3, 0), constant, 0.1, 0), constant, 1e-12);
  const Polynomial line{{2.0, -0.5}};
  const std::vector<double> x = Sampled(line, 0, 1.0, 0.1, 12);
  const SavitzkyGolay sg(5, 1);
  ExpectCloseEverywhere(Apply(sg, x, 0.1, 0), x, 1e-12);
  ExpectCloseEverywhere(Apply(sg, x, 0.1, 1), std::vector<double>(12, -0.5), 1e-12);
  // A run exactly one window long is all edge: every sample comes from the one fit.
  const Polynomial cubic{{1.0, 1.0, -2.0, 0.5}};
  const std::vector<double> five = Sampled(cubic, 0, 0.0, 0.2, 5);
  ExpectCloseEverywhere(Apply(SavitzkyGolay(5, 3), five, 0.2, 2), Sampled(cubic, 2, 0.0, 0.2, 5), 1e-9);
}

TEST(SavitzkyGolayTest, AveragesAwayWhatItsOrderCannotFollow) {
  // Order 1 over 3 samples: the centred value is the plain average of the three.
  const std::vector<double> x{0, 3, 0, 3, 0};
  const std::vector<double> y = Apply(SavitzkyGolay(3, 1), x, 1.0, 0);
  EXPECT_NEAR(y[1], 1.0, 1e-12);
  EXPECT_NEAR(y[2], 2.0, 1e-12);
  EXPECT_NEAR(y[3], 1.0, 1e-12);
  // The ends read the first/last window's line at offset -1/+1; both windows are 0, 3, 0, whose
  // least-squares line is the constant 1.
  EXPECT_NEAR(y[0], 1.0, 1e-12);
  EXPECT_NEAR(y[4], 1.0, 1e-12);
}

TEST(SavitzkyGolayTest, SecondDerivativeOfASlowSine) {
  // 1 Hz at 1 kHz through 51 samples (0.05 s): the cubic fit's bias on sin'' is about
  // (omega T)^2 / 20 ~ 0.1 % of the amplitude inside (T = half window), and a few times that
  // at the ends, where the fit is read off-centre.
  const double dt = 0.001;
  const double omega = 2.0 * kPi * 1.0;
  const std::size_t n = 2000;
  std::vector<double> x(n), expected(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * static_cast<double>(i);
    x[i] = std::sin(omega * t);
    expected[i] = -omega * omega * std::sin(omega * t);
  }
  const std::vector<double> y = Apply(SavitzkyGolay(51, 3), x, dt, 2);
  const double amplitude = omega * omega;
  for (std::size_t i = 0; i < n; ++i) {
    const bool edge = i < 25 || i >= n - 25;
    EXPECT_NEAR(y[i], expected[i], (edge ? 0.01 : 0.002) * amplitude) << "sample " << i;
  }
}

TEST(SavitzkyGolayTest, ANaNSplitsTheSignalIntoRunsFilteredApart) {
  // Different cubics on either side of the gap: each side exact, edges next to the gap included,
  // so neither run saw the other's samples.
  const Polynomial left{{1.0, 2.0, -3.0, 4.0}};
  const Polynomial right{{-5.0, 0.5, 7.0, -2.0}};
  const double dt = 0.02;
  const std::size_t n_left = 12;
  const std::size_t n_right = 9;
  std::vector<double> x = Sampled(left, 0, 0.0, dt, n_left);
  x.push_back(kNaN);
  const std::vector<double> x_right = Sampled(right, 0, dt * (n_left + 1), dt, n_right);
  x.insert(x.end(), x_right.begin(), x_right.end());
  const SavitzkyGolay sg(7, 3);
  for (int d = 0; d <= 2; ++d) {
    SCOPED_TRACE(testing::Message() << "derivative " << d);
    const std::vector<double> y = Apply(sg, x, dt, d);
    ExpectCloseEverywhere({y.begin(), y.begin() + n_left}, Sampled(left, d, 0.0, dt, n_left), 1e-9);
    EXPECT_TRUE(std::isnan(y[n_left]));
    ExpectCloseEverywhere({y.begin() + n_left + 1, y.end()}, Sampled(right, d, dt * (n_left + 1), dt, n_right), 1e-9);
  }
}

TEST(SavitzkyGolayTest, RunsShorterThanTheWindowAreNaN) {
  std::vector<double> x(20, 1.0);
  x[6] = kNaN;    // run [0, 6): 6 < 7 samples
  x[14] = kNaN;   // run [7, 14): exactly 7
  // run [15, 20): 5 samples
  const std::vector<double> y = Apply(SavitzkyGolay(7, 2), x, 0.01, 0);
  for (std::size_t i = 0; i < 20; ++i) {
    const bool defined = i >= 7 && i < 14;
    if (defined) {
      EXPECT_NEAR(y[i], 1.0, 1e-12) << i;
    } else {
      EXPECT_TRUE(std::isnan(y[i])) << i;
    }
  }
}

TEST(SavitzkyGolayTest, EmptyAndSingleSample) {
  const SavitzkyGolay sg(5, 3);
  EXPECT_TRUE(Apply(sg, {}, 0.01, 1).empty());
  const std::vector<double> one = Apply(sg, {2.0}, 0.01, 0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(std::isnan(one[0]));
}

TEST(SavitzkyGolayTest, BrokenPreconditionsAreBugs) {
  EXPECT_THROW(SavitzkyGolay(4, 2), InternalError);   // even
  EXPECT_THROW(SavitzkyGolay(5, 5), InternalError);   // window not above order
  EXPECT_THROW(SavitzkyGolay(5, -1), InternalError);  // negative order
  const SavitzkyGolay linear(5, 1);
  const std::vector<double> x(10, 1.0);
  std::vector<double> out(10);
  EXPECT_THROW(linear.Apply(x, 0.01, 2, out), InternalError);  // a line has no second derivative to give
  EXPECT_THROW(linear.Apply(x, 0.0, 0, out), InternalError);
  EXPECT_THROW(linear.Apply(x, 0.01, -1, out), InternalError);
  std::vector<double> short_out(9);
  EXPECT_THROW(linear.Apply(x, 0.01, 0, short_out), InternalError);
}

// --- finite differences --------------------------------------------------------------------------

TEST(FiniteDifferenceTest, ExactOnQuadraticsIncludingTheEnds) {
  const Polynomial p{{0.3, -1.7, 2.9}};
  const double dt = 0.05;
  for (const std::size_t n : {std::size_t{3}, std::size_t{4}, std::size_t{25}}) {
    SCOPED_TRACE(testing::Message() << n << " samples");
    const std::vector<double> x = Sampled(p, 0, -0.6, dt, n);
    for (int d = 0; d <= 2; ++d) {
      SCOPED_TRACE(testing::Message() << "derivative " << d);
      ExpectCloseEverywhere(Differences(x, dt, d), Sampled(p, d, -0.6, dt, n), 1e-12);
    }
  }
}

TEST(FiniteDifferenceTest, SecondDerivativeIsSecondOrderAtTheEndsToo) {
  // Second-order stencils are exact on cubics for the second derivative (their error is in
  // x''''), the end ones included; the three-point end stencil would be off by 6 c3 dt.
  const Polynomial cubic{{1.0, -2.0, 0.5, 3.0}};
  const double dt = 0.1;
  const std::vector<double> x = Sampled(cubic, 0, 0.0, dt, 8);
  ExpectCloseEverywhere(Differences(x, dt, 2), Sampled(cubic, 2, 0.0, dt, 8), 1e-12);
}

TEST(FiniteDifferenceTest, CentralFirstDerivativeOfACubicHasItsKnownError) {
  // (x(t+h) - x(t-h)) / 2h = x'(t) + h^2 x'''(t) / 6: for t^3, 3 t^2 + h^2.
  const Polynomial cubic{{0.0, 0.0, 0.0, 1.0}};
  const double dt = 0.1;
  const std::vector<double> y = Differences(Sampled(cubic, 0, 0.0, dt, 6), dt, 1);
  for (std::size_t i = 1; i < 5; ++i) {
    const double t = dt * static_cast<double>(i);
    EXPECT_NEAR(y[i], 3.0 * t * t + dt * dt, 1e-12) << i;
  }
}

TEST(FiniteDifferenceTest, RunsOfFewerThanThreeSamplesAreNaN) {
  const std::vector<double> x{1, 2, kNaN, 0, 1, 4, kNaN, 7};
  for (int d = 1; d <= 2; ++d) {
    const std::vector<double> y = Differences(x, 1.0, d);
    EXPECT_TRUE(std::isnan(y[0]) && std::isnan(y[1]) && std::isnan(y[2]) && std::isnan(y[6]) && std::isnan(y[7]));
    // 0, 1, 4 is t^2 at t = 0, 1, 2.
    EXPECT_NEAR(y[3], d == 1 ? 0.0 : 2.0, 1e-12);
    EXPECT_NEAR(y[4], d == 1 ? 2.0 : 2.0, 1e-12);
    EXPECT_NEAR(y[5], d == 1 ? 4.0 : 2.0, 1e-12);
  }
}

TEST(FiniteDifferenceTest, DerivativeZeroCopiesEvenShortRuns) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> x{1.5, kNaN, -2.0, inf, 3.0, 4.0};
  const std::vector<double> y = Differences(x, 0.01, 0);
  EXPECT_EQ(y[0], 1.5);
  EXPECT_TRUE(std::isnan(y[1]));
  EXPECT_EQ(y[2], -2.0);
  EXPECT_TRUE(std::isnan(y[3]));  // infinity is masked, and masked is NaN
  EXPECT_EQ(y[4], 3.0);
  EXPECT_EQ(y[5], 4.0);
}

TEST(FiniteDifferenceTest, EmptyInputAndBrokenPreconditions) {
  EXPECT_TRUE(Differences({}, 0.01, 2).empty());
  const std::vector<double> x(5, 1.0);
  std::vector<double> out(5);
  EXPECT_THROW(FiniteDifference(x, 0.01, 3, out), InternalError);
  EXPECT_THROW(FiniteDifference(x, -0.01, 1, out), InternalError);
  EXPECT_THROW(FiniteDifference(x, kNaN, 1, out), InternalError);
}

// --- Butterworth design --------------------------------------------------------------------------

TEST(ButterworthDesignTest, CoefficientsOfKnownDesigns) {
  // At fc = fs/4 the pre-warped k = tan(pi/4) = 1. Order 2: d = 2 sin(pi/4) = sqrt(2), so
  // a0 = 2 + sqrt(2) and b = [1, 2, 1] / (2 + sqrt(2)) = [0.29289, 0.58579, 0.29289],
  // a1 = 2 (1 - 1) / a0 = 0, a2 = (2 - sqrt(2)) / (2 + sqrt(2)) = 3 - 2 sqrt(2) = 0.17157.
  {
    const auto s = DesignButterworthLowPass(2, 250.0, 1000.0);
    ASSERT_EQ(s.size(), 1u);
    const double b0 = 1.0 / (2.0 + std::sqrt(2.0));
    EXPECT_NEAR(s[0].b0, b0, 1e-12);
    EXPECT_NEAR(s[0].b1, 2.0 * b0, 1e-12);
    EXPECT_NEAR(s[0].b2, b0, 1e-12);
    EXPECT_NEAR(s[0].a1, 0.0, 1e-12);
    EXPECT_NEAR(s[0].a2, 3.0 - 2.0 * std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(s[0].b0, 0.29289, 1e-5);
    EXPECT_NEAR(s[0].a2, 0.17157, 1e-5);
  }
  // Order 3 at fs/4: the pair has d = 2 sin(pi/6) = 1, a0 = 3: b = [1, 2, 1]/3, a = [1, 0, 1/3];
  // the real pole's section k (1 + z^-1) / ((1 + k) + (k - 1) z^-1) = [1/2, 1/2] / [1, 0].
  {
    const auto s = DesignButterworthLowPass(3, 25.0, 100.0);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_NEAR(s[0].b0, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(s[0].b1, 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(s[0].b2, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(s[0].a1, 0.0, 1e-12);
    EXPECT_NEAR(s[0].a2, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(s[1].b0, 0.5, 1e-12);
    EXPECT_NEAR(s[1].b1, 0.5, 1e-12);
    EXPECT_EQ(s[1].b2, 0.0);
    EXPECT_NEAR(s[1].a1, 0.0, 1e-12);
    EXPECT_EQ(s[1].a2, 0.0);
  }
  // Order 2 at fc = fs/10: k = tan(pi/10) = 0.3249197, k^2 = 0.1055728, a0 = 1 + sqrt(2) k + k^2
  // = 1.5650786: b0 = k^2/a0 = 0.0674553, a1 = 2 (k^2 - 1)/a0 = -1.1429805,
  // a2 = (1 - sqrt(2) k + k^2)/a0 = 0.4128016 (scipy's butter(2, 0.2) gives the same).
  {
    const auto s = DesignButterworthLowPass(2, 100.0, 1000.0);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(s[0].b0, 0.0674552739, 1e-9);
    EXPECT_NEAR(s[0].b1, 0.1349105478, 1e-9);
    EXPECT_NEAR(s[0].a1, -1.1429805025, 1e-9);
    EXPECT_NEAR(s[0].a2, 0.4128015981, 1e-9);
  }
}

TEST(ButterworthDesignTest, OneSectionPerPoleAndAFirstOrderOneForOddOrders) {
  for (int order = 1; order <= kMaxButterworthOrder; ++order) {
    const auto s = DesignButterworthLowPass(order, 8.0, 1000.0);
    ASSERT_EQ(s.size(), static_cast<std::size_t>((order + 1) / 2)) << order;
    const bool odd = order % 2 == 1;
    EXPECT_EQ(s.back().b2 == 0.0 && s.back().a2 == 0.0, odd) << order;
  }
}

TEST(ButterworthDesignTest, ResponseIsTheWarpedButterworthCurve) {
  // The bilinear transform of a Butterworth prototype has exactly
  // |H(f)|^2 = 1 / (1 + (tan(pi f/fs) / tan(pi fc/fs))^(2 n)): DC gain 1, 1/sqrt(2) at the
  // cutoff, monotone down to 0 at Nyquist.
  const double fs = 1000.0;
  for (int order = 1; order <= kMaxButterworthOrder; ++order) {
    for (const double fc : {0.5, 8.0, 30.0, 250.0, 450.0}) {
      SCOPED_TRACE(testing::Message() << "order " << order << " cutoff " << fc);
      const auto s = DesignButterworthLowPass(order, fc, fs);
      EXPECT_NEAR(ButterworthMagnitude(s, 0.0, fs), 1.0, 1e-12);
      EXPECT_NEAR(ButterworthMagnitude(s, fc, fs), 1.0 / std::sqrt(2.0), 1e-9);
      double previous = 1.0 + 1e-15;
      for (int i = 0; i <= 1000; ++i) {
        const double f = 0.5 * fs * i / 1000.0;
        const double magnitude = ButterworthMagnitude(s, f, fs);
        EXPECT_LE(magnitude, previous + 1e-12) << "f " << f;  // flat to rounding near DC
        previous = magnitude;
        if (i < 1000) {
          const double ratio = std::tan(kPi * f / fs) / std::tan(kPi * fc / fs);
          EXPECT_NEAR(magnitude, 1.0 / std::sqrt(1.0 + std::pow(ratio, 2 * order)), 1e-9) << "f " << f;
        }
      }
      EXPECT_NEAR(ButterworthMagnitude(s, 0.5 * fs, fs), 0.0, 1e-9);
    }
  }
}

TEST(ButterworthCheckTest, NamesTheBadValueAndTheRange) {
  EXPECT_EQ(CheckButterworth({true, 8.0, 2}, 1000.0), "");
  EXPECT_EQ(CheckButterworth({false, -8.0, 0}, 0.0), "");  // disabled: unused, unchecked

  const std::string order0 = CheckButterworth({true, 8.0, 0}, 1000.0);
  EXPECT_NE(order0.find("order 0"), std::string::npos) << order0;
  EXPECT_NE(order0.find("1 to 8"), std::string::npos) << order0;
  EXPECT_NE(CheckButterworth({true, 8.0, 9}, 1000.0).find("order 9"), std::string::npos);

  const std::string nyquist = CheckButterworth({true, 500.0, 2}, 1000.0);
  EXPECT_NE(nyquist.find("cutoff 500 Hz"), std::string::npos) << nyquist;
  EXPECT_NE(nyquist.find("Nyquist frequency 500 Hz"), std::string::npos) << nyquist;
  EXPECT_NE(CheckButterworth({true, 0.0, 2}, 1000.0).find("cutoff 0 Hz"), std::string::npos);
  EXPECT_NE(CheckButterworth({true, -3.0, 2}, 1000.0).find("cutoff -3 Hz"), std::string::npos);
  EXPECT_NE(CheckButterworth({true, kNaN, 2}, 1000.0).find("cutoff nan Hz"), std::string::npos);
  EXPECT_NE(CheckButterworth({true, 8.0, 2}, 0.0).find("sample rate 0 Hz"), std::string::npos);
  EXPECT_EQ(CheckButterworth({true, 499.9, 8}, 1000.0), "");
}

TEST(ButterworthDesignTest, RejectedOptionsAreBugsThere) {
  EXPECT_THROW(DesignButterworthLowPass(0, 8.0, 1000.0), InternalError);
  EXPECT_THROW(DesignButterworthLowPass(9, 8.0, 1000.0), InternalError);
  EXPECT_THROW(DesignButterworthLowPass(2, 500.0, 1000.0), InternalError);
  EXPECT_THROW(DesignButterworthLowPass(2, 8.0, kNaN), InternalError);
}

// --- forward-backward filtering ------------------------------------------------------------------

// Amplitude of the component at `omega` [rad/sample] over samples [begin, end), a whole number
// of periods long, by projection on sin and cos.
double Amplitude(const std::vector<double>& y, double omega, std::size_t begin, std::size_t end) {
  double s = 0.0;
  double c = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    s += y[i] * std::sin(omega * static_cast<double>(i));
    c += y[i] * std::cos(omega * static_cast<double>(i));
  }
  return 2.0 * std::hypot(s, c) / static_cast<double>(end - begin);
}

TEST(FiltFiltTest, ConstantsAndRampsPassExactlyEdgesIncluded) {
  for (int order = 1; order <= kMaxButterworthOrder; ++order) {
    for (const double fc : {2.0, 8.0, 100.0}) {
      const auto s = DesignButterworthLowPass(order, fc, 1000.0);
      for (const std::size_t n : {std::size_t{2}, std::size_t{3}, std::size_t{10}, std::size_t{2000}}) {
        SCOPED_TRACE(testing::Message() << "order " << order << " cutoff " << fc << " samples " << n);
        const std::vector<double> constant(n, 4.2);
        ExpectCloseEverywhere(Smoothed(s, constant), constant, 1e-9);
        std::vector<double> ramp(n);
        for (std::size_t i = 0; i < n; ++i) ramp[i] = -1.0 + 0.37 * static_cast<double>(i);
        ExpectCloseEverywhere(Smoothed(s, ramp), ramp, 1e-9);
      }
    }
  }
}

TEST(FiltFiltTest, AnOutlierOnTheFirstSampleIsNotTurnedIntoASlope) {
  // A line whose first sample is off it. Odd reflection makes the padded signal point-symmetric
  // about that sample, and states started on the pad's own line continue the symmetry to
  // infinity, so the zero-phase output there is the sample itself: no overshoot, no transient.
  // (A start line fitted through the outlier would be tilted by it and miss by up to 3x the
  // outlier at low cutoffs.) The last sample has no such guarantee: the backward pass starts on
  // the forward pass's output, which bends over the pad, so only a line passes exactly there.
  for (int order = 1; order <= kMaxButterworthOrder; order += 3) {
    for (const double fc : {2.0, 8.0, 30.0}) {
      SCOPED_TRACE(testing::Message() << "order " << order << " cutoff " << fc);
      const auto s = DesignButterworthLowPass(order, fc, 1000.0);
      std::vector<double> x(6000);  // long: the lightly damped pairs (order 7 at 2 Hz) ring ~5000 samples
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = 0.5 - 0.01 * static_cast<double>(i);
      x.front() += 3.0;
      const std::vector<double> y = Smoothed(s, x);
      EXPECT_NEAR(y.front(), x.front(), 1e-9);
    }
  }
}

TEST(FiltFiltTest, ZeroPhaseBelowTheCutoff) {
  // 1 Hz at 1 kHz through 8 Hz: no shift, only the gain |H(1 Hz)|^2 (just under 1).
  const double fs = 1000.0;
  const auto s = DesignButterworthLowPass(2, 8.0, fs);
  const double gain = std::pow(ButterworthMagnitude(s, 1.0, fs), 2);
  const std::size_t n = 4000;
  std::vector<double> x(n);
  const double omega = 2.0 * kPi * 1.0 / fs;
  for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(omega * static_cast<double>(i));
  const std::vector<double> y = Smoothed(s, x);
  // Away from the edges (the edges see a reflected sine, not the true continuation).
  for (std::size_t i = 500; i < n - 500; ++i) EXPECT_NEAR(y[i], gain * x[i], 1e-6) << i;
  // Peaks stay on their samples: 250, 1250, 2250, 3250 (the sine's maxima fall on samples).
  for (std::size_t peak = 250; peak < n; peak += 1000) {
    const auto first = y.begin() + static_cast<std::ptrdiff_t>(peak - 100);
    const auto at = std::max_element(first, first + 200);
    EXPECT_EQ(static_cast<std::size_t>(at - y.begin()), peak);
    EXPECT_NEAR(*at, gain, 1e-4);
  }
}

TEST(FiltFiltTest, AttenuatesByTheSquaredMagnitude) {
  const double fs = 1000.0;
  struct Case {
    int order;
    double cutoff, f;
  };
  for (const Case c : {Case{2, 8.0, 40.0}, Case{4, 8.0, 20.0}, Case{3, 30.0, 50.0}, Case{2, 8.0, 8.0}}) {
    SCOPED_TRACE(testing::Message() << "order " << c.order << " cutoff " << c.cutoff << " f " << c.f);
    const auto s = DesignButterworthLowPass(c.order, c.cutoff, fs);
    const std::size_t n = 6000;
    const double omega = 2.0 * kPi * c.f / fs;
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(omega * static_cast<double>(i));
    const std::vector<double> y = Smoothed(s, x);
    const double expected = std::pow(ButterworthMagnitude(s, c.f, fs), 2);
    EXPECT_NEAR(Amplitude(y, omega, 1000, 5000), expected, 0.01 * expected);  // 4000 samples: whole periods
  }
}

TEST(FiltFiltTest, AStepIsPointSymmetric) {
  // Zero phase: the response to a step between samples 1999 and 2000 is odd about 1999.5. (The
  // ends are 2000 samples away, where the response's tail, ~0.98^n for this slowest pole pair,
  // is far below the tolerance.)
  const auto s = DesignButterworthLowPass(4, 8.0, 1000.0);
  const std::size_t n = 4000;
  std::vector<double> x(n, 0.0);
  std::fill(x.begin() + 2000, x.end(), 1.0);
  const std::vector<double> y = Smoothed(s, x);
  for (std::size_t j = 0; j < 2000; ++j) EXPECT_NEAR(y[2000 + j] - 0.5, 0.5 - y[1999 - j], 1e-9) << j;
  EXPECT_GT(y[2000], 0.5);
  EXPECT_LT(y[2000], 1.0);
  EXPECT_NEAR(y[0], 0.0, 1e-9);
  EXPECT_NEAR(y[n - 1], 1.0, 1e-9);
}

TEST(FiltFiltTest, NaNRunsAreFilteredApart) {
  const auto s = DesignButterworthLowPass(2, 8.0, 1000.0);
  std::vector<double> x(300, 1.0);
  std::fill(x.begin() + 151, x.end(), 5.0);
  x[150] = kNaN;
  x[200] = kNaN;  // a run [201, 300)
  x[202] = kNaN;  // leaves 201 alone: one sample, NaN
  const std::vector<double> y = Smoothed(s, x);
  for (std::size_t i = 0; i < 150; ++i) EXPECT_NEAR(y[i], 1.0, 1e-9) << i;  // never saw the 5s
  for (const std::size_t i : {150, 200, 201, 202}) EXPECT_TRUE(std::isnan(y[i])) << i;
  for (std::size_t i = 151; i < 200; ++i) EXPECT_NEAR(y[i], 5.0, 1e-9) << i;
  for (std::size_t i = 203; i < 300; ++i) EXPECT_NEAR(y[i], 5.0, 1e-9) << i;
}

TEST(FiltFiltTest, EmptyOneSampleAndNoSections) {
  const auto s = DesignButterworthLowPass(2, 8.0, 1000.0);
  EXPECT_TRUE(Smoothed(s, {}).empty());
  const std::vector<double> one = Smoothed(s, {3.0});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(std::isnan(one[0]));
  const std::vector<double> x{1.0, -2.0, 7.5, kNaN, 4.0, 4.5};
  const std::vector<double> copied = Smoothed({}, x);
  for (const std::size_t i : {0, 1, 2, 4, 5}) EXPECT_EQ(copied[i], x[i]) << i;
  EXPECT_TRUE(std::isnan(copied[3]));
}

TEST(FiltFiltTest, SmoothsNoiseAndKeepsTheMean) {
  // An alternating +-1 (Nyquist, |H| = 0) on an offset: the offset stays, the alternation
  // vanishes. Only far inside: odd reflection about an end sample that is itself off by the
  // alternation moves the padding's mean by twice that, and the filter's tail carries the step
  // hundreds of samples in (~0.965^n for these poles).
  const auto s = DesignButterworthLowPass(2, 8.0, 1000.0);
  std::vector<double> x(3000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 2.0 + (i % 2 == 0 ? 1.0 : -1.0);
  const std::vector<double> y = Smoothed(s, x);
  for (std::size_t i = 1000; i < 2000; ++i) EXPECT_NEAR(y[i], 2.0, 1e-9) << i;
}

// --- the checks and batched forms the analysis runs on every series ------------------------------

TEST(AllFiniteTest, EmptyAndFiniteSeriesOfEveryLength) {
  EXPECT_TRUE(AllFinite({}));
  // Lengths around the eight sums side by side and the tail after them; the largest finite
  // doubles and subnormals are finite too (v - v is still 0 for them).
  for (std::size_t n = 1; n <= 25; ++n) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = (i % 3 == 0 ? -1.0 : 1.0) * static_cast<double>(i) * 0.37;
    EXPECT_TRUE(AllFinite(x)) << n;
    x[n / 2] = std::numeric_limits<double>::max();
    x[n - 1] = -std::numeric_limits<double>::denorm_min();
    EXPECT_TRUE(AllFinite(x)) << n;
  }
}

TEST(AllFiniteTest, OneNaNOrInfinityAnywhereIsFound) {
  const double bad[] = {kNaN, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::size_t n = 1; n <= 25; ++n) {
    for (std::size_t at = 0; at < n; ++at) {
      for (const double value : bad) {
        std::vector<double> x(n, 2.5);
        x[at] = value;
        EXPECT_FALSE(AllFinite(x)) << "length " << n << ", " << value << " at " << at;
      }
    }
  }
  // +Inf and -Inf in two of the sums: their sum is NaN, still not zero.
  std::vector<double> x(16, 1.0);
  x[1] = std::numeric_limits<double>::infinity();
  x[2] = -std::numeric_limits<double>::infinity();
  EXPECT_FALSE(AllFinite(x));
}

// Equal to the last bit, NaN where the other is NaN.
void ExpectSameBits(std::span<const double> actual, std::span<const double> expected, const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t i = 0; i < actual.size(); ++i) {
    if (std::isnan(expected[i])) {
      EXPECT_TRUE(std::isnan(actual[i])) << what << ", sample " << i;
    } else {
      EXPECT_EQ(actual[i], expected[i]) << what << ", sample " << i;
    }
  }
}

// Rows for the batched filters: every path they take. Nine full-length finite rows of different
// shapes (batches of four, four and one), rows with a masked sample and an infinity (the
// run-by-run path), one of another length between them (a batch ends there), and rows of one
// and two samples.
std::vector<std::vector<double>> MixedRows() {
  std::vector<std::vector<double>> rows;
  for (int r = 0; r < 9; ++r) {
    std::vector<double> x(700);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double t = 0.001 * static_cast<double>(i);
      x[i] = std::sin(2 * kPi * (1.0 + r) * t + r) + 0.1 * r * t + 0.01 * std::cos(2 * kPi * 90.0 * t);
    }
    rows.push_back(x);
    if (r == 2) {
      std::vector<double> masked = x;
      masked[100] = kNaN;
      masked[400] = std::numeric_limits<double>::infinity();
      rows.push_back(masked);
    }
    if (r == 5) rows.push_back(std::vector<double>(x.begin(), x.begin() + 333));
  }
  rows.push_back({4.0});
  rows.push_back({4.0, -1.0});
  rows.push_back(rows[0]);  // a row alone at the end after the short ones
  return rows;
}

std::vector<std::span<const double>> ReadSpans(const std::vector<std::vector<double>>& rows) {
  return {rows.begin(), rows.end()};
}
std::vector<std::span<double>> WriteSpans(std::vector<std::vector<double>>& rows) {
  return {rows.begin(), rows.end()};
}
std::vector<std::vector<double>> SameShape(const std::vector<std::vector<double>>& rows) {
  std::vector<std::vector<double>> out;
  for (const auto& row : rows) out.emplace_back(row.size(), 12345.0);
  return out;
}

TEST(FiltFiltRowsTest, EqualsFiltFiltRowByRowToTheLastBit) {
  const std::vector<std::vector<double>> rows = MixedRows();
  for (const auto& sections : {DesignButterworthLowPass(2, 25.0, 1000.0), DesignButterworthLowPass(3, 8.0, 1000.0),
                               std::vector<SecondOrderSection>{}}) {
    std::vector<std::vector<double>> out = SameShape(rows);
    FiltFiltRows(sections, ReadSpans(rows), WriteSpans(out));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      ExpectSameBits(out[r], Smoothed(sections, rows[r]), "row " + std::to_string(r) + " of " +
                                                              std::to_string(sections.size()) + " sections");
    }
  }
}

TEST(FiltFiltRowsTest, NoRowsAndMismatchedShapesAreBugs) {
  const auto s = DesignButterworthLowPass(2, 25.0, 1000.0);
  EXPECT_NO_THROW(FiltFiltRows(s, {}, {}));
  const std::vector<std::vector<double>> rows = {std::vector<double>(50, 1.0), std::vector<double>(50, 2.0)};
  std::vector<std::vector<double>> one = {std::vector<double>(50)};
  EXPECT_THROW(FiltFiltRows(s, ReadSpans(rows), WriteSpans(one)), InternalError);
  std::vector<std::vector<double>> short_out = {std::vector<double>(50), std::vector<double>(49)};
  EXPECT_THROW(FiltFiltRows(s, ReadSpans(rows), WriteSpans(short_out)), InternalError);
}

TEST(DifferentiatorRowsTest, SmoothRowsAndDerivativeRowsEqualTheOneRowForms) {
  // The defaults, smoothing off, Savitzky-Golay off (finite differences), both off.
  const double dt = 0.001;
  std::vector<DerivativeOptions> settings(4);
  settings[1].lowpass.enabled = false;
  settings[2].savitzky_golay.enabled = false;
  settings[3].lowpass.enabled = false;
  settings[3].savitzky_golay.enabled = false;
  const std::vector<std::vector<double>> rows = MixedRows();
  for (std::size_t o = 0; o < settings.size(); ++o) {
    const Differentiator d(settings[o], dt);
    const std::string setting = "setting " + std::to_string(o);
    std::vector<std::vector<double>> smoothed = SameShape(rows);
    d.SmoothRows(ReadSpans(rows), WriteSpans(smoothed));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      std::vector<double> one(rows[r].size(), 12345.0);
      d.Smooth(rows[r], one);
      ExpectSameBits(smoothed[r], one, setting + ", smoothed row " + std::to_string(r));
    }
    for (const int derivative : {1, 2}) {
      std::vector<std::vector<double>> out = SameShape(rows);
      d.DerivativeRows(ReadSpans(rows), derivative, WriteSpans(out));
      // In place: each output row is its own input.
      std::vector<std::vector<double>> in_place = rows;
      const std::vector<std::span<const double>> in_place_read(in_place.begin(), in_place.end());
      d.DerivativeRows(in_place_read, derivative, WriteSpans(in_place));
      for (std::size_t r = 0; r < rows.size(); ++r) {
        std::vector<double> one(rows[r].size(), 12345.0);
        d.Derivative(rows[r], derivative, one);
        const std::string what = setting + ", derivative " + std::to_string(derivative) + ", row " + std::to_string(r);
        ExpectSameBits(out[r], one, what);
        ExpectSameBits(in_place[r], one, what + " in place");
      }
    }
  }
}

TEST(DifferentiatorRowsTest, DerivativesOfAParabolaAreExactInside) {
  // x = 3 t^2 - t + 2: Savitzky-Golay (cubic) is exact on it; the Butterworth pass keeps a
  // parabola up to its slow start (a line passes exactly, a curvature leaves a transient near
  // the ends), so only the inside is held to the closed form.
  const double dt = 0.001;
  const Differentiator d(DerivativeOptions{}, dt);
  const Polynomial p{{2.0, -1.0, 3.0}};
  std::vector<std::vector<double>> rows(5, Sampled(p, 0, 0.0, dt, 2000));
  std::vector<std::vector<double>> first = SameShape(rows), second = SameShape(rows);
  d.DerivativeRows(ReadSpans(rows), 1, WriteSpans(first));
  d.DerivativeRows(ReadSpans(rows), 2, WriteSpans(second));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t i = 500; i < 1500; ++i) {
      const double t = dt * static_cast<double>(i);
      EXPECT_NEAR(first[r][i], p.Derivative(1, t), 1e-6) << r << " " << i;
      EXPECT_NEAR(second[r][i], 6.0, 1e-4) << r << " " << i;
    }
  }
}

TEST(DifferentiatorRowsTest, MismatchedRowCountsAreBugs) {
  const Differentiator d(DerivativeOptions{}, 0.001);
  const std::vector<std::vector<double>> rows = {std::vector<double>(50, 1.0), std::vector<double>(50, 2.0)};
  std::vector<std::vector<double>> one = {std::vector<double>(50)};
  EXPECT_THROW(d.SmoothRows(ReadSpans(rows), WriteSpans(one)), InternalError);
  EXPECT_THROW(d.DerivativeRows(ReadSpans(rows), 1, WriteSpans(one)), InternalError);
}

}  // namespace
}  // namespace zmpkit
