#include "io/manifest.h"

#include <algorithm>
#include <charconv>
#include <span>
#include <cmath>

#include <fast_float/fast_float.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "io/manifest_keys.h"
#include "io/yaml_checker.h"
#include "zmpkit/analysis/wrench_frame.h"
#include "zmpkit/core/units.h"

namespace zmpkit::io {

namespace {

constexpr Role kRoles[] = {Role::kJointPositions, Role::kJointVelocities, Role::kJointTorques, Role::kBasePosition,
                           Role::kBaseRpy,        Role::kBaseQuaternion,  Role::kFootForce,    Role::kFootMoment,
                           Role::kLinkPosition,   Role::kComPosition,     Role::kPlannedZmp,   Role::kPlannedCom,
                           Role::kPlannedContact, Role::kTrueCop,         Role::kTrueCom,      Role::kOther,
                           // logged derivatives (--derivatives)
                           Role::kJointAccelerations, Role::kBaseLinearVelocity, Role::kBaseAngularVelocity,
                           Role::kBaseLinearAcceleration, Role::kBaseAngularAcceleration, Role::kImuAngularVelocity,
                           Role::kImuLinearAcceleration};

// What a channel's `frame` may be for its role; empty when allowed. Nothing is accepted and then
// ignored: world-valued roles are in world only, joint values and flags have no frame, wrenches
// take the frames of wrench_frame.h; `other` channels are kept as they are and may say anything.
std::string CheckChannelFrame(Role role, const std::string& qualifier, const std::string& frame) {
  switch (role) {
    case Role::kOther: return {};
    case Role::kFootForce:
    case Role::kFootMoment: {
      std::string problem;
      ParseWrenchFrame(frame, qualifier, problem);
      return problem;
    }
    case Role::kBaseAngularVelocity:
    case Role::kBaseAngularAcceleration:
      // Gyro-like rates are as often logged in the base frame as in world.
      if (frame == "W" || frame == "world" || frame == "B" || frame == "base") return {};
      return fmt::format("frame \"{}\" for {}: expected W (world) or B (the base frame)", frame, ToString(role));
    case Role::kImuAngularVelocity:
    case Role::kImuLinearAcceleration:
      // An IMU reads in its own frame, the sensor the qualifier names: nothing else to say.
      if (frame.empty() || frame == "sensor" || frame == "S") return {};
      return fmt::format("frame \"{}\" for {}: an IMU's readings are in its own frame (frame: sensor, or none)",
                         frame, ToString(role));
    case Role::kJointPositions:
    case Role::kJointVelocities:
    case Role::kJointAccelerations:
    case Role::kJointTorques:
    case Role::kPlannedContact:
      return fmt::format("{} take no 'frame' (frame \"{}\" would be ignored)", ToString(role), frame);
    default:
      if (frame == "W" || frame == "world") return {};
      return fmt::format("frame \"{}\" for {}: zmpkit reads it in world only (frame: W); convert it before import, or "
                         "log it as role other",
                         frame, ToString(role));
  }
}

// Reads one manifest node by node; every error names the manifest line and column of the node.
class Reader : public YamlChecker {
 public:
  using YamlChecker::YamlChecker;

  // Doubles are parsed from the exact text (fast_float rounds correctly), so exports round-trip.
  double Number(const YAML::Node& node, const char* what) {
    if (node.IsScalar()) {
      const std::string& text = node.Scalar();
      double value = 0;
      const char* first = text.data();
      if (!text.empty() && text[0] == '+') ++first;
      const auto result = fast_float::from_chars(first, text.data() + text.size(), value);
      if (result.ec == std::errc() && result.ptr == text.data() + text.size()) return value;
    }
    Error(node, fmt::format("'{}' is \"{}\", expected a number", what, node.IsScalar() ? node.Scalar() : "(not a value)"));
    return 0;
  }
  bool Bool(const YAML::Node& node, const char* what) {
    const std::string text = String(node, what);
    if (text == "true" || text == "yes" || text == "on") return true;
    if (text == "false" || text == "no" || text == "off") return false;
    Error(node, fmt::format("'{}' is \"{}\", expected true or false", what, text));
    return false;
  }
  std::vector<double> Numbers(const YAML::Node& node, const char* what, std::size_t n) {
    std::vector<double> values;
    if (!node.IsSequence() || node.size() != n) {
      Error(node, fmt::format("'{}' must be a list of {} numbers", what, n));
      return std::vector<double>(n, 0.0);
    }
    for (const YAML::Node& item : node) values.push_back(Number(item, what));
    return values;
  }
  ColumnRef Column(const YAML::Node& node) {
    ColumnRef ref;
    ref.line = Line(node);
    const std::string text = String(node, "column");
    std::size_t index = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), index);
    if (result.ec == std::errc() && result.ptr == text.data() + text.size()) {
      if (index == 0) Error(node, "column index 0: columns count from 1");
      ref.index = index;
    } else {
      ref.name = text;
    }
    return ref;
  }

