// The MJCF loader: MuJoCo's own compiler (mj_loadXML) reads the file, and the RobotModel is built
// from the compiled mjModel, so defaults, classes, includes, `inertiafromgeom` and angle units
// all mean exactly what they mean to MuJoCo. tinyxml2 reads the main file beforehand for clear
// errors with lines (malformed XML, negative masses, unknown site names) and afterwards for the
// lines of bodies and joints.
//
// Choices where the mapping is not one to one:
//
//  - Body 0 (the world) is not a link. Of the bodies attached to the world, the one whose
//    subtree has joints is the robot; static top-level bodies (scenery) are skipped with a
//    warning; two or more top-level bodies with joints are an error (zmpkit models one robot).
//  - The robot's top body: with a free joint → a kFree root (X_PJ = its pose in the file); with
//    no joint → a kFixed root at its pose (a fixed-base model); with hinge/slide joints → a
//    massless kFixed root named "world" at identity, the body hanging from it.
//  - A body with several joints becomes a chain: one massless link per joint but the last, named
//    "<body>/<joint>", then the body's own link (with its mass, geoms and sites) for the last one.
//  - A joint's `pos` offset: X_PJ = X_PB * T(jnt_pos) and X_JL = T(-jnt_pos). A joint's `ref`
//    (qpos0) is folded into X_PJ, so q is exactly MuJoCo's qpos for every hinge and slide joint,
//    and q order is qpos order. Ball joints are an error.
//  - Ranges are limits when the joint is limited; MJCF has no velocity or effort limits per joint.
//  - Inertia: body_inertia (principal) rotated by body_iquat into the body frame.
//  - Geoms → visual shapes (MJCF does not separate visual and collision geometry; collisions stay
//    empty): box half-sizes → full sizes, cylinder/capsule half-lengths → lengths, meshes as
//    inline vertices and triangles in the geom frame. Planes, height fields and ellipsoids are
//    not drawn. Colour: the material's when the geom has one and keeps the default rgba.
//  - Sensors: force and torque sensors on one site make one kForceTorque sensor named after the
//    site (unnamed sites: the sensor's name less a "_force"/"_torque" suffix), posed at the site;
//    gyro and accelerometer sensors on sites become kGyro / kAccelerometer, named after the
//    sensor.
//  - Soles, per link, first found: rsdf files given in ModelLoadOptions::sole_files; a box site
//    whose name holds "sole" or "foot"; a box geom named so; the lowest box of a foot body. A named
//    box's sole is its own -z face: X_LF = X_LG * T(0, 0, -half height), the polygon its x-y
//    rectangle.
//
// MuJoCo reports through process-wide hooks (mju_user_warning): loads are serialized by a mutex
// and the hook is restored afterwards; MuJoCo's warnings become warnings here, nothing is printed.

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <regex>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "model/urdf/sole_support.h"
#include "model/urdf/xml_support.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;
using model_internal::XmlReport;
using tinyxml2::XMLElement;

constexpr std::string_view kExpectedDocument = "an MJCF <mujoco> document";

// ---- MuJoCo's process-wide warning hook --------------------------------------------------------

std::mutex& MujocoMutex() {
  static std::mutex mutex;
  return mutex;
}
std::vector<std::string>* g_warnings = nullptr;  // guarded by MujocoMutex()

void CaptureWarning(const char* message) {
  if (g_warnings != nullptr) g_warnings->emplace_back(message != nullptr ? message : "");
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

ModelPtr CompileWithMujoco(const std::string& path_text, std::string& error, std::vector<std::string>& warnings) {
  std::lock_guard lock(MujocoMutex());
  void (*previous)(const char*) = mju_user_warning;
  g_warnings = &warnings;
  mju_user_warning = CaptureWarning;
  std::array<char, 2048> buffer{};
  ModelPtr model(mj_loadXML(path_text.c_str(), nullptr, buffer.data(), static_cast<int>(buffer.size())));
  mju_user_warning = previous;
  g_warnings = nullptr;
  error = buffer.data();
  return model;
}

std::string OneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// ---- small conversions -----------------------------------------------------------------------------

Eigen::Vector3d Vec3(const mjtNum* v) { return {v[0], v[1], v[2]}; }
Eigen::Matrix3d Rot(const mjtNum* quat_wxyz) {
  return QuaternionWxyzToRotation(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]);
}
RigidTransform Pose(const mjtNum* pos, const mjtNum* quat_wxyz) { return {Rot(quat_wxyz), Vec3(pos)}; }

