// Kinematics against closed forms (a single box, a planar two-link chain, a prismatic joint) and
// against an independent, deliberately naive implementation on random trees.

#include "zmpkit/model/kinematics.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "support/random_tree.h"
#include "zmpkit/core/units.h"

namespace zmpkit {
namespace {

using testing::MakeLink;
using testing::RandomTree;

constexpr double kTol = 1e-12;

Eigen::Matrix3d BoxInertia(double m, const Eigen::Vector3d& size) {
  const double x2 = size.x() * size.x(), y2 = size.y() * size.y(), z2 = size.z() * size.z();
  return Eigen::Vector3d(m * (y2 + z2) / 12, m * (x2 + z2) / 12, m * (x2 + y2) / 12).asDiagonal();
}

// A single free box: mass 2 kg, 0.2 x 0.1 x 0.4 m, its CoM 0.05 m above the link origin.
RobotModel SingleBox() {
  RobotModel model;
  model.name = "box";
  model.links.push_back(MakeLink("box", -1, JointType::kFree, {0, 0, 0}, {0, 0, 1}, -1, 2.0, {0, 0, 0.05}));
  model.links[0].I_Lcom_L = BoxInertia(2.0, {0.2, 0.1, 0.4});
  return model;
}

// A planar arm in the xy plane on a fixed base: joints about z at the origin and at (l1, 0, 0),
// uniform rods with their CoM at mid-length.
constexpr double kL1 = 0.4, kL2 = 0.3, kM1 = 1.5, kM2 = 0.8;
RobotModel TwoLinkChain() {
  RobotModel model;
  model.name = "two_link";
  model.links.push_back(MakeLink("base", -1, JointType::kFixed, {0, 0, 0}, {0, 0, 1}, -1, 0.0, {0, 0, 0}));
  model.links.push_back(MakeLink("upper", 0, JointType::kRevolute, {0, 0, 0}, {0, 0, 1}, 0, kM1, {kL1 / 2, 0, 0}));
  model.links.push_back(MakeLink("lower", 1, JointType::kRevolute, {kL1, 0, 0}, {0, 0, 1}, 1, kM2, {kL2 / 2, 0, 0}));
  model.links[1].I_Lcom_L = Eigen::Vector3d(0, kM1 * kL1 * kL1 / 12, kM1 * kL1 * kL1 / 12).asDiagonal();
  model.links[2].I_Lcom_L = Eigen::Vector3d(0, kM2 * kL2 * kL2 / 12, kM2 * kL2 * kL2 / 12).asDiagonal();
  return model;
}

TEST(KinematicsTest, SingleBoxComAndMomentum) {
  const RobotModel model = SingleBox();
  KinematicsData data = MakeKinematicsData(model);
  const RigidTransform X_WB{RpyToRotation(0.3, -0.2, 1.0), {0.5, -0.1, 0.8}};
  CalcForwardKinematics(model, X_WB, {}, data);
  EXPECT_NEAR((data.X_WL[0].p - X_WB.p).norm(), 0, kTol);
  const Eigen::Vector3d expected_com = X_WB.p + X_WB.R * Eigen::Vector3d(0, 0, 0.05);
  EXPECT_NEAR((data.p_WCom - expected_com).norm(), 0, kTol);
  EXPECT_DOUBLE_EQ(data.total_mass, 2.0);

  const Eigen::Vector3d v(0.2, -0.3, 0.1), w(0.5, 1.0, -2.0);
  CalcLinkVelocities(model, {v, w, {}}, data);
  const Momentum momentum = CalcMomentum(model, data, data.p_WCom);
  // L = m (v_B + w × r), r from the base origin to the CoM; H about the CoM = R I Rᵀ w.
  const Eigen::Vector3d r = X_WB.R * Eigen::Vector3d(0, 0, 0.05);
  EXPECT_NEAR((momentum.linear_W - 2.0 * (v + w.cross(r))).norm(), 0, kTol);
  const Eigen::Matrix3d I_W = X_WB.R * BoxInertia(2.0, {0.2, 0.1, 0.4}) * X_WB.R.transpose();
  EXPECT_NEAR((momentum.angular_W - I_W * w).norm(), 0, kTol);
  // About the world origin the moment of the linear momentum adds in.
  const Momentum about_origin = CalcMomentum(model, data, Eigen::Vector3d::Zero());
  EXPECT_NEAR((about_origin.angular_W - (I_W * w + expected_com.cross(momentum.linear_W))).norm(), 0, kTol);
}

TEST(KinematicsTest, TwoLinkChainClosedForm) {
  const RobotModel model = TwoLinkChain();
  KinematicsData data = MakeKinematicsData(model);
  const double q1 = 0.7, q2 = -1.1, qd1 = 0.9, qd2 = 2.3;
  const std::vector<double> q{q1, q2}, qd{qd1, qd2};
  CalcForwardKinematics(model, {}, q, data);
  const Eigen::Vector3d elbow(kL1 * std::cos(q1), kL1 * std::sin(q1), 0);
  EXPECT_NEAR((data.X_WL[2].p - elbow).norm(), 0, kTol);
  const Eigen::Vector3d c1(kL1 / 2 * std::cos(q1), kL1 / 2 * std::sin(q1), 0);
  const Eigen::Vector3d c2 = elbow + Eigen::Vector3d(kL2 / 2 * std::cos(q1 + q2), kL2 / 2 * std::sin(q1 + q2), 0);
  EXPECT_NEAR((data.p_WLcom[1] - c1).norm(), 0, kTol);
  EXPECT_NEAR((data.p_WLcom[2] - c2).norm(), 0, kTol);
  EXPECT_NEAR((data.p_WCom - (kM1 * c1 + kM2 * c2) / (kM1 + kM2)).norm(), 0, kTol);
  EXPECT_TRUE(data.X_WL[2].R.isApprox(AxisAngleToRotation(Eigen::Vector3d::UnitZ(), q1 + q2), kTol));

  CalcLinkVelocities(model, {{}, {}, qd}, data);
  // Differentiating the closed forms by hand.
  const Eigen::Vector3d v1(-kL1 / 2 * std::sin(q1) * qd1, kL1 / 2 * std::cos(q1) * qd1, 0);
  const Eigen::Vector3d v2(-kL1 * std::sin(q1) * qd1 - kL2 / 2 * std::sin(q1 + q2) * (qd1 + qd2),
                           kL1 * std::cos(q1) * qd1 + kL2 / 2 * std::cos(q1 + q2) * (qd1 + qd2), 0);
  EXPECT_NEAR((data.v_WLcom_W[1] - v1).norm(), 0, kTol);
  EXPECT_NEAR((data.v_WLcom_W[2] - v2).norm(), 0, kTol);
  EXPECT_NEAR((data.w_WL_W[2] - Eigen::Vector3d(0, 0, qd1 + qd2)).norm(), 0, kTol);
  const Momentum momentum = CalcMomentum(model, data, Eigen::Vector3d::Zero());
  EXPECT_NEAR((momentum.linear_W - (kM1 * v1 + kM2 * v2)).norm(), 0, kTol);
  const double Hz = kM1 * kL1 * kL1 / 12 * qd1 + kM2 * kL2 * kL2 / 12 * (qd1 + qd2) + kM1 * c1.cross(v1).z() +
                    kM2 * c2.cross(v2).z();
  EXPECT_NEAR((momentum.angular_W - Eigen::Vector3d(0, 0, Hz)).norm(), 0, kTol);
}

TEST(KinematicsTest, PrismaticJointSlidesAlongItsAxis) {
  RobotModel model;
  model.links.push_back(MakeLink("base", -1, JointType::kFixed, {0, 0, 1}, {0, 0, 1}, -1, 1.0, {0, 0, 0}));
  model.links.push_back(MakeLink("slider", 0, JointType::kPrismatic, {0.1, 0, 0}, {1, 1, 0}, 0, 3.0, {0, 0, 0.2}));
  KinematicsData data = MakeKinematicsData(model);
  const std::vector<double> q{0.5}, qd{-2.0};
  CalcForwardKinematics(model, {}, q, data);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0).normalized();
  EXPECT_NEAR((data.X_WL[1].p - (Eigen::Vector3d(0.1, 0, 1) + 0.5 * axis)).norm(), 0, kTol);
  EXPECT_NEAR((data.p_WCom - (Eigen::Vector3d(0, 0, 1) + 3.0 * data.p_WLcom[1]) / 4.0).norm(), 0, kTol);
  CalcLinkVelocities(model, {{}, {}, qd}, data);
  EXPECT_NEAR((data.v_WLcom_W[1] - (-2.0 * axis)).norm(), 0, kTol);
}

// ---------------------------------------------------------------------------------------------
// Random trees against a naive reference: Eigen::Isometry3d products and AngleAxis for every
// joint, no fast paths, and velocities by central differences.

std::vector<Eigen::Isometry3d> NaiveForwardKinematics(const RobotModel& model, const Eigen::Isometry3d& X_WB,
                                                      const std::vector<double>& q) {
  std::vector<Eigen::Isometry3d> X_WL(model.links.size());
  const auto iso = [](const RigidTransform& X) {
    Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
    result.linear() = X.R;
    result.translation() = X.p;
    return result;
  };
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Joint& joint = model.links[i].joint;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (joint.type == JointType::kRevolute) motion.linear() = Eigen::AngleAxisd(q[joint.q_index], joint.axis_J).toRotationMatrix();
    if (joint.type == JointType::kPrismatic) motion.translation() = joint.axis_J * q[joint.q_index];
    const Eigen::Isometry3d X_WP = i == 0 ? X_WB : X_WL[static_cast<std::size_t>(model.links[i].parent)];
    X_WL[i] = i == 0 ? X_WB * iso(joint.X_JL) : X_WP * iso(joint.X_PJ) * motion * iso(joint.X_JL);
  }
  return X_WL;
}

