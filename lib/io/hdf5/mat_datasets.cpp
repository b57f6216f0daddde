#include "io/hdf5/mat_datasets.h"

#include <algorithm>
#include <span>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "io/manifest.h"
#include "io/manifest_keys.h"
#include "io/yaml_checker.h"
#include "zmpkit/core/units.h"

namespace zmpkit::io::hdf5 {

namespace {

constexpr std::string_view kSectionKeys[] = {"time", "time_unit", "orientation", "channels"};
constexpr std::string_view kChannelKeys[] = {"dataset", "role",    "qualifier", "frame",       "components", "rows",
                                             "columns", "unit",    "time",      "orientation", "interpolation"};

class SectionReader : public YamlChecker {
 public:
  using YamlChecker::YamlChecker;
  std::optional<Orientation> OrientationOf(const YAML::Node& node) {
    const std::string text = String(node, "orientation");
    std::optional<Orientation> o = OrientationFromString(text);
    if (!o) Error(node, fmt::format("orientation \"{}\", expected auto, samples_in_rows (MATLAB N x k) or samples_in_columns (k x N)", text));
    return o;
  }
  std::vector<std::size_t> Indices(const YAML::Node& node, const char* what) {
    std::vector<std::size_t> indices;
    if (!node.IsSequence() || node.size() == 0) {
      Error(node, fmt::format("'{}' must be a list of 1-based indices, e.g. [1, 2, 3]", what));
      return indices;
    }
    for (const YAML::Node& item : node) {
      long long value = 0;
      if (!item.IsScalar() || !YAML::convert<long long>::decode(item, value) || value < 1) {
        Error(item, fmt::format("'{}' entry \"{}\", expected a 1-based index", what, item.IsScalar() ? item.Scalar() : "?"));
        continue;
      }
      indices.push_back(static_cast<std::size_t>(value));
    }
    return indices;
  }

};

// The manifest's roles, and the logged derivatives' (trial.h; the CSV manifest does not read them
// yet): a MATLAB log holds its IMU's rates and the joint velocities beside the positions.
std::optional<Role> RoleFromNameInDatasets(const std::string& name) {
  if (std::optional<Role> role = RoleFromString(name)) return role;
  for (Role role : {Role::kJointAccelerations, Role::kBaseLinearVelocity, Role::kBaseAngularVelocity,
                    Role::kBaseLinearAcceleration, Role::kBaseAngularAcceleration, Role::kImuAngularVelocity,
                    Role::kImuLinearAcceleration}) {
    if (ToString(role) == name) return role;
  }
  return std::nullopt;
}

DatasetChannel ReadChannel(const YAML::Node& node, SectionReader& reader) {
  DatasetChannel channel;
  channel.line = SectionReader::Line(node);
  if (!node.IsMap()) {
    reader.Error(node, "each of 'channels' must be a map with 'dataset' and 'role'");
    return channel;
  }
  reader.Keys(node, kChannelKeys, "a datasets channel");
  if (!node["dataset"] || !node["role"]) reader.Error(node, "a datasets channel needs 'dataset' (its path in the file) and 'role'");
  if (node["dataset"]) channel.dataset = reader.String(node["dataset"], "dataset");
  if (node["role"]) {
    const std::string role = reader.String(node["role"], "role");
    if (role == kFootNormalForceRole) {
      channel.role = Role::kFootForce, channel.normal_force_only = true;
    } else if (const std::optional<Role> parsed = RoleFromNameInDatasets(role)) {
      channel.role = *parsed;
    } else {
      reader.Error(node["role"], fmt::format("unknown role \"{}\", expected joint_positions, base_position, base_rpy, "
                                             "foot_force, foot_moment, {}, link_position, ...", role, kFootNormalForceRole));
    }
  }
  if (node["qualifier"]) channel.qualifier = reader.String(node["qualifier"], "qualifier");
  if (channel.normal_force_only && channel.qualifier.empty()) {
    reader.Error(node, fmt::format("{} needs 'qualifier': the force sensor (a model sensor or a manifest 'sensors:' entry) "
                                   "whose origin is taken as the foot's CoP", kFootNormalForceRole));
  }
  if (node["frame"]) channel.frame = reader.String(node["frame"], "frame");
  if (const YAML::Node components = node["components"]) {
    if (!components.IsSequence()) reader.Error(components, "'components' must be a list of names");
    else for (const YAML::Node& c : components) channel.components.push_back(reader.String(c, "components"));
  }
  if (node["rows"] && node["columns"]) reader.Error(node, "give 'rows' or 'columns', not both");
  if (node["rows"]) channel.select = reader.Indices(node["rows"], "rows"), channel.select_rows = true;
  if (node["columns"]) channel.select = reader.Indices(node["columns"], "columns");
  if (node["unit"]) {
    channel.unit = reader.String(node["unit"], "unit");
    if (!LookUpUnit(channel.unit)) reader.Error(node["unit"], fmt::format("unknown unit \"{}\", expected m, mm, deg, N, ...", channel.unit));
  }
  if (node["time"]) channel.time = reader.String(node["time"], "time");
  if (node["orientation"]) channel.orientation = reader.OrientationOf(node["orientation"]);
  if (node["interpolation"]) {
    const std::string how = reader.String(node["interpolation"], "interpolation");
    if (how == "linear") channel.how = Interpolation::kLinear;
    else if (how == "hold") channel.how = Interpolation::kHold;
    else if (how == "angle") channel.how = Interpolation::kAngle;
    else if (how == "slerp") channel.how = Interpolation::kQuaternion;
    else reader.Error(node["interpolation"], fmt::format("interpolation \"{}\", expected linear, hold, angle or slerp", how));
  }
  return channel;
}

}  // namespace

std::optional<DatasetsSection> ReadDatasetsSection(const std::filesystem::path& path, DiagnosticSink& sink, bool& ok) {
  ok = true;
  const std::string where = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(where);
  } catch (const YAML::Exception& e) {
    sink.Error(where, e.mark.line >= 0 ? e.mark.line + 1 : 0, 0, fmt::format("not valid YAML: {}", e.msg));
    ok = false;
    return std::nullopt;
  }
  if (!root.IsMap() || !root["datasets"]) return std::nullopt;
  SectionReader reader(where, sink);
  DatasetsSection section;
  section.manifest = path;
  const YAML::Node node = root["datasets"];
  section.line = SectionReader::Line(node);
  try {
    if (!node.IsMap()) {
      reader.Error(node, "'datasets' must be a map with 'time' and 'channels'");
    } else {
      reader.Keys(node, kSectionKeys, "'datasets'");
      if (node["time"]) section.time = reader.String(node["time"], "time");
      if (node["time_unit"]) {
        const std::string unit = reader.String(node["time_unit"], "time_unit");
        const std::optional<UnitInfo> info = LookUpUnit(unit);
        if (!info || (unit != "s" && unit != "ms" && unit != "us" && unit != "ns")) {
          reader.Error(node["time_unit"], fmt::format("time unit \"{}\", expected s, ms, us or ns", unit));
        } else {
          section.time_to_seconds = info->to_si;
        }
      }
      if (node["orientation"]) {
        if (std::optional<Orientation> o = reader.OrientationOf(node["orientation"])) section.orientation = *o;
      }
      const YAML::Node channels = node["channels"];
      if (!channels || !channels.IsSequence() || channels.size() == 0) {
        reader.Error(node, "'datasets' needs 'channels': a list of {dataset: PATH, role: ROLE}");
      } else {
        for (const YAML::Node& c : channels) section.channels.push_back(ReadChannel(c, reader));
      }
    }
  } catch (const YAML::Exception& e) {
    reader.Error(node, fmt::format("unexpected 'datasets' structure: {}", e.msg));
  }
  ok = reader.ok();
  if (!ok) return std::nullopt;
  return section;
}

}  // namespace zmpkit::io::hdf5
