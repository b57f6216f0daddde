#include "zmpkit/core/series.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace zmpkit {
namespace {

TEST(SeriesTest, StartsUndefinedNotZero) {
  const Series series({"x", "y", "z"}, 4);
  EXPECT_EQ(series.size(), 4u);
  EXPECT_EQ(series.components(), 3u);
  EXPECT_EQ(series.masked_count(), 12u);
  for (std::size_t s = 0; s < 4; ++s) {
    EXPECT_FALSE(series.sample_valid(s));
    EXPECT_TRUE(std::isnan(series.value(0, s)));
  }
}

TEST(SeriesTest, NonFiniteValuesBecomeMasked) {
  Series series({"fz"}, 4);
  series.Set(0, 0, 1.5);
  series.Set(0, 1, std::numeric_limits<double>::infinity());
  series.Set(0, 2, std::numeric_limits<double>::quiet_NaN());
  series.Set(0, 3, -2.0);
  EXPECT_TRUE(series.valid(0, 0));
  EXPECT_FALSE(series.valid(0, 1));
  EXPECT_TRUE(std::isnan(series.value(0, 1)));  // +Inf is stored as NaN, masked
  EXPECT_FALSE(series.valid(0, 2));
  EXPECT_DOUBLE_EQ(series.value(0, 3), -2.0);
  EXPECT_EQ(series.masked_count(), 2u);
  series.Mask(0, 0);
  EXPECT_FALSE(series.valid(0, 0));
  EXPECT_TRUE(std::isnan(series.value(0, 0)));
  EXPECT_EQ(series.masked_count(), 3u);
}

TEST(SeriesTest, SampleIsValidOnlyWhenEveryComponentIs) {
  Series series({"x", "y"}, 2);
  series.Set(0, 0, 1);
  series.Set(1, 0, 2);
  series.Set(0, 1, 3);
  EXPECT_TRUE(series.sample_valid(0));
  EXPECT_FALSE(series.sample_valid(1));
  EXPECT_EQ(series.sample(0), Eigen::Vector2d(1, 2));
}

TEST(SeriesTest, OutOfRangeIsABugNotBadInput) {
  Series series({"x"}, 1);
  EXPECT_ANY_THROW(series.Set(1, 0, 1.0));
  EXPECT_ANY_THROW(series.Set(0, 1, 1.0));
}

TEST(TimeBaseTest, FindsTheFirstNonIncreasingStamp) {
  TimeBase time;
  time.t = {0.0, 0.001, 0.002, 0.002, 0.004};
  EXPECT_EQ(time.FirstNonIncreasing(), 3u);
  EXPECT_DOUBLE_EQ(time.duration(), 0.004);
  time.t = {0.0, 0.001};
  EXPECT_EQ(time.FirstNonIncreasing(), 2u);
}

}  // namespace
}  // namespace zmpkit