std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name != nullptr ? name : "";
}

bool LooksLikeSole(std::string_view name) {
  const std::string lower = model_internal::ToLower(name);
  return lower.find("sole") != std::string::npos || lower.find("foot") != std::string::npos;
}

class MjcfReader {
 public:
  MjcfReader(const fs::path& path, const ModelLoadOptions& options, DiagnosticSink& sink)
      : path_(path), options_(options), report_(path.string(), sink) {}

  std::optional<RobotModel> Load();

 private:
  void PreCheck(const XMLElement* root);
  void IndexLines(const XMLElement* element);
  int LocateError(const std::string& error) const;
  bool Build(const mjModel* m, RobotModel& model);
  bool AddBody(const mjModel* m, int body, int parent_link, RobotModel& model);
  void AddGeoms(const mjModel* m, RobotModel& model);
  void AddSensors(const mjModel* m, RobotModel& model);
  void AddSoles(const mjModel* m, RobotModel& model);

  fs::path path_;
  const ModelLoadOptions& options_;
  XmlReport report_;
  std::map<std::string, int, std::less<>> body_line_;
  std::map<std::string, int, std::less<>> joint_line_;
  std::map<std::string, int, std::less<>> named_line_;  // any element with a name
  std::vector<int> sensor_lines_;                       // the children of <sensor>, in order
  std::vector<int> body_link_;                          // mjModel body → link carrying its mass
  int q_count_{0};
};

std::optional<RobotModel> MjcfReader::Load() {
  const auto text = model_internal::ReadTextFile(path_, report_.path(), report_.sink());
  if (!text) return std::nullopt;
  tinyxml2::XMLDocument doc;
  if (!model_internal::ParseXml(*text, report_.path(), kExpectedDocument, doc, report_.sink())) {
    return std::nullopt;
  }
  const XMLElement* root = doc.RootElement();
  if (std::string_view(root->Name()) != "mujoco") {
    report_.Error(root, "",
                  fmt::format("the root element is <{}>; expected {}{}", root->Name(), kExpectedDocument,
                              std::string_view(root->Name()) == "robot" ? " (this is URDF: load it as URDF)" : ""));
    return std::nullopt;
  }
  IndexLines(root);
  PreCheck(root);
  if (report_.errors() > 0) return std::nullopt;

  std::string error;
  std::vector<std::string> warnings;
  const ModelPtr m = CompileWithMujoco(report_.path(), error, warnings);
  for (const std::string& warning : warnings) report_.Warning(0, "", "MuJoCo: " + OneLine(warning));
  if (!m) {
    report_.Error(LocateError(error), "",
                  "MuJoCo could not compile the model: " + OneLine(error.empty() ? "no reason given" : error));
    return std::nullopt;
  }
  if (!error.empty()) report_.Warning(LocateError(error), "", "MuJoCo: " + OneLine(error));

  RobotModel model;
  const char* model_name = root->Attribute("model");
  model.name = model_name != nullptr ? model_name : path_.stem().string();
  model.source_path = report_.path();
  if (!Build(m.get(), model)) return std::nullopt;
  AddGeoms(m.get(), model);
  AddSensors(m.get(), model);
  AddSoles(m.get(), model);
  if (report_.errors() > 0) return std::nullopt;
  return model;
}

