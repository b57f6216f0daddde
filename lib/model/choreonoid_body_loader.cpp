// Choreonoid `.body` robot models (YAML, read with yaml-cpp). The semantics follow Choreonoid's
// own StdBodyLoader: links with `parent`, joints named after their link, a link's `translation`
// and `rotation` as its joint frame in the parent at q = 0 (the joint axis is in the link frame),
// angles in degrees unless `angleUnit: radian`, mass properties from the link's own keys and its
// RigidBody elements combined. model/choreonoid/ reads the values and the elements; this file
// builds the tree, the joint order and the soles.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "model/choreonoid/elements.h"
#include "model/choreonoid/yaml_values.h"
#include "zmpkit/model/loader.h"
#include "zmpkit/model/sole_geometry.h"

namespace zmpkit {

namespace {

using choreonoid::ElementReader;
using choreonoid::LineOf;
using choreonoid::LinkContents;
using choreonoid::MassPart;
using choreonoid::ValueReader;

// A `modelFile` wrapper may point to another .body; this bounds a chain of them.
constexpr int kMaxModelFileDepth = 4;

struct LinkRecord {
  YAML::Node node;
  std::string name;
  std::string parent;
  YAML::Node parent_node;
  std::string joint_name;
  Joint joint;
  int joint_id{-1};
  YAML::Node joint_id_node;
  MassPart mass;
  LinkContents contents;
};

// Top-level keys zmpkit reads; every other key gets a note saying it is not used.
const std::set<std::string> kTopKeys = {"format", "formatVersion", "format_version", "angleUnit", "angle_unit",
                                        "name", "rootLink", "root_link", "links", "foot_links", "footLinks"};
const std::set<std::string> kLinkKeys = {
    "name", "type", "parent", "joint_name", "jointName", "translation", "rotation", "joint_id", "jointId",
    "joint_type", "jointType", "joint_axis", "jointAxis", "joint_range", "jointRange", "max_joint_velocity",
    "maxJointVelocity", "joint_velocity_range", "jointVelocityRange", "mass", "center_of_mass", "centerOfMass",
    "inertia", "elements"};

class BodyBuilder {
 public:
  BodyBuilder(const std::filesystem::path& path, const ModelLoadOptions& options, DiagnosticSink& sink)
      : path_(path), options_(options), sink_(sink), reader_(path.string(), sink),
        elements_(reader_, path.parent_path()) {}

  std::optional<RobotModel> Build(const YAML::Node& root, int depth) {
    if (!root.IsMap()) {
      reader_.Error(root, "a .body file must be a YAML map with 'format: ChoreonoidBody' and 'links'");
      return std::nullopt;
    }
    const YAML::Node format = root["format"];
    if (!format) return LoadModelFile(root, depth);
    const std::optional<std::string> format_name = reader_.String(format, "format");
    if (!format_name) return std::nullopt;
    if (*format_name != "ChoreonoidBody") {
      reader_.Error(format, fmt::format("format is \"{}\"; a Choreonoid body file says 'format: ChoreonoidBody'",
                                        *format_name));
      return std::nullopt;
    }
    if (!ReadHeader(root)) return std::nullopt;
    NoteUnusedKeys(root, kTopKeys, "top-level key ");

    RobotModel model;
    model.source_path = path_.string();
    model.name = path_.stem().string();
    if (const YAML::Node name = root["name"]) {
      const std::optional<std::string> text = reader_.String(name, "name");
      if (!text) return std::nullopt;
      model.name = *text;
    }
    const YAML::Node links = root["links"];
    if (!links) {
      reader_.Error(root, "no 'links': a .body file lists its links under 'links:'");
      return std::nullopt;
    }
    if (!ReadLinks(links)) return std::nullopt;
    std::vector<std::size_t> order;
    if (!OrderLinks(root, order)) return std::nullopt;
    Assemble(order, model);
    if (!AssignCoordinates(order, model)) return std::nullopt;
    if (!DeriveSoles(root, order, model)) return std::nullopt;
    if (reader_.failed()) return std::nullopt;
    const std::string broken = CheckModelInvariants(model);
    if (!broken.empty()) {
      sink_.Error(path_.string(), 0, 0, fmt::format("the model read from this file is inconsistent: {}", broken));
      return std::nullopt;
    }
    return model;
  }

