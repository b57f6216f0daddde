#include "zmpkit/analysis/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "zmpkit/analysis/spikes.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTight = 1e-12;

using V = Eigen::Vector2d;

/// The axis-aligned rectangle [x0, x1] x [y0, y1], counter-clockwise from its lowest-left corner.
Polygon2 Rectangle(double x0, double y0, double x1, double y1) { return {V(x0, y0), V(x1, y0), V(x1, y1), V(x0, y1)}; }

Polygon2 Concatenate(const Polygon2& a, const Polygon2& b) {
  Polygon2 all = a;
  all.insert(all.end(), b.begin(), b.end());
  return all;
}

TEST(PolygonSeriesTest, SamplesKeepTheirOwnVerticesInOrder) {
  PolygonSeries series;
  EXPECT_EQ(series.size(), 0u);
  EXPECT_TRUE(series.empty());
  const Polygon2 triangle = {V(0, 0), V(1, 0), V(0, 1)};
  const Polygon2 square = {V(0, 0), V(2, 0), V(2, 2), V(0, 2)};
  series.Reserve(5, 7);
  series.Append(triangle);
  series.AppendEmpty(2);
  series.Append(square);
  series.Append(Polygon2{});
  ASSERT_EQ(series.size(), 5u);
  EXPECT_FALSE(series.empty());
  EXPECT_EQ(series.vertex_count(), 7u);
  ASSERT_EQ(series[0].size(), 3u);
  EXPECT_TRUE(series[1].empty());
  EXPECT_TRUE(series[2].empty());
  ASSERT_EQ(series[3].size(), 4u);
  EXPECT_TRUE(series[4].empty());
  for (std::size_t v = 0; v < 3; ++v) EXPECT_EQ(series[0][v], triangle[v]) << v;
  for (std::size_t v = 0; v < 4; ++v) EXPECT_EQ(series[3][v], square[v]) << v;
  // A sample is a polygon to the geometry as a Polygon2 is.
  EXPECT_DOUBLE_EQ(Area(series[3]), 4.0);
  EXPECT_DOUBLE_EQ(SignedDistance(series[3], V(1.0, 0.5)), 0.5);
  EXPECT_TRUE(std::isnan(SignedDistance(series[1], V(0, 0))));
}

TEST(ConvexHullTest, SquareDropsInteriorRepeatedAndCollinearPoints) {
  const Polygon2 points = {V(0.5, 0.5), V(1, 1), V(0.5, 0), V(0, 0), V(1, 0.25), V(0, 1),
                           V(1, 0),     V(0, 0), V(0.2, 0.7), V(0.5, 1), V(1, 1)};
  const Polygon2 hull = ConvexHull(points);
  EXPECT_EQ(hull, Rectangle(0, 0, 1, 1));
}

TEST(ConvexHullTest, FeetSideBySideGiveOneRectangle) {
  // Two soles at the same x: their inner edges lie inside, their outer corners are collinear.
  const Polygon2 hull = ConvexHull(Concatenate(Rectangle(0, 0, 2, 1), Rectangle(0, 2, 2, 3)));
  EXPECT_EQ(hull, Rectangle(0, 0, 2, 3));
  EXPECT_DOUBLE_EQ(Area(hull), 6.0);
}

TEST(ConvexHullTest, StaggeredFeetGiveAHexagon) {
  const Polygon2 hull = ConvexHull(Concatenate(Rectangle(1, 2, 3, 3), Rectangle(0, 0, 2, 1)));
  const Polygon2 expected = {V(0, 0), V(2, 0), V(3, 2), V(3, 3), V(1, 3), V(0, 1)};
  EXPECT_EQ(hull, expected);
  EXPECT_DOUBLE_EQ(Area(hull), 7.0);  // the 3 x 3 box less two corner triangles of area 1
}

