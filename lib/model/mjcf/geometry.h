#pragma once
// Internal to the MJCF reader: MuJoCo's geometric conventions. Orientations (euler sequences,
// the z axis to a direction), the volume and inertia of primitive geoms (the compiler's
// `inertiafromgeom`), and a convex hull for meshes given as vertices only. Not installed.

#include <optional>
#include <string_view>

#include <Eigen/Core>

namespace zmpkit::model_internal::mjcf {

enum class GeomType { kPlane, kHfield, kSphere, kCapsule, kEllipsoid, kCylinder, kBox, kMesh, kSdf };

/// The type named in a `type` attribute; nullopt for an unknown name.
std::optional<GeomType> ParseGeomType(std::string_view name);

/// MJCF's `euler` (angles in rad) for a sequence of three of x y z X Y Z: a lower-case axis
/// rotates about the moving (rotated) axes, an upper-case one about the fixed axes.
Eigen::Matrix3d EulerToRotation(const Eigen::Vector3d& angles, std::string_view sequence);

/// The smallest rotation taking the z axis to `direction` (MuJoCo's `zaxis` and `fromto`);
/// a half turn about x for the -z direction.
Eigen::Matrix3d ZAxisToRotation(const Eigen::Vector3d& direction);

/// `xyaxes`: x normalized, y made orthogonal to it and normalized, z = x × y.
Eigen::Matrix3d XyAxesToRotation(const Eigen::Vector3d& x, const Eigen::Vector3d& y);

/// The volume of a solid primitive of MuJoCo's sizes (half sizes, radius and half length);
/// nullopt for planes, height fields, meshes and SDFs (no primitive volume).
std::optional<double> PrimitiveVolume(GeomType type, const Eigen::Vector3d& size);

/// The principal moments of inertia, in the geom frame, of a solid primitive of mass `mass`.
Eigen::Vector3d PrimitiveInertia(GeomType type, const Eigen::Vector3d& size, double mass);

/// The outward triangles of the convex hull of `vertices` (brute force: for a few dozen
/// vertices, as meshes written inline are). Empty for fewer than 4 non-coplanar points.
Eigen::Matrix3Xi ConvexHullTriangles(const Eigen::Matrix3Xd& vertices);

}  // namespace zmpkit::model_internal::mjcf
