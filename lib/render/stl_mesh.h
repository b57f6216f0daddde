#pragma once
// Triangle meshes from STL files (lib/render only), binary or ASCII: what URDF models most often
// point their mesh visuals at. The file is read by zmpkit::core (zmpkit/model/mesh_file.h); other
// mesh formats are not read (the scene counts them).

#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "zmpkit/model/mesh_file.h"
#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {

/// The triangles of the STL file at `path`, each vertex scaled by `scale`, each face flat (its normal
/// from its winding, as TriangleMesh makes them; the file's normals are not trusted). nullopt with
/// `why` when the file cannot be read, is neither binary STL (84 + 50 n bytes) nor ASCII STL, or holds
/// no triangle with an area or a vertex that is not finite.
std::optional<Mesh3D> ReadStlMesh(const std::filesystem::path& path, const Eigen::Vector3d& scale, std::string& why);

}  // namespace zmpkit::render
