// The URDF loader: urdfdom reads the model; tinyxml2 reads the same text again for what urdfdom
// does not give (line numbers, document order) or does not check (negative masses, references,
// cycles, numbers it logs about and then accepts).
//
// Choices where URDF leaves room, in the order a reader meets them:
//
//  - Validation comes first, on the tinyxml2 tree: every problem found is an error at its line,
//    and urdfdom only runs on a document that passed. Whatever urdfdom still logs at error level
//    is an error too (it logs some problems and returns a model anyway); its warnings are warnings.
//  - The base. A URDF names no base joint. The root link becomes links[0] with a kFree joint at
//    identity (a floating base: the usual case for humanoids), except when the root is a
//    placeholder for the world: a root link named "world", or a massless root whose only joint is
//    `floating`. Then the placeholder is dropped and its child becomes the root: kFixed at the
//    joint's origin for a `fixed` joint (a fixed-base model), kFree with X_PJ = the origin for a
//    `floating` one. A "world" root with several joints, or a movable one, stays as a massless
//    kFixed root at identity.
//  - `floating` joints anywhere else, and `planar` joints, are errors: the model has one free
//    joint (the base) and one-DOF joints; a planar joint would be two prismatic and a revolute.
//  - Links are stored depth first from the root, children in the document order of their joints;
//    q follows the document order of the movable (revolute, continuous, prismatic) joints.
//  - A link without <inertial> is massless. On a movable joint that is suspicious: a warning.
//    On a fixed joint it is a frame (sensor, camera, sole frames: JVRC-1 has 14): one note lists
//    them all. The root link without <inertial> (often a `base_link` frame) gets a note. Inertias that break the triangle inequality or are not
//    positive semi-definite load as written, with a warning (MuJoCo would refuse them).
//  - Limits: revolute and prismatic joints take lower/upper from <limit>; continuous joints have
//    none; velocity and effort are NaN when the attribute is absent.
//  - Geometry: box/cylinder/sphere/mesh. A `package://name/rest` mesh resolves to `<dir>/rest`
//    where <dir> is the nearest directory named `name` in or above the URDF's directory (or
//    beside one of those); otherwise the path is kept as written and one note per package says
//    so. Relative paths are taken from the URDF's directory. Material colours are the visual's own
//    <color>, else the named top-level material's, else grey.
//  - Soles: rsdf planar surfaces (ModelLoadOptions::sole_files, else `*.rsdf` beside the URDF and
//    in ../rsdf/<robot name>/), one per foot link (the one named exactly LeftFoot/RightFoot, else
//    the first); else a massless link on fixed joints whose name ends in "sole" (iCub's l_sole),
//    as the sole frame on the link it hangs from, its polygon from that link's box or mesh
//    footprint (sole_sources.h); else the foot link's lowest collision (then visual) box, else
//    its mesh footprint. See sole_support.h.
//  - Fixed and floating joints: an <axis> is ignored with a note (urdfdom does not read it).
//  - A visual's material named but defined nowhere (Choreonoid's export) is grey, with a note.
//  - <gazebo>, <transmission> and other top-level extension elements: one note counts them.
//  - Sensors: top-level <sensor> elements, iDynTree's and urdfdom's form (<parent link> or, for
//    force/torque, <parent joint> with <force_torque><frame>/<measure_direction>); untyped ones
//    (JVRC-1) by name. See urdf/sensor_elements.h for the poses and signs.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <system_error>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <urdf_parser/urdf_parser.h>

#include "model/urdf/console_capture.h"
#include "model/urdf/sensor_elements.h"
#include "model/urdf/sole_support.h"
#include "model/urdf/xml_support.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;
using model_internal::XmlReport;
using tinyxml2::XMLElement;

constexpr std::string_view kExpectedDocument = "a URDF <robot> document";
const std::array<std::string_view, 6> kJointTypes = {"revolute", "continuous", "prismatic",
                                                     "fixed",    "floating",   "planar"};

bool IsMovable(std::string_view type) {
  return type == "revolute" || type == "continuous" || type == "prismatic";
}

struct LinkXml {
  std::string name;
  const XMLElement* element{nullptr};
  bool has_inertial{false};
  double mass{0.0};
  int parent_joint{-1};
  std::vector<int> child_joints;  // document order
};

struct JointXml {
  std::string name;
  std::string type;
  std::string parent;
  std::string child;
  const XMLElement* element{nullptr};
  int parent_link{-1};
  int child_link{-1};
};

class UrdfReader {
 public:
  UrdfReader(const fs::path& path, const ModelLoadOptions& options, DiagnosticSink& sink)
      : path_(path), options_(options), report_(path.string(), sink) {}

  std::optional<RobotModel> Load();

