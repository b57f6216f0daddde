// The SDF loader: libsdformat (12, Debian's libsdformat-dev) reads and checks the file and resolves
// every pose (`relative_to`, <frame>, nested models, joint poses in the child frame); this file
// turns its DOM into a RobotModel. libsdformat also reads a URDF given to it (converting it, with
// fixed joints lumped): the tests use that as an oracle of the URDF loader.
//
// Choices where SDF leaves room, in the order a reader meets them:
//
//  - What libsdformat refuses is an error at the file and line it names; what it prints on its
//    console while loading (deprecations, URDF conversion remarks) is a warning (its "errors"
//    too: it loaded the model anyway). A file holding a <world> gives its first model, with a
//    note naming the others; several top-level models outside a world are refused by libsdformat.
//  - Nested models are flattened: links and joints are named with their scope (`arm::upper`).
//    q follows the document order of the movable joints, a model's own joints before those of
//    its nested models (depth first): the DOM does not keep how the two interleave in the text.
//  - Every pose is resolved into the top model's frame at the zero configuration (libsdformat's
//    SemanticPose), then X_PJ = X_MP⁻¹·X_MJ and X_JL = X_MJ⁻¹·X_MC: SDF puts the joint frame in
//    the child link by default, so X_JL is not identity in general.
//  - The base: the one link that is no joint's child. With no joint to `world` it floats (kFree
//    at identity: the trial gives its pose; a non-identity model <pose> is a note). A fixed joint
//    from `world`, or a <static> model, welds it (kFixed at its pose in the world). A movable joint
//    from `world` gets a massless root link "world" (kFixed at identity). A canonical link other
//    than the tree's root is a note.
//  - Joint types: revolute, prismatic, fixed as they are; continuous = revolute without limits;
//    universal and revolute2 = two revolute joints `<name>_axis1` (about <axis>) and
//    `<name>_axis2` (about <axis2>, carried by the first) with a massless link between them;
//    ball = three revolute joints `<name>_x`, `_y`, `_z` about the joint frame's axes (a note says
//    so: a log must give those three angles); gearbox couples two joints and is no tree edge (a
//    note); screw couples rotation and translation, which zmpkit cannot express (an error: write
//    it as a revolute or a prismatic joint). A revolute or prismatic joint whose limits are equal
//    is fixed at that position (a note): libsdformat writes the URDF fixed joints it keeps
//    (<disableFixedJointLumping>) as revolute joints with limits 0 0. Limits at ±1e16 (SDF's
//    defaults) and negative or infinite effort/velocity limits are "none" (NaN).
//  - Errors where the tree cannot be known: a link that is the child of two joints (a loop),
//    links not joined to the base (several free bodies), several joints to `world`.
//  - Inertials: mass, the CoM (<inertial><pose>), the inertia rotated from the inertial frame into
//    the link frame. A link without <inertial> gets SDF's default (1 kg, unit inertia), which
//    libsdformat gives silently: a warning names such links, as it is rarely meant.
//  - Shapes: box, sphere, cylinder, capsule, mesh (file://, relative to the file that holds it,
//    absolute; model://name/... and package://name/... from a directory `name` in or above the
//    file's directory, else kept as written with a note); planes, ellipsoids and heightmaps are
//    skipped with one note. Colours: the visual's diffuse material colour, else grey.
//  - Sensors: force_torque on a joint is mounted on the joint's child link at the sensor's pose
//    (the joint frame unless its <pose> says); its orientation follows <frame>: child (SDF's
//    default) = the child link's axes, sensor = the sensor pose's axes, parent = the parent link's
//    axes at q = 0 (exact only when the joint is fixed; a warning otherwise). zmpkit reads a logged
//    wrench as the one on the child side (SDF's default <measure_direction> child_to_parent, the
//    foot pushing on the shin, which is the floor's push on the foot); parent_to_child gets a
//    warning: such logs must be negated. A force_torque sensor on a link sits at its pose in the
//    link. Other sensor kinds (cameras, IMUs, ...) are skipped with one note.
//  - Soles: the rsdf files of ModelLoadOptions::sole_files when given, else the foot links' lowest
//    collision (then visual) box, as for URDF (sole_support.h).

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sdf/sdf.hh>

#include "model/sdf/console_capture.h"
#include "model/urdf/sole_support.h"
#include "model/urdf/xml_support.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;
using model_internal::XmlReport;

constexpr double kSdfNoLimit = 1e16;  // SDF's default <lower>/<upper>: "no limit"

RigidTransform ToTransform(const ignition::math::Pose3d& pose) {
  const ignition::math::Quaterniond& q = pose.Rot();
  return {Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized().toRotationMatrix(),
          Eigen::Vector3d(pose.Pos().X(), pose.Pos().Y(), pose.Pos().Z())};
}

int LineOf(const sdf::ElementPtr& element) {
  return element != nullptr ? element->LineNumber().value_or(0) : 0;
}

std::string ErrorText(const sdf::Errors& errors) {
  std::vector<std::string> texts;
  for (const sdf::Error& e : errors) texts.push_back(e.Message());
  return fmt::format("{}", fmt::join(texts, "; "));
}

// One link of the flattened model.
struct Body {
  std::string name;  // scoped: outer::inner::link
  const sdf::Link* link{nullptr};
  RigidTransform X_ML;  // in the top model's frame
  int line{0};
  int parent_joint{-1};
  std::vector<int> child_joints;  // document order
};

// One joint of the flattened model.
struct JointEntry {
  std::string name;
  const sdf::Joint* joint{nullptr};
  std::string parent;  // scoped body name, or "world"
  std::string child;
  std::string scope;    // "" or "outer::inner::": the model the joint is written in
  RigidTransform X_MJ;  // the joint frame in the top model's frame at q = 0
  int line{0};
  int parent_body{-1};
  int child_body{-1};
};

