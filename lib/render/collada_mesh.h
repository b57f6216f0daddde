#pragma once
// Triangle meshes from COLLADA (.dae) files (lib/render only): what many URDF packages, JVRC-1's among
// them, point their visuals and collisions at.
//
// The file is read by zmpkit::core (zmpkit/model/mesh_file.h says what is read, and why <up_axis> is
// not applied).

#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "zmpkit/model/mesh_file.h"
#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {

/// The triangles of the COLLADA file at `path`, each vertex scaled by the file's unit and then by
/// `scale`, each face flat. nullopt with `why` (the file, the line where the file says where, what
/// was expected) when the file cannot be read, is not COLLADA XML, or names an index, a source or a
/// count that does not hold, or has no triangle with an area.
std::optional<Mesh3D> ReadColladaMesh(const std::filesystem::path& path, const Eigen::Vector3d& scale,
                                      std::string& why);

}  // namespace zmpkit::render
