#include "model/vrml/builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "model/vrml/feet.h"
#include "model/vrml/fields.h"
#include "model/vrml/shapes.h"
#include "model/vrml/text.h"

namespace zmpkit::vrml {

namespace {

// Deeper than any robot; bounds the recursion over Inline chains, which the parser's own
// nesting limit does not see.
constexpr int kMaxVisitDepth = 1024;

// A Segment's mass properties, moved into its link's frame.
struct MassPart {
  double mass{0.0};
  Eigen::Vector3d p_LScom{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d I_Scom_L{Eigen::Matrix3d::Zero()};
};

// What the builder remembers about each link beside the Link itself.
struct LinkRecord {
  const Document* doc{nullptr};
  const Node* joint{nullptr};
  int joint_id{-1};
  std::vector<MassPart> parts;
  std::vector<ShapeSource> shape_sources;
};

// The rigid part of a Transform: T * C * R * C^-1 (VRML97 6.52). Scale is not rigid.
RigidTransform Rigid(const Eigen::Vector3d& translation, const Eigen::Matrix3d& R,
                     const Eigen::Vector3d& center) {
  return {R, translation + center - R * center};
}

bool IsSensorType(std::string_view type) {
  return type == "ForceSensor" || type == "Gyro" || type == "AccelerationSensor";
}

bool IsGroupingType(std::string_view type) {
  return type == "Group" || type == "Anchor" || type == "Billboard" || type == "Collision";
}

class Builder {
 public:
  Builder(DocumentLoader& loader, const ModelLoadOptions& options, DiagnosticSink& sink)
      : loader_(loader), options_(options), reader_(sink) {}

  std::optional<RobotModel> Build(const Document& doc) {
    root_doc_ = &doc;
    model_.source_path = doc.path;
    const Node* humanoid = FindHumanoid(doc.roots, 0);
    if (humanoid) {
      model_.name = !humanoid->def_name.empty()
                        ? humanoid->def_name
                        : reader_.String(doc, *humanoid, "name", "");
      WarnIfMoved(doc, *humanoid);
      VisitAll(doc, reader_.Nodes(*humanoid, "humanoidBody"), -1, RigidTransform::Identity(), 0);
    } else {
      // Not every OpenHRP model is a Humanoid (arms such as PA10 are a bare Joint tree).
      VisitAll(doc, doc.roots, -1, RigidTransform::Identity(), 0);
    }
    if (model_.name.empty()) model_.name = std::filesystem::path(doc.path).stem().string();
    if (reader_.failed()) return std::nullopt;
    if (model_.links.empty()) {
      reader_.Error(doc, humanoid ? humanoid->location : SourceLocation{},
                    humanoid ? "the Humanoid's humanoidBody holds no Joint; expected the root Joint "
                               "of the robot there"
                             : "no Humanoid node and no Joint found; expected an OpenHRP robot "
                               "model (a Humanoid whose humanoidBody holds the root Joint)");
      return std::nullopt;
    }
    CombineMasses();
    AssignCoordinates();
    if (reader_.failed()) return std::nullopt;
    std::vector<std::vector<ShapeSource>> sources;
    for (const LinkRecord& record : records_) sources.push_back(record.shape_sources);
    if (!DeriveSoles(model_, sources, options_, reader_.sink())) return std::nullopt;
    return std::move(model_);
  }

 private:
  const Node* FindHumanoid(const std::vector<NodePtr>& nodes, int depth) {
    if (depth > 16) return nullptr;
    for (const NodePtr& node : nodes) {
      if (node->type == "Humanoid") return node.get();
    }
    for (const NodePtr& node : nodes) {
      if (node->type == "Transform" || IsGroupingType(node->type)) {
        if (const Node* found = FindHumanoid(reader_.Nodes(*node, "children"), depth + 1)) return found;
      }
    }
    return nullptr;
  }