TEST(ConvexHullTest, SquareAndItsTurnedCopyGiveARegularOctagon) {
  const double r = std::numbers::sqrt2;
  const Polygon2 points = Concatenate(Rectangle(-1, -1, 1, 1), {V(r, 0), V(0, r), V(-r, 0), V(0, -r)});
  const Polygon2 hull = ConvexHull(points);
  ASSERT_EQ(hull.size(), 8u);
  EXPECT_EQ(hull.front(), V(-r, 0));  // lowest x first
  EXPECT_NEAR(Area(hull), 2.0 * std::numbers::sqrt2 * r * r, kTight);
  // Counter-clockwise: every vertex 45 degrees on from the one before.
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const V& a = hull[i];
    const V& b = hull[(i + 1) % hull.size()];
    EXPECT_NEAR(a.x() * b.y() - a.y() * b.x(), r * r * std::sin(std::numbers::pi / 4), kTight) << i;
  }
  // From the centre the nearest boundary is an edge's midpoint: the apothem r cos(pi/8).
  EXPECT_NEAR(SignedDistance(hull, V::Zero()), r * std::cos(std::numbers::pi / 8), kTight);
}

TEST(ConvexHullTest, DegenerateInputs) {
  EXPECT_TRUE(ConvexHull(Polygon2{}).empty());
  EXPECT_EQ(ConvexHull(Polygon2{V(1, 2)}), Polygon2{V(1, 2)});
  EXPECT_EQ(ConvexHull(Polygon2{V(1, 2), V(1, 2), V(1, 2)}), Polygon2{V(1, 2)});
  EXPECT_EQ(ConvexHull(Polygon2{V(3, 1), V(1, 2)}), (Polygon2{V(1, 2), V(3, 1)}));
  // Points on a line keep only the line's ends.
  EXPECT_EQ(ConvexHull(Polygon2{V(2, 2), V(0, 0), V(3, 3), V(1, 1), V(3, 3)}), (Polygon2{V(0, 0), V(3, 3)}));
  // Non-finite points are not points.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ConvexHull(Polygon2{V(0, 0), V(kNaN, 1), V(1, 0), V(inf, 5), V(0, 1)}),
            (Polygon2{V(0, 0), V(1, 0), V(0, 1)}));
}

TEST(ConvexHullTest, CallerOwnedHullKeepsItsStorage) {
  Polygon2 hull;
  const Polygon2 first = Concatenate(Rectangle(0, 0, 2, 1), Rectangle(1, 2, 3, 3));
  ConvexHull(first, hull);
  ASSERT_EQ(hull.size(), 6u);
  const V* storage = hull.data();
  const std::size_t capacity = hull.capacity();
  const Polygon2 second = Concatenate(Rectangle(5, 5, 6, 6), Rectangle(5, 7, 6, 8));  // same count
  ConvexHull(second, hull);
  EXPECT_EQ(hull, Rectangle(5, 5, 6, 8));
  EXPECT_EQ(hull.data(), storage);
  EXPECT_EQ(hull.capacity(), capacity);
}

TEST(ConvexHullTest, HullOfItselfInPlace) {
  // A clockwise sole (seen from below) with a repeated vertex becomes its CCW hull.
  Polygon2 sole = {V(0, 0), V(0, 1), V(2, 1), V(2, 1), V(2, 0)};
  ConvexHull(sole, sole);
  EXPECT_EQ(sole, Rectangle(0, 0, 2, 1));
}

TEST(ConvexHullTest, RandomCloudsGiveConvexHullsOfTheirOwnPoints) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  Polygon2 hull;
  for (int trial = 0; trial < 200; ++trial) {
    Polygon2 points(3 + static_cast<std::size_t>(trial % 14));
    for (V& p : points) p = V(coordinate(random), coordinate(random));
    ConvexHull(points, hull);
    ASSERT_GE(hull.size(), 3u);
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const V& a = hull[i];
      const V& b = hull[(i + 1) % hull.size()];
      const V& c = hull[(i + 2) % hull.size()];
      EXPECT_GT((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x(), 0.0) << "not a strict left turn";
      EXPECT_NE(std::find(points.begin(), points.end(), a), points.end()) << "vertex is not an input point";
    }
    for (const V& p : points) EXPECT_GE(SignedDistance(hull, p), -kTight);
  }
}

