#include "zmpkit/analysis/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Twice the signed area of the triangle o-a-b: positive when o→a→b turns left.
double Turn(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool LexicographicLess(const Eigen::Vector2d& l, const Eigen::Vector2d& r) {
  return l.x() < r.x() || (l.x() == r.x() && l.y() < r.y());
}

/// Which sides of the polygon's edges `p` lies on, and its squared distance to the boundary.
struct EdgeSurvey {
  bool any_left{false};
  bool any_right{false};
  bool finite{true};
  double distance_sq{std::numeric_limits<double>::infinity()};
};

EdgeSurvey SurveyEdges(PolygonView polygon, const Eigen::Vector2d& p) {
  EdgeSurvey survey;
  const Eigen::Vector2d* a = &polygon.back();
  for (const Eigen::Vector2d& b : polygon) {
    const double ex = b.x() - a->x();
    const double ey = b.y() - a->y();
    const double px = p.x() - a->x();
    const double py = p.y() - a->y();
    const double side = ex * py - ey * px;
    if (!std::isfinite(side)) {
      survey.finite = false;
      return survey;
    }
    survey.any_left |= side > 0;
    survey.any_right |= side < 0;
    // Closest point of the segment: the projection clamped to its ends, so the distance past a
    // corner is the distance to the corner. A repeated vertex (zero-length edge) is its point.
    // The division only where the clamp keeps its quotient (a projection onto the edge's
    // inside): dividing costs more than the rest of the edge together.
    const double length_sq = ex * ex + ey * ey;
    const double along = ex * px + ey * py;
    double s = 0.0;
    if (length_sq > 0 && along > 0) s = along >= length_sq ? 1.0 : along / length_sq;
    const double dx = px - s * ex;
    const double dy = py - s * ey;
    survey.distance_sq = std::min(survey.distance_sq, dx * dx + dy * dy);
    a = &b;
  }
  return survey;
}

}  // namespace

void ConvexHull(std::span<const Eigen::Vector2d> points, Polygon2& hull) {
  // Working space kept per thread between calls, so the hulls of a long trial allocate nothing
  // once it has grown, and `hull` only ever holds the result (a hull stored per sample carries
  // no spare capacity). The sorted points sit at [0, n), the chain after them: the chain never
  // holds more than 2m - 1 <= 2n - 1 points. `points` is copied out before `hull` is touched,
  // so the two may be the same vector.
  thread_local std::vector<Eigen::Vector2d> work;
  const std::size_t n = points.size();
  work.resize(3 * n);
  Eigen::Vector2d* const sorted = work.data();
  Eigen::Vector2d* const chain = work.data() + n;
  std::size_t m = 0;
  for (const Eigen::Vector2d& p : points) {
    if (p.allFinite()) sorted[m++] = p;
  }
  std::sort(sorted, sorted + m, LexicographicLess);
  m = static_cast<std::size_t>(
      std::unique(sorted, sorted + m, [](const Eigen::Vector2d& l, const Eigen::Vector2d& r) { return l == r; }) -
      sorted);
  if (m < 3) {
    hull.assign(sorted, sorted + m);
    return;
  }
  // Andrew's monotone chain: the lower hull left to right, then the upper hull right to left,
  // each dropping points that do not turn strictly left (so collinear points go).
  std::size_t k = 0;
  for (std::size_t i = 0; i < m; ++i) {
    while (k >= 2 && Turn(chain[k - 2], chain[k - 1], sorted[i]) <= 0) --k;
    chain[k++] = sorted[i];
  }
  const std::size_t upper_start = k + 1;
  for (std::size_t i = m - 1; i-- > 0;) {
    while (k >= upper_start && Turn(chain[k - 2], chain[k - 1], sorted[i]) <= 0) --k;
    chain[k++] = sorted[i];
  }
  hull.assign(chain, chain + (k - 1));  // the chain ends where it started
}

Polygon2 ConvexHull(std::span<const Eigen::Vector2d> points) {
  Polygon2 hull;
  ConvexHull(points, hull);
  return hull;
}

double SignedDistance(PolygonView polygon, const Eigen::Vector2d& p) {
  if (polygon.empty()) return kNaN;
  const EdgeSurvey survey = SurveyEdges(polygon, p);
  if (!survey.finite) return kNaN;
  const double distance = std::sqrt(survey.distance_sq);
  if (distance == 0) return 0.0;
  // Inside a convex polygon p is on the same side of every edge. A point, a segment or a
  // polygon with all vertices on one line never qualifies: p is either on both sides of its
  // edges or on their common line.
  const bool inside = survey.any_left != survey.any_right;
  return inside ? distance : -distance;
}

bool Contains(PolygonView polygon, const Eigen::Vector2d& p) {
  if (polygon.size() >= 3) {
    bool any_left = false;
    bool any_right = false;
    const Eigen::Vector2d* a = &polygon.back();
    for (const Eigen::Vector2d& b : polygon) {
      const double side = Turn(*a, b, p);
      if (!std::isfinite(side)) return false;
      any_left |= side > 0;
      any_right |= side < 0;
      if (any_left && any_right) return false;
      a = &b;
    }
    if (any_left || any_right) return true;
    // On the common line of a polygon whose vertices are all collinear: decided below.
  }
  return SignedDistance(polygon, p) == 0.0;  // false for NaN
}

double Area(PolygonView polygon) {
  if (polygon.size() < 3) return 0.0;
  double twice_area = 0.0;
  const Eigen::Vector2d* a = &polygon.back();
  for (const Eigen::Vector2d& b : polygon) {
    twice_area += a->x() * b.y() - b.x() * a->y();
    a = &b;
  }
  return 0.5 * twice_area;
}

}  // namespace zmpkit