 private:
  bool ValidateDocument(const XMLElement* robot);
  void NoteExtensionElements(const XMLElement* robot);
  void ValidateLink(const XMLElement* element, LinkXml& link);
  void ValidateShape(const XMLElement* holder, const std::string& link);
  void ValidateJoint(const XMLElement* element, JointXml& joint);
  bool ValidateTree();
  urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const std::string& text);
  int LineOfNamedThing(const std::string& message) const;
  bool Build(const urdf::ModelInterface& urdf, RobotModel& model);
  void AddLink(const urdf::ModelInterface& urdf, int link_xml, int parent, Joint joint, RobotModel& model);
  std::vector<VisualShape> Shapes(const std::vector<std::shared_ptr<urdf::Visual>>* visuals,
                                  const std::vector<std::shared_ptr<urdf::Collision>>* collisions,
                                  const LinkXml& link);
  std::string ResolveMesh(const std::string& filename);
  Eigen::Vector4d VisualRgba(const XMLElement* visual) const;
  void AddSoles(RobotModel& model);

  fs::path path_;
  const ModelLoadOptions& options_;
  XmlReport report_;
  std::vector<LinkXml> links_;
  std::vector<JointXml> joints_;
  std::map<std::string, int, std::less<>> link_index_;
  std::map<std::string, int, std::less<>> joint_index_;
  std::map<std::string, Eigen::Vector4d, std::less<>> material_rgba_;
  std::map<std::string, fs::path> package_dirs_;  // resolved packages; empty path = not found
  std::map<std::string, int, std::less<>> q_index_;
  std::vector<std::string> massless_frames_;  // links without <inertial> on fixed joints
};

std::optional<RobotModel> UrdfReader::Load() {
  const auto text = model_internal::ReadTextFile(path_, report_.path(), report_.sink());
  if (!text) return std::nullopt;
  tinyxml2::XMLDocument doc;
  if (!model_internal::ParseXml(*text, report_.path(), kExpectedDocument, doc, report_.sink())) {
    return std::nullopt;
  }
  const XMLElement* robot = doc.RootElement();
  if (std::string_view(robot->Name()) != "robot") {
    report_.Error(robot, "",
                  fmt::format("the root element is <{}>; expected {}{}", robot->Name(), kExpectedDocument,
                              std::string_view(robot->Name()) == "mujoco" ? " (this is MJCF)" : ""));
    return std::nullopt;
  }
  if (!ValidateDocument(robot)) return std::nullopt;
  const urdf::ModelInterfaceSharedPtr urdf = ParseWithUrdfdom(*text);
  if (!urdf) return std::nullopt;

  RobotModel model;
  model.name = urdf->getName();
  model.source_path = report_.path();
  if (!Build(*urdf, model)) return std::nullopt;
  model_internal::AddUrdfSensors(robot, model, report_);
  AddSoles(model);
  if (report_.errors() > 0) return std::nullopt;
  return model;
}

// ---- validation on the tinyxml2 tree -------------------------------------------------------

bool UrdfReader::ValidateDocument(const XMLElement* robot) {
  if (robot->Attribute("name") == nullptr) {
    report_.Error(robot, "", "<robot> has no 'name' attribute; expected the robot's name");
  }
  for (const XMLElement* material = robot->FirstChildElement("material"); material != nullptr;
       material = material->NextSiblingElement("material")) {
    const char* name = material->Attribute("name");
    if (name == nullptr) {
      report_.Error(material, "", "a top-level <material> has no 'name' attribute");
      continue;
    }
    Eigen::Vector4d rgba(0.7, 0.7, 0.7, 1.0);
    if (const XMLElement* color = material->FirstChildElement("color")) {
      if (auto values = report_.Numbers(color, "rgba", 4, name, "four numbers r g b a in [0, 1]", true)) {
        rgba = Eigen::Vector4d((*values)[0], (*values)[1], (*values)[2], (*values)[3]);
      }
    }
    material_rgba_[name] = rgba;
  }
  for (const XMLElement* element = robot->FirstChildElement("link"); element != nullptr;
       element = element->NextSiblingElement("link")) {
    LinkXml link;
    link.element = element;
    const char* name = element->Attribute("name");
    if (name == nullptr || *name == '\0') {
      report_.Error(element, "", "<link> has no 'name' attribute; expected a unique link name");
      continue;
    }
    link.name = name;
    if (const auto it = link_index_.find(link.name); it != link_index_.end()) {
      report_.Error(element, link.name,
                    fmt::format("link '{}' is defined twice (first at line {}); expected unique link names",
                                link.name, links_[it->second].element->GetLineNum()));
      continue;
    }
    ValidateLink(element, link);
    link_index_.emplace(link.name, static_cast<int>(links_.size()));
    links_.push_back(std::move(link));
  }
  for (const XMLElement* element = robot->FirstChildElement("joint"); element != nullptr;
       element = element->NextSiblingElement("joint")) {
    JointXml joint;
    joint.element = element;
    const char* name = element->Attribute("name");
    if (name == nullptr || *name == '\0') {
      report_.Error(element, "", "<joint> has no 'name' attribute; expected a unique joint name");
      continue;
    }
    joint.name = name;
    if (const auto it = joint_index_.find(joint.name); it != joint_index_.end()) {
      report_.Error(element, joint.name,
                    fmt::format("joint '{}' is defined twice (first at line {}); expected unique joint names",
                                joint.name, joints_[it->second].element->GetLineNum()));
      continue;
    }
    ValidateJoint(element, joint);
    joint_index_.emplace(joint.name, static_cast<int>(joints_.size()));
    joints_.push_back(std::move(joint));
  }
  NoteExtensionElements(robot);
  if (report_.errors() > 0) return false;
  if (links_.empty()) {
    report_.Error(robot, "", "<robot> has no <link>; expected at least one link");
    return false;
  }
  return ValidateTree();
}