  RigidTransform Pose(const YAML::Node& node) {
    RigidTransform X;
    if (node["translation"]) {
      const std::vector<double> p = Numbers(node["translation"], "translation", 3);
      X.p = {p[0], p[1], p[2]};
    }
    if (node["rotation"]) {
      const std::vector<double> r = Numbers(node["rotation"], "rotation", 9);
      for (int i = 0; i < 9; ++i) X.R(i / 3, i % 3) = r[static_cast<std::size_t>(i)];
    } else if (node["rpy"]) {
      std::vector<double> rpy = Numbers(node["rpy"], "rpy", 3);
      double to_si = 1.0;
      if (node["rpy_unit"]) {
        const std::string unit = String(node["rpy_unit"], "rpy_unit");
        if (unit == "deg") to_si = kPi / 180;
        else if (unit != "rad") Error(node["rpy_unit"], fmt::format("rpy_unit \"{}\", expected rad or deg", unit));
      }
      X.R = RpyToRotation(rpy[0] * to_si, rpy[1] * to_si, rpy[2] * to_si);
    }
    return X;
  }

  ManifestChannel Channel(const YAML::Node& node) {
    ManifestChannel channel;
    channel.line = Line(node);
    if (!node.IsMap()) {
      Error(node, "a channel must be a map with 'role' and 'columns'");
      return channel;
    }
    Keys(node, kChannelKeys, "a channel");
    if (!node["role"]) {
      Error(node, "channel without 'role'");
    } else {
      const std::string role = String(node["role"], "role");
      if (const auto parsed = RoleFromString(role)) {
        channel.role = *parsed;
      } else {
        Error(node["role"], fmt::format("unknown role \"{}\", expected joint_positions, base_position, foot_force, ...", role));
      }
    }
    if (node["qualifier"]) channel.qualifier = String(node["qualifier"], "qualifier");
    if (node["frame"]) {
      channel.frame = String(node["frame"], "frame");
      channel.frame_line = Line(node["frame"]);
      const std::string problem = CheckChannelFrame(channel.role, channel.qualifier, channel.frame);
      if (!problem.empty()) Error(node["frame"], problem);
    }
    if (node["source"]) channel.source = String(node["source"], "source");
    if (node["unit"]) {
      channel.unit = String(node["unit"], "unit");
      if (!LookUpUnit(channel.unit)) Error(node["unit"], fmt::format("unknown unit \"{}\", expected m, mm, deg, N.mm, ...", channel.unit));
    }
    if (node["interpolation"]) {
      const std::string how = String(node["interpolation"], "interpolation");
      if (how == "linear") channel.how = Interpolation::kLinear;
      else if (how == "hold") channel.how = Interpolation::kHold;
      else if (how == "angle") channel.how = Interpolation::kAngle;
      else if (how == "slerp") channel.how = Interpolation::kQuaternion;
      else Error(node["interpolation"], fmt::format("interpolation \"{}\", expected linear, hold, angle or slerp", how));
    }
    const YAML::Node columns = node["columns"];
    if (columns && (columns.IsMap() || columns.IsScalar())) {
      channel.selection = Selection(columns);
    } else if (!columns || !columns.IsSequence() || columns.size() == 0) {
      Error(node, "channel without 'columns': a list, a selection {match: \"glob\"} or {regex: \"...\"}, or a range \"8-109\"");
    } else {
      for (const YAML::Node& column : columns) channel.columns.push_back(Column(column));
    }
    if (node["components"]) {
      const YAML::Node components = node["components"];
      if (channel.selection) {
        Error(components, "'components' cannot go with a column selection: the selected columns' header names are the components");
      } else if (!components.IsSequence() || components.size() != channel.columns.size()) {
        Error(components, fmt::format("'components' must name each of the {} columns", channel.columns.size()));
      } else {
        for (const YAML::Node& c : components) channel.components.push_back(String(c, "components"));
      }
    }
    return channel;
  }

