// The actual ZMP's formulas against closed forms: a rigid box with a known floor wrench.
#include <cmath>

#include <gtest/gtest.h>

#include "zmpkit/analysis/actual_zmp.h"
#include "zmpkit/core/frames.h"

namespace zmpkit {
namespace {

// A box on the floor pushed sideways: the floor's force F acts at the CoP c on z = 0; the sensor
// sits d above the floor at p_WS. What the sensor measures is that force and its moment about p_WS.
struct BoxWrench {
  Eigen::Vector3d p_WS, F_W, M_W, c_W;
};

BoxWrench MakeBox(const Eigen::Vector3d& c_W, const Eigen::Vector3d& F_W, const Eigen::Vector3d& p_WS) {
  return {p_WS, F_W, (c_W - p_WS).cross(F_W), c_W};
}

TEST(ActualZmpTest, ExactCopRecoversThePointOfAPushedBox) {
  const BoxWrench box = MakeBox({0.31, -0.07, 0.0}, {25.0, -12.0, 180.0}, {0.28, -0.05, 0.04});
  const Eigen::Vector2d cop = ExactCop(box.p_WS, box.F_W, box.M_W, 0.0);
  EXPECT_NEAR(cop.x(), 0.31, 1e-14);
  EXPECT_NEAR(cop.y(), -0.07, 1e-14);
}

TEST(ActualZmpTest, Eq8ErrsByTheSensorHeightTimesTheShearRatio) {
  // Sensor frame aligned with world, d = 0.04 m above the sole: Eq.8 is off by d·F_x/F_z in x and
  // d·F_y/F_z in y, the error the paper's form makes under a horizontal force.
  const double d = 0.04;
  const Eigen::Vector3d F{25.0, -12.0, 180.0};
  const BoxWrench box = MakeBox({0.0, 0.0, 0.0}, F, {-0.02, 0.01, d});
  const Eigen::Vector2d local = Eq8Cop(box.F_W, box.M_W);  // in the sensor frame
  EXPECT_NEAR(box.p_WS.x() + local.x(), 0.0 + d * F.x() / F.z(), 1e-14);
  EXPECT_NEAR(box.p_WS.y() + local.y(), 0.0 + d * F.y() / F.z(), 1e-14);
  // Without shear Eq.8 is exact.
  const BoxWrench still = MakeBox({0.05, 0.02, 0.0}, {0.0, 0.0, 200.0}, {0.0, 0.0, d});
  const Eigen::Vector2d exact_local = Eq8Cop(still.F_W, still.M_W);
  EXPECT_NEAR(exact_local.x(), 0.05, 1e-15);
  EXPECT_NEAR(exact_local.y(), 0.02, 1e-15);
}

TEST(ActualZmpTest, ExactCopOnARaisedPlaneAndATurnedSensor) {
  // The plane at z = 0.1 (a platform); the sensor yawed by 30° and rolled by 5°: the CoP in world
  // does not depend on how the sensor is turned once its wrench is rotated to world.
  const Eigen::Vector3d c_W{1.2, 0.4, 0.1};
  const BoxWrench box = MakeBox(c_W, {-8.0, 30.0, 150.0}, {1.18, 0.43, 0.16});
  const Eigen::Matrix3d R_WS = RpyToRotation(0.0873, 0.0, 0.5236);
  const Eigen::Vector3d F_S = R_WS.transpose() * box.F_W;
  const Eigen::Vector3d M_S = R_WS.transpose() * box.M_W;
  const Eigen::Vector2d cop = ExactCop(box.p_WS, R_WS * F_S, R_WS * M_S, 0.1);
  EXPECT_NEAR(cop.x(), c_W.x(), 1e-13);
  EXPECT_NEAR(cop.y(), c_W.y(), 1e-13);
}

TEST(ActualZmpTest, CompensationAddsBackTheWeightBelowTheSensor) {
  // A 0.5 kg plate hangs 6 cm below the sensor and 2 cm forward; the floor pushes 200 N at c.
  // The sensor reads floor wrench plus the plate's weight; compensation returns the floor's.
  const double g = 9.80665, m = 0.5;
  const Eigen::Vector3d p_WS{0.0, 0.0, 0.08};
  const Eigen::Vector3d p_ScomBelow_S{0.02, 0.0, -0.06};
  const Eigen::Matrix3d R_WS = RpyToRotation(0.0, 0.1, 0.3);
  const Eigen::Vector3d c_W{0.03, -0.01, 0.0};
  const Eigen::Vector3d F_floor_W{5.0, 2.0, 200.0};
  const Eigen::Vector3d weight_W{0.0, 0.0, -m * g};
  const Eigen::Vector3d p_Wplate = p_WS + R_WS * p_ScomBelow_S;
  const Eigen::Vector3d F_sensor_W = F_floor_W + weight_W;
  const Eigen::Vector3d M_sensor_W = (c_W - p_WS).cross(F_floor_W) + (p_Wplate - p_WS).cross(weight_W);
  Eigen::Vector3d F_S = R_WS.transpose() * F_sensor_W;
  Eigen::Vector3d M_S = R_WS.transpose() * M_sensor_W;
  // Uncompensated, the CoP is off (the plate's weight acts forward of the CoP).
  const Eigen::Vector2d off = ExactCop(p_WS, R_WS * F_S, R_WS * M_S, 0.0);
  EXPECT_GT((off - c_W.head<2>()).norm(), 1e-4);
  CompensateMassBelowSensor(R_WS, m, p_ScomBelow_S, g, F_S, M_S);
  EXPECT_TRUE((R_WS * F_S).isApprox(F_floor_W, 1e-13));
  const Eigen::Vector2d cop = ExactCop(p_WS, R_WS * F_S, R_WS * M_S, 0.0);
  EXPECT_NEAR(cop.x(), c_W.x(), 1e-14);
  EXPECT_NEAR(cop.y(), c_W.y(), 1e-14);
}

// Two feet: the net ZMP is the F_z-weighted mean of the two exact CoPs, with or without shear.
TEST(ActualZmpTest, NetZmpWeighsTheFeetByTheirLoad) {
  const std::size_t n = 3;
  const Eigen::Vector3d c_left{0.1, 0.1, 0.0}, c_right{0.25, -0.1, 0.0};
  const Eigen::Vector3d F_left{10.0, 0.0, 100.0}, F_right{-4.0, 6.0, 300.0};
  std::vector<FootCop> cops(2);
  std::vector<FootMotion> motion(2);
  const Eigen::Vector3d sensors[2] = {{0.08, 0.1, 0.05}, {0.27, -0.09, 0.05}};
  const Eigen::Vector3d forces[2] = {F_left, F_right};
  const Eigen::Vector3d points[2] = {c_left, c_right};
  for (int f = 0; f < 2; ++f) {
    cops[f].F_W.resize(3, n);
    cops[f].M_W.resize(3, n);
    cops[f].eq8_unmasked.p.setZero(2, n);
    motion[f].p_WS.resize(3, n);
    for (std::size_t k = 0; k < n; ++k) {
      cops[f].F_W.col(k) = forces[f];
      cops[f].M_W.col(k) = (points[f] - sensors[f]).cross(forces[f]);
      motion[f].p_WS.col(k) = sensors[f];
    }
  }
  // Sample 0: both feet in contact; sample 1: only the right; sample 2: none (flight).
  const std::vector<std::vector<std::uint8_t>> contact = {{1, 0, 0}, {1, 1, 0}};
  const NetZmp net = ComputeNetZmp(cops, motion, contact, 0.0);
  const Eigen::Vector2d expected = (100.0 * c_left.head<2>() + 300.0 * c_right.head<2>()) / 400.0;
  EXPECT_NEAR(net.exact.p(0, 0), expected.x(), 1e-14);
  EXPECT_NEAR(net.exact.p(1, 0), expected.y(), 1e-14);
  EXPECT_NEAR(net.fz_total[0], 400.0, 1e-12);
  EXPECT_NEAR(net.exact.p(0, 1), c_right.x(), 1e-14);
  EXPECT_NEAR(net.exact.p(1, 1), c_right.y(), 1e-14);
  EXPECT_TRUE(std::isnan(net.exact.p(0, 2)));
  EXPECT_EQ(net.exact.undefined, 1u);
  // Unmasked, flight still has a point: both feet's loads.
  EXPECT_NEAR(net.exact_unmasked.p(0, 2), expected.x(), 1e-14);
}

}  // namespace
}  // namespace zmpkit