  void WarnIfMoved(const Document& doc, const Node& humanoid) {
    const Eigen::Vector3d t = reader_.Vec3(doc, humanoid, "translation", Eigen::Vector3d::Zero());
    const Eigen::Matrix3d R = reader_.Rotation(doc, humanoid, "rotation");
    if (!t.isZero() || !R.isIdentity(1e-12)) {
      reader_.Warning(doc, humanoid.location,
                      "the Humanoid's translation/rotation are ignored: as in OpenHRP, the body "
                      "is placed by its root Joint");
    }
  }

  void NoteOnce(const Document& doc, SourceLocation at, const std::string& key, std::string message) {
    if (noted_.insert(key).second) reader_.Note(doc, at, std::move(message));
  }

  // Checks once per PROTO that it declares the fields OpenHRP's ModelNodeSet requires.
  void CheckProto(const Document& doc, const Node& node, std::initializer_list<std::string_view> required) {
    if (!node.proto || !checked_protos_.insert(node.proto.get()).second) return;
    for (const std::string_view name : required) {
      if (!node.proto->Find(name)) {
        reader_.Error(doc, node.proto->location,
                      fmt::format("PROTO {} does not declare the field '{}', which OpenHRP requires "
                                  "of every {}",
                                  node.proto->name, name, node.type));
      }
    }
    if (node.proto->external) {
      NoteOnce(doc, node.proto->location, "externproto " + node.proto->name,
               fmt::format("EXTERNPROTO {}: its defaults are not read from its url; fields not "
                           "written take OpenHRP's usual defaults",
                           node.proto->name));
    }
  }

  // ---- traversal ----------------------------------------------------------------------------

  void VisitAll(const Document& doc, const std::vector<NodePtr>& nodes, int link,
                const RigidTransform& X_LT, int depth) {
    for (const NodePtr& node : nodes) Visit(doc, *node, link, X_LT, depth);
  }

  void Visit(const Document& doc, const Node& node, int link, const RigidTransform& X_LT, int depth) {
    if (depth > kMaxVisitDepth) {
      reader_.Error(doc, node.location,
                    fmt::format("the scene graph is nested deeper than {} levels", kMaxVisitDepth));
      return;
    }
    const std::string& type = node.type;
    if (type == "Joint") {
      AddJoint(doc, node, link, X_LT, depth);
    } else if (type == "Segment") {
      if (!RequireLink(doc, node, link)) return;
      AddSegment(doc, node, link, X_LT, depth);
    } else if (IsSensorType(type)) {
      if (!RequireLink(doc, node, link)) return;
      AddSensor(doc, node, link, X_LT);
    } else if (type == "Transform") {
      const RigidTransform X_TC = TransformOf(doc, node);
      VisitAll(doc, reader_.Nodes(node, "children"), link, X_LT * X_TC, depth + 1);
    } else if (IsGroupingType(type)) {
      VisitAll(doc, reader_.Nodes(node, "children"), link, X_LT, depth + 1);
    } else if (type == "Switch") {
      const int choice = reader_.Int(doc, node, "whichChoice", -1);
      const std::vector<NodePtr>& choices = reader_.Nodes(node, "choice");
      if (choice >= 0 && choice < static_cast<int>(choices.size())) {
        Visit(doc, *choices[static_cast<std::size_t>(choice)], link, X_LT, depth + 1);
      }
    } else if (type == "LOD") {
      const std::vector<NodePtr>& levels = reader_.Nodes(node, "level");
      if (!levels.empty()) Visit(doc, *levels[0], link, X_LT, depth + 1);  // the finest level
    } else if (type == "Shape") {
      AddShape(doc, node, link, X_LT);
    } else if (type == "Inline") {
      VisitInline(doc, node, link, X_LT, depth);
    } else if (type == "Humanoid") {
      reader_.Error(doc, node.location, "a Humanoid inside another; expected one Humanoid per model");
    } else if (type == "VisionSensor" || type == "RangeSensor") {
      NoteOnce(doc, node.location, type,
               fmt::format("{} nodes are not kept as sensors (zmpkit uses force, gyro and "
                           "acceleration sensors); their shapes are kept",
                           type));
      const RigidTransform X_TS = Placement(doc, node);
      VisitAll(doc, reader_.Nodes(node, "children"), link, X_LT * X_TS, depth + 1);
    } else if (node.proto) {
      NoteOnce(doc, node.location, "proto " + type,
               fmt::format("{} nodes (PROTO at line {}) mean nothing to zmpkit's model; ignored "
                           "with their contents",
                           type, node.proto->location.line));
    }
    // Other standard nodes (lights, viewpoints, interpolators, Script, ...) do not change a
    // robot's kinematics or mass and are skipped.
  }