 private:
  // No `format`: Choreonoid reads `modelFile`, a model in another format, through its own loaders.
  std::optional<RobotModel> LoadModelFile(const YAML::Node& root, int depth) {
    const YAML::Node model_file = root["modelFile"];
    if (!model_file) {
      reader_.Error(root, "neither 'format: ChoreonoidBody' nor 'modelFile' is given; expected a Choreonoid body file");
      return std::nullopt;
    }
    const std::optional<std::string> text = reader_.String(model_file, "modelFile");
    if (!text) return std::nullopt;
    std::filesystem::path target(*text);
    if (target.is_relative()) target = path_.parent_path() / target;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(target, ec)) {
      reader_.Error(model_file, fmt::format("'modelFile' names '{}', which is not a readable file", target.string()));
      return std::nullopt;
    }
    if (depth >= kMaxModelFileDepth) {
      reader_.Error(model_file, fmt::format("'modelFile' chains more than {} files deep (a loop?)", kMaxModelFileDepth));
      return std::nullopt;
    }
    reader_.Note(model_file, fmt::format("this file wraps the model '{}' (modelFile): that file is loaded; the "
                                         "wrapper's other keys (linkInfo, ...) are not used",
                                         target.string()));
    return LoadRobotModel(target, options_, sink_);
  }

  bool ReadHeader(const YAML::Node& root) {
    double version = 1.0;
    if (const YAML::Node node = ValueReader::Find(root, {"format_version", "formatVersion"})) {
      const std::optional<double> value = reader_.Number(node, "formatVersion");
      if (!value) return false;
      version = *value;
      if (version >= 2.1) {
        reader_.Warning(node, fmt::format("formatVersion {} is newer than the 2.0 zmpkit knows; read as 2.0", version));
      }
    } else {
      reader_.Warning(root, "no 'formatVersion': read as 1.0 (Choreonoid's newer releases refuse a file without it)");
    }
    if (const YAML::Node unit = ValueReader::Find(root, {"angle_unit", "angleUnit"})) {
      const std::optional<std::string> text = reader_.String(unit, "angleUnit");
      if (!text) return false;
      if (*text == "radian") {
        reader_.set_degrees(false);
        if (version >= 2.0) {
          reader_.Warning(unit, "'angleUnit: radian' with formatVersion 2.0, which Choreonoid refuses; read in radians");
        }
      } else if (*text == "degree") {
        reader_.set_degrees(true);
      } else {
        reader_.Error(unit, fmt::format("angleUnit is \"{}\"; expected degree or radian", *text));
        return false;
      }
    }
    return true;
  }

