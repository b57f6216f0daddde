#include "model/choreonoid/elements.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "zmpkit/core/frames.h"

namespace zmpkit::choreonoid {

namespace {

// Nesting deeper than this is no robot; it also stops an alias that contains its own anchor.
constexpr int kMaxDepth = 64;
// Elements read per file: aliases can multiply a subtree exponentially ("billion laughs").
constexpr long kMaxVisits = 200000;

bool IsDevice(const std::string& type) {
  return type == "Camera" || type == "CameraDevice" || type == "RangeCamera" || type == "RangeSensor" ||
         type == "SpotLight" || type == "PointLight" || type == "IMU" || type == "Imu" ||
         type == "MarkerDevice" || type == "ConveyorDevice" || type == "HolderDevice" ||
         type == "AttachmentDevice" || type == "DigitalIoDevice";
}

bool IsSceneOnly(const std::string& type) {
  return type == "Node" || type == "DirectionalLight" || type == "PerspectiveCamera" ||
         type == "OrthographicCamera" || type == "Fog";
}

// Shape frame with z along a Choreonoid cylinder's or capsule's axis, its y: Rx(-90°).
RigidTransform AlongY(const RigidTransform& X_LS) {
  return X_LS * RigidTransform::FromRotation(AxisAngleToRotation(Eigen::Vector3d::UnitX(), -std::numbers::pi / 2));
}

}  // namespace

MassPart CombineMassParts(const std::vector<MassPart>& parts) {
  MassPart total;
  for (const MassPart& part : parts) {
    total.mass += part.mass;
    total.p_LC += part.mass * part.p_LC;
  }
  if (!(total.mass > 0.0)) return MassPart{};
  total.p_LC /= total.mass;
  for (const MassPart& part : parts) {
    const Eigen::Vector3d d = part.p_LC - total.p_LC;
    // Parallel axis: I_about_C = I_about_Ci + m (|d|² 1 - d dᵀ).
    total.I_C_L += part.I_C_L + part.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return total;
}

void ElementReader::Read(const YAML::Node& elements, LinkContents& out) {
  ReadElements(elements, RigidTransform::Identity(), Target::kBoth, 0, out);
}

void ElementReader::ReadElements(const YAML::Node& elements, const RigidTransform& X_LT, Target target, int depth,
                                 LinkContents& out) {
  if (depth > kMaxDepth) {
    reader_.Error(elements, fmt::format("'elements' nest deeper than {} levels (an alias inside its own anchor?)",
                                        kMaxDepth));
    return;
  }
  if (elements.IsSequence()) {
    for (const YAML::Node& element : elements) {
      if (!element.IsMap()) {
        reader_.Error(element, "an element must be a map with a 'type' (Transform, RigidBody, Shape, ...)");
        return;
      }
      const YAML::Node type = element["type"];
      if (!type) {
        reader_.Error(element, "element without 'type' (Transform, Group, RigidBody, Shape, ForceSensor, ...)");
        return;
      }
      const std::optional<std::string> name = reader_.String(type, "type");
      if (!name) return;
      ReadNode(element, *name, X_LT, target, depth, out);
      if (reader_.failed()) return;
    }
  } else if (elements.IsMap()) {
    // One node with its `type`, or a map from type to node (`elements: { Shape: {...} }`).
    if (const YAML::Node type = elements["type"]) {
      const std::optional<std::string> name = reader_.String(type, "type");
      if (name) ReadNode(elements, *name, X_LT, target, depth, out);
      return;
    }
    for (auto it = elements.begin(); it != elements.end(); ++it) {
      // Const copies: yaml-cpp's non-const operator[] on a missing key spoils the node for later reads.
      const YAML::Node key = it->first;
      const YAML::Node element = it->second;
      const std::optional<std::string> type = reader_.String(key, "element type");
      if (!type) return;
      if (!element.IsMap()) {
        reader_.Error(element, fmt::format("the {} element must be a map", *type));
        return;
      }
      if (const YAML::Node inner = element["type"]; inner && inner.IsScalar() && inner.Scalar() != *type) {
        reader_.Error(inner, fmt::format("the element's type \"{}\" differs from the key \"{}\" it is written under",
                                         inner.Scalar(), *type));
        return;
      }
      ReadNode(element, *type, X_LT, target, depth, out);
      if (reader_.failed()) return;
    }
  } else if (elements.IsDefined() && !elements.IsNull()) {
    reader_.Error(elements, "'elements' must be a list or a map of elements");
  }
}

bool ElementReader::Local(const YAML::Node& node, const RigidTransform& X_LT, RigidTransform& X_LN) {
  RigidTransform X_TN;
  if (const YAML::Node translation = node["translation"]) {
    const std::optional<Eigen::Vector3d> p = reader_.Translation(translation);
    if (!p) return false;
    X_TN.p = *p;
  }
  if (const YAML::Node rotation = node["rotation"]) {
    const std::optional<Eigen::Matrix3d> R = reader_.Rotation(rotation);
    if (!R) return false;
    X_TN.R = *R;
  }
  if (const YAML::Node scale = node["scale"]) {
    reader_.Warning(scale, "'scale' is not applied by zmpkit: the shapes, masses and sensors under it keep their "
                           "unscaled sizes and positions");
  }
  X_LN = X_LT * X_TN;
  return true;
}

void ElementReader::ReadNode(const YAML::Node& node, const std::string& type, const RigidTransform& X_LT,
                             Target target, int depth, LinkContents& out) {
  if (++visits_ > kMaxVisits) {
    if (!budget_reported_) {
      reader_.Error(node, fmt::format("more than {} elements (aliases repeating a subtree?); expected a robot",
                                      kMaxVisits));
      budget_reported_ = true;
    }
    return;
  }
  const YAML::Node children = node["elements"];
  if (type == "Group") {
    if (node["translation"] || node["rotation"]) {
      reader_.Warning(node, "a Group has no pose in Choreonoid: its translation/rotation are ignored (use a "
                            "Transform)");
    }
    if (children) ReadElements(children, X_LT, target, depth + 1, out);
    return;
  }
  if (type == "Skip") {
    reader_.Note(node, "Skip element: ignored with what it holds, as Choreonoid does");
    return;
  }
  if (type == "Shape") {
    ReadShape(node, X_LT, target, out);
    return;
  }
  if (IsSceneOnly(type)) {
    reader_.Note(node, fmt::format("{} element: a scene node with no mass or shape zmpkit uses; ignored", type));
    return;
  }
  RigidTransform X_LN;
  if (!Local(node, X_LT, X_LN)) return;
  if (type == "Transform") {
    if (children) ReadElements(children, X_LN, target, depth + 1, out);
  } else if (type == "RigidBody") {
    ReadRigidBody(node, X_LN, out);
    if (children) ReadElements(children, X_LN, target, depth + 1, out);
  } else if (type == "Visual" || type == "Collision") {
    const Target inner = type == "Visual" ? Target::kVisual : Target::kCollision;
    if ((inner == Target::kVisual && target == Target::kCollision) ||
        (inner == Target::kCollision && target == Target::kVisual)) {
      reader_.Error(node, fmt::format("a {} node inside a {} node; Choreonoid refuses this nesting", type,
                                      target == Target::kVisual ? "Visual" : "Collision"));
      return;
    }
    if (const YAML::Node shape = node["shape"]) ReadShape(shape, X_LN, inner, out);
    if (const YAML::Node resource = node["resource"]) ReadNode(resource, "Resource", X_LN, inner, depth + 1, out);
    if (children) ReadElements(children, X_LN, inner, depth + 1, out);
  } else if (type == "Resource") {
    const YAML::Node uri = node["uri"];
    if (!uri) {
      reader_.Error(node, "Resource without 'uri'");
      return;
    }
    const std::optional<std::string> text = reader_.String(uri, "uri");
    if (!text) return;
    const std::string lower = [&] {
      std::string s = *text;
      for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return s;
    }();
    if (lower.ends_with(".yaml") || lower.ends_with(".yml") || lower.ends_with(".body")) {
      reader_.Warning(uri, fmt::format("resource '{}' is a YAML scene, which zmpkit does not read: its shapes are not "
                                       "drawn (and any masses in it are not counted)",
                                       *text));
      return;
    }
    VisualShape shape;
    shape.kind = VisualShape::Kind::kMesh;
    shape.X_LG = X_LN;
    shape.size = Eigen::Vector3d::Ones();
    shape.mesh_path = ResolveUri(*text);
    AddShape(std::move(shape), LineOf(node), target, out);
  } else if (type == "ForceSensor" || type == "RateGyroSensor" || type == "AccelerationSensor") {
    Sensor sensor;
    sensor.type = type == "ForceSensor"      ? Sensor::Type::kForceTorque
                  : type == "RateGyroSensor" ? Sensor::Type::kGyro
                                             : Sensor::Type::kAccelerometer;
    if (const YAML::Node name = node["name"]) {
      const std::optional<std::string> text = reader_.String(name, "name");
      if (!text) return;
      sensor.name = *text;
    } else {
      reader_.Warning(node, fmt::format("{} without 'name': zmpkit cannot match it to a log's channels", type));
    }
    if (const YAML::Node id = node["id"]) {
      const std::optional<int> value = reader_.Integer(id, "id");
      if (!value) return;
      sensor.id = *value;
    }
    sensor.X_LS = X_LN;
    out.sensors.push_back(std::move(sensor));
    out.sensor_lines.push_back(LineOf(node));
    if (children) ReadElements(children, X_LN, target, depth + 1, out);
  } else {
    if (IsDevice(type)) {
      reader_.Note(node, fmt::format("{} device: not used by zmpkit; ignored (its shapes are read)", type));
    } else {
      reader_.Warning(node, fmt::format("unknown element type \"{}\" (a plugin's node?): read as a Transform; any "
                                        "mass or sensor of its own is not counted",
                                        type));
    }
    if (children) ReadElements(children, X_LN, target, depth + 1, out);
  }
}

void ElementReader::ReadRigidBody(const YAML::Node& node, const RigidTransform& X_LB, LinkContents& out) {
  MassPart part;
  Eigen::Vector3d p_BC = Eigen::Vector3d::Zero();
  if (const YAML::Node com = ValueReader::Find(node, {"center_of_mass", "centerOfMass"})) {
    const std::optional<Eigen::Vector3d> v = reader_.Vector3(com, "centerOfMass");
    if (!v) return;
    p_BC = *v;
  }
  if (const YAML::Node mass = node["mass"]) {
    const std::optional<double> m = reader_.Number(mass, "mass");
    if (!m) return;
    if (*m < 0) {
      reader_.Error(mass, fmt::format("mass {} kg is negative; expected a mass >= 0", *m));
      return;
    }
    part.mass = *m;
  }
  if (const YAML::Node inertia = node["inertia"]) {
    const std::optional<Eigen::Matrix3d> I = reader_.Inertia(inertia);
    if (!I) return;
    part.I_C_L = X_LB.R * *I * X_LB.R.transpose();
  }
  part.p_LC = X_LB * p_BC;
  out.parts.push_back(part);
}

void ElementReader::ReadShape(const YAML::Node& node, const RigidTransform& X_LT, Target target, LinkContents& out) {
  if (!node.IsMap()) {
    reader_.Error(node, "a Shape must be a map with 'geometry' (and 'appearance')");
    return;
  }
  RigidTransform X_LS;
  if (!Local(node, X_LT, X_LS)) return;
  Eigen::Vector4d rgba(0.7, 0.7, 0.7, 1.0);
  // A missing key is a "zombie" node in yaml-cpp 0.7: only its bool may be asked, IsMap() throws.
  const YAML::Node appearance = node["appearance"];
  const YAML::Node material = appearance && appearance.IsMap() ? appearance["material"] : YAML::Node();
  if (material && material.IsMap()) {
    if (const YAML::Node diffuse = ValueReader::Find(material, {"diffuse", "diffuseColor"})) {
      const std::optional<Eigen::Vector3d> rgb = reader_.Vector3(diffuse, "diffuse");
      if (!rgb) return;
      rgba.head<3>() = *rgb;
    }
    if (const YAML::Node transparency = material["transparency"]) {
      const std::optional<double> t = reader_.Number(transparency, "transparency");
      if (!t) return;
      rgba[3] = std::clamp(1.0 - *t, 0.0, 1.0);
    }
  }
  const YAML::Node geometry = node["geometry"];
  if (!geometry) {
    reader_.Note(node, "Shape without 'geometry' draws nothing; skipped");
    return;
  }
  ReadGeometry(geometry, X_LS, rgba, LineOf(node), target, out);
}

void ElementReader::ReadGeometry(const YAML::Node& geometry, const RigidTransform& X_LS, const Eigen::Vector4d& rgba,
                                 int line, Target target, LinkContents& out) {
  const YAML::Node type_node = geometry["type"];
  if (!type_node) {
    reader_.Warning(geometry, "geometry without 'type' (Box, Sphere, Cylinder, ...); the shape is skipped");
    return;
  }
  const std::optional<std::string> type = reader_.String(type_node, "geometry type");
  if (!type) return;
  VisualShape shape;
  shape.X_LG = X_LS;
  shape.rgba = rgba;
  auto positive = [&](const char* key, double& value) {
    const YAML::Node node = geometry[key];
    if (!node) {
      reader_.Warning(geometry, fmt::format("{} without '{}'; the shape is skipped", *type, key));
      return false;
    }
    const std::optional<double> v = reader_.Number(node, key);
    if (!v) return false;
    if (!(*v > 0)) {
      reader_.Warning(node, fmt::format("{} '{}' is {}, expected > 0; the shape is skipped", *type, key, *v));
      return false;
    }
    value = *v;
    return true;
  };
  if (*type == "Box") {
    const YAML::Node size = geometry["size"];
    if (!size) {
      reader_.Warning(geometry, "Box without 'size'; the shape is skipped");
      return;
    }
    const std::optional<Eigen::Vector3d> s = reader_.Vector3(size, "size");
    if (!s) return;
    if (!(s->minCoeff() > 0)) {
      reader_.Warning(size, "Box 'size' must be three positive lengths; the shape is skipped");
      return;
    }
    shape.kind = VisualShape::Kind::kBox;
    shape.size = *s;
  } else if (*type == "Sphere") {
    double radius = 0;
    if (!positive("radius", radius)) return;
    shape.kind = VisualShape::Kind::kSphere;
    shape.size = {radius, 0, 0};
  } else if (*type == "Cylinder" || *type == "Capsule") {
    double radius = 0, height = 0;
    if (!positive("radius", radius) || !positive("height", height)) return;
    shape.kind = *type == "Cylinder" ? VisualShape::Kind::kCylinder : VisualShape::Kind::kCapsule;
    shape.size = {radius, height, 0};
    shape.X_LG = AlongY(X_LS);  // Choreonoid's cylinders and capsules are along y, ours along z
  } else if (*type == "IndexedFaceSet" || *type == "TriangleMesh") {
    shape.kind = VisualShape::Kind::kMesh;
    shape.size = Eigen::Vector3d::Ones();
    if (!ReadMesh(geometry, *type == "TriangleMesh", shape)) return;
  } else if (*type == "Resource") {
    const YAML::Node uri = geometry["uri"];
    if (!uri) {
      reader_.Warning(geometry, "Resource geometry without 'uri'; the shape is skipped");
      return;
    }
    const std::optional<std::string> text = reader_.String(uri, "uri");
    if (!text) return;
    shape.kind = VisualShape::Kind::kMesh;
    shape.size = Eigen::Vector3d::Ones();
    shape.mesh_path = ResolveUri(*text);
  } else if (*type == "Cone" || *type == "Extrusion" || *type == "ElevationGrid") {
    reader_.Note(geometry, fmt::format("{} geometry is not drawn by zmpkit (Box, Sphere, Cylinder, Capsule, "
                                       "IndexedFaceSet, TriangleMesh and mesh resources are); skipped",
                                       *type));
    return;
  } else {
    reader_.Warning(type_node, fmt::format("unknown geometry \"{}\"; the shape is skipped", *type));
    return;
  }
  AddShape(std::move(shape), line, target, out);
}

bool ElementReader::ReadMesh(const YAML::Node& geometry, bool triangles_only, VisualShape& shape) {
  const YAML::Node vertices = ValueReader::Find(geometry, {"vertices", "coordinate"});
  const YAML::Node faces = ValueReader::Find(geometry, {"faces", "coordIndex"});
  if (!vertices.IsSequence() || !faces.IsSequence()) {
    reader_.Note(geometry, "mesh without a 'vertices' and a 'faces' list draws nothing; skipped");
    return false;
  }
  if (vertices.size() % 3 != 0 || vertices.size() > 3000000 || faces.size() > 3000000) {
    reader_.Warning(vertices, "mesh 'vertices' must be x y z triples (at most a million); skipped");
    return false;
  }
  const long count = static_cast<long>(vertices.size() / 3);
  shape.mesh_vertices.resize(3, count);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::optional<double> v = reader_.Number(vertices[i], "vertices");
    if (!v) return false;
    shape.mesh_vertices(static_cast<long>(i % 3), static_cast<long>(i / 3)) = *v;
  }
  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> polygon;
  auto close = [&] {
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) triangles.emplace_back(polygon[0], polygon[k], polygon[k + 1]);
    polygon.clear();
  };
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const std::optional<int> index = reader_.Integer(faces[i], "faces");
    if (!index) return false;
    if (*index == -1 && !triangles_only) {
      close();
      continue;
    }
    if (*index < 0 || *index >= count) {
      reader_.Warning(faces[i], fmt::format("face index {} is outside the mesh's {} vertices; the mesh is skipped",
                                            *index, count));
      return false;
    }
    polygon.push_back(*index);
    if (triangles_only && polygon.size() == 3) close();
  }
  close();
  shape.mesh_triangles.resize(3, static_cast<long>(triangles.size()));
  for (std::size_t t = 0; t < triangles.size(); ++t) shape.mesh_triangles.col(static_cast<long>(t)) = triangles[t];
  return true;
}

void ElementReader::AddShape(VisualShape shape, int line, Target target, LinkContents& out) {
  if (target == Target::kCollision) {
    out.collisions.push_back(std::move(shape));
    out.collision_lines.push_back(line);
  } else {
    out.visuals.push_back(std::move(shape));
    out.visual_lines.push_back(line);
  }
}

std::string ElementReader::ResolveUri(const std::string& uri) const {
  std::string path = uri;
  if (path.starts_with("file://")) path = path.substr(7);
  if (path.find("://") != std::string::npos) return path;  // package:// and the like: the renderer decides
  const std::filesystem::path file(path);
  return (file.is_absolute() ? file : directory_ / file).lexically_normal().string();
}

}  // namespace zmpkit::choreonoid