  bool RequireLink(const Document& doc, const Node& node, int link) {
    if (link >= 0) return true;
    reader_.Error(doc, node.location,
                  fmt::format("{} outside any Joint; expected it among a Joint's children",
                              NodeLabel(node)));
    return false;
  }

  RigidTransform TransformOf(const Document& doc, const Node& node) {
    const Eigen::Vector3d scale = reader_.Vec3(doc, node, "scale", Eigen::Vector3d::Ones());
    if (!scale.isOnes(1e-12)) {
      reader_.Warning(doc, FieldReader::LocationOf(node, "scale"),
                      fmt::format("scale {} {} {} of {} is ignored: zmpkit's model is rigid "
                                  "(expected 1 1 1)",
                                  scale.x(), scale.y(), scale.z(), NodeLabel(node)));
    }
    return Rigid(reader_.Vec3(doc, node, "translation", Eigen::Vector3d::Zero()),
                 reader_.Rotation(doc, node, "rotation"),
                 reader_.Vec3(doc, node, "center", Eigen::Vector3d::Zero()));
  }

  // translation and rotation only: Joint and sensor PROTOs.
  RigidTransform Placement(const Document& doc, const Node& node) {
    return {reader_.Rotation(doc, node, "rotation"),
            reader_.Vec3(doc, node, "translation", Eigen::Vector3d::Zero())};
  }

  // ---- Joint ---------------------------------------------------------------------------------

  std::string LinkName(const Document& doc, const Node& node) {
    if (!node.def_name.empty()) return node.def_name;
    std::string name;
    if (node.proto && node.proto->Find("name")) name = reader_.String(doc, node, "name", "");
    if (!name.empty()) return name;
    name = fmt::format("JOINT_{}", model_.links.size());
    reader_.Warning(doc, node.location,
                    fmt::format("Joint has no DEF name and no name field; it is called '{}'", name));
    return name;
  }

  std::optional<JointType> ReadJointType(const Document& doc, const Node& node, const std::string& name) {
    const std::string type = reader_.String(doc, node, "jointType", "");
    const SourceLocation at = FieldReader::LocationOf(node, "jointType");
    if (type == "fixed") return JointType::kFixed;
    if (type == "free") return JointType::kFree;
    if (type == "rotate") return JointType::kRevolute;
    if (type == "slide") return JointType::kPrismatic;
    if (type == "crawler") {
      reader_.Warning(doc, at, fmt::format("joint '{}' is a crawler joint; zmpkit has no crawler "
                                           "model and treats it as fixed",
                                           name));
      return JointType::kFixed;
    }
    reader_.Error(doc, at,
                  fmt::format("jointType \"{}\" of joint '{}'; expected \"fixed\", \"free\", "
                              "\"rotate\", \"slide\" or \"crawler\"",
                              Printable(type, 40), name));
    return std::nullopt;
  }