// One single-axis piece of an SDF joint (a universal joint gives two).
struct Segment {
  std::string name;
  JointType type{JointType::kFixed};
  Eigen::Vector3d axis_J{Eigen::Vector3d::UnitZ()};
  double lower{kNoLimit};
  double upper{kNoLimit};
  double velocity_limit{kNoLimit};
  double effort_limit{kNoLimit};
  double locked_at{0.0};  // kFixed from a revolute/prismatic joint whose limits are equal
};

class SdfReader {
 public:
  SdfReader(const fs::path& path, const ModelLoadOptions& options, DiagnosticSink& sink)
      : path_(path), options_(options), report_(path.string(), sink) {}

  std::optional<RobotModel> Load();

 private:
  void IndexNames(const tinyxml2::XMLElement* element);
  int LineOfNamedThing(const std::string& message) const;
  void ReportLoadErrors(const sdf::Errors& errors);
  void ReportConsole(const model_internal::SdfConsoleCapture& capture);
  std::optional<RobotModel> Read(const sdf::Root& root);
  const sdf::Model* ChooseModel(const sdf::Root& root, RigidTransform& X_WM);
  void Collect(const sdf::Model& model, const std::string& scope, const RigidTransform& X_TM);
  bool LinkJoints();
  std::optional<std::vector<Segment>> Segments(const JointEntry& entry);
  bool Build(const sdf::Model& top, const RigidTransform& X_WM, RobotModel& model);
  void AddBody(int body, int parent, Joint joint, RobotModel& model);
  void AddLinkContents(const Body& body, Link& link);
  std::vector<VisualShape> Shapes(const Body& body, bool visuals);
  std::string ResolveMesh(const sdf::Mesh& mesh);
  void AddSensors(RobotModel& model);
  std::optional<RigidTransform> JointSensorPose(const JointEntry& entry, const sdf::Sensor& sensor, int line);
  void AddSoles(RobotModel& model);

  fs::path path_;
  const ModelLoadOptions& options_;
  XmlReport report_;
  std::map<std::string, int, std::less<>> name_lines_;  // name attribute -> line of its first element
  std::vector<Body> bodies_;
  std::vector<JointEntry> joints_;
  std::map<std::string, int, std::less<>> body_index_;
  std::map<std::string, int, std::less<>> q_index_;  // segment name -> q
  std::map<int, std::vector<Segment>> segments_;     // joint index -> its pieces
  std::map<std::string, fs::path> search_dirs_;      // model:// and package:// names; empty = not found
  std::vector<std::string> skipped_shapes_;
  std::vector<std::string> default_inertials_;
  std::vector<std::string> locked_joints_;
  std::size_t console_reported_{0};  // libsdformat console messages already reported
};

std::optional<RobotModel> SdfReader::Load() {
  // tinyxml2 first: it says where XML is broken (libsdformat only that it is), and its lines
  // place libsdformat's errors, which name things but seldom give a line.
  const auto text = model_internal::ReadTextFile(path_, report_.path(), report_.sink());
  if (!text) return std::nullopt;
  tinyxml2::XMLDocument doc;
  if (!model_internal::ParseXml(*text, report_.path(), "an SDF <sdf> document", doc, report_.sink())) {
    return std::nullopt;
  }
  IndexNames(doc.RootElement());

  // The capture spans every libsdformat call, not only Load: resolving poses may print too.
  model_internal::SdfConsoleCapture capture;
  sdf::Root root;
  const sdf::Errors errors = root.Load(path_.string());
  ReportConsole(capture);
  ReportLoadErrors(errors);
  if (report_.errors() > 0) return std::nullopt;
  std::optional<RobotModel> model = Read(root);
  ReportConsole(capture);
  if (report_.errors() > 0) return std::nullopt;
  return model;
}

void SdfReader::ReportConsole(const model_internal::SdfConsoleCapture& capture) {
  const std::vector<model_internal::SdfConsoleCapture::Message> messages = capture.messages();
  for (std::size_t i = console_reported_; i < messages.size(); ++i) {
    report_.Warning(LineOfNamedThing(messages[i].text), "",
                    fmt::format("libsdformat{}: {}", messages[i].error ? " (error)" : "", messages[i].text));
  }
  console_reported_ = messages.size();
}

std::optional<RobotModel> SdfReader::Read(const sdf::Root& root) {
  RigidTransform X_WM;
  const sdf::Model* top = ChooseModel(root, X_WM);
  if (top == nullptr) return std::nullopt;
  Collect(*top, "", RigidTransform::Identity());
  if (report_.errors() > 0) return std::nullopt;
  if (bodies_.empty()) {
    report_.Error(LineOf(top->Element()), "",
                  fmt::format("model '{}' has no <link>; expected at least one link", top->Name()));
    return std::nullopt;
  }
  if (!LinkJoints()) return std::nullopt;

  RobotModel model;
  model.name = top->Name();
  model.source_path = report_.path();
  if (!Build(*top, X_WM, model)) return std::nullopt;
  AddSensors(model);
  AddSoles(model);
  if (!skipped_shapes_.empty()) {
    report_.Note(0, "",
                 fmt::format("{} shape{} of kinds zmpkit does not draw (plane, ellipsoid, heightmap) skipped: {}",
                             skipped_shapes_.size(), skipped_shapes_.size() == 1 ? "" : "s",
                             fmt::join(skipped_shapes_, ", ")));
  }
  if (report_.errors() > 0) return std::nullopt;
  return model;
}

void SdfReader::IndexNames(const tinyxml2::XMLElement* element) {
  for (; element != nullptr; element = element->NextSiblingElement()) {
    if (const char* name = element->Attribute("name")) name_lines_.emplace(name, element->GetLineNum());
    IndexNames(element->FirstChildElement());
  }
}