void MjcfReader::IndexLines(const XMLElement* element) {
  for (const XMLElement* e = element->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string_view kind = e->Name();
    if (const char* name = e->Attribute("name")) {
      named_line_.emplace(name, e->GetLineNum());
      if (kind == "body") body_line_.emplace(name, e->GetLineNum());
      if (kind == "joint" || kind == "freejoint") joint_line_.emplace(name, e->GetLineNum());
    }
    if (kind == "sensor") {
      for (const XMLElement* s = e->FirstChildElement(); s != nullptr; s = s->NextSiblingElement()) {
        sensor_lines_.push_back(s->GetLineNum());
      }
    }
    IndexLines(e);
  }
}

// Checks MuJoCo makes too late or too vaguely: negative masses (MuJoCo only says "mass and inertia
// of moving bodies must be larger than mjMINVAL", and not at all for static bodies) and sensors
// on sites that do not exist (MuJoCo names neither the site nor the line). Only the main file is
// looked at; with <include>s the site check is left to MuJoCo.
void MjcfReader::PreCheck(const XMLElement* root) {
  std::vector<const XMLElement*> all;
  bool has_include = false;
  const auto collect = [&](const auto& self, const XMLElement* element) -> void {
    for (const XMLElement* e = element->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      all.push_back(e);
      if (std::string_view(e->Name()) == "include") has_include = true;
      self(self, e);
    }
  };
  collect(collect, root);
  std::vector<std::string> sites;
  for (const XMLElement* e : all) {
    const std::string_view kind = e->Name();
    const char* name = e->Attribute("name");
    if (kind == "site" && name != nullptr) sites.emplace_back(name);
    if ((kind == "inertial" || kind == "geom") && e->Attribute("mass") != nullptr) {
      const auto mass = report_.Number(e, "mass", name != nullptr ? name : "", "a non-negative mass [kg]", true);
      if (mass && *mass < 0.0) {
        report_.Error(e, name != nullptr ? name : "",
                      fmt::format("<{} mass=\"{}\">: the mass is negative; expected a non-negative mass [kg]",
                                  kind, e->Attribute("mass")));
      }
    }
  }
  if (has_include) return;
  const XMLElement* sensor_section = root->FirstChildElement("sensor");
  for (; sensor_section != nullptr; sensor_section = sensor_section->NextSiblingElement("sensor")) {
    for (const XMLElement* s = sensor_section->FirstChildElement(); s != nullptr; s = s->NextSiblingElement()) {
      const char* site = s->Attribute("site");
      if (site != nullptr && std::find(sites.begin(), sites.end(), site) == sites.end()) {
        const char* name = s->Attribute("name");
        report_.Error(s, name != nullptr ? name : "",
                      fmt::format("<{}> sensor{} names site '{}', which is not defined; expected the name "
                                  "of a <site>",
                                  s->Name(), name != nullptr ? fmt::format(" '{}'", name) : "", site));
      }
    }
  }
}

// The line of a MuJoCo error: it says "Element 'body', line 7", "line = 7" or (from tinyxml)
// "Line number=7"; failing those, the line of the object it names, or of the sensor it counts.
int MjcfReader::LocateError(const std::string& error) const {
  std::smatch match;
  static const std::regex line_pattern(R"([Ll]ine(?: number)?\s*=?\s*(\d+))");
  if (std::regex_search(error, match, line_pattern)) {
    // from_chars: a line number too long for int is no line (stoi would throw out of the error path).
    int line = 0;
    const std::string digits = match[1].str();
    if (std::from_chars(digits.data(), digits.data() + digits.size(), line).ec == std::errc() && line > 0) return line;
  }
  static const std::regex name_pattern(R"(Object name = ([^,\n]+),)");
  if (std::regex_search(error, match, name_pattern)) {
    if (const auto it = named_line_.find(match[1].str()); it != named_line_.end()) return it->second;
  }
  static const std::regex sensor_pattern(R"(in sensor '[^']*' \(id = (\d+)\))");
  if (std::regex_search(error, match, sensor_pattern)) {
    std::size_t id = 0;
    const std::string digits = match[1].str();
    if (std::from_chars(digits.data(), digits.data() + digits.size(), id).ec == std::errc() && id < sensor_lines_.size())
      return sensor_lines_[id];
  }
  return 0;
}

