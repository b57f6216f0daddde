#pragma once
// lib/analysis only: SignedDistance (zmpkit/analysis/polygon.h) of four points to one polygon at
// once, one point per vector lane. The margins of the ZMP series to the support polygon of a
// sample are several points against the same polygon: the polygon's edges are walked once for
// them all, and the lanes do the arithmetic side by side.

#include <cmath>
#include <cstddef>
#include <limits>

#include "analysis/vector_clones.h"
#include "zmpkit/analysis/polygon.h"

namespace zmpkit {

/// distance[l] = SignedDistance(polygon, (x[l], y[l])), to the bit: every lane makes the
/// operations SignedDistance makes on its point (a lane whose point is not finite ends NaN, as
/// SignedDistance does). Inlined into the vector-cloned loop that calls it.
ZMPKIT_LANES_INLINE void SignedDistanceLanes(PolygonView polygon, const Double4& x, const Double4& y,
                                             Double4& distance) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (polygon.empty()) {
    distance = Double4{kNaN, kNaN, kNaN, kNaN};
    return;
  }
  const Double4 zero = {0.0, 0.0, 0.0, 0.0}, one = {1.0, 1.0, 1.0, 1.0};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Double4 distance_sq = {kInf, kInf, kInf, kInf};
  Mask4 any_left = {0, 0, 0, 0}, any_right = {0, 0, 0, 0}, finite = {-1, -1, -1, -1};
  const Eigen::Vector2d* a = &polygon.back();
  for (const Eigen::Vector2d& b : polygon) {
    const double ex = b.x() - a->x(), ey = b.y() - a->y();
    const Double4 Ex = {ex, ex, ex, ex}, Ey = {ey, ey, ey, ey};
    const Double4 px = x - Double4{a->x(), a->x(), a->x(), a->x()};
    const Double4 py = y - Double4{a->y(), a->y(), a->y(), a->y()};
    const Double4 side = Ex * py - Ey * px;
    AndFinite(finite, side);
    any_left |= side > zero;
    any_right |= side < zero;
    // The closest point of the segment, as SurveyEdges finds it (polygon.cpp).
    const double length_sq = ex * ex + ey * ey;
    const Double4 L = {length_sq, length_sq, length_sq, length_sq};
    const Double4 along = Ex * px + Ey * py;
    const Mask4 inside_edge = along > zero;
    const Double4 s = length_sq > 0 ? (inside_edge ? (along >= L ? one : along / L) : zero) : zero;
    const Double4 dx = px - s * Ex;
    const Double4 dy = py - s * Ey;
    const Double4 d2 = dx * dx + dy * dy;
    distance_sq = d2 < distance_sq ? d2 : distance_sq;  // std::min(distance_sq, d2)
    a = &b;
  }
  for (std::size_t l = 0; l < 4; ++l) {
    const double d = std::sqrt(distance_sq[l]);
    if (!finite[l]) {
      distance[l] = kNaN;
    } else if (d == 0) {
      distance[l] = 0.0;
    } else {
      distance[l] = (any_left[l] != 0) != (any_right[l] != 0) ? d : -d;
    }
  }
}

}  // namespace zmpkit