int SdfReader::LineOfNamedThing(const std::string& message) const {
  // libsdformat names things as [name] or [model::name]; the first it names that the file
  // holds gives the line.
  for (std::size_t start = message.find('['); start != std::string::npos; start = message.find('[', start + 1)) {
    const std::size_t end = message.find(']', start + 1);
    if (end == std::string::npos) break;
    std::string name = message.substr(start + 1, end - start - 1);
    if (const std::size_t scope = name.rfind("::"); scope != std::string::npos) name = name.substr(scope + 2);
    if (const auto it = name_lines_.find(name); it != name_lines_.end()) return it->second;
  }
  return 0;
}

void SdfReader::ReportLoadErrors(const sdf::Errors& errors) {
  for (const sdf::Error& error : errors) {
    // libsdformat names the file only when it is another one (an <include>d model).
    const std::string file = error.FilePath().value_or("");
    std::string message = "libsdformat: " + error.Message();
    if (!file.empty() && fs::path(file) != path_ && fs::path(file).filename() != path_.filename()) {
      message += fmt::format(" (in {}:{})", file, error.LineNumber().value_or(0));
      report_.Error(0, "", message);
    } else {
      const int line = error.LineNumber().value_or(0);
      report_.Error(line > 0 ? line : LineOfNamedThing(error.Message()), "", message);
    }
  }
}

const sdf::Model* SdfReader::ChooseModel(const sdf::Root& root, RigidTransform& X_WM) {
  if (const sdf::Model* model = root.Model()) {
    X_WM = ToTransform(model->RawPose());
    return model;
  }
  for (uint64_t w = 0; w < root.WorldCount(); ++w) {
    const sdf::World* world = root.WorldByIndex(w);
    if (world->ModelCount() == 0) continue;
    const sdf::Model* model = world->ModelByIndex(0);
    ignition::math::Pose3d pose = model->RawPose();
    if (const sdf::Errors e = model->SemanticPose().Resolve(pose, "world"); !e.empty()) {
      report_.Warning(LineOf(model->Element()), model->Name(),
                      fmt::format("the pose of model '{}' in world '{}' could not be resolved ({}); its raw "
                                  "<pose> is used",
                                  model->Name(), world->Name(), ErrorText(e)));
      pose = model->RawPose();
    }
    X_WM = ToTransform(pose);
    std::vector<std::string> others;
    for (uint64_t m = 1; m < world->ModelCount(); ++m) others.push_back(world->ModelByIndex(m)->Name());
    for (uint64_t v = w + 1; v < root.WorldCount(); ++v) {
      for (uint64_t m = 0; m < root.WorldByIndex(v)->ModelCount(); ++m) {
        others.push_back(root.WorldByIndex(v)->ModelByIndex(m)->Name());
      }
    }
    report_.Note(LineOf(model->Element()), model->Name(),
                 others.empty()
                     ? fmt::format("world '{}': its model '{}' is loaded", world->Name(), model->Name())
                     : fmt::format("world '{}': its first model '{}' is loaded; the other models ({}) are not",
                                   world->Name(), model->Name(), fmt::join(others, ", ")));
    return model;
  }
  report_.Error(0, "",
                "the file has no <model> (neither at the top nor in a <world>); expected an SDF <model> "
                "of the robot");
  return nullptr;
}

void SdfReader::Collect(const sdf::Model& model, const std::string& scope, const RigidTransform& X_TM) {
  for (uint64_t i = 0; i < model.LinkCount(); ++i) {
    const sdf::Link* link = model.LinkByIndex(i);
    ignition::math::Pose3d pose;
    Body body;
    body.name = scope + link->Name();
    body.link = link;
    body.line = LineOf(link->Element());
    if (const sdf::Errors e = link->SemanticPose().Resolve(pose, "__model__"); !e.empty()) {
      report_.Error(body.line, body.name,
                    fmt::format("the pose of link '{}' cannot be resolved: {}", body.name, ErrorText(e)));
      continue;
    }
    body.X_ML = X_TM * ToTransform(pose);
    body_index_.emplace(body.name, static_cast<int>(bodies_.size()));
    bodies_.push_back(std::move(body));
  }
  for (uint64_t i = 0; i < model.JointCount(); ++i) {
    const sdf::Joint* joint = model.JointByIndex(i);
    JointEntry entry;
    entry.name = scope + joint->Name();
    entry.joint = joint;
    entry.line = LineOf(joint->Element());
    // Parents and children may name frames: libsdformat resolves them to the links they are
    // attached to, named within this model's scope.
    std::string parent = joint->ParentLinkName();
    std::string child;
    sdf::Errors e = joint->ResolveChildLink(child);
    if (parent != "world") {
      const sdf::Errors pe = joint->ResolveParentLink(parent);
      e.insert(e.end(), pe.begin(), pe.end());
    }
    ignition::math::Pose3d pose;
    const sdf::Errors poses = joint->SemanticPose().Resolve(pose, "__model__");
    e.insert(e.end(), poses.begin(), poses.end());
    if (!e.empty()) {
      report_.Error(entry.line, entry.name,
                    fmt::format("joint '{}' cannot be resolved: {}", entry.name, ErrorText(e)));
      continue;
    }
    entry.parent = parent == "world" ? parent : scope + parent;
    entry.child = scope + child;
    entry.X_MJ = X_TM * ToTransform(pose);
    entry.scope = scope;
    joints_.push_back(std::move(entry));
  }
  for (uint64_t i = 0; i < model.ModelCount(); ++i) {
    const sdf::Model* nested = model.ModelByIndex(i);
    ignition::math::Pose3d pose;
    if (const sdf::Errors e = nested->SemanticPose().Resolve(pose, "__model__"); !e.empty()) {
      report_.Error(LineOf(nested->Element()), nested->Name(),
                    fmt::format("the pose of nested model '{}{}' cannot be resolved: {}", scope, nested->Name(),
                                ErrorText(e)));
      continue;
    }
    Collect(*nested, scope + nested->Name() + "::", X_TM * ToTransform(pose));
  }
}

