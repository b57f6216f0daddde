// The MJCF loader: zmpkit's own reader of MuJoCo's XML (the 3.x schema and the older ones), with
// tinyxml2. MuJoCo is not called: Debian's MuJoCo 2.2.2 rejects the 3.x attributes every current
// Menagerie model uses, and MuJoCo's compiler refuses a model whose mesh files are absent even
// where every body has its <inertial>. MuJoCo 2.2.2 stays the tests' oracle on the files it
// compiles (tests/model/mjcf_oracle_test.cpp). What MJCF means is MuJoCo's XML reference and
// compiler: defaults and classes, includes, angle units and euler sequences, inertia from geoms.
//
// Read: <compiler angle eulerseq meshdir assetdir strippath autolimits inertiafromgeom
// inertiagrouprange boundmass boundinertia settotalmass>, <default> classes and `childclass`,
// <include> (spliced in place, paths relative to the main file's folder), <frame>, bodies with
// every orientation form, joints (hinge, slide, ball, free, <freejoint>), <inertial>, geoms
// (shapes, and masses from primitive geoms), sites, mesh and material assets, and the force,
// torque, gyro and accelerometer sensors. Everything else (actuators, tendons, contacts, options,
// dynamics attributes such as damping or dampratio, ...) is ignored with one note per kind.
//
// Choices where the mapping is not one to one:
//
//  - The world is not a link. Of the bodies attached to the world, the one whose subtree has
//    joints is the robot; static top-level bodies (scenery) are skipped with a warning; two or
//    more top-level bodies with joints are an error (zmpkit models one robot).
//  - The robot's top body: with a free joint → a kFree root (X_PJ = its pose in the file); with
//    no joint → a kFixed root at its pose (a fixed-base model); with other joints → a massless
//    kFixed root named "world" at identity, the body hanging from it.
//  - A body with several joints becomes a chain, as MuJoCo composes them: one massless link per
//    joint but the last, named "<body>/<joint>", then the body's own link (its mass, geoms and
//    sites) for the last one. A joint's `pos`: X_PJ = X_PB * T(pos), X_JL = T(-pos). A joint's
//    `ref` is folded into X_PJ, so q is MuJoCo's qpos for every hinge and slide joint.
//  - A ball joint becomes three hinges about the body's x, y and z axes at its `pos`, in that
//    order, named "<joint>_x", "<joint>_y", "<joint>_z" (zmpkit's joints have one coordinate
//    each; any orientation is such a product). Its cone range is not a per-axis limit: dropped,
//    with a note. q is qpos order with a ball's quaternion as its three angles.
//  - Ranges are limits when the joint is limited (`limited`, else MuJoCo 3.x's autolimits: a
//    range given means limited).
//  - Mass properties: the <inertial>, or with `inertiafromgeom` the geoms' (density × volume, or
//    their `mass`) for sphere, capsule, cylinder, ellipsoid and box geoms. A mesh geom that
//    counts for a body's inertia is an error that says what to add: zmpkit does not compute mesh
//    volumes.
//  - Geoms → visual shapes (MJCF does not separate visual and collision geometry; collisions stay
//    empty): box half-sizes → full sizes, cylinder/capsule half-lengths → lengths, inline meshes
//    as vertices and triangles, mesh files by path (an absent file costs only its drawing: the
//    renderer draws a stand-in; one note counts them). Planes, height fields, ellipsoids and SDFs
//    are not drawn. Colour: the material's when the geom has one and keeps the default rgba.
//  - Sensors: force and torque sensors on one site make one kForceTorque sensor named after the
//    site (unnamed sites: the sensor's name less a "_force"/"_torque" suffix), posed at the site;
//    gyro and accelerometer sensors on sites become kGyro / kAccelerometer, named after the sensor.
//  - Soles, per link, first found: rsdf files given in ModelLoadOptions::sole_files; a box site
//    whose name holds "sole" or "foot"; a box geom named so; the lowest box of a foot body. A named
//    box's sole is its own -z face: X_LF = X_LG * T(0, 0, -half height), the polygon its x-y
//    rectangle.

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "model/mjcf/defaults.h"
#include "model/mjcf/documents.h"
#include "model/mjcf/geometry.h"
#include "model/urdf/sole_support.h"
#include "model/urdf/xml_support.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;
using model_internal::mjcf::Defaults;
using model_internal::mjcf::Documents;
using model_internal::mjcf::GeomType;
using tinyxml2::XMLElement;

constexpr std::string_view kNotNeeded = "zmpkit reads the kinematics, the masses, shapes, sites and sensors only";
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr Eigen::Index kMaxHullVertices = 64;
const Eigen::Vector4d kDefaultGeomRgba(0.5, 0.5, 0.5, 1.0);

// The attributes zmpkit reads, per element kind; any other is noted as ignored.
const std::map<std::string, std::set<std::string, std::less<>>, std::less<>>& UsedAttributes() {
  static const auto* used = [] {
    const std::set<std::string, std::less<>> pose{"pos", "quat", "axisangle", "euler", "xyaxes", "zaxis"};
    const auto with_pose = [&](std::set<std::string, std::less<>> names) {
      names.insert(pose.begin(), pose.end());
      return names;
    };
    auto* map = new std::map<std::string, std::set<std::string, std::less<>>, std::less<>>{
        {"mujoco", {"model"}},
        {"compiler",
         {"angle", "eulerseq", "meshdir", "assetdir", "strippath", "autolimits", "inertiafromgeom", "inertiagrouprange",
          "boundmass", "boundinertia", "settotalmass", "coordinate"}},
        {"default", {"class"}},
        {"include", {"file"}},
        {"worldbody", {}},
        {"asset", {}},
        {"sensor", {}},
        {"body", with_pose({"name", "childclass"})},
        {"frame", with_pose({"name", "childclass"})},
        {"joint", {"name", "class", "type", "pos", "axis", "range", "limited", "ref"}},
        {"freejoint", {"name"}},
        {"geom", with_pose({"name", "class", "type", "fromto", "size", "rgba", "material", "mesh", "mass", "density", "group"})},
        {"site", with_pose({"name", "class", "type", "size"})},
        {"inertial", with_pose({"mass", "diaginertia", "fullinertia"})},
        {"mesh", {"name", "class", "file", "vertex", "face", "scale"}},
        {"material", {"name", "class", "rgba"}},
        {"force", {"name", "site"}},
        {"torque", {"name", "site"}},
        {"gyro", {"name", "site"}},
        {"accelerometer", {"name", "site"}},
    };
    return map;
  }();
  return *used;
}

bool LooksLikeSole(std::string_view name) {
  const std::string lower = model_internal::ToLower(name);
  return lower.find("sole") != std::string::npos || lower.find("foot") != std::string::npos;
}

// A group number as an int (a number outside int's range would be undefined to convert).
int GroupOf(double value) { return static_cast<int>(std::clamp(value, -1e9, 1e9)); }

std::string NameOf(const XMLElement* e) {
  const char* name = e->Attribute("name");
  return name != nullptr ? name : "";
}

struct Compiler {
  bool degree{true};  // MJCF's default angle unit
  std::string eulerseq{"xyz"};
  std::string meshdir;
  std::string assetdir;
  bool strippath{false};
  bool autolimits{true};  // MuJoCo 3.x's default (2.2.2's was false)
  enum class FromGeom { kFalse, kTrue, kAuto } inertia_from_geom{FromGeom::kAuto};
  int group_first{0};
  int group_last{5};
  double boundmass{0.0};
  double boundinertia{0.0};
  double settotalmass{-1.0};
};

