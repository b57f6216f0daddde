#include "model/vrml/shapes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace zmpkit::vrml {

namespace {

// Triangles around a cone's side and base; enough for a picture, not a collision model.
constexpr int kConeSegments = 16;

void ReadMaterial(const Document& doc, const Node& shape, FieldReader& reader, VisualShape& visual) {
  const std::vector<NodePtr>& appearance = reader.Nodes(shape, "appearance");
  if (appearance.empty()) return;
  const std::vector<NodePtr>& material = reader.Nodes(*appearance[0], "material");
  if (material.empty()) return;
  // VRML97 6.27 defaults: diffuseColor 0.8 0.8 0.8, transparency 0.
  const Eigen::Vector3d rgb = reader.Vec3(doc, *material[0], "diffuseColor", {0.8, 0.8, 0.8});
  const double transparency = reader.Float(doc, *material[0], "transparency", 0.0);
  visual.rgba = {std::clamp(rgb.x(), 0.0, 1.0), std::clamp(rgb.y(), 0.0, 1.0),
                 std::clamp(rgb.z(), 0.0, 1.0), std::clamp(1.0 - transparency, 0.0, 1.0)};
}

bool Positive(const Document& doc, const Node& node, std::string_view name, double value,
              FieldReader& reader) {
  if (value > 0.0 && std::isfinite(value)) return true;
  reader.Error(doc, FieldReader::LocationOf(node, name),
               fmt::format("field '{}' of {} is {}; expected a size > 0", name, NodeLabel(node), value));
  return false;
}

std::optional<VisualShape> Cone(const Document& doc, const Node& cone, FieldReader& reader,
                                VisualShape visual) {
  const double radius = reader.Float(doc, cone, "bottomRadius", 1.0);
  const double height = reader.Float(doc, cone, "height", 2.0);
  if (!Positive(doc, cone, "bottomRadius", radius, reader) ||
      !Positive(doc, cone, "height", height, reader)) {
    return std::nullopt;
  }
  // In the VRML frame: apex at +height/2 on y, base circle at -height/2.
  visual.kind = VisualShape::Kind::kMesh;
  visual.size = Eigen::Vector3d::Ones();
  visual.mesh_vertices.resize(3, kConeSegments + 2);
  for (int i = 0; i < kConeSegments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kConeSegments;
    visual.mesh_vertices.col(i) << radius * std::sin(a), -height / 2, radius * std::cos(a);
  }
  visual.mesh_vertices.col(kConeSegments) << 0, height / 2, 0;
  visual.mesh_vertices.col(kConeSegments + 1) << 0, -height / 2, 0;
  visual.mesh_triangles.resize(3, 2 * kConeSegments);
  for (int i = 0; i < kConeSegments; ++i) {
    const int j = (i + 1) % kConeSegments;
    visual.mesh_triangles.col(2 * i) << i, j, kConeSegments;          // side, outward
    visual.mesh_triangles.col(2 * i + 1) << j, i, kConeSegments + 1;  // base, facing -y
  }
  return visual;
}

std::optional<VisualShape> FaceSet(const Document& doc, const Node& faces, FieldReader& reader,
                                   VisualShape visual) {
  const std::vector<NodePtr>& coord = reader.Nodes(faces, "coord");
  if (coord.empty()) {
    reader.Note(doc, faces.location, "IndexedFaceSet without coord draws nothing; skipped");
    return std::nullopt;
  }
  const std::vector<double> points = reader.Numbers(doc, *coord[0], "point");
  const std::vector<double> indices = reader.Numbers(doc, faces, "coordIndex");
  const bool ccw = reader.Bool(doc, faces, "ccw", true);
  if (reader.failed()) return std::nullopt;
  const auto vertex_count = static_cast<long>(points.size() / 3);

  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> polygon;
  int skipped = 0;
  const SourceLocation at = FieldReader::LocationOf(faces, "coordIndex");
  // Each polygon ends at -1 (or at the end of the list); fan-triangulate from its first vertex.
  for (std::size_t i = 0; i <= indices.size(); ++i) {
    const bool end = i == indices.size() || indices[i] == -1.0;
    if (!end) {
      const double index = indices[i];
      if (index < 0 || index >= static_cast<double>(vertex_count)) {
        reader.Error(doc, at,
                     fmt::format("coordIndex {} (entry {}) of IndexedFaceSet is outside the {} "
                                 "points of its Coordinate; expected 0..{} or -1",
                                 index, i, vertex_count, vertex_count - 1));
        return std::nullopt;
      }
      polygon.push_back(static_cast<int>(index));
      continue;
    }
    if (polygon.size() >= 3) {
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
        triangles.push_back(ccw ? Eigen::Vector3i(polygon[0], polygon[k], polygon[k + 1])
                                : Eigen::Vector3i(polygon[0], polygon[k + 1], polygon[k]));
      }
    } else if (!polygon.empty()) {
      ++skipped;
    }
    polygon.clear();
  }
  if (skipped > 0) {
    reader.Warning(doc, at, fmt::format("{} face(s) of IndexedFaceSet have fewer than 3 vertices; "
                                        "skipped",
                                        skipped));
  }
  if (triangles.empty()) {
    reader.Note(doc, faces.location, "IndexedFaceSet has no faces; skipped");
    return std::nullopt;
  }
  visual.kind = VisualShape::Kind::kMesh;
  visual.size = Eigen::Vector3d::Ones();
  visual.mesh_vertices =
      Eigen::Map<const Eigen::Matrix3Xd>(points.data(), 3, vertex_count);
  visual.mesh_triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    visual.mesh_triangles.col(static_cast<Eigen::Index>(t)) = triangles[t];
  }
  return visual;
}

}  // namespace

