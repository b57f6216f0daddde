// hrpsys DataLogger logs (formats.md §1.1-1.2): one file per port, `<base>.<instance>_<port>`,
// "sec.usec v0 v1 ... " with a trailing space. Each port has its own row count (a ring buffer
// gated by isNew()), so ports are aligned by their time stamps, never by row. ZMP ports are in
// the base-link frame and are converted to world with the logged base pose.

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

#include "io/builtin.h"
#include "io/finish.h"
#include "io/manifest.h"
#include "io/table_stream.h"
#include "zmpkit/core/frames.h"

namespace zmpkit::io {

namespace {

struct PortFile {
  std::filesystem::path path;
  std::string instance;  ///< "SampleRobot(Robot)0", "sh", ...
  std::string port;      ///< "q", "basePosOut", ...
  std::string key() const { return instance + "_" + port; }
};

// "<base>.<instance>_<port>": the instance is everything before the first '_' of the last suffix.
std::optional<PortFile> ParsePortName(const std::filesystem::path& path, std::string* base = nullptr) {
  const std::string name = path.filename().string();
  const std::size_t dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0) return std::nullopt;
  const std::string suffix = name.substr(dot + 1);
  const std::size_t underscore = suffix.find('_');
  if (underscore == std::string::npos || underscore == 0 || underscore + 1 == suffix.size()) return std::nullopt;
  if (base) *base = name.substr(0, dot);
  return PortFile{path, suffix.substr(0, underscore), suffix.substr(underscore + 1)};
}

bool IsRobotHardware(const std::string& instance) {
  return instance.find("(Robot)") != std::string::npos || instance.starts_with("RobotHardware") || instance == "rh";
}

// Port files of one log: from one of its files, from its base path, or from a folder holding one log.
std::vector<PortFile> Discover(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path folder;
  std::string base;
  if (std::filesystem::is_directory(path, ec)) {
    folder = path;
  } else if (std::filesystem::is_regular_file(path, ec) && ParsePortName(path, &base)) {
    folder = path.parent_path();
  } else {
    folder = path.parent_path();
    base = path.filename().string();
  }
  if (folder.empty()) folder = ".";
  std::map<std::string, std::vector<PortFile>> by_base;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    std::string file_base;
    std::optional<PortFile> port = ParsePortName(entry.path(), &file_base);
    if (!port || (!base.empty() && file_base != base)) continue;
    by_base[file_base].push_back(std::move(*port));
  }
  // A folder with several logs is ambiguous unless one of them is named.
  if (by_base.size() != 1) return {};
  std::vector<PortFile> ports = std::move(by_base.begin()->second);
  const bool has_robot = std::any_of(ports.begin(), ports.end(), [](const PortFile& p) {
    return IsRobotHardware(p.instance) || p.instance == "sh" || p.instance == "abc" || p.instance == "st";
  });
  if (!has_robot) return {};
  std::sort(ports.begin(), ports.end(), [](const PortFile& a, const PortFile& b) { return a.key() < b.key(); });
  return ports;
}

const std::vector<std::string> kXyz{"x", "y", "z"};
const std::vector<std::string> kRpy{"roll", "pitch", "yaw"};

ChannelColumns Columns(Role role, std::string qualifier, std::string frame, std::vector<std::string> components,
                       std::size_t first_column, std::optional<Interpolation> how = {}) {
  ChannelColumns c;
  c.key = {role, std::move(qualifier)};
  c.frame = std::move(frame);
  for (std::size_t i = 0; i < components.size(); ++i) c.columns.push_back(first_column + i);
  c.components = std::move(components);
  c.how = how.value_or(DefaultInterpolation(role));  // base_rpy: as angles
  return c;
}

class HrpsysDataLoggerImporter final : public Importer {
 public:
  std::string_view name() const override { return "hrpsys_datalogger"; }
  std::string_view description() const override {
    return "hrpsys DataLogger logs <base>.<instance>_<port> (RobotHardware, sh, abc, st ports)";
  }
  std::vector<std::string_view> extensions() const override { return {}; }
  int Probe(std::span<const std::byte>) const override { return 0; }
  int ProbePath(const std::filesystem::path& path) const override { return Discover(path).empty() ? 0 : 60; }

