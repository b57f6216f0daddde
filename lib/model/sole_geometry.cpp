#include "zmpkit/model/sole_geometry.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace zmpkit {

namespace {
// The rotation's columns are the box axes in the link frame. A box qualifies when each of its
// axes lies along one of the link's axes (up to sign), so its bottom face is horizontal.
bool AxisAligned(const Eigen::Matrix3d& R, Eigen::Matrix3d& permutation_abs) {
  permutation_abs = R.cwiseAbs();
  for (int c = 0; c < 3; ++c) {
    int hits = 0;
    for (int r = 0; r < 3; ++r) {
      if (std::abs(permutation_abs(r, c) - 1.0) < 1e-9) ++hits;
      else if (permutation_abs(r, c) > 1e-9) return false;
    }
    if (hits != 1) return false;
  }
  return true;
}
}  // namespace

std::optional<Sole> SoleFromLowestBox(int link, std::span<const VisualShape> shapes,
                                      const std::string& sole_name) {
  std::optional<Sole> best;
  double best_bottom = 0.0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const VisualShape& shape = shapes[i];
    if (shape.kind != VisualShape::Kind::kBox) continue;
    Eigen::Matrix3d P;
    if (!AxisAligned(shape.X_LG.R, P)) continue;
    // Half-extents of the box along the link's axes.
    const Eigen::Vector3d half_L = P * (shape.size / 2.0);
    const Eigen::Vector3d& c = shape.X_LG.p;
    const double bottom = c.z() - half_L.z();
    if (best && bottom >= best_bottom) continue;
    Sole sole;
    sole.name = sole_name;
    sole.link = link;
    sole.X_LF = RigidTransform::FromTranslation({c.x(), c.y(), bottom});
    sole.polygon_F = {{-half_L.x(), -half_L.y()}, {half_L.x(), -half_L.y()},
                      {half_L.x(), half_L.y()}, {-half_L.x(), half_L.y()}};
    sole.origin = fmt::format("lowest box of link {} (shape {})", link, i);
    best = std::move(sole);
    best_bottom = bottom;
  }
  return best;
}

void SortCounterClockwise(std::vector<Eigen::Vector2d>& polygon) {
  if (polygon.empty()) return;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& v : polygon) centroid += v;
  centroid /= static_cast<double>(polygon.size());
  std::sort(polygon.begin(), polygon.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(a.y() - centroid.y(), a.x() - centroid.x()) <
           std::atan2(b.y() - centroid.y(), b.x() - centroid.x());
  });
}

}  // namespace zmpkit