// ---- bodies and joints ----------------------------------------------------------------------------

bool MjcfReader::Build(const mjModel* m, RobotModel& model) {
  // Which top-level bodies carry joints in their subtree.
  std::vector<int> moving_tops;
  std::vector<int> tops;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_parentid[b] == 0) tops.push_back(b);
  }
  for (const int top : tops) {
    bool has_joint = false;
    for (int b = top; b < m->nbody && !has_joint; ++b) {
      if (m->body_rootid[b] == top && m->body_jntnum[b] > 0) has_joint = true;
    }
    if (has_joint) moving_tops.push_back(top);
  }
  if (tops.empty()) {
    report_.Error(0, "", "the model has no body in <worldbody>; expected the robot's bodies");
    return false;
  }
  if (moving_tops.size() > 1) {
    std::vector<std::string> names;
    for (const int t : moving_tops) names.push_back("'" + Name(m, mjOBJ_BODY, t) + "'");
    const std::string second = Name(m, mjOBJ_BODY, moving_tops[1]);
    report_.Error(body_line_.count(second) ? body_line_.at(second) : 0, second,
                  fmt::format("{} top-level bodies have joints ({}); expected one robot under <worldbody>",
                              moving_tops.size(), fmt::join(names, ", ")));
    return false;
  }
  if (moving_tops.empty() && tops.size() > 1) {
    report_.Error(0, "",
                  fmt::format("{} top-level bodies and none has a joint; expected one robot under <worldbody>",
                              tops.size()));
    return false;
  }
  const int robot = moving_tops.empty() ? tops.front() : moving_tops.front();
  for (const int top : tops) {
    if (top == robot) continue;
    const std::string name = Name(m, mjOBJ_BODY, top);
    report_.Warning(body_line_.count(name) ? body_line_.at(name) : 0, name,
                    fmt::format("top-level body '{}' has no joint and is not part of the robot '{}': skipped",
                                name, Name(m, mjOBJ_BODY, robot)));
  }

  body_link_.assign(static_cast<std::size_t>(m->nbody), -1);
  // The root: a free joint, no joint, or hinges and slides below a "world" link.
  const int njnt = m->body_jntnum[robot];
  const int adr = m->body_jntadr[robot];
  const bool free_root = njnt >= 1 && m->jnt_type[adr] == mjJNT_FREE;
  if (free_root && njnt > 1) {
    report_.Error(0, Name(m, mjOBJ_BODY, robot), "the robot's top body has a free joint and other joints; expected a free joint alone");
    return false;
  }
  if (free_root || njnt == 0) {
    Link link;
    link.name = Name(m, mjOBJ_BODY, robot);
    link.joint.type = free_root ? JointType::kFree : JointType::kFixed;
    if (free_root) {
      const mjtNum* qpos0 = m->qpos0 + m->jnt_qposadr[adr];
      link.joint.name = Name(m, mjOBJ_JOINT, adr);
      link.joint.X_PJ = Pose(qpos0, qpos0 + 3);
      if (const auto it = joint_line_.find(link.joint.name); it != joint_line_.end()) link.joint.source_line = it->second;
    } else {
      link.joint.X_PJ = Pose(m->body_pos + 3 * robot, m->body_quat + 4 * robot);
    }
    if (link.joint.source_line == 0) {
      if (const auto it = body_line_.find(link.name); it != body_line_.end()) link.joint.source_line = it->second;
    }
    model.links.push_back(std::move(link));
    body_link_[static_cast<std::size_t>(robot)] = 0;
  } else {
    Link world;
    world.name = "world";
    world.joint.type = JointType::kFixed;
    model.links.push_back(std::move(world));
    if (!AddBody(m, robot, 0, model)) return false;
  }
  // MuJoCo stores bodies parents first, so one pass in body order keeps links parents first.
  for (int b = robot + 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != robot) continue;
    const int parent_link = body_link_[static_cast<std::size_t>(m->body_parentid[b])];
    if (!AddBody(m, b, parent_link, model)) return false;
  }
  // Mass properties of every body's own link.
  for (int b = 1; b < m->nbody; ++b) {
    const int l = body_link_[static_cast<std::size_t>(b)];
    if (l < 0) continue;
    Link& link = model.links[static_cast<std::size_t>(l)];
    link.mass = m->body_mass[b];
    link.p_LLcom = Vec3(m->body_ipos + 3 * b);
    const Eigen::Matrix3d R = Rot(m->body_iquat + 4 * b);
    link.I_Lcom_L = R * Vec3(m->body_inertia + 3 * b).asDiagonal() * R.transpose();
    link.I_Lcom_L = 0.5 * (link.I_Lcom_L + link.I_Lcom_L.transpose());
  }
  return report_.errors() == 0;
}

