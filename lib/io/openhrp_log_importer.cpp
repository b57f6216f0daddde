// OpenHRP-era logs (formats.md §2.3):
// - openhrp_log: a whitespace table after a `%` header line of labels (JA12, FX0, MZ1, zmpX,
//   waistX..waistY). Without a time column the rate is 200 Hz, as Choreonoid's reader assumes.
// - grxui_csv: OpenHRP3 GrxUI's CSV export: "Software Version, ..." header lines, a name row
//   (time, WAIST.translation[0], ..., RLEG_HIP_R.angle, lfsensor.force[0], ...), then rows.

#include <charconv>
#include <map>
#include <regex>

#include <fmt/format.h>

#include "io/builtin.h"
#include "io/finish.h"
#include "io/line_reader.h"
#include "io/table_stream.h"
#include "zmpkit/core/frames.h"

namespace zmpkit::io {

namespace {

std::string_view HeadText(std::span<const std::byte> head) {
  return {reinterpret_cast<const char*>(head.data()), head.size()};
}

const std::vector<std::string> kXyz{"x", "y", "z"};
const std::vector<std::string> kRpy{"roll", "pitch", "yaw"};

// Finds the first line for which `is_header` holds; 0 if none in the first 200 lines.
template <typename Pred>
int FindLine(const std::filesystem::path& path, Pred is_header, std::string& header) {
  LineReader reader(path, 1 << 16);
  std::string_view line;
  while (reader.Next(line) && reader.line_number() <= 200) {
    if (is_header(line)) {
      header = std::string(line);
      return reader.line_number();
    }
  }
  return 0;
}

// Puts base-frame ZMP (other:zmp_B) into world when a base pose exists.
void ZmpToWorld(Assembled& assembled, ImportReport& report) {
  Channel* zmp = nullptr;
  const Channel* p_WB = nullptr;
  const Channel* rpy_WB = nullptr;
  for (Channel& channel : assembled.channels) {
    if (channel.key.qualifier == "zmp_B") zmp = &channel;
    if (channel.key.role == Role::kBasePosition) p_WB = &channel;
    if (channel.key.role == Role::kBaseRpy) rpy_WB = &channel;
  }
  if (!zmp || !p_WB || !rpy_WB) return;
  zmp->series = BaseFrameToWorld(zmp->series, p_WB->series, rpy_WB->series);
  zmp->key = {Role::kPlannedZmp, ""};
  zmp->frame = "W";
  report.notes.push_back("zmp: taken as base-relative (as hrpsys writes it) and converted to world with the waist pose");
}

class OpenHrpLogImporter final : public Importer {
 public:
  std::string_view name() const override { return "openhrp_log"; }
  std::string_view description() const override { return "OpenHRP-era .log with a % header of labels (JA, F, M, zmp, waist)"; }
  std::vector<std::string_view> extensions() const override { return {".log"}; }
  int Probe(std::span<const std::byte> head) const override {
    const std::string_view text = HeadText(head);
    const std::size_t start = text.find_first_not_of(" \t\r\n");
    if (start == std::string_view::npos || text[start] != '%') return 0;
    const std::string_view line = text.substr(start, text.find('\n', start) - start);
    return line.find("JA") != std::string_view::npos || line.find("zmp") != std::string_view::npos ? 90 : 40;
  }

