#include "zmpkit/core/units.h"

#include <gtest/gtest.h>

namespace zmpkit {
namespace {

TEST(UnitsTest, ConvertsToSi) {
  EXPECT_DOUBLE_EQ(LookUpUnit("mm")->to_si, 1e-3);
  EXPECT_EQ(LookUpUnit("mm")->dimension, Dimension::kLength);
  EXPECT_DOUBLE_EQ(LookUpUnit("deg")->to_si * 180.0, kPi);
  EXPECT_DOUBLE_EQ(LookUpUnit("N.mm")->to_si, 1e-3);
  EXPECT_EQ(LookUpUnit("N.mm")->dimension, Dimension::kTorque);
  EXPECT_DOUBLE_EQ(LookUpUnit("ms")->to_si, 1e-3);
  EXPECT_DOUBLE_EQ(LookUpUnit("N\xC2\xB7m")->to_si, 1.0);  // N·m with a middle dot
  EXPECT_EQ(LookUpUnit("N\xC2\xB7m")->dimension, Dimension::kTorque);
}

TEST(UnitsTest, UnknownSpellingIsNotGuessed) {
  EXPECT_FALSE(LookUpUnit("furlong"));
  EXPECT_FALSE(LookUpUnit("MM"));
}

TEST(UnitsTest, DegreesAndRadians) {
  EXPECT_DOUBLE_EQ(DegToRad(180.0), kPi);
  EXPECT_DOUBLE_EQ(RadToDeg(kPi / 2), 90.0);
}

}  // namespace
}  // namespace zmpkit