bool MjcfReader::AddBody(const mjModel* m, int body, int parent_link, RobotModel& model) {
  const std::string body_name = Name(m, mjOBJ_BODY, body).empty() ? fmt::format("body{}", body)
                                                                  : Name(m, mjOBJ_BODY, body);
  const auto body_line = body_line_.find(body_name);
  const int njnt = m->body_jntnum[body];
  const int adr = m->body_jntadr[body];
  RigidTransform X_PB = Pose(m->body_pos + 3 * body, m->body_quat + 4 * body);
  if (njnt == 0) {
    Link link;
    link.name = body_name;
    link.parent = parent_link;
    link.joint.type = JointType::kFixed;
    link.joint.X_PJ = X_PB;
    link.joint.source_line = body_line != body_line_.end() ? body_line->second : 0;
    body_link_[static_cast<std::size_t>(body)] = static_cast<int>(model.links.size());
    model.links.push_back(std::move(link));
    return true;
  }
  int parent = parent_link;
  for (int k = 0; k < njnt; ++k) {
    const int j = adr + k;
    std::string joint_name = Name(m, mjOBJ_JOINT, j);
    if (joint_name.empty()) joint_name = fmt::format("joint{}", j);
    const auto joint_line = joint_line_.find(joint_name);
    const int line = joint_line != joint_line_.end() ? joint_line->second
                                                     : (body_line != body_line_.end() ? body_line->second : 0);
    const int type = m->jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
      report_.Error(line, joint_name,
                    fmt::format("joint '{}' of body '{}' is a {} joint; zmpkit models hinge and slide joints "
                                "(and a free joint on the top body): expected hinge or slide (write a ball "
                                "joint as three hinges)",
                                joint_name, body_name, type == mjJNT_BALL ? "ball" : "free"));
      return false;
    }
    const Eigen::Vector3d axis = Vec3(m->jnt_axis + 3 * j).normalized();
    const Eigen::Vector3d p_BJ = Vec3(m->jnt_pos + 3 * j);
    const double ref = m->qpos0[m->jnt_qposadr[j]];
    Link link;
    link.name = k + 1 == njnt ? body_name : body_name + "/" + joint_name;
    link.parent = parent;
    Joint& joint = link.joint;
    joint.name = joint_name;
    joint.type = type == mjJNT_HINGE ? JointType::kRevolute : JointType::kPrismatic;
    joint.axis_J = axis;
    // X_PJ = X_PB * T(jnt_pos) * Motion(-ref): q is qpos, and qpos = ref puts the body at its
    // pose in the file, as in MuJoCo.
    const RigidTransform motion_ref = type == mjJNT_HINGE
                                          ? RigidTransform::FromRotation(AxisAngleToRotation(axis, -ref))
                                          : RigidTransform::FromTranslation(-ref * axis);
    joint.X_PJ = (k == 0 ? X_PB : RigidTransform::Identity()) * RigidTransform::FromTranslation(p_BJ);
    if (ref != 0.0) joint.X_PJ = joint.X_PJ * motion_ref;
    joint.X_JL = RigidTransform::FromTranslation(-p_BJ);
    if (m->jnt_limited[j]) {
      joint.lower = m->jnt_range[2 * j];
      joint.upper = m->jnt_range[2 * j + 1];
    }
    joint.q_index = q_count_++;
    joint.source_line = line;
    parent = static_cast<int>(model.links.size());
    model.links.push_back(std::move(link));
  }
  body_link_[static_cast<std::size_t>(body)] = parent;
  return true;
}

