#include "zmpkit/model/mesh_file.h"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>


// Binary and ASCII STL: the STL half of mesh_file.h.

namespace zmpkit {
namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kFacetBytes = 50;  // normal, three vertices (12 floats), a 16-bit attribute

// Little-endian IEEE floats, as STL stores them (and as x86 is).
float FloatAt(const char* bytes) {
  float value;
  std::memcpy(&value, bytes, sizeof value);
  return value;
}

}  // namespace

std::string LowerCaseExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

bool IsStlPath(const std::filesystem::path& path) { return LowerCaseExtension(path) == ".stl"; }
bool IsColladaPath(const std::filesystem::path& path) { return LowerCaseExtension(path) == ".dae"; }

std::optional<std::vector<Eigen::Vector3d>> ReadMeshFileCorners(const std::filesystem::path& path, std::string& why) {
  if (IsStlPath(path)) return ReadStlCorners(path, why);
  if (IsColladaPath(path)) return ReadColladaCorners(path, why);
  why = fmt::format("{} is neither STL (.stl) nor COLLADA (.dae)", path.string());
  return std::nullopt;
}

std::optional<std::vector<Eigen::Vector3d>> ReadStlCorners(const std::filesystem::path& path, std::string& why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = fmt::format("cannot read the mesh file {}", path.string());
    return std::nullopt;
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Eigen::Vector3d> corners;
  // Binary when the size is what its triangle count says (an ASCII file starts with "solid", but so
  // do some binary ones' headers).
  if (bytes.size() >= kHeaderBytes + 4) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + kHeaderBytes, sizeof count);
    if (bytes.size() == kHeaderBytes + 4 + kFacetBytes * static_cast<std::size_t>(count)) {
      corners.reserve(3 * static_cast<std::size_t>(count));
      for (std::size_t t = 0; t < count; ++t) {
        const char* facet = bytes.data() + kHeaderBytes + 4 + kFacetBytes * t;
        for (int k = 0; k < 3; ++k) {
          const char* v = facet + 12 * (k + 1);  // after the normal
          corners.emplace_back(FloatAt(v), FloatAt(v + 4), FloatAt(v + 8));
        }
      }
      return corners;
    }
  }
  if (bytes.compare(0, 5, "solid") != 0) {
    why = fmt::format("{} is neither binary STL ({} bytes) nor ASCII STL", path.string(), bytes.size());
    return std::nullopt;
  }
  std::istringstream text(bytes);
  std::string word;
  while (text >> word) {
    if (word != "vertex") continue;
    Eigen::Vector3d p;
    if (!(text >> p.x() >> p.y() >> p.z())) {
      why = fmt::format("{}: a vertex without three numbers", path.string());
      return std::nullopt;
    }
    corners.push_back(p);
  }
  if (corners.empty() || corners.size() % 3 != 0) {
    why = fmt::format("{}: {} vertices, not whole triangles", path.string(), corners.size());
    return std::nullopt;
  }
  return corners;
}

}  // namespace zmpkit
