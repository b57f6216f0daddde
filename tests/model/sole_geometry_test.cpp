#include "zmpkit/model/sole_geometry.h"

#include <gtest/gtest.h>

#include "zmpkit/core/units.h"

namespace zmpkit {
namespace {

VisualShape Box(const Eigen::Vector3d& center, const Eigen::Vector3d& size, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  VisualShape shape;
  shape.kind = VisualShape::Kind::kBox;
  shape.X_LG = {R, center};
  shape.size = size;
  return shape;
}

TEST(SoleGeometryTest, TakesTheLowestBoxBottomFace) {
  // SampleRobot's foot: a 0.25 x 0.14 x 0.02 box at (0.055, 0, -0.06) above a higher ankle box.
  const std::vector<VisualShape> shapes{Box({0, 0, 0}, {0.05, 0.05, 0.05}), Box({0.055, 0, -0.06}, {0.25, 0.14, 0.02})};
  const std::optional<Sole> sole = SoleFromLowestBox(3, shapes, "left");
  ASSERT_TRUE(sole);
  EXPECT_EQ(sole->link, 3);
  EXPECT_EQ(sole->name, "left");
  EXPECT_NEAR((sole->X_LF.p - Eigen::Vector3d(0.055, 0, -0.07)).norm(), 0, 1e-15);
  ASSERT_EQ(sole->polygon_F.size(), 4u);
  EXPECT_NEAR(sole->polygon_F[0].x(), -0.125, 1e-15);
  EXPECT_NEAR(sole->polygon_F[2].x(), 0.125, 1e-15);
  EXPECT_NEAR(sole->polygon_F[2].y(), 0.07, 1e-15);
}

TEST(SoleGeometryTest, AxisSwappedBoxesCount) {
  // A box turned 90° about z swaps its x and y extents.
  const std::vector<VisualShape> shapes{Box({0, 0, -0.1}, {0.1, 0.2, 0.02}, AxisAngleToRotation(Eigen::Vector3d::UnitZ(), kPi / 2))};
  const std::optional<Sole> sole = SoleFromLowestBox(0, shapes, "s");
  ASSERT_TRUE(sole);
  EXPECT_NEAR(sole->polygon_F[2].x(), 0.1, 1e-12);
  EXPECT_NEAR(sole->polygon_F[2].y(), 0.05, 1e-12);
  EXPECT_NEAR(sole->X_LF.p.z(), -0.11, 1e-12);
}

TEST(SoleGeometryTest, TiltedOrNoBoxesGiveNoSole) {
  const std::vector<VisualShape> tilted{Box({0, 0, -0.1}, {0.1, 0.2, 0.02}, AxisAngleToRotation(Eigen::Vector3d::UnitX(), 0.3))};
  EXPECT_FALSE(SoleFromLowestBox(0, tilted, "s"));
  EXPECT_FALSE(SoleFromLowestBox(0, {}, "s"));
}

TEST(SoleGeometryTest, SortsCounterClockwise) {
  std::vector<Eigen::Vector2d> polygon{{1, 1}, {-1, -1}, {-1, 1}, {1, -1}};
  SortCounterClockwise(polygon);
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    EXPECT_GT(a.x() * b.y() - a.y() * b.x(), 0);  // each edge turns left around the centroid
  }
}

}  // namespace
}  // namespace zmpkit
