#include "model/mjcf/geometry.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

#include "zmpkit/core/frames.h"

namespace zmpkit::model_internal::mjcf {

std::optional<GeomType> ParseGeomType(std::string_view name) {
  if (name == "plane") return GeomType::kPlane;
  if (name == "hfield") return GeomType::kHfield;
  if (name == "sphere") return GeomType::kSphere;
  if (name == "capsule") return GeomType::kCapsule;
  if (name == "ellipsoid") return GeomType::kEllipsoid;
  if (name == "cylinder") return GeomType::kCylinder;
  if (name == "box") return GeomType::kBox;
  if (name == "mesh") return GeomType::kMesh;
  if (name == "sdf") return GeomType::kSdf;
  return std::nullopt;
}

Eigen::Matrix3d EulerToRotation(const Eigen::Vector3d& angles, std::string_view sequence) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    const char c = sequence[static_cast<std::size_t>(i)];
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    axis[(c == 'x' || c == 'X') ? 0 : (c == 'y' || c == 'Y') ? 1 : 2] = 1.0;
    const Eigen::Matrix3d step = AxisAngleToRotation(axis, angles[i]);
    const bool moving = c == 'x' || c == 'y' || c == 'z';
    R = moving ? Eigen::Matrix3d(R * step) : Eigen::Matrix3d(step * R);
  }
  return R;
}

Eigen::Matrix3d ZAxisToRotation(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d v = direction.normalized();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(v);
  const double s = axis.norm();
  if (s < 1e-10) {
    if (v.z() >= 0.0) return Eigen::Matrix3d::Identity();
    axis = Eigen::Vector3d::UnitX();
  } else {
    axis /= s;
  }
  return AxisAngleToRotation(axis, std::atan2(s, v.z()));
}

Eigen::Matrix3d XyAxesToRotation(const Eigen::Vector3d& x_in, const Eigen::Vector3d& y_in) {
  const Eigen::Vector3d x = x_in.normalized();
  const Eigen::Vector3d y = (y_in - x * x.dot(y_in)).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);
  return R;
}

std::optional<double> PrimitiveVolume(GeomType type, const Eigen::Vector3d& s) {
  constexpr double pi = std::numbers::pi;
  switch (type) {
    case GeomType::kSphere: return 4.0 / 3.0 * pi * s[0] * s[0] * s[0];
    case GeomType::kCapsule: return pi * s[0] * s[0] * (2.0 * s[1] + 4.0 / 3.0 * s[0]);
    case GeomType::kCylinder: return pi * s[0] * s[0] * 2.0 * s[1];
    case GeomType::kEllipsoid: return 4.0 / 3.0 * pi * s[0] * s[1] * s[2];
    case GeomType::kBox: return 8.0 * s[0] * s[1] * s[2];
    default: return std::nullopt;
  }
}

Eigen::Vector3d PrimitiveInertia(GeomType type, const Eigen::Vector3d& s, double m) {
  switch (type) {
    case GeomType::kSphere: return Eigen::Vector3d::Constant(0.4 * m * s[0] * s[0]);
    case GeomType::kCapsule: {
      // A cylinder of height h and two hemispheres (together a sphere) shifted along z.
      const double r = s[0];
      const double h = 2.0 * s[1];
      const double m_sphere = m * 4.0 * r / (4.0 * r + 3.0 * h);
      const double m_cylinder = m - m_sphere;
      const double across = m_cylinder * (3.0 * r * r + h * h) / 12.0 + 0.4 * m_sphere * r * r +
                            m_sphere * h * (3.0 * r + 2.0 * h) / 8.0;
      return {across, across, m_cylinder * r * r / 2.0 + 0.4 * m_sphere * r * r};
    }
    case GeomType::kCylinder: {
      const double across = m * (3.0 * s[0] * s[0] + 4.0 * s[1] * s[1]) / 12.0;
      return {across, across, m * s[0] * s[0] / 2.0};
    }
    case GeomType::kEllipsoid:
      return {m * (s[1] * s[1] + s[2] * s[2]) / 5.0, m * (s[0] * s[0] + s[2] * s[2]) / 5.0,
              m * (s[0] * s[0] + s[1] * s[1]) / 5.0};
    case GeomType::kBox:
      return {m * (s[1] * s[1] + s[2] * s[2]) / 3.0, m * (s[0] * s[0] + s[2] * s[2]) / 3.0,
              m * (s[0] * s[0] + s[1] * s[1]) / 3.0};
    default: return Eigen::Vector3d::Zero();
  }
}

Eigen::Matrix3Xi ConvexHullTriangles(const Eigen::Matrix3Xd& v) {
  const Eigen::Index n = v.cols();
  std::vector<Eigen::Vector3i> faces;
  const double scale = n > 0 ? (v.rowwise().maxCoeff() - v.rowwise().minCoeff()).norm() : 0.0;
  const double eps = 1e-9 * std::max(scale, 1e-300);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i + 1; j < n; ++j) {
      for (Eigen::Index k = j + 1; k < n; ++k) {
        const Eigen::Vector3d normal = (v.col(j) - v.col(i)).cross(v.col(k) - v.col(i));
        const double length = normal.norm();
        if (length <= eps * scale) continue;
        int above = 0;
        int below = 0;
        for (Eigen::Index l = 0; l < n && (above == 0 || below == 0); ++l) {
          const double d = normal.dot(v.col(l) - v.col(i)) / length;
          above += d > eps ? 1 : 0;
          below += d < -eps ? 1 : 0;
        }
        if (above > 0 && below > 0) continue;
        if (above == 0 && below == 0) continue;  // all coplanar
        const int a = static_cast<int>(i);
        faces.emplace_back(above == 0 ? Eigen::Vector3i(a, static_cast<int>(j), static_cast<int>(k))
                                      : Eigen::Vector3i(a, static_cast<int>(k), static_cast<int>(j)));
      }
    }
  }
  Eigen::Matrix3Xi triangles(3, static_cast<Eigen::Index>(faces.size()));
  for (std::size_t f = 0; f < faces.size(); ++f) triangles.col(static_cast<Eigen::Index>(f)) = faces[f];
  return triangles;
}

}  // namespace zmpkit::model_internal::mjcf