// ---- geoms, sensors, soles ------------------------------------------------------------------------

void MjcfReader::AddGeoms(const mjModel* m, RobotModel& model) {
  bool noted_ellipsoid = false;
  for (int g = 0; g < m->ngeom; ++g) {
    const int l = body_link_[static_cast<std::size_t>(m->geom_bodyid[g])];
    if (l < 0) continue;  // the world's geoms (floor) and skipped bodies
    const mjtNum* size = m->geom_size + 3 * g;
    VisualShape shape;
    shape.X_LG = Pose(m->geom_pos + 3 * g, m->geom_quat + 4 * g);
    switch (m->geom_type[g]) {
      case mjGEOM_BOX:
        shape.kind = VisualShape::Kind::kBox;
        shape.size = 2.0 * Vec3(size);
        break;
      case mjGEOM_SPHERE:
        shape.kind = VisualShape::Kind::kSphere;
        shape.size = Eigen::Vector3d(size[0], 0.0, 0.0);
        break;
      case mjGEOM_CYLINDER:
      case mjGEOM_CAPSULE:
        shape.kind = m->geom_type[g] == mjGEOM_CYLINDER ? VisualShape::Kind::kCylinder : VisualShape::Kind::kCapsule;
        shape.size = Eigen::Vector3d(size[0], 2.0 * size[1], 0.0);
        break;
      case mjGEOM_MESH: {
        const int mesh = m->geom_dataid[g];
        if (mesh < 0) continue;
        shape.kind = VisualShape::Kind::kMesh;
        shape.size = Eigen::Vector3d::Ones();
        const int nv = m->mesh_vertnum[mesh];
        const int nf = m->mesh_facenum[mesh];
        shape.mesh_vertices.resize(3, nv);
        for (int v = 0; v < nv; ++v) {
          const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
          shape.mesh_vertices.col(v) = Eigen::Vector3d(p[0], p[1], p[2]);
        }
        shape.mesh_triangles.resize(3, nf);
        for (int f = 0; f < nf; ++f) {
          const int* t = m->mesh_face + 3 * (m->mesh_faceadr[mesh] + f);
          shape.mesh_triangles.col(f) = Eigen::Vector3i(t[0], t[1], t[2]);
        }
        break;
      }
      case mjGEOM_ELLIPSOID:
        if (!noted_ellipsoid) {
          report_.Note(0, "", "ellipsoid geoms are not drawn (zmpkit's shapes have no ellipsoid)");
          noted_ellipsoid = true;
        }
        continue;
      default:
        continue;  // planes and height fields
    }
    const float* rgba = m->geom_rgba + 4 * g;
    const bool default_rgba = rgba[0] == 0.5f && rgba[1] == 0.5f && rgba[2] == 0.5f && rgba[3] == 1.0f;
    if (m->geom_matid[g] >= 0 && default_rgba) rgba = m->mat_rgba + 4 * m->geom_matid[g];
    shape.rgba = Eigen::Vector4d(rgba[0], rgba[1], rgba[2], rgba[3]);
    model.links[static_cast<std::size_t>(l)].visuals.push_back(std::move(shape));
  }
}

