// STL meshes for the renderer: the corners from zmpkit::core's reader (mesh_file.h), made into a
// flat-shaded Mesh3D.
#include "render/stl_mesh.h"

#include <fmt/format.h>

#include "render/tessellate.h"

namespace zmpkit::render {

std::optional<Mesh3D> ReadStlMesh(const std::filesystem::path& path, const Eigen::Vector3d& scale, std::string& why) {
  const std::optional<std::vector<Eigen::Vector3d>> corners = ReadStlCorners(path, why);
  if (!corners) return std::nullopt;
  std::optional<Mesh3D> mesh = CornerMesh(*corners, scale, why);
  if (!mesh) why = fmt::format("{}: {}", path.string(), why);
  return mesh;
}

}  // namespace zmpkit::render