  // `columns: {match: "leg_*"}`, `{regex: "..."}`, `{range: 8-109}` or `columns: 8-109`.
  ColumnSelection Selection(const YAML::Node& node) {
    ColumnSelection selection;
    selection.line = Line(node);
    selection.column = node.Mark().column + 1;
    YAML::Node range = node;
    if (node.IsMap()) {
      Keys(node, kColumnSelectionKeys, "a column selection");
      if (node.size() != 1) {
        Error(node, "a column selection is one of {match: \"glob\"}, {regex: \"...\"} or {range: first-last}");
        return selection;
      }
      if (node["match"]) {
        selection.kind = ColumnSelection::Kind::kGlob;
        selection.pattern = String(node["match"], "match");
        return selection;
      }
      if (node["regex"]) {
        selection.kind = ColumnSelection::Kind::kRegex;
        selection.pattern = String(node["regex"], "regex");
        return selection;
      }
      if (!node["range"]) return selection;  // the key error is reported
      range = node["range"];
    }
    selection.kind = ColumnSelection::Kind::kRange;
    const std::string text = String(range, "columns");
    const std::size_t dash = text.find('-');
    const auto parse = [&](std::string_view part, std::size_t& value) {
      const auto result = std::from_chars(part.data(), part.data() + part.size(), value);
      return result.ec == std::errc() && result.ptr == part.data() + part.size();
    };
    if (dash == std::string::npos || !parse(std::string_view(text).substr(0, dash), selection.first) ||
        !parse(std::string_view(text).substr(dash + 1), selection.last) || selection.first == 0 ||
        selection.last < selection.first) {
      Error(range, fmt::format("column range \"{}\", expected first-last (1-based, inclusive, first ≤ last), e.g. 8-109", text));
    }
    return selection;
  }

  // "left", "right"; anything else is an error.
  std::string Side(const YAML::Node& node) {
    const std::string side = String(node, "side");
    if (side != "left" && side != "right") Error(node, fmt::format("side \"{}\", expected left or right", side));
    return side;
  }

  ManifestFile File(const YAML::Node& node, const std::filesystem::path& folder) {
    ManifestFile file;
    file.line = Line(node);
    if (!node.IsMap() || !node["path"]) {
      Error(node, "a file entry needs 'path'");
      return file;
    }
    Keys(node, kFileKeys, "a file entry");
    file.path = folder / String(node["path"], "path");
    if (node["delimiter"]) file.delimiter = String(node["delimiter"], "delimiter");
    if (file.delimiter != "auto" && file.delimiter != "whitespace" && file.delimiter != "\\t" && file.delimiter.size() != 1) {
      Error(node["delimiter"], fmt::format("delimiter \"{}\", expected one character, \"whitespace\" or \"auto\"", file.delimiter));
    }
    if (node["header"]) file.header = Bool(node["header"], "header");
    if (node["skip_lines"]) file.skip_lines = static_cast<std::size_t>(Number(node["skip_lines"], "skip_lines"));
    if (node["comment"]) file.comment = String(node["comment"], "comment");
    if (node["master"]) file.master = Bool(node["master"], "master");
    if (const YAML::Node time = node["time"]) {
      if (time.IsMap()) {
        Keys(time, kTimeKeys, "'time'");
        if (time["column"]) file.time = Column(time["column"]);
        if (time["unit"]) file.time_unit = String(time["unit"], "unit");
      } else {
        file.time = Column(time);
      }
      const auto unit = LookUpUnit(file.time_unit);
      if (!unit || unit->dimension != Dimension::kTime) {
        Error(time, fmt::format("time unit \"{}\", expected s, ms, us or ns", file.time_unit));
      }
    }
    if (const YAML::Node stamps = node["stamp_ns"]; stamps && stamps.IsMap()) Keys(stamps, kStampKeys, "'stamp_ns'");
    if (const YAML::Node stamps = node["stamp_ns"]) file.stamp_ns = Column(stamps.IsMap() ? stamps["column"] : stamps);
    if (const YAML::Node channels = node["channels"]) {
      if (!channels.IsSequence()) Error(channels, "'channels' must be a list");
      else for (const YAML::Node& c : channels) file.channels.push_back(Channel(c));
    }
    return file;
  }

};

}  // namespace

