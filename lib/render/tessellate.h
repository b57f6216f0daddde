#pragma once
// Triangle meshes of the model's shape primitives (lib/render only), tessellated once per trial.
// Every mesh is in its shape frame, centred as the model defines the shape (boxes, spheres,
// cylinders and capsules about the origin, cylinders and capsules along z), wound counter-
// clockwise seen from outside, with outward normals.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zmpkit/model/robot_model.h"
#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {

/// Segments around a round shape: enough that a cylinder's outline reads as round at 720p.
inline constexpr int kRoundSlices = 32;
/// Rings from pole to pole of a sphere or a capsule's two caps.
inline constexpr int kRoundStacks = 16;

/// A box of full sizes `size` (x, y, z) about the origin: 24 vertices (4 per face), 12 triangles.
Mesh3D BoxMesh(const Eigen::Vector3d& size);
/// A cylinder of `radius` and `length` along z about the origin, with flat caps.
Mesh3D CylinderMesh(double radius, double length, int slices = kRoundSlices);
/// A capsule: a cylinder of `length` along z with hemispheres of `radius` on its ends (length 0:
/// a sphere).
Mesh3D CapsuleMesh(double radius, double length, int slices = kRoundSlices, int stacks = kRoundStacks);
Mesh3D SphereMesh(double radius, int slices = kRoundSlices, int stacks = kRoundStacks);
/// A cone with its base of `radius` on z = 0 and its apex at z = `height`.
Mesh3D ConeMesh(double radius, double height, int slices = kRoundSlices);
/// Inline triangles (VisualShape::mesh_vertices, mesh_triangles) scaled by `scale`, each face flat
/// (its normal from its winding, so the lighting and the face always agree). nullopt with `why`
/// when an index is out of range or a vertex is not finite.
std::optional<Mesh3D> TriangleMesh(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles,
                                   const Eigen::Vector3d& scale, std::string& why);

/// Triangles given as consecutive corner triples (a mesh file's faces), scaled by `scale`, each face
/// flat as TriangleMesh makes them.
std::optional<Mesh3D> CornerMesh(const std::vector<Eigen::Vector3d>& corners, const Eigen::Vector3d& scale,
                                 std::string& why);

/// A file's extension in lower case (".stl", ".dae"), for telling mesh formats apart.
std::string LowerCaseExtension(const std::filesystem::path& path);

/// The mesh of one model shape; nullopt with `why` for a size that is not positive and finite, a
/// bad inline mesh, a mesh file that cannot be read, or one that is neither STL (stl_mesh.h) nor
/// COLLADA (collada_mesh.h).
std::optional<Mesh3D> ShapeMesh(const VisualShape& shape, std::string& why);

}  // namespace zmpkit::render
