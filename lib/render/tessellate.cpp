#include "render/tessellate.h"

#include "render/collada_mesh.h"
#include "render/stl_mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include <fmt/format.h>

namespace zmpkit::render {
namespace {

using Eigen::Vector3f;

bool Positive(double value) { return std::isfinite(value) && value > 0.0; }

std::uint32_t AddVertex(Mesh3D& mesh, const Vector3f& position, const Vector3f& normal) {
  mesh.positions.push_back(position);
  mesh.normals.push_back(normal);
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

void AddTriangle(Mesh3D& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// A quad a-b-c-d counter-clockwise seen from outside, as two triangles.
void AddQuad(Mesh3D& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  AddTriangle(mesh, a, b, c);
  AddTriangle(mesh, a, c, d);
}

// Rings of vertices around z (one per entry of `rings`: its z, its radius, and the normal's
// radial and z parts), joined ring to ring; each ring repeats its first vertex at its end, so a
// seam needs no special case.
struct Ring {
  float z, radius, normal_radial, normal_z;
};

void AddRevolved(Mesh3D& mesh, std::span<const Ring> rings, int slices) {
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  for (const Ring& ring : rings) {
    for (int i = 0; i <= slices; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / slices;
      const auto c = static_cast<float>(std::cos(angle)), s = static_cast<float>(std::sin(angle));
      AddVertex(mesh, {ring.radius * c, ring.radius * s, ring.z},
                Vector3f(ring.normal_radial * c, ring.normal_radial * s, ring.normal_z).normalized());
    }
  }
  const auto stride = static_cast<std::uint32_t>(slices + 1);
  for (std::uint32_t r = 0; r + 1 < rings.size(); ++r) {
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(slices); ++i) {
      const std::uint32_t lower = first + r * stride + i, upper = lower + stride;
      // Going round counter-clockwise (seen from +z) at the lower ring, then up: outward-facing.
      AddQuad(mesh, lower, lower + 1, upper + 1, upper);
    }
  }
}

// A flat disc at height z facing +z (up) or −z.
void AddCap(Mesh3D& mesh, double radius, double z, bool up, int slices) {
  const Vector3f normal(0.0f, 0.0f, up ? 1.0f : -1.0f);
  const std::uint32_t center = AddVertex(mesh, {0.0f, 0.0f, static_cast<float>(z)}, normal);
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  for (int i = 0; i < slices; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / slices;
    // Computed as AddRevolved computes its rings, so a cap's rim meets the side's to the last bit.
    const auto r = static_cast<float>(radius);
    AddVertex(mesh, {r * static_cast<float>(std::cos(angle)), r * static_cast<float>(std::sin(angle)), static_cast<float>(z)},
              normal);
  }
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(slices); ++i) {
    const std::uint32_t a = first + i, b = first + (i + 1) % static_cast<std::uint32_t>(slices);
    if (up) AddTriangle(mesh, center, a, b);
    else AddTriangle(mesh, center, b, a);
  }
}

}  // namespace

Mesh3D BoxMesh(const Eigen::Vector3d& size) {
  Mesh3D mesh;
  mesh.closed = true;
  const Vector3f h = (0.5 * size).cast<float>();
  // Each face: its normal axis n and two in-plane axes u, v with u × v = n.
  struct Face {
    int n, u, v;
    float sign;
  };
  constexpr Face kFaces[] = {{0, 1, 2, 1.0f}, {0, 2, 1, -1.0f}, {1, 2, 0, 1.0f},
                             {1, 0, 2, -1.0f}, {2, 0, 1, 1.0f}, {2, 1, 0, -1.0f}};
  for (const Face& face : kFaces) {
    Vector3f normal = Vector3f::Zero();
    normal[face.n] = face.sign;
    std::uint32_t corner[4];
    constexpr float kSigns[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) {
      Vector3f p = Vector3f::Zero();
      p[face.n] = face.sign * h[face.n];
      p[face.u] = kSigns[k][0] * h[face.u];
      p[face.v] = kSigns[k][1] * h[face.v];
      corner[k] = AddVertex(mesh, p, normal);
    }
    AddQuad(mesh, corner[0], corner[1], corner[2], corner[3]);
  }
  return mesh;
}

Mesh3D CylinderMesh(double radius, double length, int slices) {
  Mesh3D mesh;
  mesh.closed = true;
  const auto r = static_cast<float>(radius), h = static_cast<float>(0.5 * length);
  const Ring rings[] = {{-h, r, 1.0f, 0.0f}, {h, r, 1.0f, 0.0f}};
  AddRevolved(mesh, rings, slices);
  AddCap(mesh, radius, 0.5 * length, true, slices);
  AddCap(mesh, radius, -0.5 * length, false, slices);
  return mesh;
}

Mesh3D CapsuleMesh(double radius, double length, int slices, int stacks) {
  Mesh3D mesh;
  mesh.closed = true;
  const int half = std::max(stacks / 2, 1);
  std::vector<Ring> rings;
  // The lower cap from its pole up to the equator, then the upper cap from the equator to its
  // pole: the two equator rings, `length` apart, make the cylinder between the caps.
  for (const double side : {-1.0, 1.0}) {
    for (int j = 0; j <= half; ++j) {
      const double phi = 0.5 * std::numbers::pi * (side < 0 ? static_cast<double>(j) / half - 1.0
                                                             : static_cast<double>(j) / half);
      rings.push_back({static_cast<float>(side * 0.5 * length + radius * std::sin(phi)),
                       static_cast<float>(radius * std::cos(phi)), static_cast<float>(std::cos(phi)),
                       static_cast<float>(std::sin(phi))});
    }
  }
  AddRevolved(mesh, rings, slices);
  return mesh;
}

Mesh3D SphereMesh(double radius, int slices, int stacks) { return CapsuleMesh(radius, 0.0, slices, stacks); }

Mesh3D ConeMesh(double radius, double height, int slices) {
  Mesh3D mesh;
  mesh.closed = true;
  // The side's normal leans up by atan(radius / height); the apex ring has radius 0.
  const auto r = static_cast<float>(radius), h = static_cast<float>(height);
  const Ring rings[] = {{0.0f, r, h, r}, {h, 0.0f, h, r}};
  AddRevolved(mesh, rings, slices);
  AddCap(mesh, radius, 0.0, false, slices);
  return mesh;
}

std::optional<Mesh3D> TriangleMesh(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles,
                                   const Eigen::Vector3d& scale, std::string& why) {
  if (!vertices.allFinite()) {
    why = "a vertex is not finite";
    return std::nullopt;
  }
  Mesh3D mesh;
  const Eigen::Index n = vertices.cols();
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    Vector3f corner[3];
    for (int k = 0; k < 3; ++k) {
      const int index = triangles(k, t);
      if (index < 0 || index >= n) {
        why = fmt::format("triangle {} names vertex {} of {}", t, index, n);
        return std::nullopt;
      }
      corner[k] = vertices.col(index).cwiseProduct(scale).cast<float>();
    }
    const Vector3f normal = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
    if (!(normal.norm() > 0.0f)) continue;  // a degenerate triangle covers nothing
    const std::uint32_t a = AddVertex(mesh, corner[0], normal.normalized());
    AddVertex(mesh, corner[1], normal.normalized());
    AddVertex(mesh, corner[2], normal.normalized());
    AddTriangle(mesh, a, a + 1, a + 2);
  }
  if (mesh.indices.empty()) {
    why = "no triangle with an area";
    return std::nullopt;
  }
  return mesh;
}