// <gazebo>, <transmission> and other elements URDF readers skip (urdfdom does): one note names
// each kind with its count and first line, so nothing is dropped unseen.
void UrdfReader::NoteExtensionElements(const XMLElement* robot) {
  struct Seen {
    int count{0};
    int first_line{0};
  };
  std::vector<std::pair<std::string, Seen>> seen;  // in order of first appearance
  for (const XMLElement* element = robot->FirstChildElement(); element != nullptr;
       element = element->NextSiblingElement()) {
    const std::string_view kind = element->Name();
    if (kind == "link" || kind == "joint" || kind == "material" || kind == "sensor") continue;
    auto it = std::find_if(seen.begin(), seen.end(), [&](const auto& s) { return s.first == kind; });
    if (it == seen.end()) {
      seen.push_back({std::string(kind), Seen{0, element->GetLineNum()}});
      it = seen.end() - 1;
    }
    ++it->second.count;
  }
  if (seen.empty()) return;
  std::vector<std::string> parts;
  for (const auto& [kind, s] : seen) {
    parts.push_back(fmt::format("{} <{}> (first at line {})", s.count, kind, s.first_line));
  }
  report_.Note(seen.front().second.first_line, "",
               fmt::format("extension elements ignored (zmpkit reads links, joints, materials and sensors): {}",
                           fmt::join(parts, ", ")));
}

void UrdfReader::ValidateLink(const XMLElement* element, LinkXml& link) {
  const XMLElement* inertial = element->FirstChildElement("inertial");
  if (inertial != nullptr) {
    link.has_inertial = true;
    model_internal::ReadOrigin(inertial->FirstChildElement("origin"), link.name, report_);
    const XMLElement* mass = inertial->FirstChildElement("mass");
    if (mass == nullptr) {
      report_.Error(inertial, link.name,
                    fmt::format("link '{}': <inertial> has no <mass>; expected <mass value=\"...\"/> [kg]",
                                link.name));
    } else if (auto value = report_.Number(mass, "value", link.name, "a non-negative mass [kg]", true)) {
      if (*value < 0.0) {
        report_.Error(mass, link.name,
                      fmt::format("link '{}': mass {} is negative; expected a non-negative mass [kg]",
                                  link.name, mass->Attribute("value")));
      }
      link.mass = *value;
    }
    const XMLElement* inertia = inertial->FirstChildElement("inertia");
    if (inertia == nullptr) {
      report_.Error(inertial, link.name,
                    fmt::format("link '{}': <inertial> has no <inertia>; expected <inertia ixx ixy ixz iyy "
                                "iyz izz/> [kg m^2]",
                                link.name));
    } else {
      for (const char* attribute : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
        report_.Number(inertia, attribute, link.name, "a number [kg m^2]", true);
      }
    }
  }
  for (const char* kind : {"visual", "collision"}) {
    for (const XMLElement* holder = element->FirstChildElement(kind); holder != nullptr;
         holder = holder->NextSiblingElement(kind)) {
      ValidateShape(holder, link.name);
    }
  }
}