std::optional<Role> RoleFromString(std::string_view text) {
  for (Role role : kRoles) {
    if (ToString(role) == text) return role;
  }
  return std::nullopt;
}

std::string ExactText(double value) { return fmt::format("{}", value); }

std::optional<Manifest> ReadManifest(const std::filesystem::path& path, DiagnosticSink& sink) {
  const std::string where = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    sink.Error(where, 0, 0, "cannot open the manifest");
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    sink.Error(where, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0,
               fmt::format("not valid YAML: {}", e.msg));
    return std::nullopt;
  }
  Reader reader(where, sink);
  Manifest manifest;
  manifest.path = path;
  if (!root.IsMap() || !root["zmpkit_trial"]) {
    sink.Error(where, 1, 1, "not a zmpkit trial manifest: expected a map with 'zmpkit_trial: 1'");
    return std::nullopt;
  }
  const std::filesystem::path folder = path.parent_path();
  try {
    reader.Keys(root, kRootKeys, "the manifest");
    if (reader.Number(root["zmpkit_trial"], "zmpkit_trial") != 1) reader.Error(root["zmpkit_trial"], "manifest version, expected 1");
    manifest.name = root["name"] ? reader.String(root["name"], "name") : path.parent_path().filename().string();
    if (root["format"]) manifest.format = reader.String(root["format"], "format");
    if (root["path"]) manifest.input = folder / reader.String(root["path"], "path");
    // `datasets:` is read by the matlab_v73 importer (lib/io/hdf5/mat_datasets.cpp); elsewhere it would be ignored.
    if (root["datasets"] && manifest.format != "matlab_v73") {
      reader.Error(root["datasets"], fmt::format("'datasets' maps MATLAB datasets and needs 'format: matlab_v73' (this manifest's "
                                                 "format is {})", manifest.format));
    }
    if (root["robot"]) {
      const YAML::Node robot = root["robot"];
      reader.Keys(robot, kRobotKeys, "'robot'");
      const YAML::Node model = robot.IsMap() ? robot["model"] : robot;
      if (model) {
        manifest.robot_as_written = reader.String(model, "robot");
        manifest.robot = folder / manifest.robot_as_written;
        manifest.robot_line = Reader::Line(model);
      }
    }
    if (const YAML::Node s = root["settings"]) {
      reader.Keys(s, kSettingsKeys, "'settings'");
      if (s["gravity"]) manifest.settings.gravity = reader.Number(s["gravity"], "gravity");
      if (s["zmp_plane_height"]) manifest.settings.zmp_plane_height = reader.Number(s["zmp_plane_height"], "zmp_plane_height");
      if (s["fixed_base"]) manifest.settings.fixed_base = reader.Bool(s["fixed_base"], "fixed_base");
      if (s["gap_factor"]) manifest.gap_factor = reader.Number(s["gap_factor"], "gap_factor");
      if (s["resample_hz"]) {
        manifest.resample_hz = reader.Number(s["resample_hz"], "resample_hz");
        if (!(*manifest.resample_hz > 0.0)) reader.Error(s["resample_hz"], "resample_hz, expected a positive rate [Hz]");
      }
      if (s["time_jitter_tolerance"]) {
        manifest.time_jitter_tolerance_s = reader.Number(s["time_jitter_tolerance"], "time_jitter_tolerance");
        if (!(*manifest.time_jitter_tolerance_s >= 0.0)) {
          reader.Error(s["time_jitter_tolerance"], "time_jitter_tolerance, expected zero or a positive time [s]");
        }
      }
    }
    if (const YAML::Node ports = root["ports"]) {
      for (const auto& entry : ports) manifest.ports[entry.first.Scalar()] = reader.String(entry.second, "ports");
    }
    for (const char* group : {"sensors", "soles"}) {
      const YAML::Node list = root[group];
      if (!list) continue;
      for (const YAML::Node& node : list) {
        ManifestPose pose;
        pose.line = Reader::Line(node);
        if (!node["name"] || !node["link"]) {
          reader.Error(node, fmt::format("each of '{}' needs 'name' and 'link'", group));
          continue;
        }
        const bool sensors = std::string_view(group) == "sensors";
        reader.Keys(node, sensors ? std::span<const std::string_view>(kSensorKeys) : std::span<const std::string_view>(kSoleKeys),
                    sensors ? "a sensor" : "a sole");
        pose.name = reader.String(node["name"], "name");
        if (node["side"]) pose.side = reader.Side(node["side"]);
        pose.link = reader.String(node["link"], "link");
        pose.X_LS = reader.Pose(node);
        pose.has_pose = node["translation"] || node["rotation"] || node["rpy"];
        if (const YAML::Node polygon = node["polygon"]) {
          for (const YAML::Node& vertex : polygon) {
            const std::vector<double> xy = reader.Numbers(vertex, "polygon vertex", 2);
            pose.polygon.emplace_back(xy[0], xy[1]);
          }
        }
        (std::string_view(group) == "sensors" ? manifest.sensors : manifest.soles).push_back(std::move(pose));
      }
    }
    if (const YAML::Node fixed = root["fixed_joints"]) {
      manifest.fixed_joints_line = Reader::Line(fixed);
      if (!fixed.IsMap()) {
        reader.Error(fixed, "'fixed_joints' must be a map of joint names to values [rad or m], e.g. {HEAD_P: 0}");
      } else {
        for (const auto& entry : fixed) {
          manifest.fixed_joints.emplace_back(entry.first.Scalar(), reader.Number(entry.second, "fixed_joints"));
        }
      }
    }
    if (const YAML::Node files = root["files"]) {
      for (const YAML::Node& file : files) manifest.files.push_back(reader.File(file, folder));
    }
  } catch (const YAML::Exception& e) {
    sink.Error(where, e.mark.line >= 0 ? e.mark.line + 1 : 0, 0, fmt::format("unexpected manifest structure: {}", e.msg));
    return std::nullopt;
  }
  if (manifest.format == "zmpkit_csv" && manifest.files.empty()) {
    sink.Error(where, 0, 0, "no 'files': a zmpkit_csv manifest lists its data files");
    return std::nullopt;
  }
  if (!reader.ok()) return std::nullopt;
  return manifest;
}