  std::optional<ImportedTrial> Read(const std::filesystem::path& path, const ImportOptions& options,
                                    DiagnosticSink& sink) const override {
    std::string header;
    const int header_line = FindLine(path, [](std::string_view l) {
      const std::size_t s = l.find_first_not_of(" \t");
      return s != std::string_view::npos && l[s] == '%';
    }, header);
    if (header_line == 0) {
      sink.Error(path.string(), 0, 0, "no '%' header line of column labels in the first 200 lines");
      return std::nullopt;
    }
    TableLayout layout;
    layout.skip_lines = static_cast<std::size_t>(header_line);
    std::optional<TableShape> shape = ScanTable(path, layout, sink);
    if (!shape) return std::nullopt;
    header.erase(0, header.find('%') + 1);
    std::vector<std::string> labels;
    for (std::string_view cell : SplitLine(header, kWhitespace)) labels.emplace_back(cell);
    if (labels.size() != shape->columns) {
      sink.Error(path.string(), header_line, 0, fmt::format("{} labels in the header, but rows have {} columns", labels.size(), shape->columns));
      return std::nullopt;
    }
    bool model_failed = false;
    std::shared_ptr<const RobotModel> model = ResolveModel(options, sink, model_failed);
    if (model_failed) return std::nullopt;
    const std::vector<std::string> sensors = ForceSensorNames(model.get());

    StreamSpec spec;
    spec.format = std::string(name());
    spec.gap_factor = options.gap_factor;
    static const std::regex kLabel("^(JA|JV|TQ|F|M|A|W|zmp|waist|R|P|Y)([XYZRP]?)(\\d*)$");
    std::map<std::string, ChannelColumns> groups;  // "JA", "F0", "zmp", "waist_p", ...
    ImportReport report;
    for (std::size_t c = 0; c < labels.size(); ++c) {
      const std::string& label = labels[c];
      std::smatch m;
      if (label == "time" || label == "t") {
        spec.time_column = c;
        continue;
      }
      const auto add = [&](const std::string& group, Role role, std::string qualifier, std::string frame, std::string component) {
        ChannelColumns& channel = groups[group];
        channel.key = {role, std::move(qualifier)};
        channel.frame = std::move(frame);
        channel.columns.push_back(c);
        channel.components.push_back(std::move(component));
      };
      if (!std::regex_match(label, m, kLabel)) {
        add("other:" + label, Role::kOther, label, "", "value");
        report.unknown.push_back(fmt::format("{}: column {} '{}' (not a known label)", path.string(), c + 1, label));
        continue;
      }
      const std::string kind = m[1], axis = m[2], index = m[3];
      const std::string lower_axis = axis.empty() ? "" : std::string(1, static_cast<char>(std::tolower(axis[0])));
      const auto sensor_name = [&](const std::string& i) {
        // An index too long for size_t names no listed sensor either (from_chars, unlike stoul, does not throw).
        std::size_t n = 0;
        if (!i.empty() && std::from_chars(i.data(), i.data() + i.size(), n).ec != std::errc()) n = sensors.size();
        return n < sensors.size() ? sensors[n] : "fsensor" + (i.empty() ? std::string("0") : i);
      };
      if (kind == "JA") add("JA", Role::kJointPositions, "", "", index);
      else if (kind == "JV") add("JV", Role::kJointVelocities, "", "", index);
      else if (kind == "TQ") add("TQ", Role::kJointTorques, "", "", index);
      else if (kind == "F") add("F" + index, Role::kFootForce, sensor_name(index), sensor_name(index), lower_axis);
      else if (kind == "M") add("M" + index, Role::kFootMoment, sensor_name(index), sensor_name(index), lower_axis);
      else if (kind == "zmp") add("zmp", Role::kOther, "zmp_B", "B", lower_axis);
      // "waistX waistY waistZ waistR waistP waistY": the second Y (after R or P) is the yaw.
      else if (kind == "waist" && (axis == "X" || axis == "Y" || axis == "Z") && !groups.count("waist_r") &&
               (!groups.count("waist_p") || groups["waist_p"].columns.size() < 3)) add("waist_p", Role::kBasePosition, "", "W", lower_axis);
      else if (kind == "waist") add("waist_r", Role::kBaseRpy, "", "W", axis == "R" ? "roll" : axis == "P" ? "pitch" : "yaw");
      else add("other:" + label, Role::kOther, label, "", "value");
    }
    // Joint components are named from the model when their count matches (JA<n> is jointId n).
    for (const char* g : {"JA", "JV", "TQ"}) {
      auto it = groups.find(g);
      if (it == groups.end()) continue;
      const std::vector<std::string> names = JointNames(model.get(), it->second.columns.size(), path.string(), sink);
      it->second.components = names;
    }
    for (auto& [group, channel] : groups) {
      channel.how = DefaultInterpolation(channel.key.role);
      spec.channels.push_back(std::move(channel));
    }
    if (spec.time_column == kNoTimeColumn) {
      spec.implicit_rate_hz = 200.0;
      report.notes.push_back("no time column: rows taken at 200 Hz, the rate hrpsys logs of this kind were written at");
    }
    std::optional<Stream> stream = ReadStream(path, *shape, spec, sink);
    if (!stream) return std::nullopt;
    std::vector<Stream> streams;
    streams.push_back(std::move(*stream));
    std::optional<Assembled> assembled_or = AssembleOnMaster(streams, 0, options, report, sink);
    if (!assembled_or) return std::nullopt;
    Assembled& assembled = *assembled_or;
    ZmpToWorld(assembled, report);
    return FinishTrial(path.stem().string(), std::move(assembled), std::move(model), options.settings.value_or(TrialSettings{}),
                       std::move(report), path.string(), sink);
  }
};

class GrxuiCsvImporter final : public Importer {
 public:
  std::string_view name() const override { return "grxui_csv"; }
  std::string_view description() const override { return "OpenHRP3 GrxUI log exported as CSV (Software Version header)"; }
  std::vector<std::string_view> extensions() const override { return {".csv"}; }
  int Probe(std::span<const std::byte> head) const override {
    return HeadText(head).starts_with("Software Version") ? 95 : 0;
  }