TEST(SignedDistanceTest, InsideIsTheDistanceToTheNearestEdge) {
  const Polygon2 foot = Rectangle(0, 0, 2, 1);
  EXPECT_NEAR(SignedDistance(foot, V(0.5, 0.3)), 0.3, kTight);   // bottom edge nearest
  EXPECT_NEAR(SignedDistance(foot, V(1.8, 0.5)), 0.2, kTight);   // right edge nearest
  EXPECT_NEAR(SignedDistance(foot, V(1.0, 0.5)), 0.5, kTight);   // centre: top and bottom
}

TEST(SignedDistanceTest, OutsideBesideAnEdgeAndPastACorner) {
  const Polygon2 foot = Rectangle(0, 0, 2, 1);
  EXPECT_NEAR(SignedDistance(foot, V(1.0, -0.5)), -0.5, kTight);
  EXPECT_NEAR(SignedDistance(foot, V(-0.25, 0.9)), -0.25, kTight);
  EXPECT_NEAR(SignedDistance(foot, V(3.0, 2.0)), -std::sqrt(2.0), kTight);
  EXPECT_NEAR(SignedDistance(foot, V(2.3, -0.4)), -0.5, kTight);  // 3-4-5 from corner (2, 0)
  // On the line of the bottom edge, past its end: the corner, not the line, is what counts.
  EXPECT_NEAR(SignedDistance(foot, V(2.5, 0.0)), -0.5, kTight);
}

TEST(SignedDistanceTest, BoundaryIsZero) {
  const Polygon2 foot = Rectangle(0, 0, 2, 1);
  EXPECT_EQ(SignedDistance(foot, V(1.0, 0.0)), 0.0);
  EXPECT_EQ(SignedDistance(foot, V(2.0, 1.0)), 0.0);
  EXPECT_EQ(SignedDistance(foot, V(0.0, 0.5)), 0.0);
}

TEST(SignedDistanceTest, ClockwisePolygonGivesTheSameAnswer) {
  const Polygon2 clockwise = {V(0, 0), V(0, 1), V(2, 1), V(2, 0)};
  EXPECT_NEAR(SignedDistance(clockwise, V(0.5, 0.3)), 0.3, kTight);
  EXPECT_NEAR(SignedDistance(clockwise, V(3.0, 2.0)), -std::sqrt(2.0), kTight);
  EXPECT_DOUBLE_EQ(Area(clockwise), -2.0);  // the sign tells the orientation
}

TEST(SignedDistanceTest, DegeneratePolygonsHaveNoInside) {
  EXPECT_TRUE(std::isnan(SignedDistance(Polygon2{}, V(0, 0))));
  const Polygon2 point = {V(1, 1)};
  EXPECT_NEAR(SignedDistance(point, V(4, 5)), -5.0, kTight);
  EXPECT_EQ(SignedDistance(point, V(1, 1)), 0.0);
  const Polygon2 segment = {V(0, 0), V(2, 0)};
  EXPECT_NEAR(SignedDistance(segment, V(1, 3)), -3.0, kTight);
  EXPECT_NEAR(SignedDistance(segment, V(1, -3)), -3.0, kTight);
  EXPECT_NEAR(SignedDistance(segment, V(3, 0)), -1.0, kTight);
  EXPECT_EQ(SignedDistance(segment, V(1, 0)), 0.0);
  // Three collinear vertices (not a hull of ours, but a caller's) are still a segment.
  const Polygon2 flat = {V(0, 0), V(1, 0), V(2, 0)};
  EXPECT_NEAR(SignedDistance(flat, V(3, 0)), -1.0, kTight);
  EXPECT_NEAR(SignedDistance(flat, V(1, 0.5)), -0.5, kTight);
  EXPECT_EQ(SignedDistance(flat, V(0.5, 0)), 0.0);
}

