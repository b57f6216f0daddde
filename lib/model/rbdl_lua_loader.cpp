// The RBDL Lua model loader (rbdl addons/luamodel). The file is a Lua program: Lua 5.4 runs it in
// a sandbox (model/lua/sandbox.h) and the table it returns is read as RBDL reads it:
//
//   return { gravity = {gx, gy, gz}, configuration = {...},
//            frames = { { name =, parent =, joint =, joint_frame = {r =, E =},
//                         body = {mass =, com =, inertia =}, visuals = ... }, ... } }
//
// Choices where the mapping is not one to one:
//
//  - A frame is a link; its joint connects it to its parent frame ("ROOT" is RBDL's fixed world).
//    joint_frame is RBDL's SpatialTransform(E, r): the joint frame's origin is r in the parent and
//    p_joint = E (p_parent - r), so X_PJ = (E^T, r). The joint then moves the frame: X_PL(q) =
//    X_PJ * Motion(axis, q), X_JL = identity.
//  - Joints. `{}` or none: fixed. `{ {wx,wy,wz,vx,vy,vz}, ... }` (or one flat 6-vector, as old
//    RBDL took it): one single-axis joint per 6-vector, in file order, as RBDL's
//    AddBodyMultiDofJoint splits them: the first at joint_frame, the others at identity, massless
//    links in between, the frame's body on the last. A rotation part makes a revolute axis, a
//    translation part a prismatic one. Names: a single axis is named after its frame; a split
//    joint's axes are `<frame>_0`, `<frame>_1`, ..., and so are its massless intermediate links
//    (the last link keeps the frame's name). The strings JointTypeRevoluteX/Y/Z,
//    JointTypeTranslationXYZ, JointTypeEulerZYX/XYZ/YXZ/ZXY split the same way in their own
//    axis order; JointTypeSpherical becomes Euler angles about z, y, x and JointTypeFloatingBase
//    translations x, y, z then that (RBDL uses a quaternion for both: a warning says so).
//  - The floating base. When the single frame on ROOT starts a chain of six axes (one 6-axis
//    joint, or massless one-child frames whose axes add up to six) that are translations along
//    x, y and z followed by three rotations about coordinate axes, the chain is the floating base:
//    the frame carrying the sixth axis becomes links[0] with a kFree joint, the virtual frames
//    before it are dropped, and a note gives the map from RBDL's six coordinates to X_WB.
//    Otherwise a fixed root "ROOT" at identity carries every frame on ROOT (a single frame on ROOT
//    with a fixed joint is the root itself, welded at its joint_frame).
//  - Body: RBDL's defaults (no body: massless; a body without inertia: the identity, with a
//    warning). The inertia is about the CoM, in the frame, as RBDL's Body takes it.
//  - Not read: visuals, markers, points, constraint sets and the like (one note per key). RBDL
//    Lua has no sensors or soles: soles come from ModelLoadOptions::sole_files (rsdf), else from
//    foot boxes (there are none, visuals are not read), else a warning or note says there is none.
//
// Lua tables keep no line numbers: diagnostics about a frame name it and its index, with the
// line of its `name = "..."` in the main file when that text is there.

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "model/lua/sandbox.h"
#include "model/urdf/sole_support.h"
#include "model/urdf/xml_support.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;
using model_internal::LuaValue;

constexpr double kOrthonormalError = 1e-4;  // E further from a rotation than this is an error
constexpr double kSymmetryTolerance = 1e-9;

struct Axis {
  JointType type{JointType::kRevolute};
  Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
};

struct Frame {
  std::string name;
  std::string parent_name;
  int parent{-1};  // index into frames, -1 for ROOT
  int index{0};    // 1-based, as in the file
  int line{0};
  RigidTransform X_PJ;
  bool has_joint_frame{false};
  std::vector<Axis> axes;
  std::string joint_type;  // the RBDL joint type string when one was given
  double mass{0.0};
  Eigen::Vector3d com{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d inertia{Eigen::Matrix3d::Zero()};
  bool inertia_defaulted{false};
  std::vector<int> children;
};

// A key the loader does not use, with how often and where it was first seen.
struct UnusedKey {
  int count{0};
  std::string first_frame;
  int first_line{0};
};

class RbdlLuaReader {
 public:
  RbdlLuaReader(const fs::path& path, const ModelLoadOptions& options, DiagnosticSink& sink)
      : path_(path), path_text_(path.string()), options_(options), sink_(sink) {}

  std::optional<RobotModel> Load();