TEST(KinematicsTest, RandomTreesMatchANaiveReference) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    const RobotModel model = RandomTree(rng, 12);
    KinematicsData data = MakeKinematicsData(model);
    std::vector<double> q(static_cast<std::size_t>(model.nq()));
    for (double& value : q) value = u(rng);
    Eigen::Isometry3d X_WB_iso = Eigen::Isometry3d::Identity();
    X_WB_iso.linear() = RpyToRotation(u(rng), u(rng) / 2, u(rng));
    X_WB_iso.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const RigidTransform X_WB{X_WB_iso.linear(), X_WB_iso.translation()};
    CalcForwardKinematics(model, X_WB, q, data);
    const std::vector<Eigen::Isometry3d> expected = NaiveForwardKinematics(model, X_WB_iso, q);
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < model.links.size(); ++i) {
      EXPECT_NEAR((data.X_WL[i].p - expected[i].translation()).norm(), 0, 1e-12) << "link " << i;
      EXPECT_NEAR((data.X_WL[i].R - expected[i].linear()).norm(), 0, 1e-12) << "link " << i;
      com += model.links[i].mass * (expected[i] * model.links[i].p_LLcom);
    }
    EXPECT_NEAR((data.p_WCom - com / model.TotalMass()).norm(), 0, 1e-12);
  }
}

