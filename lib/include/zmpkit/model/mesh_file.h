#pragma once
/// @file
/// Reading the triangles of the mesh files models point their shapes at: STL (binary or ASCII) and
/// COLLADA (.dae). One implementation for the model loaders (a sole's footprint, sole_sources.h)
/// and the 3-D renderer (lib/render tessellates these corners).
///
/// COLLADA: every <mesh> of <library_geometries> that the visual scene instantiates (nodes with
/// their <matrix>, <translate>, <rotate>, <scale> applied down the tree, <instance_node>
/// followed), or every geometry once when the file has no visual scene; in each mesh the
/// <triangles>, <polylist> and <polygons> primitives (polygons fanned into triangles) indexed into
/// the POSITION source of its <vertices>; lengths scaled by the asset's <unit meter>. <up_axis> is
/// not applied, as RViz, Gazebo and MoveIt do not apply it either: URDF meshes are placed in their
/// link frame as their coordinates stand.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace zmpkit {

/// Whether `path` names an STL file (extension .stl, in any case).
bool IsStlPath(const std::filesystem::path& path);
/// Whether `path` names a COLLADA file (extension .dae, in any case).
bool IsColladaPath(const std::filesystem::path& path);

/// The triangles of an STL file as corners, three per triangle, in the file's coordinates (the
/// file's normals are not read). nullopt with `why` (naming the file) when it cannot be read, is
/// neither binary STL (84 + 50 n bytes) nor ASCII STL, or holds a partial triangle.
std::optional<std::vector<Eigen::Vector3d>> ReadStlCorners(const std::filesystem::path& path, std::string& why);

/// The triangles of a COLLADA file as corners, three per triangle, in metres (the file's unit
/// applied). nullopt with `why` (the file, the line, what was expected) when the file cannot be
/// read, is not COLLADA XML, or names an index, a source or a count that does not hold.
std::optional<std::vector<Eigen::Vector3d>> ReadColladaCorners(const std::filesystem::path& path, std::string& why);

/// ReadStlCorners or ReadColladaCorners by the extension; nullopt with `why` for other formats.
std::optional<std::vector<Eigen::Vector3d>> ReadMeshFileCorners(const std::filesystem::path& path, std::string& why);

}  // namespace zmpkit