  std::optional<ImportedTrial> Read(const std::filesystem::path& path, const ImportOptions& options,
                                    DiagnosticSink& sink) const override {
    std::string names_row;
    const int names_line = FindLine(path, [](std::string_view l) { return l.starts_with("time,") || l == "time"; }, names_row);
    if (names_line == 0) {
      sink.Error(path.string(), 0, 0, "no column-name row starting with \"time,\" after the GrxUI header lines");
      return std::nullopt;
    }
    TableLayout layout;
    layout.delimiter = ',';
    layout.skip_lines = static_cast<std::size_t>(names_line - 1);
    layout.header = true;
    std::optional<TableShape> shape = ScanTable(path, layout, sink);
    if (!shape) return std::nullopt;
    bool model_failed = false;
    std::shared_ptr<const RobotModel> model = ResolveModel(options, sink, model_failed);
    if (model_failed) return std::nullopt;

    StreamSpec spec;
    spec.format = std::string(name());
    spec.gap_factor = options.gap_factor;
    spec.time_column = 0;
    ImportReport report;
    std::map<std::string, std::size_t> group_index;
    std::string root;
    ChannelColumns joints;
    joints.key = {Role::kJointPositions, ""};
    for (std::size_t c = 1; c < shape->names.size(); ++c) {
      const std::string& column = shape->names[c];
      const std::size_t dot = column.find('.');
      const std::string owner = column.substr(0, dot);
      const std::string field = dot == std::string::npos ? "" : column.substr(dot + 1);
      const std::string base_field = field.substr(0, field.find('['));
      if (base_field == "angle") {
        joints.columns.push_back(c);
        joints.components.push_back(owner);
        continue;
      }
      if (base_field == "translation" && root.empty()) root = owner;
      Role role = Role::kOther;
      std::string qualifier = owner + "." + base_field, frame;
      if (owner == root && base_field == "translation") role = Role::kBasePosition, qualifier = "", frame = "W";
      else if (owner == root && base_field == "rotation") qualifier = "base_axis_angle", frame = "W";
      else if (base_field == "force") role = Role::kFootForce, qualifier = owner, frame = owner;
      else if (base_field == "torque") role = Role::kFootMoment, qualifier = owner, frame = owner;
      const std::string key = fmt::format("{}:{}", ToString(role), qualifier);
      auto it = group_index.find(key);
      if (it == group_index.end()) {
        ChannelColumns channel;
        channel.key = {role, qualifier};
        channel.frame = frame;
        it = group_index.emplace(key, spec.channels.size()).first;
        spec.channels.push_back(std::move(channel));
      }
      ChannelColumns& channel = spec.channels[it->second];
      channel.columns.push_back(c);
      const std::size_t i = channel.components.size();
      channel.components.push_back(role == Role::kOther && base_field != "rotation" ? fmt::format("v{}", i)
                                   : qualifier == "base_axis_angle" ? std::vector<std::string>{"x", "y", "z", "angle"}[std::min<std::size_t>(i, 3)]
                                                                    : kXyz[std::min<std::size_t>(i, 2)]);
    }
    if (!joints.columns.empty()) spec.channels.push_back(std::move(joints));
    std::optional<Stream> stream = ReadStream(path, *shape, spec, sink);
    if (!stream) return std::nullopt;
    std::vector<Stream> streams;
    streams.push_back(std::move(*stream));
    std::optional<Assembled> assembled_or = AssembleOnMaster(streams, 0, options, report, sink);
    if (!assembled_or) return std::nullopt;
    Assembled& assembled = *assembled_or;
    // The root's rotation is axis-angle (x, y, z, angle): one conversion to roll-pitch-yaw.
    for (Channel& channel : assembled.channels) {
      if (channel.key.qualifier != "base_axis_angle" || channel.series.components() != 4) continue;
      Series rpy(kRpy, channel.series.size());
      for (std::size_t k = 0; k < channel.series.size(); ++k) {
        if (!channel.series.sample_valid(k)) continue;
        Eigen::Vector3d axis(channel.series.value(0, k), channel.series.value(1, k), channel.series.value(2, k));
        if (axis.norm() == 0) axis = Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d v = RotationToRpy(AxisAngleToRotation(axis.normalized(), channel.series.value(3, k)));
        for (std::size_t i = 0; i < 3; ++i) rpy.Set(i, k, v[static_cast<Eigen::Index>(i)]);
      }
      channel.key = {Role::kBaseRpy, ""};
      channel.series = std::move(rpy);
      report.notes.push_back(fmt::format("{}.rotation: axis-angle converted to roll-pitch-yaw", root));
    }
    return FinishTrial(path.stem().string(), std::move(assembled), std::move(model), options.settings.value_or(TrialSettings{}),
                       std::move(report), path.string(), sink);
  }
};

}  // namespace

std::unique_ptr<Importer> MakeOpenHrpLogImporter() { return std::make_unique<OpenHrpLogImporter>(); }
std::unique_ptr<Importer> MakeGrxuiCsvImporter() { return std::make_unique<GrxuiCsvImporter>(); }

}  // namespace zmpkit::io