struct JointSpec {
  const XMLElement* e{nullptr};
  std::string name;
  JointType type{JointType::kRevolute};
  bool free{false};
  Eigen::Vector3d pos{Eigen::Vector3d::Zero()};
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
  bool limited{false};
  double lower{0.0};
  double upper{0.0};
  double ref{0.0};
};

struct GeomSpec {
  const XMLElement* e{nullptr};
  std::string name;
  GeomType type{GeomType::kSphere};
  RigidTransform X_BG;
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  Eigen::Vector4d rgba{kDefaultGeomRgba};
  std::string material;
  std::string mesh;
  std::optional<double> mass;
  double density{1000.0};
  int group{0};
};

struct SiteSpec {
  const XMLElement* e{nullptr};
  std::string name;
  GeomType type{GeomType::kSphere};
  RigidTransform X_BS;
  Eigen::Vector3d size{Eigen::Vector3d::Constant(0.005)};
};

struct MassSpec {
  double mass{0.0};
  Eigen::Vector3d p_Bcom{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d I_Bcom{Eigen::Matrix3d::Zero()};
};

struct BodySpec {
  const XMLElement* e{nullptr};
  std::string name;
  int parent{-1};  // -1: the world
  RigidTransform X_PB;
  std::vector<JointSpec> joints;
  const XMLElement* inertial_element{nullptr};
  MassSpec inertial;
  std::vector<GeomSpec> geoms;
  std::vector<SiteSpec> sites;
  MassSpec mass;
  int link{-1};  // the link carrying the body's mass, -1 when not on the robot
};

struct MeshAsset {
  const XMLElement* e{nullptr};
  fs::path file;  // empty for inline vertices
  bool file_exists{false};
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi faces;
  Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
};

class MjcfReader {
 public:
  MjcfReader(const fs::path& path, const ModelLoadOptions& options, DiagnosticSink& sink)
      : docs_(path, sink), options_(options) {}

  std::optional<RobotModel> Load();

 private:
  // Attributes: the element's own, else its class's (defaults apply to the kinds that have them).
  const char* Attr(const XMLElement* e, std::string_view kind, const std::string& cls, const char* name,
                   const XMLElement** where = nullptr);
  std::optional<std::vector<double>> Numbers(const XMLElement* e, std::string_view kind, const std::string& cls,
                                             const char* name, std::size_t min_count, std::size_t max_count,
                                             std::string_view expected);
  bool Bool(const XMLElement* e, const char* name, bool fallback);
  void ReadSizes(const XMLElement* e, std::string_view kind, const std::string& cls, Eigen::Vector3d& size);
  std::optional<RigidTransform> Pose(const XMLElement* e, std::string_view kind, const std::string& cls);
  std::string ClassOf(const XMLElement* e, const std::string& childclass);
  void CheckAttributes(const XMLElement* e);

  void ReadCompiler(const XMLElement* e);
  void ReadAssets(const XMLElement* asset);
  void ReadBodyChildren(const XMLElement* parent, int body, const RigidTransform& X_BF, const std::string& childclass);
  void ReadJoint(const XMLElement* e, BodySpec& body, const std::string& cls);
  void ReadGeom(const XMLElement* e, int body, const RigidTransform& X_BF, const std::string& cls);
  void ReadSite(const XMLElement* e, int body, const RigidTransform& X_BF, const std::string& cls);
  void ReadInertial(const XMLElement* e, BodySpec& body);
  void CheckReferences(const XMLElement* section);
  bool ComputeMasses();
  bool Build(RobotModel& model);
  bool AddBody(int body, int parent_link, const RigidTransform& X_PB, RobotModel& model);
  void AddGeoms(RobotModel& model);
  void AddSensors(const XMLElement* root, RobotModel& model);
  void AddSoles(RobotModel& model);

  Documents docs_;
  const ModelLoadOptions& options_;
  Defaults defaults_;
  Compiler compiler_;
  std::map<std::string, MeshAsset, std::less<>> meshes_;
  std::map<std::string, Eigen::Vector4d, std::less<>> materials_;
  std::vector<BodySpec> bodies_;
  std::vector<GeomSpec> world_geoms_;
  std::vector<SiteSpec> world_sites_;
  std::map<std::string, std::pair<int, std::size_t>, std::less<>> site_of_name_;  // body, index in its sites
  std::set<std::string, std::less<>> joint_names_;
  std::set<std::string, std::less<>> body_names_{"world"};
  int joint_count_{0};
  int q_count_{0};
};

// ---- attributes ------------------------------------------------------------------------------------

const char* MjcfReader::Attr(const XMLElement* e, std::string_view kind, const std::string& cls, const char* name,
                             const XMLElement** where) {
  if (const char* value = e->Attribute(name)) {
    if (where != nullptr) *where = e;
    return value;
  }
  if (cls.empty()) return nullptr;
  const auto [value, at] = defaults_.Lookup(cls, kind, name);
  if (where != nullptr) *where = at;
  return value;
}

std::optional<std::vector<double>> MjcfReader::Numbers(const XMLElement* e, std::string_view kind,
                                                       const std::string& cls, const char* name,
                                                       std::size_t min_count, std::size_t max_count,
                                                       std::string_view expected) {
  const XMLElement* where = e;
  const char* text = Attr(e, kind, cls, name, &where);
  if (text == nullptr) return std::nullopt;
  auto values = model_internal::ParseNumbers(text);
  if (!values || values->size() < min_count || values->size() > max_count) {
    const std::string count =
        min_count == max_count ? fmt::format("{}", min_count) : fmt::format("{} to {}", min_count, max_count);
    docs_.Error(where, NameOf(e),
                fmt::format("<{} {}=\"{}\">: '{}' is not {} number{}; expected {}{}", where->Name(), name, text, name,
                            count, max_count == 1 ? "" : "s", expected,
                            where != e ? fmt::format(" (from the default class '{}')", cls) : ""));
    return std::nullopt;
  }
  return values;
}

// `size` takes one to three numbers and, as in MuJoCo, those given replace only the first ones:
// the class's sizes over the built-in ones, then the element's over those.
void MjcfReader::ReadSizes(const XMLElement* e, std::string_view kind, const std::string& cls, Eigen::Vector3d& size) {
  const auto fill = [&size](const std::vector<double>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) size[static_cast<Eigen::Index>(i)] = values[i];
  };
  constexpr std::string_view kExpected = "one to three sizes [m]";
  if (e->Attribute("size") != nullptr && defaults_.Lookup(cls, kind, "size").first != nullptr) {
    // The class's value, read through a lookup that skips the element's own.
    const auto [text, at] = defaults_.Lookup(cls, kind, "size");
    const auto values = model_internal::ParseNumbers(text);
    if (values && !values->empty() && values->size() <= 3) fill(*values);  // a bad one is reported where used alone
  }
  if (const auto values = Numbers(e, kind, cls, "size", 1, 3, kExpected)) fill(*values);
}

bool MjcfReader::Bool(const XMLElement* e, const char* name, bool fallback) {
  const char* text = e->Attribute(name);
  if (text == nullptr) return fallback;
  const std::string_view value(text);
  if (value == "true") return true;
  if (value == "false") return false;
  docs_.Error(e, NameOf(e), fmt::format("<{} {}=\"{}\">: expected \"true\" or \"false\"", e->Name(), name, text));
  return fallback;
}

std::string MjcfReader::ClassOf(const XMLElement* e, const std::string& childclass) {
  const char* cls = e->Attribute("class");
  if (cls == nullptr) return childclass.empty() ? "main" : childclass;
  if (!defaults_.Has(cls)) {
    docs_.Error(e, NameOf(e),
                fmt::format("<{} class=\"{}\">: there is no default class '{}'; expected the class of a <default>",
                            e->Name(), cls, cls));
    return "main";
  }
  return cls;
}

