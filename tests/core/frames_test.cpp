#include "zmpkit/core/frames.h"

#include <random>

#include <gtest/gtest.h>

#include "zmpkit/core/units.h"

namespace zmpkit {
namespace {

TEST(FramesTest, ComposesAsXacEqualsXabTimesXbc) {
  // B is 1 m along A's x and turned 90° about z; C is 1 m along B's x. So C is at (1, 1, 0) in A.
  const RigidTransform X_AB{AxisAngleToRotation(Eigen::Vector3d::UnitZ(), kPi / 2), {1, 0, 0}};
  const RigidTransform X_BC = RigidTransform::FromTranslation({1, 0, 0});
  const RigidTransform X_AC = X_AB * X_BC;
  EXPECT_NEAR((X_AC.p - Eigen::Vector3d(1, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(X_AC.R.isApprox(X_AB.R));
  EXPECT_NEAR((X_AB * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_TRUE((X_AB * X_AB.inverse()).isApprox(RigidTransform::Identity(), 1e-15));
}

TEST(FramesTest, RpyIsFixedAxesXThenYThenZ) {
  const double roll = 0.3, pitch = -0.4, yaw = 1.2;
  const Eigen::Matrix3d expected = AxisAngleToRotation(Eigen::Vector3d::UnitZ(), yaw) *
                                   AxisAngleToRotation(Eigen::Vector3d::UnitY(), pitch) *
                                   AxisAngleToRotation(Eigen::Vector3d::UnitX(), roll);
  EXPECT_TRUE(RpyToRotation(roll, pitch, yaw).isApprox(expected, 1e-15));
  // A pure yaw of 90° turns x into y.
  EXPECT_NEAR((RpyToRotation(0, 0, kPi / 2) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-15);
}

TEST(FramesTest, RpyRoundTripsOverRandomAngles) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), half(-1.5, 1.5);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d rpy(angle(rng), half(rng), angle(rng));
    EXPECT_NEAR((RotationToRpy(RpyToRotation(rpy)) - rpy).norm(), 0.0, 1e-12);
  }
}

TEST(FramesTest, QuaternionIsWxyz) {
  // 90° about x: w = cos 45°, x = sin 45°.
  const double h = std::sqrt(0.5);
  EXPECT_TRUE(QuaternionWxyzToRotation(h, h, 0, 0).isApprox(AxisAngleToRotation(Eigen::Vector3d::UnitX(), kPi / 2), 1e-15));
}

TEST(FramesTest, SkewIsTheCrossProduct) {
  const Eigen::Vector3d a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_NEAR((Skew(a) * b - a.cross(b)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace zmpkit