 private:
  void IndexNameLines(const std::string& text);
  std::string Where(const Frame& frame) const {
    return fmt::format("frame '{}' (frames[{}])", frame.name, frame.index);
  }
  void Error(const Frame& frame, std::string message) {
    sink_.Report({Severity::kError, path_text_, frame.line, 0, frame.name, Where(frame) + ": " + message});
    ++errors_;
  }
  void Warning(const Frame& frame, std::string message) {
    sink_.Report({Severity::kWarning, path_text_, frame.line, 0, frame.name, Where(frame) + ": " + message});
  }
  void FileError(std::string message) {
    sink_.Error(path_text_, 0, 0, std::move(message));
    ++errors_;
  }

  bool ReadTop(const LuaValue& top);
  bool ReadFrame(const LuaValue& value, Frame& frame);
  std::optional<Eigen::Vector3d> Vector3(const LuaValue& value, const Frame* frame, std::string_view what);
  std::optional<Eigen::Matrix3d> Matrix3(const LuaValue& value, const Frame& frame, std::string_view what);
  bool ReadJointFrame(const LuaValue& value, Frame& frame);
  bool ReadJoint(const LuaValue& value, Frame& frame);
  bool ReadNamedJoint(const std::string& type, Frame& frame);
  bool ReadBody(const LuaValue& value, Frame& frame);
  void NoteUnused(const LuaValue& table, std::initializer_list<std::string_view> known, std::string_view prefix,
                  const Frame& frame);
  std::vector<int> FloatingChain(int first) const;
  bool Build(RobotModel& model);
  void AddFrameLinks(int f, int parent_link, RobotModel& model);
  void AddSoles(RobotModel& model);

  fs::path path_;
  std::string path_text_;
  const ModelLoadOptions& options_;
  DiagnosticSink& sink_;
  int errors_{0};
  std::map<std::string, int, std::less<>> name_line_;
  std::vector<Frame> frames_;
  std::map<std::string, UnusedKey> unused_;
  int repaired_rotations_{0};
  std::string worst_rotation_frame_;
  int worst_rotation_line_{0};
  double worst_rotation_error_{0.0};
  std::vector<int> frame_link_;  // frame → the link that carries its body
  int q_count_{0};
};

void RbdlLuaReader::IndexNameLines(const std::string& text) {
  static const std::regex name_pattern(R"re(\bname\s*=\s*(?:"([^"\n]*)"|'([^'\n]*)'))re");
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find("name") == std::string::npos) continue;
    for (std::sregex_iterator it(line.begin(), line.end(), name_pattern), end; it != end; ++it) {
      const std::string name = (*it)[1].matched ? (*it)[1].str() : (*it)[2].str();
      name_line_.emplace(name, n);
    }
  }
}

std::optional<RobotModel> RbdlLuaReader::Load() {
  const auto text = model_internal::ReadTextFile(path_, path_text_, sink_);
  if (!text) return std::nullopt;
  const model_internal::LuaRunResult run = model_internal::RunLuaSandboxed(path_, path_text_, *text);
  for (const std::string& printed : run.printed) {
    sink_.Note(path_text_, 0, 0, "the model printed: " + printed);
  }
  if (run.printed_dropped > 0) {
    sink_.Note(path_text_, 0, 0, fmt::format("the model printed {} more lines (not shown)", run.printed_dropped));
  }
  if (run.failed) {
    sink_.Error(run.error_path, run.error_line, 0, "Lua: " + run.error_message);
    return std::nullopt;
  }
  const LuaValue& top = *run.value;
  if (!top.is_table()) {
    FileError(fmt::format("the file returns {}; expected the model's table (end the file with `return model`, "
                          "model = {{ frames = {{ ... }} }})",
                          top.TypeName()));
    return std::nullopt;
  }
  if (run.returned_global) {
    sink_.Warning(path_text_, 0, 0,
                  "the file returns no table; the global table 'model' is read instead (RBDL reads only what "
                  "the file returns: add `return model`)");
  }
  IndexNameLines(*text);
  if (!ReadTop(top)) return std::nullopt;

  RobotModel model;
  model.name = path_.stem().string();
  model.source_path = path_text_;
  if (!Build(model)) return std::nullopt;
  AddSoles(model);
  if (errors_ > 0) return std::nullopt;
  return model;
}

// ---- reading the table ------------------------------------------------------------------------