void MjcfReader::CheckAttributes(const XMLElement* e) {
  const auto& used = UsedAttributes();
  const auto it = used.find(std::string_view(e->Name()));
  if (it == used.end()) return;
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (it->second.count(std::string_view(a->Name())) == 0) {
      docs_.Ignore(e, fmt::format("ignored attributes of <{}>", e->Name()), a->Name(), kNotNeeded);
    }
  }
}

// pos and one of quat, axisangle, euler, xyaxes, zaxis (MuJoCo refuses two): the element's own,
// else its class's.
std::optional<RigidTransform> MjcfReader::Pose(const XMLElement* e, std::string_view kind, const std::string& cls) {
  RigidTransform X;
  const int errors = docs_.errors();
  if (const auto pos = Numbers(e, kind, cls, "pos", 3, 3, "three numbers x y z [m]")) {
    X.p = Eigen::Vector3d((*pos)[0], (*pos)[1], (*pos)[2]);
  }
  static constexpr const char* kForms[] = {"quat", "axisangle", "euler", "xyaxes", "zaxis"};
  std::vector<const char*> own;
  for (const char* form : kForms) {
    if (e->Attribute(form) != nullptr) own.push_back(form);
  }
  if (own.size() > 1) {
    docs_.Error(e, NameOf(e),
                fmt::format("<{}> has both '{}' and '{}'; expected one orientation (quat, axisangle, euler, xyaxes "
                            "or zaxis)",
                            e->Name(), own[0], own[1]));
    return std::nullopt;
  }
  const char* form = own.empty() ? nullptr : own.front();
  const std::string scope = own.empty() ? cls : "";
  if (form == nullptr && !cls.empty()) {
    for (const char* f : kForms) {
      if (defaults_.Lookup(cls, kind, f).first != nullptr) {
        form = f;
        break;
      }
    }
  }
  if (form != nullptr) {
    const std::string_view f(form);
    const double unit = compiler_.degree ? kDeg : 1.0;
    if (f == "quat") {
      if (const auto q = Numbers(e, kind, scope, form, 4, 4, "four numbers w x y z")) {
        const Eigen::Vector4d v((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
        if (v.norm() < 1e-12) {
          docs_.Error(e, NameOf(e), fmt::format("<{} quat>: the quaternion is zero; expected a non-zero w x y z", e->Name()));
        } else {
          const Eigen::Vector4d u = v.normalized();
          X.R = QuaternionWxyzToRotation(u[0], u[1], u[2], u[3]);
        }
      }
    } else if (f == "axisangle") {
      if (const auto a = Numbers(e, kind, scope, form, 4, 4, "four numbers: an axis x y z and an angle")) {
        const Eigen::Vector3d axis((*a)[0], (*a)[1], (*a)[2]);
        if (axis.norm() < 1e-12) {
          docs_.Error(e, NameOf(e), fmt::format("<{} axisangle>: the axis is zero; expected a non-zero axis", e->Name()));
        } else {
          X.R = AxisAngleToRotation(axis.normalized(), (*a)[3] * unit);
        }
      }
    } else if (f == "euler") {
      if (const auto a = Numbers(e, kind, scope, form, 3, 3, "three angles")) {
        X.R = model_internal::mjcf::EulerToRotation(Eigen::Vector3d((*a)[0], (*a)[1], (*a)[2]) * unit,
                                                    compiler_.eulerseq);
      }
    } else if (f == "xyaxes") {
      if (const auto a = Numbers(e, kind, scope, form, 6, 6, "six numbers: the x axis and the y axis")) {
        const Eigen::Vector3d x((*a)[0], (*a)[1], (*a)[2]);
        const Eigen::Vector3d y((*a)[3], (*a)[4], (*a)[5]);
        if (x.cross(y).norm() < 1e-12 * std::max(1.0, x.norm() * y.norm())) {
          docs_.Error(e, NameOf(e),
                      fmt::format("<{} xyaxes>: the axes are zero or parallel; expected two independent axes", e->Name()));
        } else {
          X.R = model_internal::mjcf::XyAxesToRotation(x, y);
        }
      }
    } else {
      if (const auto a = Numbers(e, kind, scope, form, 3, 3, "three numbers: the z axis")) {
        const Eigen::Vector3d z((*a)[0], (*a)[1], (*a)[2]);
        if (z.norm() < 1e-12) {
          docs_.Error(e, NameOf(e), fmt::format("<{} zaxis>: the axis is zero; expected a non-zero axis", e->Name()));
        } else {
          X.R = model_internal::mjcf::ZAxisToRotation(z);
        }
      }
    }
  }
  if (docs_.errors() != errors) return std::nullopt;
  return X;
}

// ---- sections ----------------------------------------------------------------------------------------

void MjcfReader::ReadCompiler(const XMLElement* e) {
  CheckAttributes(e);
  if (const char* angle = e->Attribute("angle")) {
    const std::string_view a(angle);
    if (a == "degree" || a == "radian") {
      compiler_.degree = a == "degree";
    } else {
      docs_.Error(e, "", fmt::format("<compiler angle=\"{}\">: expected \"degree\" or \"radian\"", angle));
    }
  }
  if (const char* seq = e->Attribute("eulerseq")) {
    const std::string_view s(seq);
    const bool ok = s.size() == 3 && std::all_of(s.begin(), s.end(), [](char c) {
                      return std::string_view("xyzXYZ").find(c) != std::string_view::npos;
                    });
    if (ok) {
      compiler_.eulerseq = seq;
    } else {
      docs_.Error(e, "", fmt::format("<compiler eulerseq=\"{}\">: expected three of x y z X Y Z", seq));
    }
  }
  if (const char* dir = e->Attribute("meshdir")) compiler_.meshdir = dir;
  if (const char* dir = e->Attribute("assetdir")) compiler_.assetdir = dir;
  compiler_.strippath = Bool(e, "strippath", compiler_.strippath);
  compiler_.autolimits = Bool(e, "autolimits", compiler_.autolimits);
  if (const char* from_geom = e->Attribute("inertiafromgeom")) {
    const std::string_view v(from_geom);
    if (v == "true") {
      compiler_.inertia_from_geom = Compiler::FromGeom::kTrue;
    } else if (v == "false") {
      compiler_.inertia_from_geom = Compiler::FromGeom::kFalse;
    } else if (v == "auto") {
      compiler_.inertia_from_geom = Compiler::FromGeom::kAuto;
    } else {
      docs_.Error(e, "", fmt::format("<compiler inertiafromgeom=\"{}\">: expected \"true\", \"false\" or \"auto\"", from_geom));
    }
  }
  if (const auto range = Numbers(e, "compiler", "", "inertiagrouprange", 2, 2, "two geom groups, first and last")) {
    compiler_.group_first = GroupOf((*range)[0]);
    compiler_.group_last = GroupOf((*range)[1]);
  }
  if (const auto v = Numbers(e, "compiler", "", "boundmass", 1, 1, "a mass [kg]")) compiler_.boundmass = v->front();
  if (const auto v = Numbers(e, "compiler", "", "boundinertia", 1, 1, "an inertia [kg m^2]")) compiler_.boundinertia = v->front();
  if (const auto v = Numbers(e, "compiler", "", "settotalmass", 1, 1, "a mass [kg]")) compiler_.settotalmass = v->front();
  if (const char* coordinate = e->Attribute("coordinate"); coordinate != nullptr && std::string_view(coordinate) != "local") {
    docs_.Error(e, "",
                fmt::format("<compiler coordinate=\"{}\">: zmpkit reads local coordinates only (MuJoCo 3.x removed "
                            "global ones); expected \"local\"",
                            coordinate));
  }
}

void MjcfReader::ReadAssets(const XMLElement* asset) {
  for (const XMLElement* e : docs_.Children(asset)) {
    const std::string_view kind = e->Name();
    if (kind != "mesh" && kind != "material") {
      docs_.Ignore(e, "ignored assets", kind, "zmpkit draws no textures, height fields or skins");
      continue;
    }
    CheckAttributes(e);
    const std::string cls = ClassOf(e, "");
    if (kind == "material") {
      Eigen::Vector4d rgba(1, 1, 1, 1);
      if (const auto v = Numbers(e, kind, cls, "rgba", 4, 4, "four numbers r g b a in [0, 1]")) {
        rgba = Eigen::Vector4d((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
      }
      materials_[NameOf(e)] = rgba;
      continue;
    }
    MeshAsset mesh;
    mesh.e = e;
    std::string name = NameOf(e);
    if (const auto scale = Numbers(e, kind, cls, "scale", 3, 3, "three scale factors")) {
      mesh.scale = Eigen::Vector3d((*scale)[0], (*scale)[1], (*scale)[2]);
    }
    if (const char* file = Attr(e, kind, cls, "file")) {
      fs::path relative = compiler_.strippath ? fs::path(file).filename() : fs::path(file);
      if (name.empty()) name = relative.stem().string();
      const std::string& dir = !compiler_.meshdir.empty() ? compiler_.meshdir : compiler_.assetdir;
      fs::path path = relative.is_absolute() ? relative : (fs::path(dir).is_absolute() ? fs::path(dir) : docs_.model_dir() / dir) / relative;
      mesh.file = path.lexically_normal();
      std::error_code ec;
      mesh.file_exists = fs::is_regular_file(mesh.file, ec);
    } else if (const auto vertex = Numbers(e, kind, cls, "vertex", 0, 1u << 30, "x y z triples")) {
      if (vertex->size() % 3 != 0 || vertex->size() < 12) {
        docs_.Error(e, name, fmt::format("<mesh vertex>: {} numbers; expected x y z triples, at least four vertices",
                                         vertex->size()));
        continue;
      }
      const auto n = static_cast<Eigen::Index>(vertex->size() / 3);
      mesh.vertices = Eigen::Map<const Eigen::Matrix3Xd>(vertex->data(), 3, n);
      if (const auto face = Numbers(e, kind, cls, "face", 0, 1u << 30, "vertex index triples")) {
        const bool ok = face->size() % 3 == 0 && std::all_of(face->begin(), face->end(), [n](double i) {
                          return i >= 0 && i < static_cast<double>(n) && i == std::floor(i);
                        });
        if (!ok) {
          docs_.Error(e, name, fmt::format("<mesh face>: expected triples of vertex indices from 0 to {}", n - 1));
          continue;
        }
        mesh.faces.resize(3, static_cast<Eigen::Index>(face->size() / 3));
        for (std::size_t i = 0; i < face->size(); ++i) mesh.faces(static_cast<Eigen::Index>(i % 3), static_cast<Eigen::Index>(i / 3)) = static_cast<int>((*face)[i]);
      } else {
        // MuJoCo draws a vertex-only mesh as its convex hull; the brute-force hull is for the few
        // vertices written inline (more are not drawn, with a note).
        if (n <= kMaxHullVertices) mesh.faces = model_internal::mjcf::ConvexHullTriangles(mesh.vertices);
      }
    } else if (docs_.errors() == 0) {
      docs_.Error(e, name, "<mesh> has neither 'file' nor 'vertex'; expected a mesh file or inline vertices");
      continue;
    }
    if (name.empty()) {
      docs_.Error(e, "", "<mesh> has no name and no file; expected a 'name'");
      continue;
    }
    meshes_[name] = std::move(mesh);
  }
}

void MjcfReader::ReadBodyChildren(const XMLElement* parent, int body, const RigidTransform& X_BF,
                                  const std::string& childclass) {
  for (const XMLElement* e : docs_.Children(parent)) {
    const std::string_view kind = e->Name();
    if (kind == "body" || kind == "frame") {
      CheckAttributes(e);
      const char* own_class = e->Attribute("childclass");
      if (own_class != nullptr && !defaults_.Has(own_class)) {
        docs_.Error(e, NameOf(e), fmt::format("<{} childclass=\"{}\">: there is no default class '{}'; expected the "
                                              "class of a <default>", kind, own_class, own_class));
      }
      const std::string inner_class = own_class != nullptr ? own_class : childclass;
      const auto pose = Pose(e, kind, "");
      if (!pose) continue;
      if (kind == "frame") {
        ReadBodyChildren(e, body, X_BF * *pose, inner_class);
        continue;
      }
      BodySpec spec;
      spec.e = e;
      spec.name = NameOf(e).empty() ? fmt::format("body{}", bodies_.size() + 1) : NameOf(e);
      spec.parent = body;
      spec.X_PB = X_BF * *pose;
      if (!body_names_.insert(spec.name).second) {
        docs_.Error(e, spec.name, fmt::format("a second body named '{}'; expected unique body names", spec.name));
        continue;
      }
      const int index = static_cast<int>(bodies_.size());
      bodies_.push_back(std::move(spec));
      ReadBodyChildren(e, index, RigidTransform::Identity(), inner_class);
    } else if (kind == "joint" || kind == "freejoint") {
      CheckAttributes(e);
      if (body < 0) {
        docs_.Error(e, NameOf(e), fmt::format("a <{}> directly in <worldbody>; expected it in a <body>", kind));
        continue;
      }
      ReadJoint(e, bodies_[static_cast<std::size_t>(body)], kind == "joint" ? ClassOf(e, childclass) : "");
    } else if (kind == "geom") {
      CheckAttributes(e);
      ReadGeom(e, body, X_BF, ClassOf(e, childclass));
    } else if (kind == "site") {
      CheckAttributes(e);
      ReadSite(e, body, X_BF, ClassOf(e, childclass));
    } else if (kind == "inertial") {
      CheckAttributes(e);
      if (body < 0) {
        docs_.Error(e, "", "an <inertial> directly in <worldbody>; expected it in a <body>");
        continue;
      }
      ReadInertial(e, bodies_[static_cast<std::size_t>(body)]);
    } else if (kind == "replicate" || kind == "attach" || kind == "composite" || kind == "flexcomp") {
      docs_.Error(e, NameOf(e),
                  fmt::format("<{}> makes bodies zmpkit does not generate; expected the model with it expanded (MuJoCo's "
                              "`compile` sample writes the expanded model)",
                              kind));
    } else {
      docs_.Ignore(e, fmt::format("ignored <{}> elements", kind), "", kNotNeeded);
    }
  }
}

void MjcfReader::ReadJoint(const XMLElement* e, BodySpec& body, const std::string& cls) {
  const std::string_view kind = e->Name();
  JointSpec joint;
  joint.e = e;
  const std::string given_name = NameOf(e);
  joint.name = given_name.empty() ? fmt::format("joint{}", joint_count_) : given_name;
  ++joint_count_;
  if (!given_name.empty() && !joint_names_.insert(given_name).second) {
    docs_.Error(e, given_name, fmt::format("a second joint named '{}'; expected unique joint names", given_name));
    return;
  }
  const char* type = kind == "freejoint" ? "free" : Attr(e, kind, cls, "type");
  const std::string_view t = type != nullptr ? type : "hinge";
  bool ball = false;
  if (t == "free") {
    joint.free = true;
    joint.type = JointType::kFree;
    body.joints.push_back(std::move(joint));
    return;
  }
  if (t == "slide") {
    joint.type = JointType::kPrismatic;
  } else if (t == "ball") {
    ball = true;
  } else if (t != "hinge") {
    docs_.Error(e, joint.name, fmt::format("<joint type=\"{}\">: expected hinge, slide, ball or free", t));
    return;
  }
  if (const auto pos = Numbers(e, kind, cls, "pos", 3, 3, "three numbers x y z [m]")) {
    joint.pos = Eigen::Vector3d((*pos)[0], (*pos)[1], (*pos)[2]);
  }
  if (const auto axis = Numbers(e, kind, cls, "axis", 3, 3, "three numbers x y z")) {
    joint.axis = Eigen::Vector3d((*axis)[0], (*axis)[1], (*axis)[2]);
    if (joint.axis.norm() < 1e-12) {
      docs_.Error(e, joint.name, "<joint axis>: the axis is zero; expected a non-zero direction");
      return;
    }
    joint.axis.normalize();
  }
  const double unit = (joint.type == JointType::kRevolute && compiler_.degree) ? kDeg : 1.0;
  const auto range = Numbers(e, kind, cls, "range", 2, 2, "two numbers, lower and upper");
  if (const auto ref = Numbers(e, kind, cls, "ref", 1, 1, "a number")) joint.ref = ref->front() * unit;
  const char* limited = Attr(e, kind, cls, "limited");
  const std::string_view l = limited != nullptr ? limited : "auto";
  if (l == "true" || l == "false") {
    joint.limited = l == "true";
  } else if (l == "auto") {
    joint.limited = range.has_value();
    if (range && !compiler_.autolimits) {
      docs_.Warning(e, joint.name,
                    "the joint has a range but no 'limited' and <compiler autolimits=\"false\">: taken as limited "
                    "(MuJoCo would refuse it); set limited=\"true\" or \"false\"");
    }
  } else {
    docs_.Error(e, joint.name, fmt::format("<joint limited=\"{}\">: expected \"true\", \"false\" or \"auto\"", l));
  }
  if (range && joint.limited) {
    joint.lower = (*range)[0] * unit;
    joint.upper = (*range)[1] * unit;
  }
  if (!ball) {
    body.joints.push_back(std::move(joint));
    return;
  }
  // A ball: three hinges about the body's x, y, z at its pos (see the file comment).
  if (joint.limited) {
    docs_.Ignore(e, "ignored ranges of ball joints", "", "a cone range is no limit on the three hinges that stand for the ball");
  }
  docs_.Ignore(e, "ball joints read as three hinges about x, y, z, named <joint>_x, _y, _z", "",
               "zmpkit's joints have one coordinate each");
  const std::string base = joint.name;
  for (int k = 0; k < 3; ++k) {
    JointSpec hinge = joint;
    hinge.name = base + std::string("_") + "xyz"[k];
    hinge.type = JointType::kRevolute;
    hinge.axis = Eigen::Vector3d::Unit(k);
    hinge.limited = false;
    hinge.ref = 0.0;
    body.joints.push_back(std::move(hinge));
  }
}

void MjcfReader::ReadGeom(const XMLElement* e, int body, const RigidTransform& X_BF, const std::string& cls) {
  constexpr std::string_view kind = "geom";
  GeomSpec geom;
  geom.e = e;
  geom.name = NameOf(e);
  const char* mesh = Attr(e, kind, cls, "mesh");
  const char* type = Attr(e, kind, cls, "type");
  const auto parsed = model_internal::mjcf::ParseGeomType(type != nullptr ? type : (mesh != nullptr ? "mesh" : "sphere"));
  if (!parsed) {
    docs_.Error(e, geom.name,
                fmt::format("<geom type=\"{}\">: expected plane, hfield, sphere, capsule, ellipsoid, cylinder, box, "
                            "mesh or sdf",
                            type));
    return;
  }
  geom.type = *parsed;
  if (mesh != nullptr) geom.mesh = mesh;
  ReadSizes(e, kind, cls, geom.size);
  const auto pose = Pose(e, kind, cls);
  if (!pose) return;
  geom.X_BG = X_BF * *pose;
  if (const auto fromto = Numbers(e, kind, cls, "fromto", 6, 6, "six numbers: the two end points")) {
    const Eigen::Vector3d from((*fromto)[0], (*fromto)[1], (*fromto)[2]);
    const Eigen::Vector3d to((*fromto)[3], (*fromto)[4], (*fromto)[5]);
    const bool along = geom.type == GeomType::kCapsule || geom.type == GeomType::kCylinder ||
                       geom.type == GeomType::kBox || geom.type == GeomType::kEllipsoid;
    if (!along || (to - from).norm() < 1e-12) {
      docs_.Error(e, geom.name, "<geom fromto>: expected two distinct points on a capsule, cylinder, box or ellipsoid");
      return;
    }
    geom.X_BG = X_BF * RigidTransform{model_internal::mjcf::ZAxisToRotation(to - from), 0.5 * (from + to)};
    const double half = 0.5 * (to - from).norm();
    geom.size[(geom.type == GeomType::kCapsule || geom.type == GeomType::kCylinder) ? 1 : 2] = half;
  }
  if (const auto rgba = Numbers(e, kind, cls, "rgba", 4, 4, "four numbers r g b a in [0, 1]")) {
    geom.rgba = Eigen::Vector4d((*rgba)[0], (*rgba)[1], (*rgba)[2], (*rgba)[3]);
  }
  if (const char* material = Attr(e, kind, cls, "material")) geom.material = material;
  if (const auto mass = Numbers(e, kind, cls, "mass", 1, 1, "a non-negative mass [kg]")) {
    if (mass->front() < 0.0) {
      docs_.Error(e, geom.name,
                  fmt::format("<geom mass=\"{}\">: the mass is negative; expected a non-negative mass [kg]", mass->front()));
    }
    geom.mass = mass->front();
  }
  if (const auto density = Numbers(e, kind, cls, "density", 1, 1, "a non-negative density [kg/m^3]")) {
    if (density->front() < 0.0) {
      docs_.Error(e, geom.name,
                  fmt::format("<geom density=\"{}\">: the density is negative; expected a non-negative density [kg/m^3]",
                              density->front()));
    }
    geom.density = density->front();
  }
  if (const auto group = Numbers(e, kind, cls, "group", 1, 1, "a geom group")) geom.group = GroupOf(group->front());
  if (body < 0) {
    world_geoms_.push_back(std::move(geom));
  } else {
    bodies_[static_cast<std::size_t>(body)].geoms.push_back(std::move(geom));
  }
}

void MjcfReader::ReadSite(const XMLElement* e, int body, const RigidTransform& X_BF, const std::string& cls) {
  constexpr std::string_view kind = "site";
  SiteSpec site;
  site.e = e;
  site.name = NameOf(e);
  if (const char* type = Attr(e, kind, cls, "type")) {
    const auto parsed = model_internal::mjcf::ParseGeomType(type);
    if (!parsed) {
      docs_.Error(e, site.name, fmt::format("<site type=\"{}\">: expected sphere, capsule, ellipsoid, cylinder or box", type));
      return;
    }
    site.type = *parsed;
  }
  ReadSizes(e, kind, cls, site.size);
  const auto pose = Pose(e, kind, cls);
  if (!pose) return;
  site.X_BS = X_BF * *pose;
  std::vector<SiteSpec>& list = body < 0 ? world_sites_ : bodies_[static_cast<std::size_t>(body)].sites;
  if (!site.name.empty()) site_of_name_[site.name] = {body, list.size()};
  list.push_back(std::move(site));
}

void MjcfReader::ReadInertial(const XMLElement* e, BodySpec& body) {
  constexpr std::string_view kind = "inertial";
  if (body.inertial_element != nullptr) {
    docs_.Error(e, body.name, fmt::format("body '{}' has a second <inertial>; expected one", body.name));
    return;
  }
  body.inertial_element = e;
  const auto mass = Numbers(e, kind, "", "mass", 1, 1, "a non-negative mass [kg]");
  if (!mass) {
    if (e->Attribute("mass") == nullptr) {
      docs_.Error(e, body.name, "<inertial> has no 'mass' attribute; expected the body's mass [kg]");
    }
    return;
  }
  if (mass->front() < 0.0) {
    docs_.Error(e, body.name,
                fmt::format("<inertial mass=\"{}\">: the mass is negative; expected a non-negative mass [kg]",
                            e->Attribute("mass")));
    return;
  }
  if (e->Attribute("pos") == nullptr) {
    docs_.Error(e, body.name, "<inertial> has no 'pos' attribute; expected the centre of mass x y z [m] in the body frame");
    return;
  }
  const auto pose = Pose(e, kind, "");
  if (!pose) return;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  if (const auto full = Numbers(e, kind, "", "fullinertia", 6, 6, "six numbers ixx iyy izz ixy ixz iyz [kg m^2]")) {
    const auto& f = *full;
    I << f[0], f[3], f[4], f[3], f[1], f[5], f[4], f[5], f[2];
  } else if (const auto diag = Numbers(e, kind, "", "diaginertia", 3, 3, "three principal moments [kg m^2]")) {
    if (std::any_of(diag->begin(), diag->end(), [](double v) { return v < 0.0; })) {
      docs_.Error(e, body.name, "<inertial diaginertia>: a moment is negative; expected three non-negative moments [kg m^2]");
      return;
    }
    I = Eigen::Vector3d((*diag)[0], (*diag)[1], (*diag)[2]).asDiagonal();
  } else if (e->Attribute("fullinertia") == nullptr && e->Attribute("diaginertia") == nullptr) {
    docs_.Error(e, body.name, "<inertial> has neither 'diaginertia' nor 'fullinertia'; expected the body's inertia");
    return;
  } else {
    return;
  }
  body.inertial.mass = mass->front();
  body.inertial.p_Bcom = pose->p;
  body.inertial.I_Bcom = pose->R * I * pose->R.transpose();
}

// Names that other elements refer to must exist (MuJoCo refuses the model otherwise), even in
// the sections zmpkit ignores: a typo there is a typo in the model.
void MjcfReader::CheckReferences(const XMLElement* section) {
  for (const XMLElement* e : docs_.Children(section)) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
      const std::string_view attr = a->Name();
      const std::string_view base = attr.ends_with('1') || attr.ends_with('2') ? attr.substr(0, attr.size() - 1) : attr;
      const std::string value = a->Value();
      bool known = true;
      if (base == "joint") known = joint_names_.count(value) != 0;
      else if (base == "site") known = site_of_name_.count(value) != 0;
      else if (base == "body") known = body_names_.count(value) != 0;
      if (known) continue;
      const std::string name = NameOf(e);
      docs_.Error(e, name,
                  fmt::format("<{}>{} names {} '{}', which is not defined; expected the name of a <{}>", e->Name(),
                              name.empty() ? "" : fmt::format(" '{}'", name), base, value, base));
    }
    CheckReferences(e);
  }
}

// ---- mass properties -------------------------------------------------------------------------------

bool MjcfReader::ComputeMasses() {
  using FromGeom = Compiler::FromGeom;
  for (BodySpec& body : bodies_) {
    const bool from_geoms = compiler_.inertia_from_geom == FromGeom::kTrue ||
                            (compiler_.inertia_from_geom == FromGeom::kAuto && body.inertial_element == nullptr);
    if (!from_geoms) {
      body.mass = body.inertial;
    } else {
      struct Part {
        double mass;
        RigidTransform X_BG;
        Eigen::Vector3d I_G;
      };
      std::vector<Part> parts;
      for (const GeomSpec& geom : body.geoms) {
        if (geom.group < compiler_.group_first || geom.group > compiler_.group_last) continue;
        if (geom.type == GeomType::kPlane) continue;
        const auto volume = model_internal::mjcf::PrimitiveVolume(geom.type, geom.size);
        if (!volume) {
          if ((geom.mass && *geom.mass == 0.0) || (!geom.mass && geom.density == 0.0)) continue;
          std::string what = "a " + std::string(geom.e->Attribute("type") != nullptr ? geom.e->Attribute("type") : "mesh");
          if (const auto it = meshes_.find(geom.mesh); it != meshes_.end() && !it->second.file.empty()) {
            what = it->second.file_exists ? fmt::format("mesh {}", it->second.file.string())
                                          : fmt::format("mesh {} (missing)", it->second.file.string());
          }
          docs_.Error(geom.e, body.name,
                      fmt::format("the mass properties of body '{}' cannot be known: its geom is {}, which counts "
                                  "for the body's inertia (inertiafromgeom) and zmpkit computes the inertia of "
                                  "primitive geoms only; add an <inertial> to the body{}, or mass=\"0\" to the geom",
                                  body.name, what,
                                  compiler_.inertia_from_geom == FromGeom::kTrue ? " and <compiler inertiafromgeom=\"auto\">" : ""));
          continue;
        }
        const double mass = geom.mass ? *geom.mass : geom.density * *volume;
        parts.push_back({mass, geom.X_BG, model_internal::mjcf::PrimitiveInertia(geom.type, geom.size, mass)});
      }
      MassSpec total;
      for (const Part& part : parts) {
        total.mass += part.mass;
        total.p_Bcom += part.mass * part.X_BG.p;
      }
      if (total.mass > 0.0) total.p_Bcom /= total.mass;
      for (const Part& part : parts) {
        const Eigen::Vector3d d = part.X_BG.p - total.p_Bcom;
        total.I_Bcom += part.X_BG.R * part.I_G.asDiagonal() * part.X_BG.R.transpose() +
                        part.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      }
      body.mass = total;
    }
    if (compiler_.boundmass > 0.0) body.mass.mass = std::max(body.mass.mass, compiler_.boundmass);
    if (compiler_.boundinertia > 0.0) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(body.mass.I_Bcom);
      const Eigen::Vector3d moments = eigen.eigenvalues().cwiseMax(compiler_.boundinertia);
      body.mass.I_Bcom = eigen.eigenvectors() * moments.asDiagonal() * eigen.eigenvectors().transpose();
    }
    body.mass.I_Bcom = 0.5 * (body.mass.I_Bcom + body.mass.I_Bcom.transpose());
  }
  if (compiler_.settotalmass > 0.0) {
    double total = 0.0;
    for (const BodySpec& body : bodies_) total += body.mass.mass;
    if (total > 0.0) {
      const double scale = compiler_.settotalmass / total;
      for (BodySpec& body : bodies_) {
        body.mass.mass *= scale;
        body.mass.I_Bcom *= scale;
      }
    }
  }
  return docs_.errors() == 0;
}

// ---- the model ---------------------------------------------------------------------------------------

std::optional<RobotModel> MjcfReader::Load() {
  if (!docs_.Load()) return std::nullopt;
  const XMLElement* root = docs_.root();
  CheckAttributes(root);
  const auto sections = docs_.Children(root);
  for (const XMLElement* e : sections) {
    if (std::string_view(e->Name()) == "compiler") ReadCompiler(e);
  }
  for (const XMLElement* e : sections) {
    if (std::string_view(e->Name()) != "default") continue;
    CheckAttributes(e);
    defaults_.Read(e, docs_, [this](const XMLElement* d) {
      const std::string_view kind = d->Name();
      if (kind == "joint" || kind == "geom" || kind == "site" || kind == "mesh" || kind == "material") {
        CheckAttributes(d);
      } else {
        docs_.Ignore(d, "ignored defaults", kind, kNotNeeded);
      }
    });
  }
  for (const XMLElement* e : sections) {
    if (std::string_view(e->Name()) == "asset") ReadAssets(e);
  }
  const XMLElement* worldbody = nullptr;
  for (const XMLElement* e : sections) {
    const std::string_view kind = e->Name();
    if (kind == "worldbody") {
      if (worldbody == nullptr) worldbody = e;
      ReadBodyChildren(e, -1, RigidTransform::Identity(), "");
    } else if (kind != "compiler" && kind != "default" && kind != "asset" && kind != "sensor") {
      docs_.Ignore(e, fmt::format("ignored <{}> sections", kind), "", kNotNeeded);
    }
  }
  for (const XMLElement* e : sections) {
    const std::string_view kind = e->Name();
    if (kind == "sensor" || kind == "actuator" || kind == "tendon" || kind == "equality" || kind == "contact") {
      CheckReferences(e);
    }
  }
  if (docs_.errors() > 0) return std::nullopt;
  if (bodies_.empty()) {
    docs_.Error(worldbody != nullptr ? worldbody : root, "",
                "the model has no body in <worldbody>; expected the robot's bodies");
    return std::nullopt;
  }
  if (!ComputeMasses()) return std::nullopt;

  RobotModel model;
  const char* model_name = root->Attribute("model");
  model.name = model_name != nullptr ? model_name : docs_.main_path().stem().string();
  model.source_path = docs_.main_path().string();
  if (!Build(model)) return std::nullopt;
  AddGeoms(model);
  AddSensors(root, model);
  AddSoles(model);
  docs_.FlushIgnored();
  if (docs_.errors() > 0) return std::nullopt;
  return model;
}

bool MjcfReader::Build(RobotModel& model) {
  // Top-level bodies, and which of them carry joints in their subtree.
  std::vector<int> tops;
  std::vector<int> moving_tops;
  std::vector<int> root_of(bodies_.size(), -1);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const int parent = bodies_[b].parent;
    root_of[b] = parent < 0 ? static_cast<int>(b) : root_of[static_cast<std::size_t>(parent)];
    if (parent < 0) tops.push_back(static_cast<int>(b));
  }
  for (const int top : tops) {
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      if (root_of[b] == top && !bodies_[b].joints.empty()) {
        moving_tops.push_back(top);
        break;
      }
    }
  }
  const auto top_name = [&](int t) { return "'" + bodies_[static_cast<std::size_t>(t)].name + "'"; };
  if (moving_tops.size() > 1) {
    std::vector<std::string> names;
    for (const int t : moving_tops) names.push_back(top_name(t));
    const BodySpec& second = bodies_[static_cast<std::size_t>(moving_tops[1])];
    docs_.Error(second.e, second.name,
                fmt::format("{} top-level bodies have joints ({}); expected one robot under <worldbody>",
                            moving_tops.size(), fmt::join(names, ", ")));
    return false;
  }
  if (moving_tops.empty() && tops.size() > 1) {
    const BodySpec& second = bodies_[static_cast<std::size_t>(tops[1])];
    docs_.Error(second.e, second.name,
                fmt::format("{} top-level bodies and none has a joint; expected one robot under <worldbody>", tops.size()));
    return false;
  }
  const int robot = moving_tops.empty() ? tops.front() : moving_tops.front();
  for (const int top : tops) {
    if (top == robot) continue;
    const BodySpec& scenery = bodies_[static_cast<std::size_t>(top)];
    docs_.Warning(scenery.e, scenery.name,
                  fmt::format("top-level body '{}' has no joint and is not part of the robot {}: skipped", scenery.name,
                              top_name(robot)));
  }
  // Free joints: on the robot's top body, alone.
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodySpec& body = bodies_[b];
    for (const JointSpec& joint : body.joints) {
      if (!joint.free) continue;
      if (static_cast<int>(b) != robot) {
        docs_.Error(joint.e, joint.name,
                    fmt::format("body '{}' has a free joint but is not the robot's top body; expected free joints on "
                                "top-level bodies only",
                                body.name));
        return false;
      }
      if (body.joints.size() > 1) {
        docs_.Error(joint.e, body.name, "the robot's top body has a free joint and other joints; expected a free joint alone");
        return false;
      }
    }
  }

  BodySpec& top = bodies_[static_cast<std::size_t>(robot)];
  const bool free_root = !top.joints.empty() && top.joints.front().free;
  if (free_root || top.joints.empty()) {
    Link link;
    link.name = top.name;
    link.joint.type = free_root ? JointType::kFree : JointType::kFixed;
    link.joint.X_PJ = top.X_PB;
    link.joint.source_line = (free_root ? top.joints.front().e : top.e)->GetLineNum();
    if (free_root) link.joint.name = top.joints.front().name;
    model.links.push_back(std::move(link));
    top.link = 0;
  } else {
    Link world;
    world.name = "world";
    world.joint.type = JointType::kFixed;
    model.links.push_back(std::move(world));
    if (!AddBody(robot, 0, top.X_PB, model)) return false;
  }
  // Bodies are stored parents first (document order), so one pass keeps links parents first.
  for (std::size_t b = static_cast<std::size_t>(robot) + 1; b < bodies_.size(); ++b) {
    if (root_of[b] != robot) continue;
    const BodySpec& body = bodies_[b];
    const int parent_link = bodies_[static_cast<std::size_t>(body.parent)].link;
    if (!AddBody(static_cast<int>(b), parent_link, body.X_PB, model)) return false;
  }
  for (const BodySpec& body : bodies_) {
    if (body.link < 0) continue;
    Link& link = model.links[static_cast<std::size_t>(body.link)];
    link.mass = body.mass.mass;
    link.p_LLcom = body.mass.p_Bcom;
    link.I_Lcom_L = body.mass.I_Bcom;
  }
  return docs_.errors() == 0;
}