void UrdfReader::ValidateShape(const XMLElement* holder, const std::string& link) {
  model_internal::ReadOrigin(holder->FirstChildElement("origin"), link, report_);
  const XMLElement* geometry = holder->FirstChildElement("geometry");
  const XMLElement* shape = geometry != nullptr ? geometry->FirstChildElement() : nullptr;
  if (shape == nullptr) {
    report_.Error(holder, link,
                  fmt::format("link '{}': <{}> has no <geometry> shape; expected <box>, <cylinder>, "
                              "<sphere> or <mesh>",
                              link, holder->Name()));
    return;
  }
  const std::string_view kind = shape->Name();
  if (kind == "box") {
    if (auto size = report_.Numbers(shape, "size", 3, link, "three non-negative sizes x y z [m]", true)) {
      if (std::any_of(size->begin(), size->end(), [](double v) { return v < 0.0; })) {
        report_.Error(shape, link, fmt::format("<box size=\"{}\">: expected three non-negative sizes [m]",
                                               shape->Attribute("size")));
      }
    }
  } else if (kind == "cylinder") {
    report_.Number(shape, "radius", link, "a radius [m]", true);
    report_.Number(shape, "length", link, "a length [m]", true);
  } else if (kind == "sphere") {
    report_.Number(shape, "radius", link, "a radius [m]", true);
  } else if (kind == "mesh") {
    if (shape->Attribute("filename") == nullptr) {
      report_.Error(shape, link, "<mesh> has no 'filename' attribute; expected the mesh file");
    }
    report_.Numbers(shape, "scale", 3, link, "three scale factors x y z", false);
  } else {
    report_.Error(shape, link,
                  fmt::format("link '{}': unknown geometry <{}>; expected <box>, <cylinder>, <sphere> or "
                              "<mesh>",
                              link, kind));
  }
  if (const XMLElement* material = holder->FirstChildElement("material")) {
    if (const XMLElement* color = material->FirstChildElement("color")) {
      report_.Numbers(color, "rgba", 4, link, "four numbers r g b a in [0, 1]", true);
    } else if (const char* name = material->Attribute("name");
               name != nullptr && material->FirstChildElement("texture") == nullptr &&
               material_rgba_.find(name) == material_rgba_.end()) {
      // Choreonoid's URDF export names materials it never defines; RViz draws them in a default
      // colour, and urdfdom warns (ParseWithUrdfdom drops its warning: this note says it).
      report_.Note(material->GetLineNum(), link,
                   fmt::format("link '{}': material '{}' is defined nowhere (no top-level <material "
                               "name=\"{}\"> and no <color> here): drawn in the default grey",
                               link, name, name));
    }
  }
}

void UrdfReader::ValidateJoint(const XMLElement* element, JointXml& joint) {
  const char* type = element->Attribute("type");
  if (type == nullptr) {
    report_.Error(element, joint.name,
                  fmt::format("joint '{}' has no 'type' attribute; expected revolute, continuous, "
                              "prismatic, fixed or floating",
                              joint.name));
  } else {
    joint.type = type;
    if (std::find(kJointTypes.begin(), kJointTypes.end(), joint.type) == kJointTypes.end()) {
      report_.Error(element, joint.name,
                    fmt::format("joint '{}' has type '{}'; expected revolute, continuous, prismatic, fixed "
                                "or floating",
                                joint.name, joint.type));
    } else if (joint.type == "planar") {
      report_.Error(element, joint.name,
                    fmt::format("joint '{}' is planar, which zmpkit does not model; expected revolute, "
                                "continuous, prismatic, fixed or floating (write a planar joint as two "
                                "prismatic joints and a revolute one)",
                                joint.name));
    }
  }
  for (const char* role : {"parent", "child"}) {
    const XMLElement* ref = element->FirstChildElement(role);
    const char* link = ref != nullptr ? ref->Attribute("link") : nullptr;
    if (link == nullptr) {
      report_.Error(ref != nullptr ? ref : element, joint.name,
                    fmt::format("joint '{}' has no <{} link=\"...\"/>; expected the {} link's name",
                                joint.name, role, role));
      continue;
    }
    (std::string_view(role) == "parent" ? joint.parent : joint.child) = link;
  }
  model_internal::ReadOrigin(element->FirstChildElement("origin"), joint.name, report_);
  const XMLElement* axis = element->FirstChildElement("axis");
  if (axis != nullptr && (joint.type == "fixed" || joint.type == "floating")) {
    // urdfdom and ROS do not read the axis of these joints; generated URDFs (iCub's) write
    // <axis xyz="0 0 0"/> on them.
    report_.Note(axis->GetLineNum(), joint.name,
                 fmt::format("joint '{}' is {}: its <axis{}> is ignored", joint.name, joint.type,
                             axis->Attribute("xyz") != nullptr
                                 ? fmt::format(" xyz=\"{}\"", axis->Attribute("xyz"))
                                 : std::string()));
  } else if (axis != nullptr) {
    if (auto xyz = report_.Numbers(axis, "xyz", 3, joint.name, "three numbers x y z (a non-zero axis)", false)) {
      if (Eigen::Vector3d((*xyz)[0], (*xyz)[1], (*xyz)[2]).norm() < 1e-12) {
        report_.Error(axis, joint.name,
                      fmt::format("joint '{}': axis \"{}\" is zero; expected a non-zero axis", joint.name,
                                  axis->Attribute("xyz")));
      }
    }
  }
  const XMLElement* limit = element->FirstChildElement("limit");
  if (limit != nullptr) {
    std::optional<double> lower = report_.Number(limit, "lower", joint.name, "a position limit [rad or m]", false);
    std::optional<double> upper = report_.Number(limit, "upper", joint.name, "a position limit [rad or m]", false);
    report_.Number(limit, "effort", joint.name, "an effort limit [N m or N]", false);
    report_.Number(limit, "velocity", joint.name, "a velocity limit [rad/s or m/s]", false);
    if ((joint.type == "revolute" || joint.type == "prismatic") && lower.value_or(0.0) > upper.value_or(0.0)) {
      report_.Error(limit, joint.name,
                    fmt::format("joint '{}': lower limit {} is above upper limit {}; expected lower <= upper",
                                joint.name, lower.value_or(0.0), upper.value_or(0.0)));
    }
  } else if (joint.type == "revolute" || joint.type == "prismatic") {
    report_.Error(element, joint.name,
                  fmt::format("joint '{}' of type {} has no <limit>; URDF requires <limit lower upper "
                              "effort velocity/> for revolute and prismatic joints (or use 'continuous')",
                              joint.name, joint.type));
  }
}