bool RbdlLuaReader::ReadTop(const LuaValue& top) {
  for (std::size_t k = 0; k < top.keys.size(); ++k) {
    const std::string& key = top.keys[k];
    if (key == "frames" || key == "gravity") continue;
    if (key == "configuration") {
      sink_.Note(path_text_, 0, 0,
                 "'configuration' (axis_front, axis_up, axis_right) is for RBDL's viewers; zmpkit does not use "
                 "it (its world has z up)");
      continue;
    }
    sink_.Note(path_text_, 0, 0, fmt::format("the model's key '{}' is not used by zmpkit", key));
  }
  if (const LuaValue* gravity = top.Field("gravity")) {
    const auto g = Vector3(*gravity, nullptr, "gravity");
    if (!g) return false;
    if (g->norm() == 0.0 || (g->normalized() - Eigen::Vector3d(0.0, 0.0, -1.0)).norm() > 1e-9) {
      sink_.Warning(path_text_, 0, 0,
                    fmt::format("gravity is ({}, {}, {}); zmpkit takes gravity along the world's -z (the "
                                "floating base's pose comes from the trial, in a z-up world)",
                                (*g)[0], (*g)[1], (*g)[2]));
    }
  } else {
    sink_.Note(path_text_, 0, 0,
               "the model gives no gravity (RBDL's default is (0, -9.81, 0), y up); zmpkit takes gravity "
               "along the world's -z");
  }
  const LuaValue* frames = top.Field("frames");
  if (frames == nullptr || !frames->is_table() || frames->array.empty()) {
    FileError(fmt::format("the model's 'frames' is {}; expected a list of frames, frames = {{ {{ name = "
                          "\"base\", parent = \"ROOT\", ... }}, ... }}",
                          frames == nullptr        ? "missing"
                          : frames->is_table()     ? "an empty list"
                                                   : std::string(frames->TypeName())));
    return false;
  }
  if (frames->other_keys > 0 || !frames->keys.empty()) {
    sink_.Warning(path_text_, 0, 0,
                  fmt::format("'frames' has {} entries outside its list 1..{}; RBDL reads frames[1..n] only, and "
                              "so does zmpkit",
                              frames->other_keys + frames->keys.size(), frames->array.size()));
  }
  std::map<std::string, int, std::less<>> index_of;
  frames_.resize(frames->array.size());
  for (std::size_t i = 0; i < frames->array.size(); ++i) {
    Frame& frame = frames_[i];
    frame.index = static_cast<int>(i) + 1;
    // A frame with a bad body or joint still names itself and its parent, so that its children
    // are not reported too.
    if (!ReadFrame(frames->array[i], frame) && frame.parent_name.empty()) continue;
    if (frame.parent_name == "ROOT") {
      frame.parent = -1;
    } else if (const auto it = index_of.find(frame.parent_name); it != index_of.end()) {
      frame.parent = it->second;
      frames_[static_cast<std::size_t>(it->second)].children.push_back(static_cast<int>(i));
    } else {
      Error(frame, fmt::format("its parent '{}' is no frame above it; expected \"ROOT\" or the name of an "
                               "earlier frame (RBDL adds frames in file order)",
                               frame.parent_name));
      continue;
    }
    if (!index_of.emplace(frame.name, static_cast<int>(i)).second || frame.name == "ROOT") {
      Error(frame, fmt::format("the name '{}' is {}; expected a name of its own (RBDL refuses a body name "
                               "twice)",
                               frame.name, frame.name == "ROOT" ? "RBDL's world" : "taken by an earlier frame"));
    }
  }
  for (const auto& [key, unused] : unused_) {
    sink_.Report({Severity::kNote, path_text_, unused.first_line, 0, unused.first_frame,
                  fmt::format("{} {} not used by zmpkit ({} frame{}, first '{}')", key,
                              unused.count == 1 ? "is" : "are", unused.count, unused.count == 1 ? "" : "s",
                              unused.first_frame)});
  }
  if (repaired_rotations_ > 0) {
    sink_.Report({Severity::kNote, path_text_, worst_rotation_line_, 0, worst_rotation_frame_,
                  fmt::format("{} joint_frame rotation{} E rounded in the file re-orthonormalized (largest "
                              "deviation {:.2g}, frame '{}')",
                              repaired_rotations_, repaired_rotations_ == 1 ? "" : "s", worst_rotation_error_,
                              worst_rotation_frame_)});
  }
  return errors_ == 0;
}

void RbdlLuaReader::NoteUnused(const LuaValue& table, std::initializer_list<std::string_view> known,
                               std::string_view prefix, const Frame& frame) {
  for (const std::string& key : table.keys) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    UnusedKey& unused = unused_[fmt::format("{}'{}'", prefix, key)];
    if (unused.count++ == 0) {
      unused.first_frame = frame.name;
      unused.first_line = frame.line;
    }
  }
}