bool MjcfReader::AddBody(int b, int parent_link, const RigidTransform& X_PB, RobotModel& model) {
  BodySpec& body = bodies_[static_cast<std::size_t>(b)];
  if (body.joints.empty()) {
    Link link;
    link.name = body.name;
    link.parent = parent_link;
    link.joint.type = JointType::kFixed;
    link.joint.X_PJ = X_PB;
    link.joint.source_line = body.e->GetLineNum();
    body.link = static_cast<int>(model.links.size());
    model.links.push_back(std::move(link));
    return true;
  }
  int parent = parent_link;
  for (std::size_t k = 0; k < body.joints.size(); ++k) {
    const JointSpec& spec = body.joints[k];
    Link link;
    link.name = k + 1 == body.joints.size() ? body.name : body.name + "/" + spec.name;
    link.parent = parent;
    Joint& joint = link.joint;
    joint.name = spec.name;
    joint.type = spec.type;
    joint.axis_J = spec.axis;
    // X_PJ = X_PB * T(pos) * Motion(-ref): q is qpos, and qpos = ref puts the body at its pose
    // in the file, as in MuJoCo.
    joint.X_PJ = (k == 0 ? X_PB : RigidTransform::Identity()) * RigidTransform::FromTranslation(spec.pos);
    if (spec.ref != 0.0) {
      joint.X_PJ = joint.X_PJ * (spec.type == JointType::kRevolute
                                     ? RigidTransform::FromRotation(AxisAngleToRotation(spec.axis, -spec.ref))
                                     : RigidTransform::FromTranslation(-spec.ref * spec.axis));
    }
    joint.X_JL = RigidTransform::FromTranslation(-spec.pos);
    if (spec.limited) {
      joint.lower = spec.lower;
      joint.upper = spec.upper;
    }
    joint.q_index = q_count_++;
    joint.source_line = spec.e->GetLineNum();
    parent = static_cast<int>(model.links.size());
    model.links.push_back(std::move(link));
  }
  body.link = parent;
  return true;
}