bool ApplyModelOverrides(const Manifest& manifest, RobotModel& model, DiagnosticSink& sink) {
  bool ok = true;
  for (const ManifestPose& pose : manifest.sensors) {
    const int link = model.FindLink(pose.link);
    if (link < 0) {
      sink.Error(manifest.path.string(), pose.line, 0, fmt::format("sensor '{}': the model has no link \"{}\"", pose.name, pose.link));
      ok = false;
      continue;
    }
    Sensor* target = nullptr;
    for (Sensor& sensor : model.sensors) {
      if (sensor.name == pose.name) target = &sensor;
    }
    if (!target) {
      model.sensors.push_back({});
      target = &model.sensors.back();
      target->name = pose.name;
    }
    target->link = link;
    target->X_LS = pose.X_LS;
    if (!pose.side.empty()) {
      target->side = pose.side;
      target->side_origin = fmt::format("manifest {}:{}", manifest.path.filename().string(), pose.line);
    }
  }
  for (const ManifestPose& pose : manifest.soles) {
    const int link = model.FindLink(pose.link);
    if (link < 0) {
      sink.Error(manifest.path.string(), pose.line, 0, fmt::format("sole '{}': the model has no link \"{}\"", pose.name, pose.link));
      ok = false;
      continue;
    }
    Sole* target = nullptr;
    for (Sole& sole : model.soles) {
      if (sole.name == pose.name) target = &sole;
    }
    if (!target) {
      model.soles.push_back({});
      target = &model.soles.back();
      target->name = pose.name;
    }
    // A sole named without a pose keeps the frame the model gives it on the same link (a sole
    // frame such as iCub's l_sole, whose polygon the manifest adds).
    if (pose.has_pose || target->link != link) target->X_LF = pose.X_LS;
    target->link = link;
    if (!pose.polygon.empty()) target->polygon_F = pose.polygon;
    if (!pose.side.empty()) {
      target->side = pose.side;
      target->side_origin = fmt::format("manifest {}:{}", manifest.path.filename().string(), pose.line);
    }
    target->origin = fmt::format("manifest {}:{}", manifest.path.filename().string(), pose.line);
  }
  return ok;
}

}  // namespace zmpkit::io