bool RbdlLuaReader::ReadFrame(const LuaValue& value, Frame& frame) {
  frame.name = fmt::format("frame{}", frame.index);
  if (!value.is_table()) {
    Error(frame, fmt::format("it is {}; expected a table {{ name = ..., parent = ..., ... }}", value.TypeName()));
    return false;
  }
  const LuaValue* name = value.Field("name");
  if (name != nullptr && name->is_string() && !name->text.empty()) {
    frame.name = name->text;
    if (const auto it = name_line_.find(frame.name); it != name_line_.end()) frame.line = it->second;
  } else if (name != nullptr && !name->is_nil() && !name->is_string()) {
    Error(frame, fmt::format("its name is {}; expected a string", name->TypeName()));
    return false;
  } else {
    Warning(frame, fmt::format("it has no name; it is called '{}' here", frame.name));
  }
  const LuaValue* parent = value.Field("parent");
  if (parent == nullptr || !parent->is_string()) {
    Error(frame, fmt::format("its parent is {}; expected parent = \"ROOT\" or the name of an earlier frame",
                             parent == nullptr ? "missing" : std::string(parent->TypeName())));
    return false;
  }
  frame.parent_name = parent->text;
  NoteUnused(value, {"name", "parent", "joint", "joint_frame", "body"}, "frames' key ", frame);
  bool ok = true;
  if (const LuaValue* joint_frame = value.Field("joint_frame")) ok = ReadJointFrame(*joint_frame, frame) && ok;
  if (const LuaValue* joint = value.Field("joint")) ok = ReadJoint(*joint, frame) && ok;
  if (const LuaValue* body = value.Field("body")) ok = ReadBody(*body, frame) && ok;
  return ok;
}

std::optional<Eigen::Vector3d> RbdlLuaReader::Vector3(const LuaValue& value, const Frame* frame,
                                                      std::string_view what) {
  const bool shape = value.is_table() && value.array.size() == 3 && value.keys.empty() && value.other_keys == 0;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  bool numbers = shape;
  for (std::size_t i = 0; numbers && i < 3; ++i) {
    numbers = value.array[i].is_number() && std::isfinite(value.array[i].number);
    if (numbers) v[static_cast<Eigen::Index>(i)] = value.array[i].number;
  }
  if (numbers) return v;
  const std::string message = fmt::format(
      "{} is {}; expected three finite numbers {{x, y, z}}", what,
      value.is_table() ? fmt::format("a table of {} entries", value.array.size() + value.keys.size() + value.other_keys)
                       : std::string(value.TypeName()));
  if (frame != nullptr) {
    Error(*frame, message);
  } else {
    FileError(message);
  }
  return std::nullopt;
}

// A 3x3 matrix as three rows of three numbers, or (as old RBDL took it) nine numbers in
// column-major order.
std::optional<Eigen::Matrix3d> RbdlLuaReader::Matrix3(const LuaValue& value, const Frame& frame,
                                                      std::string_view what) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  if (value.is_table() && value.array.size() == 9) {
    for (std::size_t i = 0; i < 9; ++i) {
      if (!value.array[i].is_number() || !std::isfinite(value.array[i].number)) {
        Error(frame, fmt::format("{}[{}] is {}; expected a finite number", what, i + 1, value.array[i].TypeName()));
        return std::nullopt;
      }
      m.data()[i] = value.array[i].number;
    }
    return m;
  }
  if (!value.is_table() || value.array.size() != 3) {
    Error(frame, fmt::format("{} is {}; expected three rows of three numbers {{{{a, b, c}}, {{d, e, f}}, {{g, h, i}}}}",
                             what, value.is_table() ? fmt::format("a table of {} rows", value.array.size())
                                                    : std::string(value.TypeName())));
    return std::nullopt;
  }
  for (int r = 0; r < 3; ++r) {
    const auto row = Vector3(value.array[static_cast<std::size_t>(r)], &frame, fmt::format("{} row {}", what, r + 1));
    if (!row) return std::nullopt;
    m.row(r) = row->transpose();
  }
  return m;
}

bool RbdlLuaReader::ReadJointFrame(const LuaValue& value, Frame& frame) {
  if (!value.is_table()) {
    Error(frame, fmt::format("joint_frame is {}; expected {{ r = {{x, y, z}}, E = {{...}} }}", value.TypeName()));
    return false;
  }
  NoteUnused(value, {"r", "E"}, "joint_frame's key ", frame);
  frame.has_joint_frame = true;
  if (const LuaValue* r = value.Field("r")) {
    const auto p = Vector3(*r, &frame, "joint_frame.r");
    if (!p) return false;
    frame.X_PJ.p = *p;
  }
  if (const LuaValue* e = value.Field("E")) {
    const auto E = Matrix3(*e, frame, "joint_frame.E");
    if (!E) return false;
    const double deviation = (*E * E->transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (deviation > kOrthonormalError || E->determinant() < 0.0) {
      Error(frame, fmt::format("joint_frame.E is not a rotation (|E E^T - I| = {:.3g}, det E = {:.6g}); expected "
                               "an orthonormal matrix with determinant +1, the rotation from the parent's "
                               "coordinates to the joint's",
                               deviation, E->determinant()));
      return false;
    }
    Eigen::Matrix3d R_PJ = E->transpose();
    if (deviation > 1e-12) {
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R_PJ, Eigen::ComputeFullU | Eigen::ComputeFullV);
      R_PJ = svd.matrixU() * svd.matrixV().transpose();
      ++repaired_rotations_;
      if (deviation > worst_rotation_error_) {
        worst_rotation_error_ = deviation;
        worst_rotation_frame_ = frame.name;
        worst_rotation_line_ = frame.line;
      }
    }
    frame.X_PJ.R = R_PJ;
  }
  return true;
}