// ---- geoms, sensors, soles ------------------------------------------------------------------------

void MjcfReader::AddGeoms(RobotModel& model) {
  const XMLElement* first_missing = nullptr;
  int missing = 0;
  for (const BodySpec& body : bodies_) {
    if (body.link < 0) continue;
    for (const GeomSpec& geom : body.geoms) {
      VisualShape shape;
      shape.X_LG = geom.X_BG;
      switch (geom.type) {
        case GeomType::kBox:
          shape.kind = VisualShape::Kind::kBox;
          shape.size = 2.0 * geom.size;
          break;
        case GeomType::kSphere:
          shape.kind = VisualShape::Kind::kSphere;
          shape.size = Eigen::Vector3d(geom.size[0], 0.0, 0.0);
          break;
        case GeomType::kCylinder:
        case GeomType::kCapsule:
          shape.kind = geom.type == GeomType::kCylinder ? VisualShape::Kind::kCylinder : VisualShape::Kind::kCapsule;
          shape.size = Eigen::Vector3d(geom.size[0], 2.0 * geom.size[1], 0.0);
          break;
        case GeomType::kMesh: {
          const auto it = meshes_.find(geom.mesh);
          if (it == meshes_.end()) {
            docs_.Error(geom.e, geom.name,
                        fmt::format("<geom mesh=\"{}\">: there is no mesh '{}'; expected the name of a <mesh> asset",
                                    geom.mesh, geom.mesh));
            continue;
          }
          const MeshAsset& mesh = it->second;
          shape.kind = VisualShape::Kind::kMesh;
          if (!mesh.file.empty()) {
            shape.mesh_path = mesh.file.string();
            shape.size = mesh.scale;
            if (!mesh.file_exists && missing++ == 0) first_missing = geom.e;
          } else {
            if (mesh.faces.cols() == 0) {
              docs_.Ignore(geom.e, "inline meshes not drawn (no faces, and coplanar or more than 64 vertices)", "",
                          "zmpkit computes the hull of a few inline vertices only");
              continue;
            }
            shape.size = Eigen::Vector3d::Ones();
            shape.mesh_vertices = mesh.scale.asDiagonal() * mesh.vertices;
            shape.mesh_triangles = mesh.faces;
          }
          break;
        }
        case GeomType::kEllipsoid:
          docs_.Ignore(geom.e, "ellipsoid geoms not drawn", "", "zmpkit's shapes have no ellipsoid");
          continue;
        default:
          docs_.Ignore(geom.e, "plane, height field and SDF geoms on the robot not drawn", "", "zmpkit has no such shapes");
          continue;
      }
      Eigen::Vector4d rgba = geom.rgba;
      if (!geom.material.empty()) {
        const auto it = materials_.find(geom.material);
        if (it == materials_.end()) {
          docs_.Error(geom.e, geom.name,
                      fmt::format("<geom material=\"{}\">: there is no material '{}'; expected the name of a "
                                  "<material> asset",
                                  geom.material, geom.material));
          continue;
        }
        if (rgba == kDefaultGeomRgba) rgba = it->second;
      }
      shape.rgba = rgba;
      model.links[static_cast<std::size_t>(body.link)].visuals.push_back(std::move(shape));
    }
  }
  if (missing > 0) {
    docs_.Note(first_missing, "",
               fmt::format("{} mesh geom{} without {} mesh file (the first here): drawn as stand-in{}; no mass depends "
                           "on them",
                           missing, missing == 1 ? "" : "s", missing == 1 ? "its" : "their", missing == 1 ? "" : "s"));
  }
}