TEST(KinematicsTest, VelocitiesAreTheDerivativesOfPoses) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const RobotModel model = RandomTree(rng, 10);
    const std::size_t nq = static_cast<std::size_t>(model.nq());
    std::vector<double> q(nq), qd(nq);
    for (std::size_t i = 0; i < nq; ++i) q[i] = 2 * u(rng), qd[i] = u(rng);
    const Eigen::Vector3d p_WB(u(rng), u(rng), u(rng)), v_WB(u(rng), u(rng), u(rng)), w_WB(u(rng), u(rng), u(rng));
    const Eigen::Matrix3d R_WB = RpyToRotation(u(rng), u(rng), u(rng));
    // The configuration at time t along the velocity (the base turning at constant w_WB).
    const auto at = [&](double t, KinematicsData& d) {
      std::vector<double> qt(nq);
      for (std::size_t i = 0; i < nq; ++i) qt[i] = q[i] + qd[i] * t;
      const Eigen::Matrix3d R = w_WB.norm() > 0 ? AxisAngleToRotation(w_WB.normalized(), w_WB.norm() * t) * R_WB : R_WB;
      CalcForwardKinematics(model, {R, p_WB + v_WB * t}, qt, d);
    };
    KinematicsData data = MakeKinematicsData(model), plus = data, minus = data;
    at(0, data);
    CalcLinkVelocities(model, {v_WB, w_WB, qd}, data);
    const double h = 1e-6;
    at(h, plus);
    at(-h, minus);
    Eigen::Vector3d linear = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < model.links.size(); ++i) {
      const Eigen::Vector3d v_fd = (plus.p_WLcom[i] - minus.p_WLcom[i]) / (2 * h);
      EXPECT_NEAR((data.v_WLcom_W[i] - v_fd).norm(), 0, 1e-7) << "link " << i;
      const Eigen::Matrix3d Rdot = (plus.X_WL[i].R - minus.X_WL[i].R) / (2 * h);
      const Eigen::Matrix3d W = Rdot * data.X_WL[i].R.transpose();
      EXPECT_NEAR((data.w_WL_W[i] - Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0))).norm(), 0, 1e-7) << "link " << i;
      linear += model.links[i].mass * v_fd;
    }
    // Linear momentum is the total mass times the CoM velocity.
    const Momentum momentum = CalcMomentum(model, data, data.p_WCom);
    EXPECT_NEAR((momentum.linear_W - linear).norm(), 0, 1e-6);
    EXPECT_NEAR((momentum.linear_W / model.TotalMass() - (plus.p_WCom - minus.p_WCom) / (2 * h)).norm(), 0, 1e-7);
  }
}