std::optional<VisualShape> ShapeFromNode(const Document& doc, const Node& shape,
                                         const RigidTransform& X_LT, FieldReader& reader) {
  const std::vector<NodePtr>& geometry_nodes = reader.Nodes(shape, "geometry");
  if (geometry_nodes.empty()) return std::nullopt;  // VRML: a Shape without geometry draws nothing
  const Node& geometry = *geometry_nodes[0];

  VisualShape visual;
  visual.X_LG = X_LT;
  ReadMaterial(doc, shape, reader, visual);

  if (geometry.type == "Box") {
    const Eigen::Vector3d size = reader.Vec3(doc, geometry, "size", {2, 2, 2});
    for (int i = 0; i < 3; ++i) {
      if (!Positive(doc, geometry, "size", size[i], reader)) return std::nullopt;
    }
    visual.kind = VisualShape::Kind::kBox;
    visual.size = size;
    return visual;
  }
  if (geometry.type == "Sphere") {
    const double radius = reader.Float(doc, geometry, "radius", 1.0);
    if (!Positive(doc, geometry, "radius", radius, reader)) return std::nullopt;
    visual.kind = VisualShape::Kind::kSphere;
    visual.size = {radius, 0, 0};
    return visual;
  }
  if (geometry.type == "Cylinder") {
    const double radius = reader.Float(doc, geometry, "radius", 1.0);
    const double height = reader.Float(doc, geometry, "height", 2.0);
    if (!Positive(doc, geometry, "radius", radius, reader) ||
        !Positive(doc, geometry, "height", height, reader)) {
      return std::nullopt;
    }
    visual.kind = VisualShape::Kind::kCylinder;
    visual.size = {radius, height, 0};
    // Rx(-90°) takes the shape frame's z onto the VRML cylinder's y axis.
    visual.X_LG = X_LT * RigidTransform::FromRotation(
                             AxisAngleToRotation(Eigen::Vector3d::UnitX(), -std::numbers::pi / 2));
    return visual;
  }
  if (geometry.type == "Cone") return Cone(doc, geometry, reader, std::move(visual));
  if (geometry.type == "IndexedFaceSet") return FaceSet(doc, geometry, reader, std::move(visual));
  reader.Note(doc, geometry.location,
              fmt::format("{} geometry is not drawn by zmpkit (Box, Sphere, Cylinder, Cone and "
                          "IndexedFaceSet are); skipped",
                          geometry.type));
  return std::nullopt;
}

}  // namespace zmpkit::vrml