  Eigen::Vector3d ReadAxis(const Document& doc, const Node& node, const std::string& name, JointType type) {
    const FieldValue* value = FindValue(node, "jointAxis");
    const SourceLocation at = FieldReader::LocationOf(node, "jointAxis");
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // the Joint PROTO's usual default
    if (value && value->strings.size() == 1) {
      // OpenHRP2 style (BodyInfo_impl.cpp): "X", "Y" or "Z".
      const std::string& letter = value->strings[0];
      if (letter == "X" || letter == "x") axis = Eigen::Vector3d::UnitX();
      else if (letter == "Y" || letter == "y") axis = Eigen::Vector3d::UnitY();
      else if (letter == "Z" || letter == "z") axis = Eigen::Vector3d::UnitZ();
      else {
        reader_.Error(doc, at, fmt::format("jointAxis \"{}\" of joint '{}'; expected \"X\", \"Y\", "
                                           "\"Z\" or three numbers",
                                           Printable(letter, 40), name));
      }
    } else if (value) {
      axis = reader_.Vec3(doc, node, "jointAxis", axis);
    }
    const bool moves = type == JointType::kRevolute || type == JointType::kPrismatic;
    if (axis.norm() < 1e-12) {
      if (moves) {
        reader_.Error(doc, at, fmt::format("jointAxis of joint '{}' is zero; expected a direction",
                                           name));
      }
      return Eigen::Vector3d::UnitZ();
    }
    return axis.normalized();
  }

  void ReadLimits(const Document& doc, const Node& node, Joint& joint) {
    // OpenHRP reads the first element of each limit list.
    auto first = [&](std::string_view field) {
      const std::vector<double> values = reader_.Numbers(doc, node, field);
      return values.empty() ? kNoLimit : values[0];
    };
    joint.lower = first("llimit");
    joint.upper = first("ulimit");
    if (!std::isnan(joint.lower) && !std::isnan(joint.upper) && joint.lower > joint.upper) {
      reader_.Warning(doc, FieldReader::LocationOf(node, "llimit"),
                      fmt::format("llimit {} of joint '{}' is above its ulimit {}; they are swapped",
                                  joint.lower, joint.name, joint.upper));
      std::swap(joint.lower, joint.upper);
    }
    const double lv = first("lvlimit");
    const double uv = first("uvlimit");
    if (!std::isnan(lv) && !std::isnan(uv)) {
      joint.velocity_limit = std::min(std::abs(lv), std::abs(uv));
    } else if (!std::isnan(lv) || !std::isnan(uv)) {
      joint.velocity_limit = std::abs(std::isnan(lv) ? uv : lv);
    }
    if (node.proto && node.proto->Find("climit")) {
      const double climit = first("climit");
      if (!std::isnan(climit)) {
        joint.effort_limit = std::abs(climit * reader_.Float(doc, node, "gearRatio", 1.0) *
                                      reader_.Float(doc, node, "torqueConst", 1.0));
      }
    }
  }