// One spatial axis {wx, wy, wz, vx, vy, vz}: a rotation or a translation.
bool ReadSpatialAxis(const LuaValue& value, Axis& axis, std::string& problem) {
  if (!value.is_table() || value.array.size() != 6) {
    problem = fmt::format("is {}; expected six numbers {{wx, wy, wz, vx, vy, vz}}",
                          value.is_table() ? fmt::format("a table of {} numbers", value.array.size())
                                           : std::string(value.TypeName()));
    return false;
  }
  double s[6];
  for (std::size_t i = 0; i < 6; ++i) {
    if (!value.array[i].is_number() || !std::isfinite(value.array[i].number)) {
      problem = fmt::format("has {} at position {}; expected six finite numbers", value.array[i].TypeName(), i + 1);
      return false;
    }
    s[i] = value.array[i].number;
  }
  const Eigen::Vector3d w(s[0], s[1], s[2]);
  const Eigen::Vector3d v(s[3], s[4], s[5]);
  if (w.norm() == 0.0 && v.norm() == 0.0) {
    problem = "is zero; expected a rotation {wx, wy, wz, 0, 0, 0} or a translation {0, 0, 0, vx, vy, vz}";
    return false;
  }
  if (w.norm() != 0.0 && v.norm() != 0.0) {
    problem = "turns and slides at once (a helical axis), which zmpkit cannot represent; expected a rotation "
              "{wx, wy, wz, 0, 0, 0} or a translation {0, 0, 0, vx, vy, vz}";
    return false;
  }
  axis.type = w.norm() != 0.0 ? JointType::kRevolute : JointType::kPrismatic;
  axis.axis = w.norm() != 0.0 ? w : v;
  return true;
}

bool RbdlLuaReader::ReadNamedJoint(const std::string& type, Frame& frame) {
  const auto rotations = [](std::string_view order) {
    std::vector<Axis> axes;
    for (const char c : order) axes.push_back({JointType::kRevolute, Eigen::Vector3d::Unit(c - 'X')});
    return axes;
  };
  const auto translations = [] {
    std::vector<Axis> axes;
    for (int i = 0; i < 3; ++i) axes.push_back({JointType::kPrismatic, Eigen::Vector3d::Unit(i)});
    return axes;
  };
  frame.joint_type = type;
  if (type == "JointTypeFixed") {
    frame.axes.clear();
  } else if (type == "JointTypeRevoluteX" || type == "JointTypeRevoluteY" || type == "JointTypeRevoluteZ") {
    frame.axes = rotations(type.substr(type.size() - 1));
  } else if (type == "JointTypeTranslationXYZ") {
    frame.axes = translations();
  } else if (type == "JointTypeEulerZYX" || type == "JointTypeEulerXYZ" || type == "JointTypeEulerYXZ" ||
             type == "JointTypeEulerZXY") {
    frame.axes = rotations(type.substr(type.size() - 3));
  } else if (type == "JointTypeSpherical") {
    frame.axes = rotations("ZYX");
  } else if (type == "JointTypeFloatingBase") {
    frame.axes = translations();
    const auto spherical = rotations("ZYX");
    frame.axes.insert(frame.axes.end(), spherical.begin(), spherical.end());
  } else {
    Error(frame, fmt::format("joint type '{}' is not one RBDL's Lua models name; expected JointTypeFixed, "
                             "JointTypeRevoluteX/Y/Z, JointTypeTranslationXYZ, JointTypeSpherical, "
                             "JointTypeEulerZYX/XYZ/YXZ/ZXY, JointTypeFloatingBase, or a list of 6-vector axes",
                             type));
    return false;
  }
  return true;
}

