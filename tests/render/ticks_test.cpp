// Nice axis ticks (1, 2, 5 × 10^k) and their labels.

#include "render/ticks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace zmpkit::render {
namespace {

void ExpectTicks(const AxisTicks& ticks, const std::vector<double>& expected, double tolerance) {
  ASSERT_EQ(ticks.values.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(ticks.values[i], expected[i], tolerance) << i;
}

// The step is 1, 2 or 5 times a power of ten.
bool IsNiceStep(double step) {
  const double exponent = std::floor(std::log10(step) + 1e-12);
  const double mantissa = step / std::pow(10.0, exponent);
  for (const double nice : {1.0, 2.0, 5.0, 10.0}) {
    if (std::abs(mantissa - nice) < 1e-9 * nice) return true;
  }
  return false;
}

// Everything a tick set over [lo, hi] must satisfy whatever the step chosen.
void ExpectWellFormed(const AxisTicks& ticks, double lo, double hi, int max_count = 8) {
  ASSERT_GE(ticks.values.size(), 4u) << "[" << lo << ", " << hi << "]";
  EXPECT_LE(ticks.values.size(), static_cast<std::size_t>(max_count));
  EXPECT_TRUE(IsNiceStep(ticks.step)) << ticks.step;
  const double slack = 1e-9 * ticks.step;
  for (std::size_t i = 0; i < ticks.values.size(); ++i) {
    EXPECT_GE(ticks.values[i], lo - slack);
    EXPECT_LE(ticks.values[i], hi + slack);
    // On the step's grid, evenly spaced.
    const double index = ticks.values[i] / ticks.step;
    EXPECT_NEAR(index, std::round(index), 1e-6);
    // Far from zero the doubles themselves are only as fine as the magnitude allows.
    const double resolution = 1e-9 * ticks.step + 4e-16 * std::abs(ticks.values[i]);
    if (i > 0) {
      EXPECT_NEAR(ticks.values[i] - ticks.values[i - 1], ticks.step, resolution);
    }
  }
  // No room for another tick at either end.
  EXPECT_LT(ticks.values.front() - ticks.step, lo);
  EXPECT_GT(ticks.values.back() + ticks.step, hi);
}

TEST(NiceTicksTest, UnitRangeGivesTenthsByTwo) {
  const AxisTicks ticks = NiceTicks(0.0, 1.0);
  ExpectTicks(ticks, {0.0, 0.2, 0.4, 0.6, 0.8, 1.0}, 1e-15);
  EXPECT_DOUBLE_EQ(ticks.step, 0.2);
  EXPECT_EQ(TickLabels(ticks), (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
}

TEST(NiceTicksTest, OffsetRangeAcrossZero) {
  const AxisTicks ticks = NiceTicks(-0.13, 0.41);
  ExpectTicks(ticks, {-0.1, 0.0, 0.1, 0.2, 0.3, 0.4}, 1e-15);
  EXPECT_DOUBLE_EQ(ticks.step, 0.1);
  EXPECT_EQ(TickLabels(ticks), (std::vector<std::string>{"-0.1", "0.0", "0.1", "0.2", "0.3", "0.4"}));
  ExpectWellFormed(ticks, -0.13, 0.41);
}

TEST(NiceTicksTest, DecimalsAreExactNotAccumulated) {
  // 3 × 0.1 is 0.30000000000000004 in doubles; ticks are made as 3 / 10.
  const AxisTicks ticks = NiceTicks(0.0, 0.5);
  ASSERT_EQ(ticks.values.size(), 6u);
  EXPECT_EQ(ticks.values[3], 0.3);
  EXPECT_EQ(ticks.values[1], 0.1);
  const AxisTicks offset = NiceTicks(1000.25, 1000.95);
  ExpectWellFormed(offset, 1000.25, 1000.95);
  EXPECT_EQ(TickLabels(offset).front(), "1000.3");
}

TEST(NiceTicksTest, LargerRangesUseLargerSteps) {
  ExpectTicks(NiceTicks(0.0, 10.0), {0, 2, 4, 6, 8, 10}, 0.0);
  ExpectTicks(NiceTicks(-3.0, 47.0), {0, 10, 20, 30, 40}, 0.0);
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{
           {0.0, 1.7}, {-2.2, 2.2}, {0.013, 0.019}, {-950.0, -10.0}, {9.81, 9.83}, {0.0, 16.5}, {1.0, 16.0}}) {
    ExpectWellFormed(NiceTicks(lo, hi), lo, hi);
  }
}

TEST(NiceTicksTest, TinyAndHugeRanges) {
  const AxisTicks tiny = NiceTicks(0.0, 3e-9);
  ExpectWellFormed(tiny, 0.0, 3e-9);
  EXPECT_NEAR(tiny.step, 5e-10, 1e-24);
  const std::vector<std::string> tiny_labels = TickLabels(tiny);
  EXPECT_EQ(tiny_labels.front(), "0");
  EXPECT_EQ(tiny_labels[1], "0.5e-9");
  EXPECT_EQ(tiny_labels.back(), "3.0e-9");

  const AxisTicks huge = NiceTicks(-1e12, 7.3e12);
  ExpectWellFormed(huge, -1e12, 7.3e12);
  const std::vector<std::string> huge_labels = TickLabels(huge);
  EXPECT_EQ(std::set<std::string>(huge_labels.begin(), huge_labels.end()).size(), huge_labels.size());
  EXPECT_NE(std::find(huge_labels.begin(), huge_labels.end(), "0"), huge_labels.end());

  // A tiny span far from zero: the step follows the span, not the magnitude.
  const AxisTicks narrow = NiceTicks(1e9, 1e9 + 1.0);
  ExpectWellFormed(narrow, 1e9, 1e9 + 1.0);
  EXPECT_NEAR(narrow.step, 0.2, 1e-12);
}

TEST(NiceTicksTest, MaxCountIsAHardLimit) {
  const AxisTicks five = NiceTicks(0.0, 10.0, 5);
  ExpectTicks(five, {0, 5, 10}, 0.0);  // 2 would give 6 ticks; 5 gives 3, below 4 but allowed
  const AxisTicks two = NiceTicks(0.0, 1.0, 2);
  ExpectTicks(two, {0.0, 1.0}, 0.0);
  const AxisTicks three = NiceTicks(0.0, 1.0, 3);
  EXPECT_LE(three.values.size(), 3u);
  EXPECT_GE(three.values.size(), 2u);
}

TEST(NiceTicksTest, DegenerateRanges) {
  const AxisTicks point = NiceTicks(2.5, 2.5);
  ExpectTicks(point, {2.5}, 0.0);
  EXPECT_EQ(point.step, 0.0);
  EXPECT_EQ(TickLabels(point), std::vector<std::string>{"2.5"});
  EXPECT_EQ(TickLabels(NiceTicks(0.0, 0.0)), std::vector<std::string>{"0"});
  EXPECT_TRUE(NiceTicks(1.0, 0.0).values.empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(NiceTicks(nan, 1.0).values.empty());
  EXPECT_TRUE(NiceTicks(0.0, inf).values.empty());
  EXPECT_TRUE(NiceTicks(-1.7e308, 1.7e308).values.empty());  // the span overflows
  EXPECT_TRUE(TickLabels({}).empty());
}

TEST(TickLabelsTest, NeverNegativeZero) {
  for (const auto& [lo, hi] :
       std::vector<std::pair<double, double>>{{-1.0, 1.0}, {-0.5, 0.05}, {-3e-9, 3e-9}, {-2e7, 1e7}}) {
    for (const std::string& label : TickLabels(NiceTicks(lo, hi))) {
      const bool negative_zero = label.front() == '-' && label.find_first_not_of("0.", 1) == std::string::npos;
      EXPECT_FALSE(negative_zero) << label;
    }
  }
}

TEST(TickLabelsTest, DecimalsFollowTheStep) {
  EXPECT_EQ(TickLabels(NiceTicks(0.0, 100.0)), (std::vector<std::string>{"0", "20", "40", "60", "80", "100"}));
  const std::vector<std::string> hundredths = TickLabels(NiceTicks(0.0, 0.25));
  EXPECT_EQ(hundredths.front(), "0.00");
  EXPECT_EQ(hundredths[1], "0.05");
}

}  // namespace
}  // namespace zmpkit::render
