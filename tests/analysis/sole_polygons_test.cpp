// The soles' polygons in world, sample by sample (lib/analysis/support.h), from the sensor's pose
// and the fixed sensor-to-sole transform, against the scalar kinematics' own sole pose
// (CalcSolePose) on random trees and poses; an unknown pose and a foot without a sole.
#include "analysis/support.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "support/random_tree.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/model/kinematics.h"

namespace zmpkit {
namespace {

TEST(SolePolygonsInWorld, FollowTheSolePoseOfTheScalarKinematics) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    RobotModel model = testing::RandomTree(rng, 8);
    const int link = 6;
    model.sensors.push_back({"s", Sensor::Type::kForceTorque, -1, link,
                             {RpyToRotation(u(rng), u(rng), u(rng)), {u(rng), u(rng), u(rng)}}, "", ""});
    // Upright or turned over: a sole seen from below comes out clockwise and is reordered.
    model.soles.push_back({"sole", link, {RpyToRotation(u(rng), u(rng), u(rng)), {u(rng), u(rng), u(rng)}},
                           {{-0.1, -0.05}, {0.12, -0.05}, {0.12, 0.06}, {-0.1, 0.06}}, "test", "", ""});
    FootGeometry foot;
    foot.sensor_index = 0;
    foot.sole_index = 0;
    const std::size_t n = 12;
    FootMotion motion;
    motion.p_WS.resize(3, static_cast<Eigen::Index>(n));
    motion.R_WS.resize(9, static_cast<Eigen::Index>(n));
    std::vector<Polygon2> expected(n);
    KinematicsData data = MakeKinematicsData(model);
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<double> q(static_cast<std::size_t>(model.nq()));
      for (double& angle : q) angle = 3.0 * u(rng);
      CalcForwardKinematics(model, {RpyToRotation(u(rng), u(rng), u(rng)), {u(rng), u(rng), u(rng)}}, q, data);
      const RigidTransform X_WS = CalcSensorPose(model, data, model.sensors[0]);
      const auto K = static_cast<Eigen::Index>(k);
      motion.p_WS.col(K) = X_WS.p;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) motion.R_WS(3 * r + c, K) = X_WS.R(r, c);
      const RigidTransform X_WF = CalcSolePose(model, data, model.soles[0]);
      for (const Eigen::Vector2d& v : model.soles[0].polygon_F) {
        expected[k].push_back((X_WF * Eigen::Vector3d(v.x(), v.y(), 0.0)).head<2>());
      }
      if (Area(expected[k]) < 0.0) expected[k] = ConvexHull(expected[k]);
    }
    motion.p_WS(1, 5) = std::nan("");  // sample 5 unknown
    const PolygonSeries polygons = SolePolygonsInWorld(model, foot, motion);
    ASSERT_EQ(polygons.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " sample " << k);
      if (k == 5) {
        EXPECT_TRUE(polygons[k].empty());
        continue;
      }
      ASSERT_EQ(polygons[k].size(), expected[k].size());
      EXPECT_GT(Area(polygons[k]), 0.0);
      for (std::size_t v = 0; v < expected[k].size(); ++v) {
        EXPECT_NEAR(polygons[k][v].x(), expected[k][v].x(), 1e-12);
        EXPECT_NEAR(polygons[k][v].y(), expected[k][v].y(), 1e-12);
      }
    }
    foot.sole_index = -1;
    const PolygonSeries without_sole = SolePolygonsInWorld(model, foot, motion);
    ASSERT_EQ(without_sole.size(), n);
    for (std::size_t k = 0; k < n; ++k) EXPECT_TRUE(without_sole[k].empty());
  }
}

}  // namespace
}  // namespace zmpkit