  void AddJoint(const Document& doc, const Node& node, int parent, const RigidTransform& X_PT, int depth) {
    if (std::find(joint_path_.begin(), joint_path_.end(), &node) != joint_path_.end()) {
      reader_.Error(doc, node.location, fmt::format("{} contains itself; expected a tree of Joints",
                                                    NodeLabel(node)));
      return;
    }
    if (!joints_seen_.insert(&node).second) {
      reader_.Error(doc, node.location,
                    fmt::format("{} is used a second time in the body (by USE); expected each Joint "
                                "once in the tree",
                                NodeLabel(node)));
      return;
    }
    CheckProto(doc, node, {"center", "children", "rotation", "translation", "jointType", "jointId"});

    Link link;
    link.name = LinkName(doc, node);
    link.parent = parent;
    Joint& joint = link.joint;
    joint.name = link.name;
    joint.source_line = node.location.line;
    const std::optional<JointType> type = ReadJointType(doc, node, link.name);
    if (!type) return;
    joint.type = *type;
    if (parent < 0 && !model_.links.empty()) {
      reader_.Error(doc, node.location,
                    fmt::format("second root Joint '{}' (the first is '{}'); expected exactly one "
                                "Joint in humanoidBody, holding all the others",
                                link.name, model_.links[0].name));
      return;
    }
    if (parent < 0 && joint.type != JointType::kFree && joint.type != JointType::kFixed) {
      reader_.Error(doc, FieldReader::LocationOf(node, "jointType"),
                    fmt::format("the root joint '{}' is a {} joint; expected \"free\" (a floating "
                                "base) or \"fixed\" (welded to the world)",
                                link.name, ToString(joint.type)));
      return;
    }
    if (parent >= 0 && joint.type == JointType::kFree) {
      reader_.Error(doc, FieldReader::LocationOf(node, "jointType"),
                    fmt::format("joint '{}' is \"free\" but not the root; expected only the root "
                                "Joint to be free",
                                link.name));
      return;
    }
    if (const int index = model_.FindLink(link.name); index >= 0) {
      reader_.Error(doc, node.location,
                    fmt::format("a second joint named '{}' (the first at line {}); expected unique "
                                "names",
                                link.name, model_.links[static_cast<std::size_t>(index)].joint.source_line));
      return;
    }

    // OpenHRP: b = parentRs * translation, Rs = parentRs * rodrigues(rotation); axis, CoM and
    // inertia are then expressed in Rs, which is our joint (= link) frame.
    joint.X_PJ = X_PT * Placement(doc, node);
    joint.axis_J = ReadAxis(doc, node, link.name, joint.type);
    if (joint.type == JointType::kRevolute || joint.type == JointType::kPrismatic) {
      ReadLimits(doc, node, joint);
    }
    const Eigen::Vector3d center = reader_.Vec3(doc, node, "center", Eigen::Vector3d::Zero());
    const Eigen::Vector3d scale = reader_.Vec3(doc, node, "scale", Eigen::Vector3d::Ones());
    if (!center.isZero() || !scale.isOnes(1e-12)) {
      reader_.Warning(doc, node.location,
                      fmt::format("center/scale of joint '{}' are ignored, as OpenHRP ignores them",
                                  link.name));
    }

    LinkRecord record;
    record.doc = &doc;
    record.joint = &node;
    record.joint_id = reader_.Int(doc, node, "jointId", -1);
    if (record.joint_id < -1) {
      reader_.Warning(doc, FieldReader::LocationOf(node, "jointId"),
                      fmt::format("jointId {} of joint '{}' is read as -1 (no id)", record.joint_id,
                                  link.name));
      record.joint_id = -1;
    }
    const int index = static_cast<int>(model_.links.size());
    model_.links.push_back(std::move(link));
    records_.push_back(std::move(record));

    joint_path_.push_back(&node);
    VisitAll(doc, reader_.Nodes(node, "children"), index, RigidTransform::Identity(), depth + 1);
    joint_path_.pop_back();
  }

  // ---- Segment, sensors, shapes, Inline ----------------------------------------------------

  void AddSegment(const Document& doc, const Node& node, int link, const RigidTransform& X_LT, int depth) {
    CheckProto(doc, node, {"centerOfMass", "mass", "momentsOfInertia"});
    const std::string& link_name = model_.links[static_cast<std::size_t>(link)].name;
    if (!Written(node, "mass")) {
      reader_.Error(doc, node.location,
                    fmt::format("{} in joint '{}' has no 'mass' field; expected mass [kg] on every "
                                "Segment (write 'mass 0' for a massless one)",
                                NodeLabel(node), link_name));
    } else {
      MassPart part;
      part.mass = reader_.Float(doc, node, "mass", 0.0);
      if (part.mass < 0.0) {
        reader_.Error(doc, FieldReader::LocationOf(node, "mass"),
                      fmt::format("mass {} of {} is negative; expected a mass >= 0 [kg]", part.mass,
                                  NodeLabel(node)));
      }
      const Eigen::Vector3d c = reader_.Vec3(doc, node, "centerOfMass", Eigen::Vector3d::Zero());
      Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
      const std::vector<double> moments = reader_.Numbers(doc, node, "momentsOfInertia");
      if (moments.size() == 9) {
        I = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(moments.data());
      } else if (FindValue(node, "momentsOfInertia")) {
        reader_.Error(doc, FieldReader::LocationOf(node, "momentsOfInertia"),
                      fmt::format("momentsOfInertia of {} holds {} numbers; expected 9 (a row-major "
                                  "3x3 matrix)",
                                  NodeLabel(node), moments.size()));
      }
      const double scale = std::max(1.0, I.cwiseAbs().maxCoeff());
      if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
        reader_.Warning(doc, FieldReader::LocationOf(node, "momentsOfInertia"),
                        fmt::format("momentsOfInertia of {} is not symmetric; its symmetric part is "
                                    "used",
                                    NodeLabel(node)));
      }
      I = 0.5 * (I + I.transpose());
      part.p_LScom = X_LT * c;
      part.I_Scom_L = X_LT.R * I * X_LT.R.transpose();
      records_[static_cast<std::size_t>(link)].parts.push_back(part);
    }
    VisitAll(doc, reader_.Nodes(node, "children"), link, X_LT, depth + 1);
  }