  void NoteUnusedKeys(const YAML::Node& map, const std::set<std::string>& known, std::string_view what) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar() || known.count(key.Scalar())) continue;
      reader_.Note(key, fmt::format("{}'{}' is not used by zmpkit; ignored", what, key.Scalar()));
    }
  }

  bool ReadLinks(const YAML::Node& links) {
    if (links.IsSequence()) {
      if (links.size() == 0) {
        reader_.Error(links, "'links' is empty; expected at least the root link");
        return false;
      }
      for (const YAML::Node& link : links) {
        if (!ReadLinkNode(link, "")) return false;
      }
      return true;
    }
    if (links.IsMap()) {  // a map from node type to node, as Choreonoid also accepts
      for (auto it = links.begin(); it != links.end(); ++it) {
        const YAML::Node key = it->first;
        const YAML::Node link = it->second;
        const std::optional<std::string> type = reader_.String(key, "link type");
        if (!type || !ReadLinkNode(link, *type)) return false;
      }
      return true;
    }
    reader_.Error(links, "'links' must be a list of links");
    return false;
  }

  bool ReadLinkNode(const YAML::Node& node, const std::string& listed_type) {
    if (!node.IsMap()) {
      reader_.Error(node, "a link must be a map with 'name', 'parent', 'jointType', ...");
      return false;
    }
    std::string type = listed_type;
    if (const YAML::Node type_node = node["type"]) {
      const std::optional<std::string> text = reader_.String(type_node, "type");
      if (!text) return false;
      type = *text;
    }
    if (type == "Skip") {
      reader_.Note(node, "a Skip node in 'links': ignored, as Choreonoid does");
      return true;
    }
    if (!type.empty() && type != "Link") {
      reader_.Error(node, fmt::format("a {} node in 'links' is not read by zmpkit (Link nodes are): its links' "
                                      "kinematics are unknown; write them as Link nodes",
                                      type));
      return false;
    }
    LinkRecord record;
    record.node = node;
    record.joint.source_line = LineOf(node);
    if (const YAML::Node name = node["name"]) {
      const std::optional<std::string> text = reader_.String(name, "name");
      if (!text) return false;
      record.name = *text;
    } else {
      record.name = fmt::format("link{}", records_.size());
      reader_.Warning(node, fmt::format("link without 'name': named '{}'", record.name));
    }
    if (by_name_.count(record.name)) {
      reader_.Error(node["name"], fmt::format("link name '{}' is used twice (first at line {}); expected unique names",
                                              record.name, records_[by_name_[record.name]].joint.source_line));
      return false;
    }
    if (const YAML::Node parent = node["parent"]) {
      const std::optional<std::string> text = reader_.String(parent, "parent");
      if (!text) return false;
      record.parent = *text;
      record.parent_node = parent;
    }
    record.joint_name = record.name;
    if (const YAML::Node joint_name = ValueReader::Find(node, {"joint_name", "jointName"})) {
      const std::optional<std::string> text = reader_.String(joint_name, "jointName");
      if (!text) return false;
      record.joint_name = *text;
    }
    if (!ReadJoint(node, record) || !ReadMass(node, record)) return false;
    NoteUnusedKeys(node, kLinkKeys, fmt::format("link '{}': key ", record.name));
    by_name_[record.name] = records_.size();
    records_.push_back(std::move(record));
    return true;
  }

  bool ReadJoint(const YAML::Node& node, LinkRecord& record) {
    Joint& joint = record.joint;
    joint.name = record.joint_name;
    if (const YAML::Node translation = node["translation"]) {
      const std::optional<Eigen::Vector3d> p = reader_.Translation(translation);
      if (!p) return false;
      joint.X_PJ.p = *p;
    }
    if (const YAML::Node rotation = node["rotation"]) {
      const std::optional<Eigen::Matrix3d> R = reader_.Rotation(rotation);
      if (!R) return false;
      joint.X_PJ.R = *R;
    }
    if (const YAML::Node id = ValueReader::Find(node, {"joint_id", "jointId"})) {
      const std::optional<int> value = reader_.Integer(id, "jointId");
      if (!value) return false;
      record.joint_id = *value;
      record.joint_id_node = id;
    }
    joint.type = JointType::kFixed;  // Choreonoid's default
    if (const YAML::Node type = ValueReader::Find(node, {"joint_type", "jointType"})) {
      const std::optional<std::string> text = reader_.String(type, "jointType");
      if (!text) return false;
      if (*text == "revolute") {
        joint.type = JointType::kRevolute;
      } else if (*text == "prismatic" || *text == "slide") {
        joint.type = JointType::kPrismatic;
      } else if (*text == "free") {
        joint.type = JointType::kFree;
      } else if (*text == "fixed") {
        joint.type = JointType::kFixed;
      } else if (*text == "pseudoContinuousTrack" || *text == "pseudo_continuous_track") {
        reader_.Warning(type, fmt::format("joint '{}' is a pseudo continuous track, which does not move its link; "
                                          "read as fixed",
                                          joint.name));
      } else {
        reader_.Error(type, fmt::format("jointType \"{}\" of link '{}'; expected revolute, prismatic (or slide), "
                                        "fixed or free",
                                        *text, record.name));
        return false;
      }
    }
    if (const YAML::Node axis = ValueReader::Find(node, {"joint_axis", "jointAxis"})) {
      if (!ReadAxis(axis, record)) return false;
    }
    const bool revolute = joint.type == JointType::kRevolute;
    auto limit = [&](const YAML::Node& value, bool upper) -> std::optional<double> {
      if (value.IsScalar() && value.Scalar() == "unlimited") return kNoLimit;
      const std::optional<double> v = reader_.Number(value, "jointRange");
      if (!v) return std::nullopt;
      (void)upper;
      return revolute ? reader_.ToRadians(*v) : *v;
    };
    if (const YAML::Node range = ValueReader::Find(node, {"joint_range", "jointRange"})) {
      if (range.IsScalar()) {
        const std::optional<double> upper = limit(range, true);
        if (!upper) return false;
        joint.upper = *upper;
        joint.lower = -*upper;
      } else if (range.IsSequence() && range.size() == 2) {
        const std::optional<double> lower = limit(range[0], false);
        const std::optional<double> upper = limit(range[1], true);
        if (!lower || !upper) return false;
        joint.lower = *lower;
        joint.upper = *upper;
      } else {
        reader_.Error(range, "'jointRange' must be [lower, upper] or one value for +-value");
        return false;
      }
    }
    if (const YAML::Node velocity = ValueReader::Find(node, {"max_joint_velocity", "maxJointVelocity"})) {
      const std::optional<double> v = reader_.Number(velocity, "maxJointVelocity");
      if (!v) return false;
      joint.velocity_limit = std::abs(revolute ? reader_.ToRadians(*v) : *v);
    } else if (const YAML::Node range = ValueReader::Find(node, {"joint_velocity_range", "jointVelocityRange"})) {
      if (!range.IsSequence() || range.size() != 2) {
        reader_.Error(range, "'jointVelocityRange' must be [lower, upper]");
        return false;
      }
      const std::optional<double> lower = reader_.Number(range[0], "jointVelocityRange");
      const std::optional<double> upper = reader_.Number(range[1], "jointVelocityRange");
      if (!lower || !upper) return false;
      const double v = std::max(std::abs(*lower), std::abs(*upper));
      joint.velocity_limit = revolute ? reader_.ToRadians(v) : v;
    }
    return true;
  }

  bool ReadAxis(const YAML::Node& axis, LinkRecord& record) {
    Eigen::Vector3d a;
    if (axis.IsScalar()) {
      std::string symbol = axis.Scalar();
      for (char& c : symbol) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      const bool negative = symbol.starts_with("-");
      if (negative) symbol = symbol.substr(1);
      if (symbol == "X") a = Eigen::Vector3d::UnitX();
      else if (symbol == "Y") a = Eigen::Vector3d::UnitY();
      else if (symbol == "Z") a = Eigen::Vector3d::UnitZ();
      else {
        reader_.Error(axis, fmt::format("jointAxis \"{}\" of link '{}'; expected X, Y, Z, -X, -Y, -Z or [x, y, z]",
                                        axis.Scalar(), record.name));
        return false;
      }
      if (negative) a = -a;
    } else {
      const std::optional<Eigen::Vector3d> v = reader_.Vector3(axis, "jointAxis");
      if (!v) return false;
      a = *v;
    }
    const double norm = a.norm();
    if (!(norm > 1e-9)) {
      reader_.Error(axis, fmt::format("jointAxis of link '{}' is the zero vector; expected a direction", record.name));
      return false;
    }
    if (std::abs(norm - 1.0) > 1e-9) {
      reader_.Warning(axis, fmt::format("jointAxis of link '{}' has length {}; normalised", record.name, norm));
    }
    record.joint.axis_J = a / norm;
    return true;
  }

  bool ReadMass(const YAML::Node& node, LinkRecord& record) {
    if (const YAML::Node elements = node["elements"]) {
      elements_.Read(elements, record.contents);
      if (reader_.failed()) return false;
    }
    // The link's own keys are one more part, after its RigidBody elements (Choreonoid's rule).
    const YAML::Node com = ValueReader::Find(node, {"center_of_mass", "centerOfMass"});
    const YAML::Node mass = node["mass"];
    const YAML::Node inertia = node["inertia"];
    std::vector<MassPart> parts = record.contents.parts;
    if (com || mass || inertia) {
      MassPart own;
      if (com) {
        const std::optional<Eigen::Vector3d> c = reader_.Vector3(com, "centerOfMass");
        if (!c) return false;
        own.p_LC = *c;
      }
      if (mass) {
        const std::optional<double> m = reader_.Number(mass, "mass");
        if (!m) return false;
        if (*m < 0) {
          reader_.Error(mass, fmt::format("mass {} kg of link '{}' is negative; expected a mass >= 0", *m, record.name));
          return false;
        }
        own.mass = *m;
      }
      if (inertia) {
        const std::optional<Eigen::Matrix3d> I = reader_.Inertia(inertia);
        if (!I) return false;
        own.I_C_L = *I;
      }
      parts.push_back(own);
    }
    record.mass = choreonoid::CombineMassParts(parts);
    const Eigen::Matrix3d& I = record.mass.I_C_L;
    const double asymmetry = (I - I.transpose()).cwiseAbs().maxCoeff();
    if (asymmetry > 1e-9 * std::max(1.0, I.cwiseAbs().maxCoeff())) {
      reader_.Warning(inertia ? inertia : node, fmt::format("the inertia of link '{}' is not symmetric (by {}); its "
                                                            "symmetric part is used",
                                                            record.name, asymmetry));
    }
    record.mass.I_C_L = 0.5 * (I + I.transpose());
    if (record.mass.mass == 0.0 && record.mass.I_C_L.isZero() && inertia && !I.isZero()) {
      reader_.Note(inertia, fmt::format("link '{}' has an inertia but no mass: both are zero, as in Choreonoid",
                                        record.name));
    }
    return true;
  }

  // Parents first: depth-first from the root, children in file order.
  bool OrderLinks(const YAML::Node& root_node, std::vector<std::size_t>& order) {
    std::size_t root = 0;
    if (const YAML::Node name = ValueReader::Find(root_node, {"root_link", "rootLink"})) {
      const std::optional<std::string> text = reader_.String(name, "rootLink");
      if (!text) return false;
      const auto it = by_name_.find(*text);
      if (it == by_name_.end()) {
        reader_.Error(name, fmt::format("rootLink '{}' is not a link of this file", *text));
        return false;
      }
      root = it->second;
    }
    std::vector<std::vector<std::size_t>> children(records_.size());
    for (std::size_t i = 0; i < records_.size(); ++i) {
      LinkRecord& record = records_[i];
      if (i == root) {
        if (!record.parent.empty()) {
          reader_.Warning(record.parent_node, fmt::format("the root link '{}' has a parent '{}'; ignored",
                                                          record.name, record.parent));
        }
        continue;
      }
      if (record.parent.empty()) {
        reader_.Error(record.node, fmt::format("link '{}' has no 'parent'; add 'parent: <link name>' (only the root "
                                               "link '{}' has none)",
                                               record.name, records_[root].name));
        return false;
      }
      const auto it = by_name_.find(record.parent);
      if (it == by_name_.end()) {
        reader_.Error(record.parent_node, fmt::format("parent '{}' of link '{}' is not a link of this file",
                                                      record.parent, record.name));
        return false;
      }
      children[it->second].push_back(i);
    }
    std::vector<std::size_t> stack = {root};
    std::vector<bool> seen(records_.size(), false);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      seen[i] = true;
      order.push_back(i);
      for (auto it = children[i].rbegin(); it != children[i].rend(); ++it) stack.push_back(*it);
    }
    for (std::size_t i = 0; i < records_.size(); ++i) {
      if (!seen[i]) {
        reader_.Error(records_[i].node, fmt::format("link '{}' does not reach the root link '{}' through its "
                                                    "parents (a cycle?)",
                                                    records_[i].name, records_[root].name));
        return false;
      }
    }
    return true;
  }

  void Assemble(const std::vector<std::size_t>& order, RobotModel& model) {
    std::vector<int> index_of(records_.size(), -1);
    std::set<std::string> joint_names;
    for (std::size_t k = 0; k < order.size(); ++k) {
      LinkRecord& record = records_[order[k]];
      index_of[order[k]] = static_cast<int>(k);
      Link link;
      link.name = record.name;
      link.parent = k == 0 ? -1 : index_of[by_name_[record.parent]];
      link.joint = record.joint;
      if (k == 0 && link.joint.type != JointType::kFree && link.joint.type != JointType::kFixed) {
        reader_.Warning(record.node, fmt::format("the root link '{}' has a {} joint, which has nothing to move "
                                                 "against; read as fixed",
                                                 record.name, ToString(link.joint.type)));
        link.joint.type = JointType::kFixed;
      }
      if (k > 0 && link.joint.type == JointType::kFree) {
        reader_.Error(record.node, fmt::format("link '{}' has a free joint, which zmpkit allows only on the root link "
                                               "(its pose would not follow from the joint positions); give it a "
                                               "revolute, prismatic or fixed joint",
                                               record.name));
      }
      if (!joint_names.insert(link.joint.name).second) {
        reader_.Error(record.node, fmt::format("joint name '{}' is used twice; expected unique joint names",
                                               link.joint.name));
      }
      link.mass = record.mass.mass;
      link.p_LLcom = record.mass.p_LC;
      link.I_Lcom_L = record.mass.I_C_L;
      link.visuals = record.contents.visuals;
      link.collisions = record.contents.collisions;
      for (Sensor sensor : record.contents.sensors) {
        sensor.link = static_cast<int>(k);
        model.sensors.push_back(std::move(sensor));
      }
      model.links.push_back(std::move(link));
    }
  }

  // q: the moving joints with a jointId in id order, then those without one in file order.
  bool AssignCoordinates(const std::vector<std::size_t>& order, RobotModel& model) {
    std::map<int, std::size_t> first_with_id;
    std::vector<std::pair<long, std::size_t>> moving;  // (sort key, link index)
    std::vector<std::size_t> unnumbered;
    std::string unnumbered_names;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const LinkRecord& record = records_[order[k]];
      const JointType type = model.links[k].joint.type;
      const bool moves = type == JointType::kRevolute || type == JointType::kPrismatic;
      if (record.joint_id >= 0) {
        if (const auto it = first_with_id.find(record.joint_id); it != first_with_id.end()) {
          reader_.Warning(record.joint_id_node, fmt::format("jointId {} of link '{}' is also the id of link '{}'; "
                                                            "the two keep their file order in q",
                                                            record.joint_id, record.name, model.links[it->second].name));
        } else {
          first_with_id[record.joint_id] = k;
        }
        if (!moves) {
          reader_.Note(record.joint_id_node, fmt::format("link '{}' has jointId {} but a {} joint: it takes no "
                                                         "coordinate in q",
                                                         record.name, record.joint_id, ToString(type)));
          continue;
        }
      }
      if (!moves) continue;
      if (record.joint_id >= 0) {
        moving.emplace_back(record.joint_id, k);
      } else {
        unnumbered.push_back(k);
        unnumbered_names += fmt::format("{}{}", unnumbered_names.empty() ? "" : ", ", record.name);
      }
    }
    std::stable_sort(moving.begin(), moving.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (!unnumbered.empty() && !moving.empty()) {
      sink_.Warning(path_.string(), 0, 0,
                    fmt::format("moving joints without a jointId ({}) take the q indices after the numbered ones, in "
                                "file order",
                                unnumbered_names));
    }
    int q = 0;
    bool renumbered = false;
    for (const auto& [id, k] : moving) {
      renumbered = renumbered || id != q;
      model.links[k].joint.q_index = q++;
    }
    for (const std::size_t k : unnumbered) model.links[k].joint.q_index = q++;
    if (renumbered) {
      sink_.Warning(path_.string(), 0, 0,
                    "the jointIds of the moving joints are not 0..n-1; q follows their order, so some q indices "
                    "differ from the jointIds");
    }
    return !reader_.failed();
  }

  bool DeriveSoles(const YAML::Node& root, const std::vector<std::size_t>& order, RobotModel& model) {
    std::vector<int> feet;
    auto add = [&](int link) {
      if (link >= 0 && std::find(feet.begin(), feet.end(), link) == feet.end()) feet.push_back(link);
    };
    std::string how;
    if (!options_.foot_links.empty()) {
      for (const std::string& name : options_.foot_links) {
        int link = model.FindLink(name);
        if (link < 0) link = model.FindJoint(name);
        if (link < 0) {
          sink_.Error(path_.string(), 0, 0,
                      fmt::format("foot link '{}' (from the load options) is not a link of model '{}'", name, model.name));
          return false;
        }
        add(link);
      }
      how = "the foot-link option";
    } else if (const YAML::Node listed = ValueReader::Find(root, {"foot_links", "footLinks"})) {
      // Choreonoid's LeggedBodyHelper reads `foot_links: [ { link: NAME, sole_center: [...] } ]`.
      if (!listed.IsSequence()) {
        reader_.Warning(listed, "'foot_links' is not a list of { link: NAME }; feet are found from the force sensors");
      } else {
        for (const YAML::Node& entry : listed) {
          const YAML::Node name = entry.IsMap() ? entry["link"] : entry;
          if (!name || !name.IsScalar()) {
            reader_.Warning(entry, "a 'foot_links' entry without 'link: NAME'; skipped");
            continue;
          }
          const int link = model.FindLink(name.Scalar());
          if (link < 0) {
            reader_.Warning(name, fmt::format("foot link '{}' is not a link of this file; skipped", name.Scalar()));
            continue;
          }
          add(link);
        }
      }
      how = "foot_links";
    }
    if (feet.empty()) {
      for (const Sensor& sensor : model.sensors) {
        if (sensor.type == Sensor::Type::kForceTorque) add(sensor.link);
      }
      how = "the links with force sensors";
    }
    const std::vector<RigidTransform> X_WL = ZeroPoses(model);
    for (const int foot : feet) {
      const auto i = static_cast<std::size_t>(foot);
      const Link& link = model.links[i];
      const double y = X_WL[i].p.y();
      std::string side = y > 1e-9 ? "left" : y < -1e-9 ? "right" : link.name;
      if (std::any_of(model.soles.begin(), model.soles.end(), [&](const Sole& s) { return s.name == side; })) {
        side = link.name;
      }
      const LinkContents& contents = records_[order[i]].contents;
      bool from_collisions = false;
      std::optional<Sole> sole = SoleFromLowestBox(foot, link.visuals, side);
      if (!sole) {
        sole = SoleFromLowestBox(foot, link.collisions, side);
        from_collisions = true;
      }
      if (!sole) {
        sink_.Warning(path_.string(), link.joint.source_line, 0,
                      fmt::format("foot link '{}' (from {}) has no box aligned with its frame, so no sole is derived "
                                  "for it (the ZMP checks need one per foot; --foot-link names other feet)",
                                  link.name, how));
        continue;
      }
      const std::vector<VisualShape>& shapes = from_collisions ? link.collisions : link.visuals;
      const std::vector<int>& lines = from_collisions ? contents.collision_lines : contents.visual_lines;
      const std::size_t box = SourceBox(shapes, *sole);
      sole->origin = fmt::format("lowest box of link {} ({}:{})", link.name, path_.string(),
                                 box < lines.size() ? lines[box] : 0);
      model.soles.push_back(std::move(*sole));
    }
    return true;
  }

  static std::vector<RigidTransform> ZeroPoses(const RobotModel& model) {
    std::vector<RigidTransform> X_WL(model.links.size());
    for (std::size_t i = 0; i < model.links.size(); ++i) {
      const Link& link = model.links[i];
      const RigidTransform X_PL = link.joint.X_PJ * link.joint.X_JL;
      X_WL[i] = link.parent < 0 ? X_PL : X_WL[static_cast<std::size_t>(link.parent)] * X_PL;
    }
    return X_WL;
  }

  // The box whose bottom centre is the sole frame's origin.
  static std::size_t SourceBox(const std::vector<VisualShape>& shapes, const Sole& sole) {
    std::size_t best = 0;
    double best_distance = INFINITY;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      if (shapes[i].kind != VisualShape::Kind::kBox) continue;
      const Eigen::Vector3d half_L = shapes[i].X_LG.R.cwiseAbs() * (shapes[i].size / 2.0);
      const double distance = (shapes[i].X_LG.p - Eigen::Vector3d(0, 0, half_L.z()) - sole.X_LF.p).norm();
      if (distance < best_distance) {
        best_distance = distance;
        best = i;
      }
    }
    return best;
  }

  std::filesystem::path path_;
  const ModelLoadOptions& options_;
  DiagnosticSink& sink_;
  ValueReader reader_;
  ElementReader elements_;
  std::vector<LinkRecord> records_;
  std::map<std::string, std::size_t> by_name_;
};

thread_local int model_file_depth = 0;  // modelFile wrappers being loaded on this thread

}  // namespace

std::optional<RobotModel> LoadChoreonoidBodyModel(const std::filesystem::path& path, const ModelLoadOptions& options,
                                                  DiagnosticSink& sink) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    sink.Error(path.string(), 0, 0, "cannot open the model file (does it exist, is it readable?)");
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    sink.Error(path.string(), e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0,
               fmt::format("not valid YAML: {}", e.msg));
    return std::nullopt;
  }
  struct DepthGuard {
    DepthGuard() { ++model_file_depth; }
    ~DepthGuard() { --model_file_depth; }
  } guard;
  try {
    BodyBuilder builder(path, options, sink);
    return builder.Build(root, model_file_depth - 1);
  } catch (const YAML::Exception& e) {
    sink.Error(path.string(), e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0,
               fmt::format("unexpected structure: {}", e.msg));
    return std::nullopt;
  }
}

}  // namespace zmpkit