bool UrdfReader::ValidateTree() {
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
    JointXml& joint = joints_[j];
    for (const bool parent : {true, false}) {
      const std::string& name = parent ? joint.parent : joint.child;
      const auto it = link_index_.find(name);
      if (it == link_index_.end()) {
        report_.Error(joint.element->FirstChildElement(parent ? "parent" : "child"), joint.name,
                      fmt::format("joint '{}': {} link '{}' is not defined; expected the name of a <link>",
                                  joint.name, parent ? "parent" : "child", name));
        continue;
      }
      (parent ? joint.parent_link : joint.child_link) = it->second;
    }
    if (joint.parent_link < 0 || joint.child_link < 0) continue;
    if (joint.parent_link == joint.child_link) {
      report_.Error(joint.element, joint.name,
                    fmt::format("joint '{}' joins link '{}' to itself: a joint cycle", joint.name, joint.parent));
      continue;
    }
    LinkXml& child = links_[joint.child_link];
    if (child.parent_joint >= 0) {
      report_.Error(joint.element, joint.name,
                    fmt::format("link '{}' is the child of two joints, '{}' (line {}) and '{}'; expected "
                                "one parent joint per link (a tree)",
                                child.name, joints_[child.parent_joint].name,
                                joints_[child.parent_joint].element->GetLineNum(), joint.name));
      continue;
    }
    child.parent_joint = j;
    links_[joint.parent_link].child_joints.push_back(j);
  }
  if (report_.errors() > 0) return false;

  std::vector<int> roots;
  for (int i = 0; i < static_cast<int>(links_.size()); ++i) {
    if (links_[i].parent_joint < 0) roots.push_back(i);
  }
  // Links that do not reach a root by their parents lie on, or hang from, a joint cycle.
  for (int i = 0; i < static_cast<int>(links_.size()); ++i) {
    std::vector<int> seen;
    int link = i;
    while (links_[link].parent_joint >= 0 &&
           std::find(seen.begin(), seen.end(), link) == seen.end()) {
      seen.push_back(link);
      link = joints_[links_[link].parent_joint].parent_link;
    }
    if (links_[link].parent_joint < 0) continue;
    // `link` is on a cycle: name its joints, in order, from the one first in the document.
    std::vector<int> cycle;
    int at = link;
    do {
      cycle.push_back(links_[at].parent_joint);
      at = joints_[links_[at].parent_joint].parent_link;
    } while (at != link);
    std::reverse(cycle.begin(), cycle.end());
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    std::string path = joints_[cycle.front()].parent;
    std::vector<std::string> names;
    for (const int j : cycle) {
      path += " -> " + joints_[j].child;
      names.push_back("'" + joints_[j].name + "'");
    }
    report_.Error(joints_[cycle.front()].element, joints_[cycle.front()].name,
                  fmt::format("joint cycle: {} (joints {}); expected a tree of links", path,
                              fmt::join(names, ", ")));
    return false;
  }
  if (roots.size() > 1) {
    std::vector<std::string> names;
    for (const int r : roots) names.push_back(fmt::format("'{}' (line {})", links_[r].name, links_[r].element->GetLineNum()));
    report_.Error(links_[roots[1]].element, links_[roots[1]].name,
                  fmt::format("{} links have no parent joint: {}; expected one root link (a single tree)",
                              roots.size(), fmt::join(names, ", ")));
    return false;
  }
  return true;
}

// ---- urdfdom ---------------------------------------------------------------------------------

int UrdfReader::LineOfNamedThing(const std::string& message) const {
  // urdfdom names links and joints as [name] or 'name'.
  for (const auto& [open, close] : {std::pair{'[', ']'}, std::pair{'\'', '\''}}) {
    for (std::size_t start = message.find(open); start != std::string::npos;
         start = message.find(open, start + 1)) {
      const std::size_t end = message.find(close, start + 1);
      if (end == std::string::npos) break;
      const std::string name = message.substr(start + 1, end - start - 1);
      if (const auto it = link_index_.find(name); it != link_index_.end()) {
        return links_[it->second].element->GetLineNum();
      }
      if (const auto it = joint_index_.find(name); it != joint_index_.end()) {
        return joints_[it->second].element->GetLineNum();
      }
      start = end;
    }
  }
  return 0;
}