bool SdfReader::LinkJoints() {
  std::vector<std::string> gearboxes;
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
    JointEntry& joint = joints_[j];
    if (joint.joint->Type() == sdf::JointType::GEARBOX) {
      gearboxes.push_back(joint.name);
      continue;
    }
    const auto child = body_index_.find(joint.child);
    if (child == body_index_.end()) {
      report_.Error(joint.line, joint.name,
                    fmt::format("joint '{}': child '{}' is not a link of the model; expected the name of a <link>",
                                joint.name, joint.child));
      continue;
    }
    joint.child_body = child->second;
    if (joint.parent != "world") {
      const auto parent = body_index_.find(joint.parent);
      if (parent == body_index_.end()) {
        report_.Error(joint.line, joint.name,
                      fmt::format("joint '{}': parent '{}' is not a link of the model; expected the name of a "
                                  "<link> or 'world'",
                                  joint.name, joint.parent));
        continue;
      }
      joint.parent_body = parent->second;
    }
    Body& body = bodies_[joint.child_body];
    if (body.parent_joint >= 0) {
      const JointEntry& first = joints_[body.parent_joint];
      report_.Error(joint.line, joint.name,
                    fmt::format("link '{}' is the child of two joints, '{}' (line {}) and '{}': a kinematic "
                                "loop, which zmpkit cannot model; expected one parent joint per link (remove "
                                "one of them, or make it a gearbox)",
                                body.name, first.name, first.line, joint.name));
      continue;
    }
    body.parent_joint = j;
    if (joint.parent_body >= 0) bodies_[joint.parent_body].child_joints.push_back(j);
  }
  if (!gearboxes.empty()) {
    report_.Note(0, "",
                 fmt::format("gearbox joint{} {} couple{} two joints and are not part of the kinematic tree: "
                             "not loaded",
                             gearboxes.size() == 1 ? "" : "s", fmt::join(gearboxes, ", "),
                             gearboxes.size() == 1 ? "s" : ""));
  }
  if (report_.errors() > 0) return false;

  std::vector<int> world_joints;
  std::vector<int> roots;
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
    if (joints_[j].child_body >= 0 && joints_[j].parent == "world") world_joints.push_back(j);
  }
  if (world_joints.size() > 1) {
    std::vector<std::string> names;
    for (const int j : world_joints) names.push_back(fmt::format("'{}' (line {})", joints_[j].name, joints_[j].line));
    report_.Error(joints_[world_joints[1]].line, joints_[world_joints[1]].name,
                  fmt::format("{} joints have 'world' as parent: {}; expected at most one (the base's): the "
                              "others close a loop through the world",
                              world_joints.size(), fmt::join(names, ", ")));
    return false;
  }
  for (int b = 0; b < static_cast<int>(bodies_.size()); ++b) {
    if (bodies_[b].parent_joint < 0) roots.push_back(b);
  }
  if (roots.size() > 1) {
    std::vector<std::string> names;
    for (const int r : roots) names.push_back(fmt::format("'{}' (line {})", bodies_[r].name, bodies_[r].line));
    report_.Error(bodies_[roots[1]].line, bodies_[roots[1]].name,
                  fmt::format("{} links are no joint's child: {}; expected one tree of links: join each of "
                              "them to the others by a joint (a fixed joint if they are welded together)",
                              roots.size(), fmt::join(names, ", ")));
    return false;
  }
  if (roots.empty() && world_joints.empty()) {
    report_.Error(joints_.empty() ? 0 : joints_.front().line, "",
                  "every link is some joint's child: the joints form a loop; expected one base link that no "
                  "joint moves");
    return false;
  }
  // Every link must hang from the base: those that do not lie on (or hang from) a loop.
  std::vector<bool> reached(bodies_.size(), false);
  std::vector<int> stack = roots;
  if (!world_joints.empty()) stack.push_back(joints_[world_joints[0]].child_body);
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    if (reached[b]) continue;
    reached[b] = true;
    for (const int j : bodies_[b].child_joints) stack.push_back(joints_[j].child_body);
  }
  for (int b = 0; b < static_cast<int>(bodies_.size()); ++b) {
    if (reached[b]) continue;
    report_.Error(bodies_[b].line, bodies_[b].name,
                  fmt::format("link '{}' does not hang from the base: its joints form a loop; expected a tree "
                              "of links",
                              bodies_[b].name));
    return false;
  }
  if (!roots.empty() && !world_joints.empty()) {
    report_.Error(bodies_[roots[0]].line, bodies_[roots[0]].name,
                  fmt::format("link '{}' is no joint's child, but joint '{}' already joins '{}' to the world; "
                              "expected one tree of links: join '{}' to the others by a joint",
                              bodies_[roots[0]].name, joints_[world_joints[0]].name,
                              joints_[world_joints[0]].child, bodies_[roots[0]].name));
    return false;
  }

  // The joints' pieces and q, in document order.
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
    if (joints_[j].child_body < 0) continue;
    std::optional<std::vector<Segment>> segments = Segments(joints_[j]);
    if (!segments) continue;
    for (const Segment& s : *segments) {
      if (s.type != JointType::kFixed) q_index_.emplace(s.name, static_cast<int>(q_index_.size()));
    }
    segments_.emplace(j, std::move(*segments));
  }
  if (!locked_joints_.empty()) {
    report_.Note(0, "",
                 fmt::format("{} joint{} whose lower and upper limits are equal, loaded as fixed at that position: {}",
                             locked_joints_.size(), locked_joints_.size() == 1 ? "" : "s",
                             fmt::join(locked_joints_, ", ")));
  }
  return report_.errors() == 0;
}

