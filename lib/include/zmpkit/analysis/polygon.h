#pragma once
/// @file
/// Support-polygon geometry in the ZMP plane (world x-y, metres): the convex hull of the contact
/// points, and the signed distance of a ZMP to it (the stability margin). SignedDistance and
/// Contains run once per sample for every series, so they allocate nothing.

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace zmpkit {

/// A convex polygon: vertices counter-clockwise seen from +z, no repeated closing vertex. Fewer
/// than 3 vertices is a degenerate polygon: empty, a point, or a segment.
using Polygon2 = std::vector<Eigen::Vector2d>;

/// A polygon's vertices as the functions below read them: a Polygon2, or one sample of a
/// PolygonSeries.
using PolygonView = std::span<const Eigen::Vector2d>;

/// A polygon per sample (a foot's sole, the support polygon), stored flat: every sample's vertices
/// in one block, in sample order, and where each sample's start. A trial of 60,000 samples holds
/// three of them: one block each instead of 60,000 small vectors to allocate, walk and free.
class PolygonSeries {
 public:
  /// Samples held.
  std::size_t size() const { return starts_.size() - 1; }
  bool empty() const { return size() == 0; }
  /// Vertices held, of every sample.
  std::size_t vertex_count() const { return vertices_.size(); }
  /// Sample k's polygon: valid until the series is next changed. @pre k < size()
  PolygonView operator[](std::size_t k) const {
    return {vertices_.data() + starts_[k], starts_[k + 1] - starts_[k]};
  }
  /// Room for `samples` more samples of `vertices` vertices in all.
  void Reserve(std::size_t samples, std::size_t vertices) {
    starts_.reserve(starts_.size() + samples);
    vertices_.reserve(vertices_.size() + vertices);
  }
  /// Adds the next sample's polygon (empty: none).
  void Append(PolygonView polygon) {
    vertices_.insert(vertices_.end(), polygon.begin(), polygon.end());
    starts_.push_back(vertices_.size());
  }
  /// `samples` more samples without a polygon.
  void AppendEmpty(std::size_t samples) { starts_.insert(starts_.end(), samples, vertices_.size()); }

 private:
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<std::size_t> starts_{0};  // sample k at [starts_[k], starts_[k + 1])
};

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
double SignedDistance(PolygonView polygon, const Eigen::Vector2d& p);

/// Whether `p` lies in the closed polygon (the boundary counts as inside); for a degenerate
/// polygon, whether `p` lies on the point or segment. False for an empty polygon and for
/// non-finite input.
bool Contains(PolygonView polygon, const Eigen::Vector2d& p);

/// The signed enclosed area [m²]: positive for the counter-clockwise order of a Polygon2,
/// negative for a clockwise one (a sole seen from below), 0 for a degenerate polygon (a foot
/// with no contact has no support area; a true zero, not an undefined value).
double Area(PolygonView polygon);

}  // namespace zmpkit