urdf::ModelInterfaceSharedPtr UrdfReader::ParseWithUrdfdom(const std::string& text) {
  urdf::ModelInterfaceSharedPtr urdf;
  std::vector<model_internal::ConsoleBridgeCapture::Message> messages;
  std::string exception;
  {
    model_internal::ConsoleBridgeCapture capture;
    try {
      urdf = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      exception = e.what();
    }
    messages = capture.messages();
  }
  bool failed = !exception.empty();
  for (const auto& message : messages) {
    // ValidateShape has noted each undefined material at its line.
    if (!message.error && message.text.starts_with("link '") && message.text.find("' material '") != std::string::npos &&
        message.text.ends_with("' undefined.")) {
      continue;
    }
    const int line = LineOfNamedThing(message.text);
    if (message.error) {
      failed = true;
      report_.Error(line, "", "urdfdom: " + message.text);
    } else {
      report_.Warning(line, "", "urdfdom: " + message.text);
    }
  }
  if (!exception.empty()) report_.Error(0, "", "urdfdom failed: " + exception);
  if (!urdf && !failed) report_.Error(0, "", "urdfdom could not read the model and gave no reason");
  if (failed) return nullptr;
  return urdf;
}

// ---- building the RobotModel -----------------------------------------------------------------

RigidTransform ToTransform(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  return {Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix(),
          Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z)};
}

bool UrdfReader::Build(const urdf::ModelInterface& urdf, RobotModel& model) {
  // q: movable joints in document order.
  for (const JointXml& joint : joints_) {
    if (IsMovable(joint.type)) q_index_.emplace(joint.name, static_cast<int>(q_index_.size()));
  }
  int root = -1;
  for (int i = 0; i < static_cast<int>(links_.size()); ++i) {
    if (links_[i].parent_joint < 0) root = i;
  }
  const LinkXml& root_link = links_[root];
  const bool massless_root = !root_link.has_inertial || root_link.mass == 0.0;
  const bool world_root =
      root_link.name == "world" ||
      (massless_root && root_link.child_joints.size() == 1 &&
       joints_[root_link.child_joints.front()].type == "floating");

  // Floating joints are allowed only as the one joint of a world placeholder.
  for (const JointXml& joint : joints_) {
    if (joint.type != "floating") continue;
    if (!(world_root && joint.parent_link == root && root_link.child_joints.size() == 1)) {
      report_.Error(joint.element, joint.name,
                    fmt::format("joint '{}' is floating but joins '{}' to '{}': zmpkit allows a floating "
                                "joint only as the single joint from a massless root link (the world) "
                                "to the base",
                                joint.name, joint.parent, joint.child));
    }
  }
  // Our element walk and urdfdom's parse must name the same links and joints: a name holding
  // tabs, carriage returns or line breaks (which XML's attribute normalization may change) can
  // read differently in the two, and a lookup would then find nothing.
  const auto printable = [](const std::string& name) {
    std::string out;
    for (char c : name) out += (c == '\r' ? std::string("\\r") : c == '\n' ? std::string("\\n") : c == '\t' ? std::string("\\t") : std::string(1, c));
    return out;
  };
  for (const JointXml& joint : joints_) {
    if (urdf.getJoint(joint.name) == nullptr) {
      report_.Error(joint.element, printable(joint.name),
                    fmt::format("urdfdom reads no joint named '{}' here (tabs, carriage returns or line breaks in "
                                "a name read differently once XML normalizes them): expected a plain name",
                                printable(joint.name)));
    }
  }
  for (const LinkXml& link : links_) {
    if (urdf.getLink(link.name) == nullptr) {
      report_.Error(link.element, printable(link.name),
                    fmt::format("urdfdom reads no link named '{}' here (tabs, carriage returns or line breaks in "
                                "a name read differently once XML normalizes them): expected a plain name",
                                printable(link.name)));
    }
  }
  if (report_.errors() > 0) return false;
  if (root_link.name == "world" && !massless_root) {
    report_.Warning(root_link.element, root_link.name,
                    fmt::format("link 'world' has mass {} kg, ignored: a root link named 'world' stands "
                                "for the world frame",
                                root_link.mass));
  }

  Joint base;
  base.source_line = root_link.element->GetLineNum();
  if (world_root && root_link.child_joints.size() == 1 &&
      (joints_[root_link.child_joints.front()].type == "fixed" ||
       joints_[root_link.child_joints.front()].type == "floating")) {
    const JointXml& joint = joints_[root_link.child_joints.front()];
    const urdf::JointConstSharedPtr j = urdf.getJoint(joint.name);
    base.name = joint.name;
    base.type = joint.type == "fixed" ? JointType::kFixed : JointType::kFree;
    base.X_PJ = ToTransform(j->parent_to_joint_origin_transform);
    base.source_line = joint.element->GetLineNum();
    AddLink(urdf, joint.child_link, -1, base, model);
  } else {
    base.type = world_root ? JointType::kFixed : JointType::kFree;
    if (!root_link.has_inertial && !world_root) {
      report_.Note(root_link.element->GetLineNum(), root_link.name,
                   fmt::format("root link '{}' has no <inertial>: a massless base frame", root_link.name));
    }
    AddLink(urdf, root, -1, base, model);
  }
  if (!massless_frames_.empty()) {
    report_.Note(0, "",
                 fmt::format("{} link{} without <inertial> on fixed joints, loaded as massless frames: {}",
                             massless_frames_.size(), massless_frames_.size() == 1 ? "" : "s",
                             fmt::join(massless_frames_, ", ")));
  }
  return report_.errors() == 0;
}