std::optional<std::vector<Segment>> SdfReader::Segments(const JointEntry& entry) {
  const sdf::Joint& joint = *entry.joint;
  auto axis_segment = [&](unsigned index, std::string name, JointType type, bool limited) -> std::optional<Segment> {
    const sdf::JointAxis* axis = joint.Axis(index);
    if (axis == nullptr) {
      report_.Error(entry.line, entry.name,
                    fmt::format("joint '{}' has no <{}>; expected its axis <xyz>", entry.name,
                                index == 0 ? "axis" : "axis2"));
      return std::nullopt;
    }
    ignition::math::Vector3d xyz;
    if (const sdf::Errors e = axis->ResolveXyz(xyz); !e.empty()) {
      report_.Error(LineOf(axis->Element()), entry.name,
                    fmt::format("joint '{}': its axis cannot be resolved: {}", entry.name, ErrorText(e)));
      return std::nullopt;
    }
    const Eigen::Vector3d v(xyz.X(), xyz.Y(), xyz.Z());
    if (!(v.norm() > 1e-12)) {
      report_.Error(LineOf(axis->Element()), entry.name,
                    fmt::format("joint '{}': its axis is zero; expected a non-zero <xyz>", entry.name));
      return std::nullopt;
    }
    Segment s;
    s.name = std::move(name);
    s.type = type;
    s.axis_J = v.normalized();
    if (limited) {
      if (std::abs(axis->Lower()) < kSdfNoLimit) s.lower = axis->Lower();
      if (std::abs(axis->Upper()) < kSdfNoLimit) s.upper = axis->Upper();
    }
    // A single-axis joint whose limits are equal cannot move: libsdformat writes URDF fixed
    // joints kept by <disableFixedJointLumping> so (revolute, limits 0 0). It is fixed at that
    // position, so logs need not give it; a note lists such joints.
    if (limited && joint.Type() != sdf::JointType::UNIVERSAL && joint.Type() != sdf::JointType::REVOLUTE2 &&
        s.lower == s.upper) {
      s.locked_at = s.lower;
      s.type = JointType::kFixed;
      locked_joints_.push_back(fmt::format("{} (line {})", entry.name, entry.line));
    }
    // Not enforced: negative (the spec's default -1) or infinite (the DOM's default).
    if (axis->MaxVelocity() >= 0.0 && std::isfinite(axis->MaxVelocity())) s.velocity_limit = axis->MaxVelocity();
    if (axis->Effort() >= 0.0 && std::isfinite(axis->Effort())) s.effort_limit = axis->Effort();
    return s;
  };
  std::vector<Segment> segments;
  auto add = [&](std::optional<Segment> s) {
    if (!s) return false;
    segments.push_back(std::move(*s));
    return true;
  };
  switch (joint.Type()) {
    case sdf::JointType::FIXED: {
      Segment s;
      s.name = entry.name;
      segments.push_back(s);
      return segments;
    }
    case sdf::JointType::REVOLUTE:
      if (!add(axis_segment(0, entry.name, JointType::kRevolute, true))) return std::nullopt;
      return segments;
    case sdf::JointType::CONTINUOUS:
      if (!add(axis_segment(0, entry.name, JointType::kRevolute, false))) return std::nullopt;
      return segments;
    case sdf::JointType::PRISMATIC:
      if (!add(axis_segment(0, entry.name, JointType::kPrismatic, true))) return std::nullopt;
      return segments;
    case sdf::JointType::UNIVERSAL:
    case sdf::JointType::REVOLUTE2:
      if (!add(axis_segment(0, entry.name + "_axis1", JointType::kRevolute, true)) ||
          !add(axis_segment(1, entry.name + "_axis2", JointType::kRevolute, true))) {
        return std::nullopt;
      }
      report_.Note(entry.line, entry.name,
                   fmt::format("{} joint '{}' is loaded as two revolute joints, '{}_axis1' about <axis> and "
                               "'{}_axis2' about <axis2> (carried by the first), with a massless link between",
                               joint.Type() == sdf::JointType::UNIVERSAL ? "universal" : "revolute2", entry.name,
                               entry.name, entry.name));
      return segments;
    case sdf::JointType::BALL:
      for (const auto& [suffix, axis] : {std::pair{"_x", Eigen::Vector3d::UnitX()},
                                         std::pair{"_y", Eigen::Vector3d::UnitY()},
                                         std::pair{"_z", Eigen::Vector3d::UnitZ()}}) {
        Segment s;
        s.name = entry.name + suffix;
        s.type = JointType::kRevolute;
        s.axis_J = axis;
        segments.push_back(s);
      }
      report_.Note(entry.line, entry.name,
                   fmt::format("ball joint '{}' is loaded as three revolute joints '{}_x', '{}_y', '{}_z' about "
                               "the joint frame's x, y and z axes, in that order (intrinsic x-y-z angles), with "
                               "massless links between: a log must give those three angles",
                               entry.name, entry.name, entry.name, entry.name));
      return segments;
    case sdf::JointType::SCREW:
      report_.Error(entry.line, entry.name,
                    fmt::format("joint '{}' is a screw joint (rotation and translation coupled by "
                                "<thread_pitch>), which zmpkit cannot model; expected revolute, prismatic, "
                                "continuous, fixed, universal, revolute2 or ball (write it as a revolute joint "
                                "if its travel is negligible)",
                                entry.name));
      return std::nullopt;
    case sdf::JointType::GEARBOX:
    case sdf::JointType::INVALID:
      break;
  }
  report_.Error(entry.line, entry.name,
                fmt::format("joint '{}' has no valid type; expected revolute, prismatic, continuous, fixed, "
                            "universal, revolute2 or ball",
                            entry.name));
  return std::nullopt;
}

