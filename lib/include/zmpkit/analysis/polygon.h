#pragma once
/// @file
/// Support-polygon geometry in the ZMP plane (world x-y, metres): the convex hull of the contact
/// points, and the signed distance of a ZMP to it (the stability margin). SignedDistance and
/// Contains run once per sample for every series, so they allocate nothing.

#include <span>
#include <vector>

#include <Eigen/Core>

namespace zmpkit {

/// A convex polygon: vertices counter-clockwise seen from +z, no repeated closing vertex. Fewer
/// than 3 vertices is a degenerate polygon: empty, a point, or a segment.
using Polygon2 = std::vector<Eigen::Vector2d>;

/// The convex hull of `points` (Andrew's monotone chain), counter-clockwise, starting at the
/// lowest-x (then lowest-y) point, with collinear and repeated points removed. Non-finite points
/// are ignored. Fewer than 3 distinct points, or all points on one line, give a degenerate hull
/// of 0, 1 or 2 points (for a line: its two end points).
Polygon2 ConvexHull(std::span<const Eigen::Vector2d> points);

/// As above, writing into `hull`, which keeps its capacity: refilling one Polygon2 sample after
/// sample allocates nothing once it is large enough (the sorting space is kept per thread).
/// `hull` is only ever given room for the result, so hulls stored per sample cost only their
/// vertices. `points` may be `hull` itself.
void ConvexHull(std::span<const Eigen::Vector2d> points, Polygon2& hull);

/// The signed Euclidean distance from `p` to the polygon's boundary: positive inside (the
/// stability margin), zero on the boundary, negative outside; outside past a corner it is minus
/// the distance to that corner. A degenerate polygon has no inside: for a point or a segment the
/// result is minus the distance to it (0 on it). Either orientation is accepted. NaN for an
/// empty polygon or when `p` or a vertex is not finite.
double SignedDistance(const Polygon2& polygon, const Eigen::Vector2d& p);

/// Whether `p` lies in the closed polygon (the boundary counts as inside); for a degenerate
/// polygon, whether `p` lies on the point or segment. False for an empty polygon and for
/// non-finite input.
bool Contains(const Polygon2& polygon, const Eigen::Vector2d& p);

/// The signed enclosed area [m²]: positive for the counter-clockwise order of a Polygon2,
/// negative for a clockwise one (a sole seen from below), 0 for a degenerate polygon (a foot
/// with no contact has no support area; a true zero, not an undefined value).
double Area(const Polygon2& polygon);

}  // namespace zmpkit