  std::optional<ImportedTrial> Read(const std::filesystem::path& path, const ImportOptions& options,
                                    DiagnosticSink& sink) const override {
    const std::vector<PortFile> ports = Discover(path);
    if (ports.empty()) {
      sink.Error(path.string(), 0, 0,
                 "no hrpsys DataLogger files (<base>.<instance>_<port>, e.g. log.RobotHardware0_q) found here, "
                 "or several logs: name one by its base path");
      return std::nullopt;
    }
    bool model_failed = false;
    std::shared_ptr<const RobotModel> model = ResolveModel(options, sink, model_failed);
    if (model_failed) return std::nullopt;
    std::set<std::string> force_sensors;
    for (const std::string& s : ForceSensorNames(model.get())) force_sensors.insert(s);
    std::set<std::string> keys;
    for (const PortFile& p : ports) keys.insert(p.key());

    ImportReport report;
    std::vector<Stream> streams;
    std::optional<std::size_t> master;
    std::set<Role> taken;  // a role given by two ports keeps the first; the second goes to `other`
    bool ok = true;
    for (const PortFile& port : ports) {
      const std::string key = port.key();
      const auto override_it = options.port_roles.find(key);
      if (override_it != options.port_roles.end() && override_it->second == "ignore") {
        report.notes.push_back(fmt::format("{}: ignored (port map)", port.path.string()));
        continue;
      }
      const std::optional<TableShape> shape = ScanTable(port.path, TableLayout{}, sink);
      if (!shape) {
        ok = false;
        continue;
      }
      const std::size_t n = shape->columns - 1;
      StreamSpec spec;
      spec.format = std::string(name());
      spec.time_column = 0;
      spec.integer_stamps = true;
      spec.gap_factor = options.gap_factor;
      const bool rh = IsRobotHardware(port.instance);
      bool known = true;
      const auto take = [&](Role role) { return taken.insert(role).second; };
      if (override_it != options.port_roles.end()) {
        const std::optional<Role> role = RoleFromString(override_it->second);
        if (!role) {
          sink.Error(path.string(), 0, 0, fmt::format("port map: \"{}\" for {} is not a role (or \"ignore\")", override_it->second, key));
          ok = false;
          continue;
        }
        const bool joints = *role == Role::kJointPositions || *role == Role::kJointVelocities || *role == Role::kJointTorques;
        spec.channels.push_back(Columns(*role, *role == Role::kOther ? key : "", "",
                                        joints ? JointNames(model.get(), n, port.path.string(), sink) : Numbered("v", n), 1));
        taken.insert(*role);
      } else if (rh && port.port == "q" && take(Role::kJointPositions)) {
        spec.channels.push_back(Columns(Role::kJointPositions, "", "", JointNames(model.get(), n, port.path.string(), sink), 1));
      } else if (rh && port.port == "dq" && take(Role::kJointVelocities)) {
        spec.channels.push_back(Columns(Role::kJointVelocities, "", "", JointNames(model.get(), n, port.path.string(), sink), 1));
      } else if (rh && port.port == "tau" && take(Role::kJointTorques)) {
        spec.channels.push_back(Columns(Role::kJointTorques, "", "", JointNames(model.get(), n, port.path.string(), sink), 1));
      } else if (rh && n == 6 && (force_sensors.count(port.port) || (force_sensors.empty() && port.port.ends_with("fsensor")))) {
        spec.channels.push_back(Columns(Role::kFootForce, port.port, port.port, kXyz, 1));
        spec.channels.push_back(Columns(Role::kFootMoment, port.port, port.port, kXyz, 4));
      } else if (key == "sh_basePosOut" && n == 3 && take(Role::kBasePosition)) {
        spec.channels.push_back(Columns(Role::kBasePosition, "", "W", kXyz, 1));
      } else if (key == "sh_baseRpyOut" && n == 3 && take(Role::kBaseRpy)) {
        spec.channels.push_back(Columns(Role::kBaseRpy, "", "W", kRpy, 1));
      } else if (key == "abc_baseTformOut" && n == 12 && !keys.count("sh_basePosOut") && take(Role::kBasePosition)) {
        taken.insert(Role::kBaseRpy);
        spec.channels.push_back(Columns(Role::kBasePosition, "", "W", kXyz, 1));
        spec.channels.push_back(Columns(Role::kOther, "abc_baseTformOut_R", "W", Numbered("R", 9), 4));
      } else if ((key == "abc_zmpOut" || (key == "sh_zmpOut" && !keys.count("abc_zmpOut"))) && n == 3) {
        spec.channels.push_back(Columns(Role::kOther, "zmp_B:" + key, "B", kXyz, 1));
      } else if (key == "st_zmp" && n == 3) {
        spec.channels.push_back(Columns(Role::kOther, "zmp_B:" + key, "B", kXyz, 1));
      } else if (key == "abc_cogOut" && n == 3 && take(Role::kPlannedCom)) {
        spec.channels.push_back(Columns(Role::kPlannedCom, "", "W", kXyz, 1));
      } else if (key == "abc_contactStates") {
        for (std::size_t i = 0; i < n; ++i) {
          spec.channels.push_back(Columns(Role::kPlannedContact, fmt::format("ee{}", i), "", {"in_contact"}, 1 + i, Interpolation::kHold));
        }
      } else {
        known = false;
        spec.channels.push_back(Columns(Role::kOther, key, "", Numbered("v", n), 1));
      }
      std::optional<Stream> stream = ReadStream(port.path, *shape, spec, sink);
      if (!stream) {
        ok = false;
        continue;
      }
      if (!known) report.unknown.push_back(fmt::format("{}: port {} ({} values; kept as other:{})", port.path.string(), key, n, key));
      if (rh && port.port == "q") master = streams.size();
      streams.push_back(std::move(*stream));
    }
    if (!ok) return std::nullopt;
    if (streams.empty()) {
      sink.Error(path.string(), 0, 0, "every port was ignored; nothing to import");
      return std::nullopt;
    }
    if (!master) {  // no joint angles: the port with the most rows leads
      master = 0;
      for (std::size_t s = 1; s < streams.size(); ++s) {
        if (streams[s].t.size() > streams[*master].t.size()) master = s;
      }
    }
    report.notes.push_back(fmt::format("time base: {} ({} rows); other ports aligned by their stamps",
                                       streams[*master].report.path, streams[*master].t.size()));
    std::optional<Assembled> assembled_or = AssembleOnMaster(streams, *master, options, report, sink);
    if (!assembled_or) return std::nullopt;
    Assembled& assembled = *assembled_or;
    ConvertBaseMatrix(assembled);
    ConvertZmps(assembled, report);
    return FinishTrial(ports.front().path.filename().string().substr(0, ports.front().path.filename().string().rfind('.')),
                       std::move(assembled), std::move(model), options.settings.value_or(TrialSettings{}),
                       std::move(report), path.string(), sink);
  }

