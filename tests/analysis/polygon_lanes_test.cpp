// SignedDistanceLanes (lib/analysis/polygon_lanes.h), four points against one polygon, held to the
// bit to SignedDistance of each point: the margins are computed with it.
#include "analysis/polygon_lanes.h"

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace zmpkit {
namespace {

bool Same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(SignedDistanceLanes, IsSignedDistanceOfEachPointToTheBit) {
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  const double kInf = std::numeric_limits<double>::infinity();
  std::vector<Polygon2> polygons = {
      {},                                      // empty
      {{0.1, 0.2}},                            // a point
      {{0.0, 0.0}, {0.3, 0.1}},                // a segment
      {{0.0, 0.0}, {0.1, 0.1}, {0.2, 0.2}},    // collinear vertices
      {{0.0, 0.0}, {0.2, 0.0}, {0.2, 0.1}, {0.0, 0.1}},  // a sole
      {{0.0, 0.0}, {0.2, 0.0}, {0.2, 0.0}, {0.2, 0.1}},  // a repeated vertex
      {{0.0, 0.0}, {kNaN, 0.0}, {0.2, 0.1}},  // an unknown vertex
  };
  for (int i = 0; i < 200; ++i) {
    std::vector<Eigen::Vector2d> points(3 + static_cast<std::size_t>(i % 9));
    for (Eigen::Vector2d& p : points) p = {0.3 * unit(random), 0.2 * unit(random)};
    polygons.push_back(ConvexHull(points));
  }
  std::size_t inside = 0, outside = 0, compared = 0;
  for (const Polygon2& polygon : polygons) {
    for (int trial = 0; trial < 50; ++trial) {
      Double4 x, y, distance;
      for (int l = 0; l < 4; ++l) {
        x[l] = 0.4 * unit(random);
        y[l] = 0.3 * unit(random);
      }
      // Points on a vertex and on an edge's midpoint, and unknown or infinite points.
      if (!polygon.empty() && trial % 5 == 0) {
        x[0] = polygon[0].x();
        y[0] = polygon[0].y();
        const Eigen::Vector2d mid = 0.5 * (polygon[0] + polygon.back());
        x[1] = mid.x();
        y[1] = mid.y();
      }
      if (trial % 7 == 1) x[2] = kNaN;
      if (trial % 11 == 2) y[3] = kInf;
      SignedDistanceLanes(polygon, x, y, distance);
      for (int l = 0; l < 4; ++l) {
        const double expected = SignedDistance(polygon, Eigen::Vector2d(x[l], y[l]));
        EXPECT_TRUE(Same(distance[l], expected)) << "lane " << l << ": " << distance[l] << " against " << expected;
        ++compared;
        inside += expected > 0 ? 1 : 0;
        outside += expected < 0 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(inside, compared / 20);  // both sides were tried
  EXPECT_GT(outside, compared / 4);
}

}  // namespace
}  // namespace zmpkit
