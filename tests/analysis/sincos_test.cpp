// The vectorised sines and cosines against the C library's, in units in the last place, over the
// angles joints take, at the reduction's quadrant boundaries, and at the values it must pass through.
#include "analysis/sincos.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace zmpkit {
namespace {

// The distance between two doubles in representable values (ulps); both finite.
std::int64_t UlpDistance(double a, double b) {
  if (a == b) return 0;
  auto ordered = [](double x) {
    std::int64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    return bits < 0 ? std::numeric_limits<std::int64_t>::min() - bits : bits;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

// Absolute error in ulps of 1: near a zero of sin or cos the value is tiny and its own ulps meaningless,
// what the forward kinematics sees is the error next to the other component (of magnitude 1).
double ErrorInUlpsOfOne(double got, double want) { return std::abs(got - want) / std::numeric_limits<double>::epsilon(); }

void ExpectClose(const std::vector<double>& x) {
  std::vector<double> s(x.size()), c(x.size());
  SinCos(x, s, c);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double want_s = std::sin(x[i]), want_c = std::cos(x[i]);
    // Within 2 ulps of the value, or (near a zero) within 1 ulp of 1.
    EXPECT_TRUE(UlpDistance(s[i], want_s) <= 2 || ErrorInUlpsOfOne(s[i], want_s) <= 1.0)
        << "sin(" << x[i] << ") = " << s[i] << ", libm " << want_s;
    EXPECT_TRUE(UlpDistance(c[i], want_c) <= 2 || ErrorInUlpsOfOne(c[i], want_c) <= 1.0)
        << "cos(" << x[i] << ") = " << c[i] << ", libm " << want_c;
  }
}

TEST(SinCos, MatchesTheLibraryOverJointAngles) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-20.0, 20.0);
  std::vector<double> x(100003);  // not a multiple of the vector width: the loop's remainder too
  for (double& v : x) v = angle(random);
  ExpectClose(x);
}

TEST(SinCos, AtTheQuadrantBoundariesAndExactValues) {
  std::vector<double> x = {0.0, -0.0, 1e-300, -1e-300, 1e-8};
  for (int k = -16; k <= 16; ++k) {
    const double at = k * std::numbers::pi / 4.0;  // the reduction's boundaries and the zeros
    x.insert(x.end(), {at, std::nextafter(at, 1e9), std::nextafter(at, -1e9)});
  }
  ExpectClose(x);
  std::vector<double> s(x.size()), c(x.size());
  SinCos(x, s, c);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_TRUE(std::signbit(s[1]));  // sin(−0) = −0
}

TEST(SinCos, LargeAnglesAndNonFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<double> x = {99999.0, -99999.5, 1e5 + 0.25, 1e7, -3e9, 1e300, nan, inf, -inf};
  std::vector<double> s(x.size()), c(x.size());
  SinCos(x, s, c);
  for (std::size_t i = 0; i < 6; ++i) {  // beyond 1e5 rad: the library's own values
    EXPECT_TRUE(UlpDistance(s[i], std::sin(x[i])) <= 2 || ErrorInUlpsOfOne(s[i], std::sin(x[i])) <= 1.0) << x[i];
    EXPECT_TRUE(UlpDistance(c[i], std::cos(x[i])) <= 2 || ErrorInUlpsOfOne(c[i], std::cos(x[i])) <= 1.0) << x[i];
  }
  for (std::size_t i = 6; i < x.size(); ++i) {
    EXPECT_TRUE(std::isnan(s[i])) << x[i];
    EXPECT_TRUE(std::isnan(c[i])) << x[i];
  }
}

}  // namespace
}  // namespace zmpkit