 private:
  static void ConvertBaseMatrix(Assembled& assembled) {
    for (Channel& channel : assembled.channels) {
      if (channel.key.qualifier != "abc_baseTformOut_R") continue;
      Series rpy(kRpy, channel.series.size());
      for (std::size_t k = 0; k < channel.series.size(); ++k) {
        if (!channel.series.sample_valid(k)) continue;
        Eigen::Matrix3d R;
        for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = channel.series.value(static_cast<std::size_t>(i), k);
        const Eigen::Vector3d v = RotationToRpy(R);
        for (std::size_t c = 0; c < 3; ++c) rpy.Set(c, k, v[static_cast<Eigen::Index>(c)]);
      }
      channel.key = {Role::kBaseRpy, ""};
      channel.series = std::move(rpy);
    }
  }

  // abc_zmpOut / sh_zmpOut (reference) and st_zmp (the Stabilizer's actual estimate) to world.
  static void ConvertZmps(Assembled& assembled, ImportReport& report) {
    const Channel* p_WB = nullptr;
    const Channel* rpy_WB = nullptr;
    for (const Channel& channel : assembled.channels) {
      if (channel.key.role == Role::kBasePosition) p_WB = &channel;
      if (channel.key.role == Role::kBaseRpy) rpy_WB = &channel;
    }
    for (Channel& channel : assembled.channels) {
      if (!channel.key.qualifier.starts_with("zmp_B:")) continue;
      const std::string port = channel.key.qualifier.substr(6);
      if (!p_WB || !rpy_WB) {
        report.notes.push_back(fmt::format("{} kept in the base frame (other:{}): no base pose port", port, channel.key.qualifier));
        continue;
      }
      channel.series = BaseFrameToWorld(channel.series, p_WB->series, rpy_WB->series);
      channel.frame.assign(1, 'W');  // not = "W": GCC 12 gives a false -Wrestrict for that
      channel.key = port == "st_zmp" ? ChannelKey{Role::kOther, "st_zmp_W"} : ChannelKey{Role::kPlannedZmp, ""};
      report.notes.push_back(fmt::format("{}: base frame converted to world with the base pose", port));
    }
  }
};

}  // namespace

std::unique_ptr<Importer> MakeHrpsysDataLoggerImporter() { return std::make_unique<HrpsysDataLoggerImporter>(); }

}  // namespace zmpkit::io