bool SdfReader::Build(const sdf::Model& top, const RigidTransform& X_WM, RobotModel& model) {
  int root = -1;
  int world_joint = -1;
  for (int b = 0; b < static_cast<int>(bodies_.size()); ++b) {
    if (bodies_[b].parent_joint < 0) root = b;
  }
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
    if (joints_[j].child_body >= 0 && joints_[j].parent == "world") world_joint = j;
  }
  if (root < 0) root = joints_[world_joint].child_body;
  if (const std::string& canonical = top.CanonicalLinkName();
      !canonical.empty() && canonical != bodies_[root].name) {
    report_.Note(LineOf(top.Element()), top.Name(),
                 fmt::format("the canonical link is '{}', but the tree's base (the link no joint moves) is "
                             "'{}': the trial's base pose is that of '{}'",
                             canonical, bodies_[root].name, bodies_[root].name));
  }

  const Body& base = bodies_[root];
  Joint base_joint;
  base_joint.source_line = base.line;
  if (world_joint >= 0) {
    const JointEntry& entry = joints_[world_joint];
    const std::vector<Segment>& segments = segments_.at(world_joint);
    if (segments.size() == 1 && segments[0].type == JointType::kFixed) {
      // Welded: the base link sits at its pose in the world.
      base_joint.name = entry.name;
      base_joint.type = JointType::kFixed;
      // The whole pose in X_PJ (X_JL identity): code that places a fixed root reads X_PJ alone.
      base_joint.X_PJ = X_WM * base.X_ML;
      base_joint.source_line = entry.line;
      AddBody(root, -1, base_joint, model);
    } else {
      // A movable joint to the world: the world is a massless root link, welded at the model's pose.
      Link world;
      world.name = "world";
      world.joint.name = "world";
      world.joint.type = JointType::kFixed;
      world.joint.X_PJ = X_WM;
      world.joint.source_line = entry.line;
      model.links.push_back(std::move(world));
      AddBody(root, 0, Joint{}, model);
    }
  } else if (top.Static()) {
    base_joint.type = JointType::kFixed;
    base_joint.X_PJ = X_WM * base.X_ML;
    report_.Note(LineOf(top.Element()), top.Name(),
                 fmt::format("model '{}' is <static>: its base '{}' is welded to the world at its pose",
                             top.Name(), base.name));
    AddBody(root, -1, base_joint, model);
  } else {
    base_joint.type = JointType::kFree;
    if (!X_WM.isApprox(RigidTransform::Identity(), 1e-15)) {
      report_.Note(LineOf(top.Element()), top.Name(),
                   fmt::format("the model's <pose> places a floating base; zmpkit takes the base pose from the "
                               "trial, so the pose is not used"));
    }
    AddBody(root, -1, base_joint, model);
  }
  if (!default_inertials_.empty()) {
    report_.Warning(0, "",
                    fmt::format("{} link{} without <inertial> get SDF's default of 1 kg with unit inertia: {}; "
                                "add an <inertial> (a zero <mass> for a massless frame) if that is not meant",
                                default_inertials_.size(), default_inertials_.size() == 1 ? "" : "s",
                                fmt::join(default_inertials_, ", ")));
  }
  return report_.errors() == 0;
}

void SdfReader::AddBody(int body_index, int parent, Joint joint, RobotModel& model) {
  // Depth first from the base, children in the document order of their joints; iterative so that
  // a long chain cannot exhaust the stack. `joint` is the base's joint when parent < 0; otherwise
  // the body's own joint is built from its SDF joint.
  struct Pending {
    int body;
    int parent;
  };
  std::vector<Pending> stack{{body_index, parent}};
  bool first = true;
  while (!stack.empty()) {
    const Pending pending = stack.back();
    stack.pop_back();
    const Body& body = bodies_[pending.body];
    int attach = pending.parent;
    if (first && parent < 0) {
      Link link;
      link.name = body.name;
      link.parent = -1;
      link.joint = joint;
      AddLinkContents(body, link);
      attach = static_cast<int>(model.links.size());
      model.links.push_back(std::move(link));
    } else {
      const JointEntry& entry = joints_[body.parent_joint];
      const RigidTransform X_MP = entry.parent_body >= 0 ? bodies_[entry.parent_body].X_ML : RigidTransform{};
      const std::vector<Segment>& segments = segments_.at(body.parent_joint);
      for (std::size_t s = 0; s < segments.size(); ++s) {
        const bool last = s + 1 == segments.size();
        Link link;
        link.name = last ? body.name : segments[s].name;
        link.parent = attach;
        link.joint.name = segments[s].name;
        link.joint.type = segments[s].type;
        link.joint.axis_J = segments[s].axis_J;
        link.joint.lower = segments[s].lower;
        link.joint.upper = segments[s].upper;
        link.joint.velocity_limit = segments[s].velocity_limit;
        link.joint.effort_limit = segments[s].effort_limit;
        link.joint.source_line = entry.line;
        if (const auto q = q_index_.find(segments[s].name); q != q_index_.end()) link.joint.q_index = q->second;
        // The pieces of a split joint share the joint frame: the first carries X_PJ, the last X_JL.
        if (s == 0) link.joint.X_PJ = X_MP.inverse() * entry.X_MJ;
        if (segments[s].type == JointType::kFixed && segments[s].locked_at != 0.0) {
          // A locked joint: its frame moved to where its limits hold it.
          const Eigen::Vector3d& axis = segments[s].axis_J;
          const RigidTransform motion =
              entry.joint->Type() == sdf::JointType::PRISMATIC
                  ? RigidTransform::FromTranslation(axis * segments[s].locked_at)
                  : RigidTransform::FromRotation(AxisAngleToRotation(axis, segments[s].locked_at));
          link.joint.X_PJ = link.joint.X_PJ * motion;
        }
        if (last) {
          link.joint.X_JL = entry.X_MJ.inverse() * body.X_ML;
          AddLinkContents(body, link);
        }
        attach = static_cast<int>(model.links.size());
        model.links.push_back(std::move(link));
      }
    }
    first = false;
    const int index = attach;
    for (auto it = body.child_joints.rbegin(); it != body.child_joints.rend(); ++it) {
      if (segments_.count(*it) == 0) continue;
      stack.push_back({joints_[*it].child_body, index});
    }
  }
}