void UrdfReader::AddLink(const urdf::ModelInterface& urdf, int link_xml, int parent, Joint joint,
                         RobotModel& model) {
  // Depth first, children in document order of their joints; iterative so that a long chain
  // cannot exhaust the stack.
  struct Pending {
    int link_xml;
    int parent;
    Joint joint;
  };
  std::vector<Pending> stack;
  stack.push_back({link_xml, parent, std::move(joint)});
  while (!stack.empty()) {
    Pending pending = std::move(stack.back());
    stack.pop_back();
    const LinkXml& xml = links_[pending.link_xml];
    const urdf::LinkConstSharedPtr u = urdf.getLink(xml.name);
    Link link;
    link.name = xml.name;
    link.parent = pending.parent;
    link.joint = std::move(pending.joint);
    if (u->inertial) {
      const urdf::Inertial& in = *u->inertial;
      const RigidTransform X_LI = ToTransform(in.origin);
      Eigen::Matrix3d I_I;
      I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      link.mass = in.mass;
      link.p_LLcom = X_LI.p;
      link.I_Lcom_L = X_LI.R * I_I * X_LI.R.transpose();
      link.I_Lcom_L = 0.5 * (link.I_Lcom_L + link.I_Lcom_L.transpose());
      const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I_I).eigenvalues();
      const XMLElement* inertia = xml.element->FirstChildElement("inertial")->FirstChildElement("inertia");
      const double scale = std::max(moments.cwiseAbs().maxCoeff(), 1e-300);
      if (moments.minCoeff() < -1e-12 * scale) {
        report_.Warning(inertia, xml.name,
                        fmt::format("link '{}': inertia is not positive semi-definite (principal moments "
                                    "{:.6g}, {:.6g}, {:.6g} kg m^2); loaded as written",
                                    xml.name, moments[0], moments[1], moments[2]));
      } else if (moments[0] + moments[1] < moments[2] * (1.0 - 1e-9)) {
        report_.Warning(inertia, xml.name,
                        fmt::format("link '{}': inertia breaks the triangle inequality (principal moments "
                                    "{:.6g} + {:.6g} < {:.6g} kg m^2); loaded as written (MuJoCo would "
                                    "refuse it)",
                                    xml.name, moments[0], moments[1], moments[2]));
      }
    } else if (pending.parent >= 0 && link.joint.type != JointType::kFixed) {
      report_.Warning(xml.element, xml.name,
                      fmt::format("link '{}' has no <inertial> but moves on joint '{}': loaded as a "
                                  "massless link",
                                  xml.name, link.joint.name));
    } else if (pending.parent >= 0) {
      massless_frames_.push_back(xml.name);
    }
    link.visuals = Shapes(&u->visual_array, nullptr, xml);
    link.collisions = Shapes(nullptr, &u->collision_array, xml);
    const int index = static_cast<int>(model.links.size());
    model.links.push_back(std::move(link));

    for (auto it = xml.child_joints.rbegin(); it != xml.child_joints.rend(); ++it) {
      const JointXml& jx = joints_[*it];
      const urdf::JointConstSharedPtr uj = urdf.getJoint(jx.name);
      Joint j;
      j.name = jx.name;
      j.source_line = jx.element->GetLineNum();
      j.X_PJ = ToTransform(uj->parent_to_joint_origin_transform);
      if (IsMovable(jx.type)) {
        j.type = jx.type == "prismatic" ? JointType::kPrismatic : JointType::kRevolute;
        j.axis_J = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z).normalized();
        j.q_index = q_index_.at(jx.name);
        const XMLElement* limit = jx.element->FirstChildElement("limit");
        if (limit != nullptr && uj->limits) {
          if (jx.type != "continuous") {
            j.lower = uj->limits->lower;
            j.upper = uj->limits->upper;
          }
          if (limit->Attribute("velocity") != nullptr) j.velocity_limit = uj->limits->velocity;
          if (limit->Attribute("effort") != nullptr) j.effort_limit = uj->limits->effort;
        }
      }
      stack.push_back({jx.child_link, index, std::move(j)});
    }
  }
}