TEST(SignedDistanceTest, NonFiniteInputIsUndefined) {
  const Polygon2 foot = Rectangle(0, 0, 2, 1);
  EXPECT_TRUE(std::isnan(SignedDistance(foot, V(kNaN, 0.5))));
  EXPECT_TRUE(std::isnan(SignedDistance(foot, V(std::numeric_limits<double>::infinity(), 0.5))));
  EXPECT_TRUE(std::isnan(SignedDistance(Polygon2{V(0, 0), V(1, 0), V(kNaN, 1)}, V(0.2, 0.1))));
  EXPECT_TRUE(std::isnan(SignedDistance(Polygon2{V(kNaN, 0)}, V(0.2, 0.1))));
}

TEST(ContainsTest, ClosedPolygon) {
  const Polygon2 foot = Rectangle(0, 0, 2, 1);
  EXPECT_TRUE(Contains(foot, V(0.5, 0.3)));
  EXPECT_TRUE(Contains(foot, V(1.0, 0.0)));  // edge
  EXPECT_TRUE(Contains(foot, V(2.0, 1.0)));  // corner
  EXPECT_FALSE(Contains(foot, V(1.0, -1e-9)));
  EXPECT_FALSE(Contains(foot, V(2.5, 0.0)));  // on an edge's line, past the corner
  EXPECT_FALSE(Contains(foot, V(3.0, 2.0)));
  EXPECT_FALSE(Contains(foot, V(kNaN, 0.5)));
}

TEST(ContainsTest, DegeneratePolygons) {
  EXPECT_FALSE(Contains(Polygon2{}, V(0, 0)));
  EXPECT_TRUE(Contains(Polygon2{V(1, 1)}, V(1, 1)));
  EXPECT_FALSE(Contains(Polygon2{V(1, 1)}, V(1, 1.5)));
  const Polygon2 segment = {V(0, 0), V(2, 0)};
  EXPECT_TRUE(Contains(segment, V(1, 0)));
  EXPECT_FALSE(Contains(segment, V(3, 0)));
  EXPECT_FALSE(Contains(segment, V(1, 0.1)));
  const Polygon2 flat = {V(0, 0), V(1, 0), V(2, 0)};
  EXPECT_TRUE(Contains(flat, V(1.5, 0)));
  EXPECT_FALSE(Contains(flat, V(2.5, 0)));
  EXPECT_FALSE(Contains(flat, V(1, 1)));
}

TEST(ContainsTest, AgreesWithTheSignOfTheDistance) {
  const Polygon2 hull = ConvexHull(Concatenate(Rectangle(0, 0, 2, 1), Rectangle(1, 2, 3, 3)));
  for (int ix = -5; ix <= 35; ++ix) {
    for (int iy = -5; iy <= 35; ++iy) {
      const V p(0.1 * ix + 0.013, 0.1 * iy + 0.007);  // off the grid of the vertices
      EXPECT_EQ(Contains(hull, p), SignedDistance(hull, p) > 0) << p.transpose();
    }
  }
}

TEST(AreaTest, KnownShapes) {
  EXPECT_DOUBLE_EQ(Area(Rectangle(0, 0, 2, 1)), 2.0);
  EXPECT_DOUBLE_EQ(Area(Polygon2{V(0, 0), V(4, 0), V(0, 3)}), 6.0);
  EXPECT_DOUBLE_EQ(Area(Polygon2{V(0, 0), V(0, 3), V(4, 0)}), -6.0);
  EXPECT_DOUBLE_EQ(Area(Rectangle(-3.5, 10, -1.5, 10.25)), 0.5);  // away from the origin
  EXPECT_EQ(Area(Polygon2{}), 0.0);
  EXPECT_EQ(Area(Polygon2{V(1, 1)}), 0.0);
  EXPECT_EQ(Area(Polygon2{V(0, 0), V(2, 0)}), 0.0);
  EXPECT_TRUE(std::isnan(Area(Polygon2{V(0, 0), V(1, 0), V(kNaN, 1)})));
}

// --- flags from signed distances ---------------------------------------------------------------