void SdfReader::AddLinkContents(const Body& body, Link& link) {
  const sdf::ElementPtr element = body.link->Element();
  if (element != nullptr && !element->HasElement("inertial")) default_inertials_.push_back(body.name);
  const ignition::math::Inertiald& inertial = body.link->Inertial();
  link.mass = inertial.MassMatrix().Mass();
  const RigidTransform X_LI = ToTransform(inertial.Pose());
  const ignition::math::Matrix3d moi = inertial.MassMatrix().Moi();
  Eigen::Matrix3d I_I;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) I_I(r, c) = moi(r, c);
  }
  link.p_LLcom = X_LI.p;
  link.I_Lcom_L = X_LI.R * I_I * X_LI.R.transpose();
  link.I_Lcom_L = 0.5 * (link.I_Lcom_L + link.I_Lcom_L.transpose());
  link.visuals = Shapes(body, true);
  link.collisions = Shapes(body, false);
}

std::vector<VisualShape> SdfReader::Shapes(const Body& body, bool visuals) {
  std::vector<VisualShape> shapes;
  const sdf::Link& link = *body.link;
  const uint64_t count = visuals ? link.VisualCount() : link.CollisionCount();
  for (uint64_t i = 0; i < count; ++i) {
    const sdf::Visual* visual = visuals ? link.VisualByIndex(i) : nullptr;
    const sdf::Collision* collision = visuals ? nullptr : link.CollisionByIndex(i);
    const sdf::Geometry* geometry = visuals ? visual->Geom() : collision->Geom();
    const std::string name = body.name + "/" + (visuals ? visual->Name() : collision->Name());
    ignition::math::Pose3d pose;
    const sdf::Errors e = visuals ? visual->SemanticPose().Resolve(pose) : collision->SemanticPose().Resolve(pose);
    if (!e.empty() || geometry == nullptr) {
      report_.Warning(body.line, body.name,
                      fmt::format("{} '{}' skipped: {}", visuals ? "visual" : "collision", name,
                                  geometry == nullptr ? "no geometry" : ErrorText(e)));
      continue;
    }
    VisualShape shape;
    shape.X_LG = ToTransform(pose);
    switch (geometry->Type()) {
      case sdf::GeometryType::BOX: {
        const auto size = geometry->BoxShape()->Size();
        shape.kind = VisualShape::Kind::kBox;
        shape.size = Eigen::Vector3d(size.X(), size.Y(), size.Z());
        break;
      }
      case sdf::GeometryType::SPHERE:
        shape.kind = VisualShape::Kind::kSphere;
        shape.size = Eigen::Vector3d(geometry->SphereShape()->Radius(), 0.0, 0.0);
        break;
      case sdf::GeometryType::CYLINDER:
        shape.kind = VisualShape::Kind::kCylinder;
        shape.size = Eigen::Vector3d(geometry->CylinderShape()->Radius(), geometry->CylinderShape()->Length(), 0.0);
        break;
      case sdf::GeometryType::CAPSULE:
        shape.kind = VisualShape::Kind::kCapsule;
        shape.size = Eigen::Vector3d(geometry->CapsuleShape()->Radius(), geometry->CapsuleShape()->Length(), 0.0);
        break;
      case sdf::GeometryType::MESH: {
        const sdf::Mesh& mesh = *geometry->MeshShape();
        shape.kind = VisualShape::Kind::kMesh;
        shape.size = Eigen::Vector3d(mesh.Scale().X(), mesh.Scale().Y(), mesh.Scale().Z());
        shape.mesh_path = ResolveMesh(mesh);
        break;
      }
      default:
        skipped_shapes_.push_back(name);
        continue;
    }
    if (visuals && visual->Material() != nullptr) {
      const ignition::math::Color c = visual->Material()->Diffuse();
      shape.rgba = Eigen::Vector4d(c.R(), c.G(), c.B(), c.A());
    }
    shapes.push_back(std::move(shape));
  }
  return shapes;
}

std::string SdfReader::ResolveMesh(const sdf::Mesh& mesh) {
  const std::string uri = mesh.Uri();
  std::error_code ec;
  const fs::path holder = mesh.FilePath().empty() ? path_ : fs::path(mesh.FilePath());
  const fs::path base_dir = fs::absolute(holder, ec).parent_path();
  constexpr std::string_view kFile = "file://";
  if (uri.starts_with(kFile)) return uri.substr(kFile.size());
  std::string_view scheme;
  for (const std::string_view s : {std::string_view("model://"), std::string_view("package://")}) {
    if (uri.starts_with(s)) scheme = s;
  }
  if (scheme.empty()) {
    const fs::path file(uri);
    return file.is_absolute() ? uri : (base_dir / file).lexically_normal().string();
  }
  const std::string rest = uri.substr(scheme.size());
  const std::size_t slash = rest.find('/');
  const std::string name = rest.substr(0, slash);
  const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  auto [it, inserted] = search_dirs_.emplace(std::string(scheme) + name, fs::path());
  if (inserted) {
    for (fs::path dir = base_dir;; dir = dir.parent_path()) {
      if (dir.filename() == name) {
        it->second = dir;
        break;
      }
      if (fs::is_directory(dir / name, ec)) {
        it->second = dir / name;
        break;
      }
      if (dir == dir.parent_path()) break;
    }
    if (it->second.empty()) {
      report_.Note(0, "",
                   fmt::format("'{}' is not a directory in or above {}: its mesh paths are kept as written "
                               "({}{}/...)",
                               name, base_dir.string(), scheme, name));
    }
  }
  if (it->second.empty()) return uri;
  return (it->second / inside).lexically_normal().string();
}