std::vector<VisualShape> UrdfReader::Shapes(const std::vector<std::shared_ptr<urdf::Visual>>* visuals,
                                            const std::vector<std::shared_ptr<urdf::Collision>>* collisions,
                                            const LinkXml& link) {
  std::vector<VisualShape> shapes;
  const char* kind = visuals != nullptr ? "visual" : "collision";
  const XMLElement* holder = link.element->FirstChildElement(kind);
  const std::size_t count = visuals != nullptr ? visuals->size() : collisions->size();
  for (std::size_t i = 0; i < count; ++i, holder = holder != nullptr ? holder->NextSiblingElement(kind) : nullptr) {
    const urdf::Pose& origin = visuals != nullptr ? (*visuals)[i]->origin : (*collisions)[i]->origin;
    const urdf::GeometrySharedPtr& geometry = visuals != nullptr ? (*visuals)[i]->geometry : (*collisions)[i]->geometry;
    if (!geometry) continue;
    VisualShape shape;
    shape.X_LG = ToTransform(origin);
    switch (geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(*geometry);
        shape.kind = VisualShape::Kind::kBox;
        shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
        shape.kind = VisualShape::Kind::kCylinder;
        shape.size = Eigen::Vector3d(cylinder.radius, cylinder.length, 0.0);
        break;
      }
      case urdf::Geometry::SPHERE: {
        shape.kind = VisualShape::Kind::kSphere;
        shape.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(*geometry).radius, 0.0, 0.0);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(*geometry);
        shape.kind = VisualShape::Kind::kMesh;
        shape.size = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
        shape.mesh_path = ResolveMesh(mesh.filename);
        break;
      }
    }
    if (visuals != nullptr && holder != nullptr) shape.rgba = VisualRgba(holder);
    shapes.push_back(std::move(shape));
  }
  return shapes;
}

Eigen::Vector4d UrdfReader::VisualRgba(const XMLElement* visual) const {
  const Eigen::Vector4d grey(0.7, 0.7, 0.7, 1.0);
  const XMLElement* material = visual->FirstChildElement("material");
  if (material == nullptr) return grey;
  if (const XMLElement* color = material->FirstChildElement("color")) {
    if (auto v = model_internal::ParseNumbers(color->Attribute("rgba") ? color->Attribute("rgba") : "");
        v && v->size() == 4) {
      return {(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
    }
  }
  if (const char* name = material->Attribute("name")) {
    if (const auto it = material_rgba_.find(name); it != material_rgba_.end()) return it->second;
  }
  return grey;
}

std::string UrdfReader::ResolveMesh(const std::string& filename) {
  std::error_code ec;
  const fs::path base_dir = fs::absolute(path_, ec).parent_path();
  constexpr std::string_view kPackage = "package://";
  constexpr std::string_view kFile = "file://";
  if (filename.starts_with(kFile)) return filename.substr(kFile.size());
  if (!filename.starts_with(kPackage)) {
    const fs::path file(filename);
    return file.is_absolute() ? filename : (base_dir / file).lexically_normal().string();
  }
  const std::string rest = filename.substr(kPackage.size());
  const std::size_t slash = rest.find('/');
  const std::string package = rest.substr(0, slash);
  const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  auto [it, inserted] = package_dirs_.emplace(package, fs::path());
  if (inserted) {
    for (fs::path dir = base_dir;; dir = dir.parent_path()) {
      if (dir.filename() == package) {
        it->second = dir;
        break;
      }
      if (fs::is_directory(dir / package, ec)) {
        it->second = dir / package;
        break;
      }
      if (dir == dir.parent_path()) break;
    }
    if (it->second.empty()) {
      report_.Note(0, "",
                   fmt::format("package '{}' is not a directory in or above {}: its mesh paths are kept "
                               "as written (package://{}/...)",
                               package, base_dir.string(), package));
    }
  }
  if (it->second.empty()) return filename;
  return (it->second / inside).lexically_normal().string();
}

void UrdfReader::AddSoles(RobotModel& model) {
  std::vector<model_internal::PlanarSurface> surfaces;
  if (!options_.sole_files.empty()) {
    for (const fs::path& file : options_.sole_files) {
      if (!model_internal::ReadRsdfFile(file, surfaces, report_.sink())) {
        report_.Error(0, "", fmt::format("the sole file {} could not be read (see above)", file.string()));
      }
    }
  } else {
    // Auto-found files are optional: their problems are warnings, and the boxes take over.
    model_internal::DowngradingSink downgrade(report_.sink());
    for (const fs::path& file : model_internal::FindRsdfFiles(path_, model.name)) {
      model_internal::ReadRsdfFile(file, surfaces, downgrade);
    }
  }
  model_internal::AddSolesFromSurfaces(surfaces, options_, model, report_.sink());
  const std::vector<NamedFrame> frames = model_internal::FramesOfMasslessLinks(model);
  AddSolesFromNamedFrames(frames, model, report_.path(), options_.supplied_soles, report_.sink());
  model_internal::AddSolesFromBoxes(options_, report_.path(), model, report_.sink());
}

}  // namespace

std::optional<RobotModel> LoadUrdfModel(const std::filesystem::path& path, const ModelLoadOptions& options,
                                        DiagnosticSink& sink) {
  return UrdfReader(path, options, sink).Load();
}

}  // namespace zmpkit