bool RbdlLuaReader::ReadJoint(const LuaValue& value, Frame& frame) {
  if (value.is_string()) return ReadNamedJoint(value.text, frame);
  if (!value.is_table()) {
    Error(frame, fmt::format("joint is {}; expected a list of axes {{ {{wx, wy, wz, vx, vy, vz}}, ... }} or "
                             "{{\"JointType...\"}}",
                             value.TypeName()));
    return false;
  }
  const std::vector<LuaValue>& entries = value.array;
  if (entries.empty()) return true;  // {}: fixed
  if (entries.size() == 1 && entries[0].is_string()) return ReadNamedJoint(entries[0].text, frame);
  if (entries.size() == 6 && std::all_of(entries.begin(), entries.end(), [](const LuaValue& v) { return v.is_number(); })) {
    Axis axis;
    std::string problem;
    if (!ReadSpatialAxis(value, axis, problem)) {
      Error(frame, "its joint axis " + problem);
      return false;
    }
    frame.axes.push_back(axis);
  } else {
    if (entries.size() > 6) {
      Error(frame, fmt::format("its joint has {} axes; expected at most 6 (RBDL's limit)", entries.size()));
      return false;
    }
    for (std::size_t k = 0; k < entries.size(); ++k) {
      Axis axis;
      std::string problem;
      if (!ReadSpatialAxis(entries[k], axis, problem)) {
        Error(frame, fmt::format("its joint axis {} {}", k + 1, problem));
        return false;
      }
      frame.axes.push_back(axis);
    }
  }
  for (std::size_t k = 0; k < frame.axes.size(); ++k) {
    const double norm = frame.axes[k].axis.norm();
    if (std::abs(norm - 1.0) > 1e-9) {
      Warning(frame, fmt::format("its joint axis {} has length {:.6g}; it is made a unit axis{}", k + 1, norm,
                                 frame.axes[k].type == JointType::kPrismatic
                                     ? " (RBDL would slide |axis| times q: q here is that distance)"
                                     : ""));
    }
    frame.axes[k].axis.normalize();
  }
  return true;
}

bool RbdlLuaReader::ReadBody(const LuaValue& value, Frame& frame) {
  if (!value.is_table()) {
    Error(frame, fmt::format("body is {}; expected {{ mass = ..., com = {{...}}, inertia = {{...}} }}", value.TypeName()));
    return false;
  }
  NoteUnused(value, {"mass", "com", "inertia"}, "body's key ", frame);
  const LuaValue* mass = value.Field("mass");
  if (mass == nullptr) {
    Warning(frame, "its body has no mass; 0 kg, as RBDL takes it");
  } else if (!mass->is_number() || !std::isfinite(mass->number)) {
    Error(frame, fmt::format("its mass is {}; expected a finite number of kg", mass->is_number() ? fmt::format("{}", mass->number) : std::string(mass->TypeName())));
    return false;
  } else if (mass->number < 0.0) {
    Error(frame, fmt::format("its mass is {} kg; expected a mass of at least 0 kg", mass->number));
    return false;
  } else {
    frame.mass = mass->number;
  }
  if (const LuaValue* com = value.Field("com")) {
    const auto c = Vector3(*com, &frame, "its com");
    if (!c) return false;
    frame.com = *c;
  }
  if (const LuaValue* inertia = value.Field("inertia")) {
    const auto I = Matrix3(*inertia, frame, "its inertia");
    if (!I) return false;
    const double scale = std::max(1.0, I->cwiseAbs().maxCoeff());
    const double asymmetry = (*I - I->transpose()).cwiseAbs().maxCoeff();
    if (asymmetry > kSymmetryTolerance * scale) {
      Error(frame, fmt::format("its inertia is not symmetric (largest |I - I^T| entry {:.6g} kg·m²); expected "
                               "a symmetric matrix about the CoM, in the frame",
                               asymmetry));
      return false;
    }
    frame.inertia = 0.5 * (*I + I->transpose());
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(frame.inertia, Eigen::EigenvaluesOnly)
                                .eigenvalues()
                                .minCoeff();
    if (smallest < -1e-9 * scale) {
      Warning(frame, fmt::format("its inertia has a negative principal moment ({:.6g} kg·m²); kept as written",
                                 smallest));
    }
  } else {
    frame.inertia = Eigen::Matrix3d::Identity();
    frame.inertia_defaulted = true;  // warned about in Build, unless the frame is a dropped virtual one
  }
  return true;
}

// ---- the tree -----------------------------------------------------------------------------------

// The frames, from `first` down, that make up a floating base, the last one being the base
// link; empty when they do not.
std::vector<int> RbdlLuaReader::FloatingChain(int first) const {
  std::vector<int> chain;
  std::vector<Axis> axes;
  int f = first;
  while (true) {
    const Frame& frame = frames_[static_cast<std::size_t>(f)];
    if (f != first && frame.has_joint_frame &&
        (frame.X_PJ.p.norm() != 0.0 || !frame.X_PJ.R.isIdentity(0.0))) {
      return {};
    }
    chain.push_back(f);
    axes.insert(axes.end(), frame.axes.begin(), frame.axes.end());
    if (axes.size() >= 6) break;
    if (frame.axes.empty() || frame.mass != 0.0 || frame.children.size() != 1) return {};
    f = frame.children.front();
  }
  if (axes.size() != 6) return {};
  bool seen[3] = {false, false, false};
  for (int k = 0; k < 3; ++k) {
    const Axis& axis = axes[static_cast<std::size_t>(k)];
    int which = -1;
    for (int i = 0; i < 3; ++i) {
      if (axis.axis.isApprox(Eigen::Vector3d::Unit(i), 1e-12)) which = i;
    }
    if (axis.type != JointType::kPrismatic || which < 0 || seen[which]) return {};
    seen[which] = true;
  }
  int previous = -1;
  for (int k = 3; k < 6; ++k) {
    const Axis& axis = axes[static_cast<std::size_t>(k)];
    int which = -1;
    for (int i = 0; i < 3; ++i) {
      if (axis.axis.isApprox(Eigen::Vector3d::Unit(i), 1e-12)) which = i;
    }
    if (axis.type != JointType::kRevolute || which < 0 || which == previous) return {};
    previous = which;
  }
  return chain;
}