std::optional<RigidTransform> SdfReader::JointSensorPose(const JointEntry& entry, const sdf::Sensor& sensor,
                                                         int line) {
  // libsdformat 12 gives a joint's sensors no pose graph (Resolve fails), so the sensor's
  // <pose relative_to> is resolved here: the joint frame by default, else a link or joint of the
  // joint's model (frames are not resolved here: an error says so).
  const RigidTransform raw = ToTransform(sensor.RawPose());
  const std::string& relative_to = sensor.PoseRelativeTo();
  if (relative_to.empty() || relative_to == entry.joint->Name()) return entry.X_MJ * raw;
  const std::string scoped = entry.scope + relative_to;
  if (const auto it = body_index_.find(scoped); it != body_index_.end()) return bodies_[it->second].X_ML * raw;
  for (const JointEntry& other : joints_) {
    if (other.name == scoped) return other.X_MJ * raw;
  }
  if (relative_to == "__model__") {
    ignition::math::Pose3d pose;
    if (entry.joint->SemanticPose().Resolve(pose, "__model__").empty()) {
      return entry.X_MJ * ToTransform(pose).inverse() * raw;  // the joint's model frame in the top's
    }
  }
  report_.Error(line, sensor.Name(),
                fmt::format("sensor '{}': its <pose relative_to=\"{}\"> names no link or joint of the model "
                            "(libsdformat 12 does not resolve a joint sensor's pose); expected the pose relative "
                            "to the joint (no relative_to), a link or a joint",
                            sensor.Name(), relative_to));
  return std::nullopt;
}

void SdfReader::AddSensors(RobotModel& model) {
  std::vector<std::string> skipped;
  auto add = [&](const sdf::Sensor& sensor, int link, const RigidTransform& X_LS, int line) {
    if (model.FindSensor(sensor.Name()) != nullptr) {
      report_.Error(line, sensor.Name(),
                    fmt::format("sensor '{}' is defined twice; expected unique sensor names", sensor.Name()));
      return;
    }
    Sensor s;
    s.name = sensor.Name();
    s.type = Sensor::Type::kForceTorque;
    s.link = link;
    s.X_LS = X_LS;
    model.sensors.push_back(std::move(s));
  };
  for (const JointEntry& entry : joints_) {
    if (entry.child_body < 0) continue;
    for (uint64_t i = 0; i < entry.joint->SensorCount(); ++i) {
      const sdf::Sensor& sensor = *entry.joint->SensorByIndex(i);
      const int line = LineOf(sensor.Element());
      if (sensor.Type() != sdf::SensorType::FORCE_TORQUE) {
        skipped.push_back(fmt::format("{} ({})", sensor.Name(), sensor.TypeStr()));
        continue;
      }
      const std::optional<RigidTransform> X_MS = JointSensorPose(entry, sensor, line);
      if (!X_MS) continue;
      const Body& child = bodies_[entry.child_body];
      const int link = model.FindLink(child.name);
      RigidTransform X_LS = child.X_ML.inverse() * *X_MS;
      const sdf::ForceTorque* ft = sensor.ForceTorqueSensor();
      const sdf::ForceTorqueFrame frame = ft != nullptr ? ft->Frame() : sdf::ForceTorqueFrame::CHILD;
      if (frame == sdf::ForceTorqueFrame::CHILD || frame == sdf::ForceTorqueFrame::INVALID) {
        X_LS.R.setIdentity();
      } else if (frame == sdf::ForceTorqueFrame::PARENT) {
        const RigidTransform X_MP =
            entry.parent_body >= 0 ? bodies_[entry.parent_body].X_ML : RigidTransform{};
        X_LS.R = (child.X_ML.inverse() * X_MP).R;
        if (entry.joint->Type() != sdf::JointType::FIXED) {
          report_.Warning(line, sensor.Name(),
                          fmt::format("sensor '{}' gives its wrench in the parent link's axes (<frame>parent), "
                                      "but joint '{}' moves: zmpkit holds those axes at their pose at q = 0 in "
                                      "link '{}'; use <frame>child</frame> or <frame>sensor</frame>",
                                      sensor.Name(), entry.name, child.name));
        }
      }
      if (ft != nullptr && ft->MeasureDirection() == sdf::ForceTorqueMeasureDirection::PARENT_TO_CHILD) {
        report_.Warning(line, sensor.Name(),
                        fmt::format("sensor '{}' measures the wrench of the parent on the child "
                                    "(<measure_direction>parent_to_child): zmpkit reads logged wrenches as the "
                                    "child's on the parent (child_to_parent), so its logs must be negated",
                                    sensor.Name()));
      }
      add(sensor, link, X_LS, line);
    }
  }
  for (const Body& body : bodies_) {
    for (uint64_t i = 0; i < body.link->SensorCount(); ++i) {
      const sdf::Sensor& sensor = *body.link->SensorByIndex(i);
      if (sensor.Type() != sdf::SensorType::FORCE_TORQUE) {
        skipped.push_back(fmt::format("{} ({})", sensor.Name(), sensor.TypeStr()));
        continue;
      }
      ignition::math::Pose3d pose;
      const int line = LineOf(sensor.Element());
      if (const sdf::Errors e = sensor.SemanticPose().Resolve(pose); !e.empty()) {
        report_.Error(line, sensor.Name(),
                      fmt::format("the pose of sensor '{}' cannot be resolved: {}", sensor.Name(), ErrorText(e)));
        continue;
      }
      add(sensor, model.FindLink(body.name), ToTransform(pose), line);
    }
  }
  if (!skipped.empty()) {
    report_.Note(0, "",
                 fmt::format("{} sensor{} of kinds zmpkit does not model skipped: {}", skipped.size(),
                             skipped.size() == 1 ? "" : "s", fmt::join(skipped, ", ")));
  }
}

void SdfReader::AddSoles(RobotModel& model) {
  std::vector<model_internal::PlanarSurface> surfaces;
  for (const fs::path& file : options_.sole_files) {
    if (!model_internal::ReadRsdfFile(file, surfaces, report_.sink())) {
      report_.Error(0, "", fmt::format("the sole file {} could not be read (see above)", file.string()));
    }
  }
  model_internal::AddSolesFromSurfaces(surfaces, options_, model, report_.sink());
  model_internal::AddSolesFromBoxes(options_, report_.path(), model, report_.sink());
}

}  // namespace

std::optional<RobotModel> LoadSdfModel(const std::filesystem::path& path, const ModelLoadOptions& options,
                                       DiagnosticSink& sink) {
  return SdfReader(path, options, sink).Load();
}

}  // namespace zmpkit