TEST(KinematicsTest, SensorAndSolePosesFollowTheirLink) {
  RobotModel model = TwoLinkChain();
  model.sensors.push_back({"fs", Sensor::Type::kForceTorque, 0, 2, RigidTransform::FromTranslation({kL2, 0, -0.05}), "", ""});
  model.soles.push_back({"sole", 2, RigidTransform::FromTranslation({kL2, 0, -0.1}), {{-0.1, -0.05}, {0.1, -0.05}, {0.1, 0.05}}, "test", "", ""});
  KinematicsData data = MakeKinematicsData(model);
  const std::vector<double> q{kPi / 2, 0};
  CalcForwardKinematics(model, {}, q, data);
  // The arm points along +y: the link's x axis is world y.
  EXPECT_NEAR((CalcSensorPose(model, data, model.sensors[0]).p - Eigen::Vector3d(0, kL1 + kL2, -0.05)).norm(), 0, kTol);
  EXPECT_NEAR((CalcSolePose(model, data, model.soles[0]).p - Eigen::Vector3d(0, kL1 + kL2, -0.1)).norm(), 0, kTol);
}

TEST(KinematicsTest, WrongSizesAreBugs) {
  const RobotModel model = TwoLinkChain();
  KinematicsData data = MakeKinematicsData(model);
  const std::vector<double> q{0.0};
  EXPECT_ANY_THROW(CalcForwardKinematics(model, {}, q, data));
  KinematicsData other = MakeKinematicsData(SingleBox());
  const std::vector<double> q2{0.0, 0.0};
  EXPECT_ANY_THROW(CalcForwardKinematics(model, {}, q2, other));
}

TEST(RobotModelTest, InvariantsHoldForHandBuiltModelsAndCatchBreakage) {
  RobotModel model = TwoLinkChain();
  EXPECT_EQ(CheckModelInvariants(model), "");
  EXPECT_EQ(model.nq(), 2);
  EXPECT_EQ(model.CoordinateNames(), (std::vector<std::string>{"upper_joint", "lower_joint"}));
  EXPECT_EQ(model.FindLink("lower"), 2);
  EXPECT_EQ(model.FindJoint("upper_joint"), 1);
  EXPECT_EQ(model.LinkOfCoordinate(1), 2);
  EXPECT_DOUBLE_EQ(model.TotalMass(), kM1 + kM2);
  model.links[2].joint.q_index = 0;
  EXPECT_NE(CheckModelInvariants(model), "");
  model = TwoLinkChain();
  model.links[1].mass = -1;
  EXPECT_NE(CheckModelInvariants(model), "");
  model = TwoLinkChain();
  model.links[1].parent = 2;
  EXPECT_NE(CheckModelInvariants(model), "");
}

}  // namespace
}  // namespace zmpkit