void RbdlLuaReader::AddFrameLinks(int f, int parent_link, RobotModel& model) {
  const Frame& frame = frames_[static_cast<std::size_t>(f)];
  const int n = static_cast<int>(frame.axes.size());
  int parent = parent_link;
  for (int k = 0; k < std::max(n, 1); ++k) {
    Link link;
    const bool last = k + 1 >= n;
    link.name = last ? frame.name : fmt::format("{}_{}", frame.name, k);
    link.parent = parent;
    Joint& joint = link.joint;
    joint.name = n > 1 ? fmt::format("{}_{}", frame.name, k) : frame.name;
    joint.source_line = frame.line;
    joint.X_PJ = k == 0 ? frame.X_PJ : RigidTransform::Identity();
    if (n == 0) {
      joint.type = JointType::kFixed;
    } else {
      joint.type = frame.axes[static_cast<std::size_t>(k)].type;
      joint.axis_J = frame.axes[static_cast<std::size_t>(k)].axis;
      joint.q_index = q_count_++;
    }
    if (last) {
      link.mass = frame.mass;
      link.p_LLcom = frame.com;
      link.I_Lcom_L = frame.inertia;
    }
    parent = static_cast<int>(model.links.size());
    model.links.push_back(std::move(link));
  }
  frame_link_[static_cast<std::size_t>(f)] = parent;
}

std::string AxisLetter(const Eigen::Vector3d& axis) {
  for (int i = 0; i < 3; ++i) {
    if (axis.isApprox(Eigen::Vector3d::Unit(i), 1e-12)) return std::string(1, static_cast<char>('x' + i));
  }
  return "?";
}

