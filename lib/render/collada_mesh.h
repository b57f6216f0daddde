#pragma once
// Triangle meshes from COLLADA (.dae) files (lib/render only): what many URDF packages, JVRC-1's among
// them, point their visuals and collisions at.
//
// What is read: every <mesh> of <library_geometries> that the visual scene instantiates (nodes with
// their <matrix>, <translate>, <rotate>, <scale> applied down the tree, <instance_node> followed), or
// every geometry once when the file has no visual scene; in each mesh the <triangles>, <polylist> and
// <polygons> primitives (polygons fanned into triangles) indexed into the POSITION source of its
// <vertices>; lengths scaled by the asset's <unit meter>. Materials, normals and texture coordinates
// are not read (faces are flat-shaded from their winding, as for STL).
//
// <up_axis> is not applied, as RViz, Gazebo and MoveIt do not apply it either: URDF meshes are made
// to be placed in their link frame as their coordinates stand, whatever axis the file calls up.

#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {

/// Whether `path` names a COLLADA file (extension .dae, in any case).
bool IsColladaPath(const std::filesystem::path& path);

/// The triangles of the COLLADA file at `path`, each vertex scaled by the file's unit and then by
/// `scale`, each face flat. nullopt with `why` (the file, the line where the file says where, what
/// was expected) when the file cannot be read, is not COLLADA XML, or names an index, a source or a
/// count that does not hold, or has no triangle with an area.
std::optional<Mesh3D> ReadColladaMesh(const std::filesystem::path& path, const Eigen::Vector3d& scale,
                                      std::string& why);

}  // namespace zmpkit::render
