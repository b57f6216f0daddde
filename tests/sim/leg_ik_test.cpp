// The analytical leg IK of samples/sim against zmpkit's own forward kinematics on zmpbot as the
// VRML source of truth describes it: for random reachable leg configurations, FK gives the ankle
// pose, IK must give back the joint angles, and the sole must land where FK says.

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sim/leg_ik.h"
#include "support/test_paths.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/units.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace zmpkit::sim {
namespace {

class LegIkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    CollectingSink sink;
    auto loaded = LoadRobotModel(testing::Samples("robot/zmpbot.wrl"), ModelLoadOptions{}, sink);
    ASSERT_TRUE(loaded.has_value()) << "zmpbot.wrl did not load";
    model_ = std::move(*loaded);
    data_ = MakeKinematicsData(model_);
  }
  RobotModel model_;
  KinematicsData data_;
  LegGeometry leg_;
};

TEST_F(LegIkTest, RoundTripsThroughZmpkitForwardKinematics) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int left_ankle = model_.FindJoint("LLEG_ANKLE_R");
  const int right_ankle = model_.FindJoint("RLEG_ANKLE_R");
  ASSERT_GE(left_ankle, 0);
  ASSERT_GE(right_ankle, 0);
  for (int trial = 0; trial < 200; ++trial) {
    // A random base pose and leg angles inside the joint ranges, knee bent (IK's branch).
    const RigidTransform X_WB{RpyToRotation(0.3 * u(rng), 0.3 * u(rng), kPi * u(rng)),
                              Eigen::Vector3d(u(rng), u(rng), 0.7 + 0.1 * u(rng))};
    std::vector<double> q(12);
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? 1.0 : -1.0;
      q[6 * side + 0] = 0.7 * u(rng);
      q[6 * side + 1] = 0.2 + 0.3 * u(rng) * s;  // inside both hips' roll ranges
      q[6 * side + 2] = -0.5 + 0.8 * u(rng);
      q[6 * side + 3] = 1.2 + 1.0 * u(rng);
      q[6 * side + 4] = -0.2 + 0.8 * u(rng);
      q[6 * side + 5] = 0.45 * u(rng);
    }
    CalcForwardKinematics(model_, X_WB, q, data_);
    for (const auto& [side, link] : {std::pair{Side::kLeft, left_ankle}, std::pair{Side::kRight, right_ankle}}) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << (side == Side::kLeft ? " left" : " right"));
      const RigidTransform& X_WA = data_.X_WL[static_cast<std::size_t>(link)];
      const int offset = 6 * Index(side);
      LegAngles expected;
      for (int j = 0; j < 6; ++j) expected[static_cast<std::size_t>(j)] = q[static_cast<std::size_t>(offset + j)];
      // Our own chain agrees with zmpkit's kinematics...
      EXPECT_TRUE(LegForward(leg_, side, X_WB, expected).isApprox(X_WA, 1e-12));
      // ...and IK inverts it.
      const LegIkResult ik = SolveLegIk(leg_, side, X_WB, X_WA);
      EXPECT_TRUE(ik.reached);
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(ik.q[static_cast<std::size_t>(j)], expected[static_cast<std::size_t>(j)], 1e-9) << "joint " << j;
    }
  }
}

TEST_F(LegIkTest, PutsTheSoleOnItsTargetInZmpkitKinematics) {
  // A walking posture: the base 0.63 m up, the left foot 0.1 m ahead and lifted, yawed.
  const RigidTransform X_WB = RigidTransform::FromTranslation({0.02, 0.01, 0.63});
  const RigidTransform X_WAl{RpyToRotation(0.0, 0.0, 0.1), Eigen::Vector3d(0.1, 0.09, 0.13)};
  const RigidTransform X_WAr = RigidTransform::FromTranslation({-0.05, -0.09, 0.1});
  std::vector<double> q(12);
  for (const auto& [side, X_WA] : {std::pair{Side::kLeft, X_WAl}, std::pair{Side::kRight, X_WAr}}) {
    const LegIkResult ik = SolveLegIk(leg_, side, X_WB, X_WA);
    ASSERT_TRUE(ik.reached);
    for (int j = 0; j < 6; ++j) q[static_cast<std::size_t>(6 * Index(side) + j)] = ik.q[static_cast<std::size_t>(j)];
  }
  CalcForwardKinematics(model_, X_WB, q, data_);
  const Sole* left = model_.FindSoleOnLink(model_.FindJoint("LLEG_ANKLE_R"));
  const Sole* right = model_.FindSoleOnLink(model_.FindJoint("RLEG_ANKLE_R"));
  ASSERT_NE(left, nullptr);
  ASSERT_NE(right, nullptr);
  const RigidTransform X_WFl = CalcSolePose(model_, data_, *left);
  const RigidTransform X_WFr = CalcSolePose(model_, data_, *right);
  EXPECT_TRUE(X_WFl.isApprox(X_WAl * RigidTransform::FromTranslation({leg_.sole_ahead, 0, -leg_.ankle_to_sole}), 1e-9));
  EXPECT_TRUE(X_WFr.isApprox(X_WAr * RigidTransform::FromTranslation({leg_.sole_ahead, 0, -leg_.ankle_to_sole}), 1e-9));
}

TEST_F(LegIkTest, ReportsAnAnkleOutOfReach) {
  const RigidTransform X_WB = RigidTransform::FromTranslation({0, 0, 0.7});
  const LegIkResult ik = SolveLegIk(leg_, Side::kLeft, X_WB, RigidTransform::FromTranslation({0, 0.09, -0.2}));
  EXPECT_FALSE(ik.reached);
  EXPECT_NEAR(ik.q[3], 0.0, 1e-6);  // the knee straight, reaching as far as it can
}

}  // namespace
}  // namespace zmpkit::sim