bool RbdlLuaReader::Build(RobotModel& model) {
  std::vector<int> on_root;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (frames_[i].parent < 0) on_root.push_back(static_cast<int>(i));
  }
  frame_link_.assign(frames_.size(), -1);
  std::vector<bool> placed(frames_.size(), false);
  const std::vector<int> chain = on_root.size() == 1 ? FloatingChain(on_root.front()) : std::vector<int>{};
  if (!chain.empty()) {
    // The floating base: the frame carrying the sixth axis is links[0], kFree.
    const Frame& base = frames_[static_cast<std::size_t>(chain.back())];
    const Frame& first = frames_[static_cast<std::size_t>(chain.front())];
    Link link;
    link.name = base.name;
    link.joint.name = base.name;
    link.joint.type = JointType::kFree;
    link.joint.X_PJ = first.X_PJ;
    link.joint.source_line = first.line;
    link.mass = base.mass;
    link.p_LLcom = base.com;
    link.I_Lcom_L = base.inertia;
    model.links.push_back(std::move(link));
    std::vector<std::string> coordinates;
    std::vector<std::string> factors;
    std::vector<Axis> axes;
    for (const int f : chain) {
      const auto& a = frames_[static_cast<std::size_t>(f)].axes;
      axes.insert(axes.end(), a.begin(), a.end());
      placed[static_cast<std::size_t>(f)] = true;
      frame_link_[static_cast<std::size_t>(f)] = 0;
    }
    for (const Axis& axis : axes) {
      const std::string letter = AxisLetter(axis.axis);
      coordinates.push_back(fmt::format("{}_{}{}", base.name, axis.type == JointType::kPrismatic ? "t" : "r", letter));
    }
    for (std::size_t k = 3; k < 6; ++k) factors.push_back(fmt::format("R{}({})", AxisLetter(axes[k].axis), coordinates[k]));
    std::string translation = "T(";
    for (const char letter : {'x', 'y', 'z'}) {
      translation += fmt::format("{}{}_t{}", letter == 'x' ? "" : ", ", base.name, letter);
    }
    translation += ")";
    const bool quaternion = std::any_of(chain.begin(), chain.end(), [&](int f) {
      const std::string& type = frames_[static_cast<std::size_t>(f)].joint_type;
      return type == "JointTypeFloatingBase" || type == "JointTypeSpherical";
    });
    std::string virtual_frames;
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      virtual_frames += fmt::format("{}'{}'", k == 0 ? "" : ", ", frames_[static_cast<std::size_t>(chain[k])].name);
    }
    const std::string from_virtual =
        chain.size() > 1 ? fmt::format(", from the virtual frame{} {}", chain.size() > 2 ? "s" : "", virtual_frames)
                         : std::string();
    const std::string quaternion_note =
        quaternion ? " (JointTypeFloatingBase or JointTypeSpherical: in RBDL's q the rotation is a quaternion, "
                     "x, y, z in place of the three angles and w at the end of q)"
                   : "";
    const std::string message = fmt::format(
        "floating base '{}' (kFree root){}: RBDL's first six coordinates ({}) are its pose, X_WB = {}{} · {}; "
        "zmpkit's q starts after them{}",
        base.name, from_virtual, fmt::join(coordinates, ", "), first.has_joint_frame ? "X_joint_frame · " : "",
        translation, fmt::join(factors, " · "), quaternion_note);
    sink_.Report({Severity::kNote, path_text_, first.line, 0, base.name, message});
    if (first.has_joint_frame && (first.X_PJ.p.norm() != 0.0 || !first.X_PJ.R.isIdentity(0.0))) {
      sink_.Report({Severity::kWarning, path_text_, first.line, 0, base.name,
                    fmt::format("the floating base's joint_frame is not the identity; a trial's base pose X_WB "
                                "must include it (X_WB = X_joint_frame · T · R)")});
    }
  } else if (on_root.size() == 1 && frames_[static_cast<std::size_t>(on_root.front())].axes.empty()) {
    AddFrameLinks(on_root.front(), -1, model);  // a fixed-base model: the root welded at its joint_frame
    placed[static_cast<std::size_t>(on_root.front())] = true;
  } else {
    Link world;
    world.name = "ROOT";
    world.joint.name = "ROOT";
    world.joint.type = JointType::kFixed;
    model.links.push_back(std::move(world));
    if (on_root.size() == 1) {
      sink_.Note(path_text_, frames_[static_cast<std::size_t>(on_root.front())].line, 0,
                 fmt::format("frame '{}' on ROOT moves but is no floating base (three translations along x, y, z "
                             "then three rotations about coordinate axes): the model is fixed to the world at "
                             "'ROOT' and its joints are coordinates of q",
                             frames_[static_cast<std::size_t>(on_root.front())].name));
    }
  }
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (placed[i]) continue;
    const int parent = frames_[i].parent;
    if (parent >= 0 && frame_link_[static_cast<std::size_t>(parent)] < 0) {
      FileError(fmt::format("internal: frame '{}' comes before its parent", frames_[i].name));
      return false;
    }
    AddFrameLinks(static_cast<int>(i), parent < 0 ? 0 : frame_link_[static_cast<std::size_t>(parent)], model);
  }
  const int base_frame = chain.empty() ? -1 : chain.back();
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& frame = frames_[i];
    const bool dropped = frame_link_[i] == 0 && !chain.empty() && static_cast<int>(i) != base_frame;
    if (frame.inertia_defaulted && !dropped) {
      Warning(frame, "its body has no inertia; RBDL's default, the identity (1 kg·m² about each axis), is used");
    }
    if ((frame.joint_type == "JointTypeSpherical" || frame.joint_type == "JointTypeFloatingBase") &&
        frame_link_[i] != 0) {
      Warning(frame, fmt::format("{}: RBDL's coordinates of its rotation are a quaternion (w at the end of q); "
                                 "zmpkit's are Euler angles about z, y, x ({}_{} .. {}_{}), so a log's values "
                                 "for it need converting",
                                 frame.joint_type, frame.name, frame.axes.size() - 3, frame.name, frame.axes.size() - 1));
    }
  }
  return true;
}

void RbdlLuaReader::AddSoles(RobotModel& model) {
  if (!options_.sole_files.empty()) {
    std::vector<model_internal::PlanarSurface> surfaces;
    for (const fs::path& file : options_.sole_files) {
      if (!model_internal::ReadRsdfFile(file, surfaces, sink_)) {
        FileError(fmt::format("the sole file {} could not be read (see above)", file.string()));
      }
    }
    model_internal::AddSolesFromSurfaces(surfaces, options_, model, sink_);
  }
  model_internal::AddSolesFromBoxes(options_, path_text_, model, sink_);
}

}  // namespace

std::optional<RobotModel> LoadRbdlLuaModel(const std::filesystem::path& path, const ModelLoadOptions& options,
                                           DiagnosticSink& sink) {
  return RbdlLuaReader(path, options, sink).Load();
}

}  // namespace zmpkit