void MjcfReader::AddSensors(const mjModel* m, RobotModel& model) {
  std::map<int, std::size_t> ft_of_site;  // site → index in model.sensors
  for (int s = 0; s < m->nsensor; ++s) {
    const int type = m->sensor_type[s];
    if (m->sensor_objtype[s] != mjOBJ_SITE) continue;
    const int site = m->sensor_objid[s];
    const int l = body_link_[static_cast<std::size_t>(m->site_bodyid[site])];
    if (l < 0) continue;
    Sensor sensor;
    sensor.link = l;
    sensor.X_LS = Pose(m->site_pos + 3 * site, m->site_quat + 4 * site);
    std::string name = Name(m, mjOBJ_SENSOR, s);
    if (type == mjSENS_FORCE || type == mjSENS_TORQUE) {
      if (ft_of_site.count(site) != 0) continue;
      sensor.type = Sensor::Type::kForceTorque;
      sensor.name = Name(m, mjOBJ_SITE, site);
      if (sensor.name.empty()) {
        for (const std::string_view suffix : {"_force", "_torque"}) {
          if (name.size() > suffix.size() && name.ends_with(suffix)) name.resize(name.size() - suffix.size());
        }
        sensor.name = name.empty() ? fmt::format("site{}", site) : name;
      }
      ft_of_site.emplace(site, model.sensors.size());
    } else if (type == mjSENS_GYRO || type == mjSENS_ACCELEROMETER) {
      sensor.type = type == mjSENS_GYRO ? Sensor::Type::kGyro : Sensor::Type::kAccelerometer;
      sensor.name = name.empty() ? fmt::format("sensor{}", s) : name;
    } else {
      continue;
    }
    model.sensors.push_back(std::move(sensor));
  }
}

void MjcfReader::AddSoles(const mjModel* m, RobotModel& model) {
  if (!options_.sole_files.empty()) {
    std::vector<model_internal::PlanarSurface> surfaces;
    for (const fs::path& file : options_.sole_files) {
      if (!model_internal::ReadRsdfFile(file, surfaces, report_.sink())) {
        report_.Error(0, "", fmt::format("the sole file {} could not be read (see above)", file.string()));
      }
    }
    model_internal::AddSolesFromSurfaces(surfaces, options_, model, report_.sink());
  }
  const auto has_sole = [&model](int link) { return model.FindSoleOnLink(link) != nullptr; };
  const auto add_box_sole = [&](int link, const std::string& name, const RigidTransform& X_LG,
                                const mjtNum* half, const char* what) {
    Sole sole;
    sole.name = name;
    sole.link = link;
    sole.X_LF = X_LG * RigidTransform::FromTranslation({0.0, 0.0, -half[2]});
    sole.polygon_F = {{-half[0], -half[1]}, {half[0], -half[1]}, {half[0], half[1]}, {-half[0], half[1]}};
    sole.origin = fmt::format("{} {}", what, name);
    model.soles.push_back(std::move(sole));
  };
  for (int s = 0; s < m->nsite; ++s) {
    const std::string name = Name(m, mjOBJ_SITE, s);
    const int l = body_link_[static_cast<std::size_t>(m->site_bodyid[s])];
    if (l < 0 || m->site_type[s] != mjGEOM_BOX || !LooksLikeSole(name) || has_sole(l)) continue;
    add_box_sole(l, name, Pose(m->site_pos + 3 * s, m->site_quat + 4 * s), m->site_size + 3 * s, "box site");
  }
  for (int g = 0; g < m->ngeom; ++g) {
    const std::string name = Name(m, mjOBJ_GEOM, g);
    const int l = body_link_[static_cast<std::size_t>(m->geom_bodyid[g])];
    if (l < 0 || m->geom_type[g] != mjGEOM_BOX || !LooksLikeSole(name) || has_sole(l)) continue;
    add_box_sole(l, name, Pose(m->geom_pos + 3 * g, m->geom_quat + 4 * g), m->geom_size + 3 * g, "box geom");
  }
  model_internal::AddSolesFromBoxes(options_, report_.path(), model, report_.sink());
}

}  // namespace

std::optional<RobotModel> LoadMjcfModel(const std::filesystem::path& path, const ModelLoadOptions& options,
                                        DiagnosticSink& sink) {
  return MjcfReader(path, options, sink).Load();
}

}  // namespace zmpkit