std::optional<Mesh3D> CornerMesh(const std::vector<Eigen::Vector3d>& corners, const Eigen::Vector3d& scale,
                                 std::string& why) {
  const auto n = static_cast<Eigen::Index>(corners.size());
  Eigen::Matrix3Xd vertices(3, n);
  Eigen::Matrix3Xi triangles(3, n / 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    vertices.col(i) = corners[static_cast<std::size_t>(i)];
    triangles(i % 3, i / 3) = static_cast<int>(i);
  }
  return TriangleMesh(vertices, triangles, scale, why);
}

std::string LowerCaseExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::optional<Mesh3D> ShapeMesh(const VisualShape& shape, std::string& why) {
  const Eigen::Vector3d& s = shape.size;
  switch (shape.kind) {
    case VisualShape::Kind::kBox:
      if (Positive(s.x()) && Positive(s.y()) && Positive(s.z())) return BoxMesh(s);
      why = fmt::format("a box of sizes {} {} {} m", s.x(), s.y(), s.z());
      return std::nullopt;
    case VisualShape::Kind::kSphere:
      if (Positive(s.x())) return SphereMesh(s.x());
      why = fmt::format("a sphere of radius {} m", s.x());
      return std::nullopt;
    case VisualShape::Kind::kCylinder:
      if (Positive(s.x()) && Positive(s.y())) return CylinderMesh(s.x(), s.y());
      why = fmt::format("a cylinder of radius {} m and length {} m", s.x(), s.y());
      return std::nullopt;
    case VisualShape::Kind::kCapsule:
      if (Positive(s.x()) && std::isfinite(s.y()) && s.y() >= 0.0) return CapsuleMesh(s.x(), s.y());
      why = fmt::format("a capsule of radius {} m and length {} m", s.x(), s.y());
      return std::nullopt;
    case VisualShape::Kind::kMesh: {
      if (!(Positive(s.x()) && Positive(s.y()) && Positive(s.z()))) {
        why = fmt::format("a mesh scaled by {} {} {}", s.x(), s.y(), s.z());
        return std::nullopt;
      }
      if (shape.mesh_vertices.cols() > 0) return TriangleMesh(shape.mesh_vertices, shape.mesh_triangles, s, why);
      if (!shape.mesh_path.empty() && IsStlPath(shape.mesh_path)) return ReadStlMesh(shape.mesh_path, s, why);
      if (!shape.mesh_path.empty() && IsColladaPath(shape.mesh_path)) return ReadColladaMesh(shape.mesh_path, s, why);
      why = shape.mesh_path.empty() ? "a mesh without vertices" : "a mesh file not read (" + shape.mesh_path + ")";
      return std::nullopt;
    }
  }
  why = "an unknown shape kind";
  return std::nullopt;
}

}  // namespace zmpkit::render