void MjcfReader::AddSensors(const XMLElement* root, RobotModel& model) {
  std::map<const SiteSpec*, std::size_t> ft_of_site;  // site → index in model.sensors
  int count = 0;
  for (const XMLElement* section : docs_.Children(root)) {
    if (std::string_view(section->Name()) != "sensor") continue;
    CheckAttributes(section);
    for (const XMLElement* e : docs_.Children(section)) {
      const std::string_view kind = e->Name();
      const int index = count++;
      const bool ft = kind == "force" || kind == "torque";
      if (!ft && kind != "gyro" && kind != "accelerometer") {
        docs_.Ignore(e, "ignored sensors", kind, "zmpkit uses force, torque, gyro and accelerometer sensors");
        continue;
      }
      CheckAttributes(e);
      const char* site_name = e->Attribute("site");
      if (site_name == nullptr) {
        docs_.Error(e, NameOf(e), fmt::format("<{}> has no 'site' attribute; expected the site it measures at", kind));
        continue;
      }
      const auto [body, at] = site_of_name_.at(site_name);  // CheckReferences made sure it exists
      if (body < 0 || bodies_[static_cast<std::size_t>(body)].link < 0) {
        docs_.Ignore(e, "ignored sensors on sites off the robot", kind, "they measure nothing of the robot");
        continue;
      }
      const BodySpec& owner = bodies_[static_cast<std::size_t>(body)];
      const SiteSpec& site = owner.sites[at];
      Sensor sensor;
      sensor.link = owner.link;
      sensor.X_LS = site.X_BS;
      std::string name = NameOf(e);
      if (ft) {
        if (ft_of_site.count(&site) != 0) continue;
        sensor.type = Sensor::Type::kForceTorque;
        sensor.name = site.name;
        ft_of_site.emplace(&site, model.sensors.size());
      } else {
        sensor.type = kind == "gyro" ? Sensor::Type::kGyro : Sensor::Type::kAccelerometer;
        sensor.name = name.empty() ? fmt::format("sensor{}", index) : name;
      }
      model.sensors.push_back(std::move(sensor));
    }
  }
}