TEST(FlagOutsideDistanceTest, IntervalsBeyondTheToleranceWithTheirWorstDistance) {
  // Positive inside. Samples 1-2 are outside by more than 0.4 (a run, worst 2), 3 is unknown and
  // ends it, 4 starts another (worst 3), 5 is outside by less than the tolerance, 7 is the last.
  const std::vector<double> distance = {1.0, -0.5, -2.0, kNaN, -3.0, -0.1, 0.2, -1.0};
  const std::vector<Flag> flags = FlagOutsideDistance("zmp_eq4", FlagCause::kOutsideSupport, distance, 0.4);
  ASSERT_EQ(flags.size(), 3u);
  const SampleInterval expected[] = {{1, 3}, {4, 5}, {7, 8}};
  const double worst[] = {2.0, 3.0, 1.0};
  for (std::size_t i = 0; i < flags.size(); ++i) {
    EXPECT_EQ(flags[i].series, "zmp_eq4");
    EXPECT_EQ(flags[i].cause, FlagCause::kOutsideSupport);
    EXPECT_EQ(flags[i].samples.begin, expected[i].begin) << i;
    EXPECT_EQ(flags[i].samples.end, expected[i].end) << i;
    EXPECT_EQ(flags[i].worst, worst[i]) << i;
  }
  // At tolerance 0 the boundary (distance 0) is not outside, but -0.1 is.
  const std::vector<Flag> strict =
      FlagOutsideDistance("cop", FlagCause::kOutsideSole, std::vector<double>{0.0, -0.1, 0.0, kNaN}, 0.0);
  ASSERT_EQ(strict.size(), 1u);
  EXPECT_EQ(strict[0].samples.begin, 1u);
  EXPECT_EQ(strict[0].samples.end, 2u);
  EXPECT_EQ(strict[0].cause, FlagCause::kOutsideSole);
  EXPECT_DOUBLE_EQ(strict[0].worst, 0.1);
  EXPECT_TRUE(FlagOutsideDistance("none", FlagCause::kOutsideSole, {}, 0.0).empty());
  EXPECT_TRUE(FlagOutsideDistance("none", FlagCause::kOutsideSole, std::vector<double>(5, kNaN), 0.0).empty());
}

TEST(FlagOutsideDistanceTest, SameFlagsAsFlagOutsideOnThePolygons) {
  // The oracle: FlagOutside measures the distances itself from per-sample polygons.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(-0.3, 1.3);
  const std::size_t n = 2000;
  SeriesRows p(2, static_cast<Eigen::Index>(n));
  std::vector<Polygon2> polygons(n);
  std::vector<double> distance(n, kNaN);
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    // Runs of points walking in and out of a square that shifts, an empty polygon now and then.
    p(0, K) = 0.5 + 0.8 * std::sin(0.01 * static_cast<double>(k)) + 0.01 * coordinate(rng);
    p(1, K) = k % 97 == 0 ? kNaN : coordinate(rng) * 0.1 + 0.5;
    if (k % 211 != 0) polygons[k] = Rectangle(0.001 * static_cast<double>(k % 50), 0.0, 1.0, 1.0);
    if (!polygons[k].empty() && std::isfinite(p(1, K))) distance[k] = SignedDistance(polygons[k], p.col(K));
  }
  const auto polygon_at = [&](std::size_t k) -> const Polygon2& { return polygons[k]; };
  for (const double tolerance : {0.0, 0.05}) {
    const std::vector<Flag> expected = FlagOutside("x", FlagCause::kOutsideSole, p, polygon_at, tolerance);
    const std::vector<Flag> actual = FlagOutsideDistance("x", FlagCause::kOutsideSole, distance, tolerance);
    ASSERT_FALSE(expected.empty());
    ASSERT_EQ(actual.size(), expected.size()) << tolerance;
    for (std::size_t i = 0; i < actual.size(); ++i) {
      EXPECT_EQ(actual[i].samples.begin, expected[i].samples.begin) << i;
      EXPECT_EQ(actual[i].samples.end, expected[i].samples.end) << i;
      EXPECT_EQ(actual[i].worst, expected[i].worst) << i;
    }
  }
}

}  // namespace
}  // namespace zmpkit
