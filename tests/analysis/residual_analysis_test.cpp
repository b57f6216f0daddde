// Winter's residual analysis (residual_analysis.h) on constructed signals with a known answer.
#include "zmpkit/analysis/residual_analysis.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace zmpkit {
namespace {

constexpr double kPi = std::numbers::pi;

// A sinusoid of amplitude a at f0 plus white Gaussian noise of RMS sigma, n samples at rate_hz.
std::vector<double> NoisySine(double a, double f0, double sigma, double rate_hz, std::size_t n, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = a * std::sin(2 * kPi * f0 * static_cast<double>(k) / rate_hz) + noise(random);
  return x;
}

// The cut-off Winter's rule picks lies above the signal's frequency (at f0 a zero-phase 4th-order
// response halves the sine, a residual of a/(2√2), far above the noise) and below the bound where
// the sine's residual must already be under the noise: with H = 1/(1 + (f0/fc)⁴) the residual
// sine (a/√2)(1 − H) ≤ (a/√2)(f0/fc)⁴ meets the noise's share σ √(2 c fc/fN) (c ≥ 1, the filter's
// noise band over its cut-off; fc > f0) at fc ≤ f0 (a/σ)^¼ (fN/(2 f0))^⅛.
double UpperBound(double a, double f0, double sigma, double rate_hz) {
  return f0 * std::pow(a / sigma, 0.25) * std::pow(0.5 * rate_hz / (2 * f0), 0.125);
}

TEST(ResidualAnalysis, SineInWhiteNoiseCutsBetweenTheSignalAndTheBound) {
  struct Case {
    double f0, sigma, rate_hz;
  };
  for (const Case c : {Case{2.0, 0.01, 1000.0}, Case{1.0, 0.003, 200.0}, Case{0.8, 0.02, 100.0}}) {
    SCOPED_TRACE(testing::Message() << "f0 " << c.f0 << " Hz, sigma " << c.sigma << ", " << c.rate_hz << " Hz");
    const std::vector<double> x = NoisySine(1.0, c.f0, c.sigma, c.rate_hz, static_cast<std::size_t>(20 * c.rate_hz), 7);
    const std::span<const double> rows[] = {x};
    const ResidualAnalysis r = AnalyzeResiduals(rows, c.rate_hz);
    ASSERT_TRUE(r.found) << r.problem;
    EXPECT_GT(r.cutoff_hz, c.f0);
    EXPECT_LT(r.cutoff_hz, UpperBound(1.0, c.f0, c.sigma, c.rate_hz));
    // The intercept is the noise RMS: within 5 % (the line's fit over 9 cut-offs of one 20 s draw).
    EXPECT_NEAR(r.noise_rms, c.sigma, 0.05 * c.sigma);
  }
}

// More noise, a lower cut-off: the rule trades the signal's residual against the noise.
TEST(ResidualAnalysis, MoreNoiseLowersTheCutOff) {
  const std::vector<double> quiet = NoisySine(1.0, 1.5, 0.001, 500.0, 10000, 3);
  const std::vector<double> noisy = NoisySine(1.0, 1.5, 0.03, 500.0, 10000, 3);
  const std::span<const double> q[] = {quiet}, n[] = {noisy};
  const ResidualAnalysis a = AnalyzeResiduals(q, 500.0), b = AnalyzeResiduals(n, 500.0);
  ASSERT_TRUE(a.found && b.found);
  EXPECT_GT(a.cutoff_hz, 1.2 * b.cutoff_hz);
}

// Pooled signals: the noise RMS is the pool's (two signals of RMS 0.01 and 0.02: √((0.01² + 0.02²)/2)),
// and masked samples are left out rather than bridged.
TEST(ResidualAnalysis, PoolsSignalsAndSkipsMaskedSamples) {
  std::vector<double> a = NoisySine(1.0, 2.0, 0.01, 1000.0, 20000, 11);
  const std::vector<double> b = NoisySine(0.5, 1.0, 0.02, 1000.0, 20000, 12);
  for (std::size_t k = 5000; k < 5200; ++k) a[k] = std::numeric_limits<double>::quiet_NaN();
  const std::span<const double> rows[] = {a, b};
  const ResidualAnalysis r = AnalyzeResiduals(rows, 1000.0);
  ASSERT_TRUE(r.found) << r.problem;
  EXPECT_EQ(r.signals, 2u);
  const double pooled = std::sqrt((0.01 * 0.01 + 0.02 * 0.02) / 2);
  EXPECT_NEAR(r.noise_rms, pooled, 0.05 * pooled);
  EXPECT_GT(r.cutoff_hz, 2.0);
}

// Exact values (a simulation's) have no noise floor: no cut-off, and the reason.
TEST(ResidualAnalysis, NoiseFreeSignalHasNoCutOff) {
  const std::vector<double> x = NoisySine(1.0, 2.0, 0.0, 1000.0, 5000, 1);
  const std::span<const double> rows[] = {x};
  const ResidualAnalysis r = AnalyzeResiduals(rows, 1000.0);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.problem.find("noise"), std::string::npos) << r.problem;
}

// The residual itself: 0 for a constant, the noise RMS (to the filter's band) far above the signal.
TEST(ResidualAnalysis, PooledResidualOfAConstantIsZero) {
  const std::vector<double> x(1000, 3.25);
  const std::span<const double> rows[] = {x};
  EXPECT_NEAR(PooledResidual(rows, 5.0, 100.0, 2), 0.0, 1e-12);
}

}  // namespace
}  // namespace zmpkit