  void AddSensor(const Document& doc, const Node& node, int link, const RigidTransform& X_LT) {
    CheckProto(doc, node, {"sensorId", "translation", "rotation"});
    Sensor sensor;
    sensor.type = node.type == "ForceSensor" ? Sensor::Type::kForceTorque
                  : node.type == "Gyro"      ? Sensor::Type::kGyro
                                             : Sensor::Type::kAccelerometer;
    sensor.id = reader_.Int(doc, node, "sensorId", -1);
    sensor.link = link;
    sensor.X_LS = X_LT * Placement(doc, node);
    sensor.name = node.def_name;
    if (sensor.name.empty() && node.proto && node.proto->Find("name")) {
      sensor.name = reader_.String(doc, node, "name", "");
    }
    if (sensor.name.empty()) sensor.name = fmt::format("{}{}", node.type, sensor.id);
    if (model_.FindSensor(sensor.name)) {
      reader_.Warning(doc, node.location,
                      fmt::format("a second sensor named '{}'; lookups by name find the first",
                                  sensor.name));
    }
    model_.sensors.push_back(std::move(sensor));
  }

  void AddShape(const Document& doc, const Node& node, int link, const RigidTransform& X_LT) {
    if (link < 0) {
      NoteOnce(doc, node.location, "shape outside joint",
               "a Shape outside any Joint belongs to no link; ignored");
      return;
    }
    std::optional<VisualShape> visual = ShapeFromNode(doc, node, X_LT, reader_);
    if (!visual) return;
    const std::vector<NodePtr>& geometry = reader_.Nodes(node, "geometry");
    const int line = geometry.empty() ? node.location.line : geometry[0]->location.line;
    model_.links[static_cast<std::size_t>(link)].visuals.push_back(std::move(*visual));
    records_[static_cast<std::size_t>(link)].shape_sources.push_back({doc.path, line});
  }

  void VisitInline(const Document& doc, const Node& node, int link, const RigidTransform& X_LT, int depth) {
    const FieldValue* url = FindValue(node, "url");
    if (!url) {
      reader_.Error(doc, node.location, "Inline has no url; expected url \"file.wrl\"");
      return;
    }
    const Document* inlined = loader_.LoadInline(doc, *url);
    if (!inlined) {
      reader_.MarkFailed();
      return;
    }
    if (inlined == root_doc_ ||
        std::find(inline_stack_.begin(), inline_stack_.end(), inlined) != inline_stack_.end()) {
      reader_.Error(doc, url->location,
                    fmt::format("Inline of {} includes a file that is already being read; expected "
                                "no Inline cycle",
                                inlined->path));
      return;
    }
    inline_stack_.push_back(inlined);
    VisitAll(*inlined, inlined->roots, link, X_LT, depth + 1);
    inline_stack_.pop_back();
  }

  // ---- after the traversal -------------------------------------------------------------------

  void CombineMasses() {
    for (std::size_t i = 0; i < model_.links.size(); ++i) {
      const std::vector<MassPart>& parts = records_[i].parts;
      Link& link = model_.links[i];
      if (parts.empty()) continue;
      double mass = 0.0;
      Eigen::Vector3d moment = Eigen::Vector3d::Zero();
      for (const MassPart& part : parts) {
        mass += part.mass;
        moment += part.mass * part.p_LScom;
      }
      // A massless link has no CoM; its first Segment's keeps the number meaningful.
      const Eigen::Vector3d c = mass > 0.0 ? Eigen::Vector3d(moment / mass) : parts[0].p_LScom;
      Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
      for (const MassPart& part : parts) {
        const Eigen::Vector3d d = part.p_LScom - c;
        I += part.I_Scom_L + part.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      }
      link.mass = mass;
      link.p_LLcom = c;
      link.I_Lcom_L = 0.5 * (I + I.transpose());
    }
  }