void MjcfReader::AddSoles(RobotModel& model) {
  if (!options_.sole_files.empty()) {
    std::vector<model_internal::PlanarSurface> surfaces;
    for (const fs::path& file : options_.sole_files) {
      if (!model_internal::ReadRsdfFile(file, surfaces, docs_.sink())) {
        docs_.Error(nullptr, "", fmt::format("the sole file {} could not be read (see above)", file.string()));
      }
    }
    model_internal::AddSolesFromSurfaces(surfaces, options_, model, docs_.sink());
  }
  const auto has_sole = [&model](int link) { return model.FindSoleOnLink(link) != nullptr; };
  const auto add_box_sole = [&](int link, const std::string& name, const RigidTransform& X_LG,
                                const Eigen::Vector3d& half, const char* what) {
    Sole sole;
    sole.name = name;
    sole.link = link;
    sole.X_LF = X_LG * RigidTransform::FromTranslation({0.0, 0.0, -half[2]});
    sole.polygon_F = {{-half[0], -half[1]}, {half[0], -half[1]}, {half[0], half[1]}, {-half[0], half[1]}};
    sole.origin = fmt::format("{} {}", what, name);
    model.soles.push_back(std::move(sole));
  };
  for (const BodySpec& body : bodies_) {
    for (const SiteSpec& site : body.sites) {
      if (body.link < 0 || site.type != GeomType::kBox || !LooksLikeSole(site.name) || has_sole(body.link)) continue;
      add_box_sole(body.link, site.name, site.X_BS, site.size, "box site");
    }
  }
  for (const BodySpec& body : bodies_) {
    for (const GeomSpec& geom : body.geoms) {
      if (body.link < 0 || geom.type != GeomType::kBox || !LooksLikeSole(geom.name) || has_sole(body.link)) continue;
      add_box_sole(body.link, geom.name, geom.X_BG, geom.size, "box geom");
    }
  }
  model_internal::AddSolesFromBoxes(options_, docs_.main_path().string(), model, docs_.sink());
}

}  // namespace

std::optional<RobotModel> LoadMjcfModel(const std::filesystem::path& path, const ModelLoadOptions& options,
                                        DiagnosticSink& sink) {
  return MjcfReader(path, options, sink).Load();
}

}  // namespace zmpkit