  void AssignCoordinates() {
    std::map<int, std::size_t> by_id;  // jointId -> link
    int max_id = -1;
    bool duplicated = false;
    for (std::size_t i = 0; i < records_.size(); ++i) {
      const int id = records_[i].joint_id;
      if (id < 0) continue;
      const Node& node = *records_[i].joint;
      if (const auto it = by_id.find(id); it != by_id.end()) {
        reader_.Error(*records_[i].doc, FieldReader::LocationOf(node, "jointId"),
                      fmt::format("jointId {} of joint '{}' is already the id of joint '{}' (line "
                                  "{}); expected each jointId once",
                                  id, model_.links[i].name, model_.links[it->second].name,
                                  model_.links[it->second].joint.source_line));
        duplicated = true;
        continue;
      }
      by_id[id] = i;
      max_id = std::max(max_id, id);
      const JointType type = model_.links[i].joint.type;
      if (type == JointType::kFixed || type == JointType::kFree) {
        reader_.Warning(*records_[i].doc, FieldReader::LocationOf(node, "jointId"),
                        fmt::format("joint '{}' is {} but has jointId {}; it takes no coordinate in q",
                                    model_.links[i].name, ToString(type), id));
      }
    }
    if (duplicated) return;  // the model fails; warnings about its numbering would be noise
    // Sort keys: the jointId, or after the largest id in document order for joints without one.
    std::vector<std::pair<long, std::size_t>> moving;
    std::string unnumbered;
    long next = max_id + 1;
    for (std::size_t i = 0; i < records_.size(); ++i) {
      const JointType type = model_.links[i].joint.type;
      if (type != JointType::kRevolute && type != JointType::kPrismatic) continue;
      if (records_[i].joint_id >= 0) {
        moving.emplace_back(records_[i].joint_id, i);
      } else {
        moving.emplace_back(next++, i);
        unnumbered += fmt::format("{}{}", unnumbered.empty() ? "" : ", ", model_.links[i].name);
      }
    }
    if (!unnumbered.empty()) {
      reader_.Warning(*root_doc_, {},
                      fmt::format("moving joints without a jointId get the q indices after jointId "
                                  "{}, in file order: {}",
                                  max_id, unnumbered));
    }
    std::sort(moving.begin(), moving.end());
    bool renumbered = false;
    for (std::size_t rank = 0; rank < moving.size(); ++rank) {
      const auto [key, i] = moving[rank];
      model_.links[i].joint.q_index = static_cast<int>(rank);
      renumbered = renumbered || (records_[i].joint_id >= 0 && key != static_cast<long>(rank));
    }
    if (renumbered) {
      reader_.Warning(*root_doc_, {},
                      "the jointIds of the moving joints are not 0..n-1; q follows their order, so "
                      "some q indices differ from the jointIds");
    }
  }

  DocumentLoader& loader_;
  const ModelLoadOptions& options_;
  FieldReader reader_;
  const Document* root_doc_{nullptr};
  RobotModel model_;
  std::vector<LinkRecord> records_;  ///< parallel to model_.links
  std::vector<const Node*> joint_path_;
  std::set<const Node*> joints_seen_;
  std::vector<const Document*> inline_stack_;
  std::set<const ProtoDeclaration*> checked_protos_;
  std::set<std::string> noted_;
};

}  // namespace

std::optional<RobotModel> BuildRobotModel(DocumentLoader& loader, const Document& document,
                                          const ModelLoadOptions& options, DiagnosticSink& sink) {
  return Builder(loader, options, sink).Build(document);
}

}  // namespace zmpkit::vrml
