// hrpsys SequencePlayer files (formats.md §1.1): `<base>.pos .waist .hip .zmp .wrenches
// .optionaldata`, each "time v0 v1 ... " with a trailing space. The `.zmp` is in the base (WAIST)
// frame; with a `.waist` it is converted once to world: p_WZmp = p_WB + R_WB(rpy) p_BZmp.

#include <array>
#include <set>

#include <fmt/format.h>

#include "io/builtin.h"
#include "io/finish.h"
#include "io/table_stream.h"
#include "zmpkit/core/frames.h"

namespace zmpkit::io {

namespace {

constexpr std::array<std::string_view, 8> kSuffixes{".pos", ".waist", ".hip", ".zmp", ".wrenches", ".optionaldata",
                                                     ".gsens", ".torque"};

bool IsSuffix(const std::string& ext) {
  for (std::string_view s : kSuffixes) {
    if (ext == s) return true;
  }
  return false;
}

// The base path shared by the files: from one of them, from a directory holding one set, or as given.
std::optional<std::filesystem::path> FindBase(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    if (IsSuffix(path.extension().string())) return std::filesystem::path(path).replace_extension();
    return std::nullopt;
  }
  if (std::filesystem::is_directory(path, ec)) {
    std::set<std::filesystem::path> bases;
    for (const auto& entry : std::filesystem::directory_iterator(path, ec)) {
      if (entry.is_regular_file(ec) && IsSuffix(entry.path().extension().string())) {
        bases.insert(std::filesystem::path(entry.path()).replace_extension());
      }
    }
    if (bases.size() == 1) return *bases.begin();
    return std::nullopt;
  }
  for (std::string_view s : kSuffixes) {
    if (std::filesystem::exists(path.string() + std::string(s), ec)) return path;
  }
  return std::nullopt;
}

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

const std::vector<std::string> kXyz{"x", "y", "z"};
const std::vector<std::string> kRpy{"roll", "pitch", "yaw"};

class HrpsysSeqplayImporter final : public Importer {
 public:
  std::string_view name() const override { return "hrpsys_seqplay"; }
  std::string_view description() const override {
    return "hrpsys SequencePlayer files <base>.pos .waist .hip .zmp .wrenches .optionaldata";
  }
  std::vector<std::string_view> extensions() const override { return {kSuffixes.begin(), kSuffixes.end()}; }
  int Probe(std::span<const std::byte>) const override { return 0; }  // numbers only: named by suffix
  int ProbePath(const std::filesystem::path& path) const override { return FindBase(path) ? 60 : 0; }

  std::optional<ImportedTrial> Read(const std::filesystem::path& path, const ImportOptions& options,
                                    DiagnosticSink& sink) const override {
    const std::optional<std::filesystem::path> base = FindBase(path);
    if (!base) {
      sink.Error(path.string(), 0, 0, "no hrpsys SequencePlayer files (<base>.pos, .waist, .zmp, ...) found here");
      return std::nullopt;
    }
    bool model_failed = false;
    std::shared_ptr<const RobotModel> model = ResolveModel(options, sink, model_failed);
    if (model_failed) return std::nullopt;
    const std::vector<std::string> sensors = ForceSensorNames(model.get());

    ImportReport report;
    std::vector<Stream> streams;
    std::size_t master = 0;
    int zmp_stream = -1, waist_stream = -1;
    bool ok = true;
    for (std::string_view suffix : kSuffixes) {
      const std::filesystem::path file = base->string() + std::string(suffix);
      std::error_code ec;
      if (!std::filesystem::exists(file, ec)) continue;
      TableLayout layout;  // whitespace, no header
      const std::optional<TableShape> shape = ScanTable(file, layout, sink);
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
      if (suffix == ".pos") {
        spec.channels.push_back(Columns(Role::kJointPositions, "", "", JointNames(model.get(), n, file.string(), sink), 1));
      } else if (suffix == ".waist") {
        if (n == 6) {
          spec.channels.push_back(Columns(Role::kBasePosition, "", "W", kXyz, 1));
          spec.channels.push_back(Columns(Role::kBaseRpy, "", "W", kRpy, 4));
        } else if (n == 12) {  // Choreonoid's plain-matrix variant: position + R row-major
          spec.channels.push_back(Columns(Role::kBasePosition, "", "W", kXyz, 1));
          spec.channels.push_back(Columns(Role::kOther, "waist_R_WB", "W", Numbered("R", 9), 4));
        } else {
          sink.Error(file.string(), 0, 0, fmt::format("{} values per row, expected 6 (x y z roll pitch yaw) or 12", n));
          ok = false;
          continue;
        }
      } else if (suffix == ".hip") {  // base RPY; the .waist's wins when both are there
        const bool has_waist = std::filesystem::exists(base->string() + ".waist", ec);
        spec.channels.push_back(Columns(has_waist ? Role::kOther : Role::kBaseRpy, has_waist ? "hip_rpy" : "", "W", kRpy, 1));
      } else if (suffix == ".zmp") {
        if (n != 3) {
          sink.Error(file.string(), 0, 0, fmt::format("{} values per row, expected 3 (ZMP x y z in the base frame)", n));
          ok = false;
          continue;
        }
        spec.channels.push_back(Columns(Role::kOther, "zmp_B", "B", kXyz, 1));
      } else if (suffix == ".wrenches") {
        if (n % 6 != 0) {
          sink.Error(file.string(), 0, 0, fmt::format("{} values per row, expected 6 per force sensor", n));
          ok = false;
          continue;
        }
        std::vector<std::string> names = sensors.size() >= n / 6 ? sensors : Numbered("fsensor", n / 6);
        for (std::size_t s = 0; s < n / 6; ++s) {
          spec.channels.push_back(Columns(Role::kFootForce, names[s], names[s], kXyz, 1 + 6 * s));
          spec.channels.push_back(Columns(Role::kFootMoment, names[s], names[s], kXyz, 4 + 6 * s));
        }
      } else if (suffix == ".optionaldata") {
        // hrpsys writes a contact flag per end effector, then as many remaining swing/support times.
        const std::size_t m = n / 2;
        std::vector<std::string> names = sensors.size() >= m ? sensors : Numbered("contact", m);
        for (std::size_t s = 0; s < m; ++s) {
          spec.channels.push_back(Columns(Role::kPlannedContact, names[s], "", {"in_contact"}, 1 + s, Interpolation::kHold));
        }
        for (std::size_t s = 0; s < m; ++s) {
          spec.channels.push_back(Columns(Role::kOther, "swing_support_time:" + names[s], "", {"t"}, 1 + m + s));
        }
        if (n % 2) report.unknown.push_back(fmt::format("{}: column {} (an odd count of optional data)", file.string(), n + 1));
      } else {
        spec.channels.push_back(Columns(Role::kOther, std::string(suffix.substr(1)), "", Numbered("v", n), 1));
      }
      std::optional<Stream> stream = ReadStream(file, *shape, spec, sink);
      if (!stream) {
        ok = false;
        continue;
      }
      if (suffix == ".pos") master = streams.size();
      if (suffix == ".zmp") zmp_stream = static_cast<int>(streams.size());
      if (suffix == ".waist") waist_stream = static_cast<int>(streams.size());
      streams.push_back(std::move(*stream));
    }
    if (!ok) return std::nullopt;
    if (streams.empty()) {
      sink.Error(path.string(), 0, 0, "no readable SequencePlayer file");
      return std::nullopt;
    }
    (void)zmp_stream;
    std::optional<Assembled> assembled_or = AssembleOnMaster(streams, master, options, report, sink);
    if (!assembled_or) return std::nullopt;
    Assembled& assembled = *assembled_or;
    ConvertWaistMatrix(assembled, report);
    if (waist_stream >= 0 || zmp_stream >= 0) ConvertZmp(assembled, report);
    return FinishTrial(base->filename().string(), std::move(assembled), std::move(model), options.settings.value_or(TrialSettings{}),
                       std::move(report), path.string(), sink);
  }

 private:
  // Choreonoid's 12-column .waist: turn R into roll-pitch-yaw so the trial has one base pose form.
  static void ConvertWaistMatrix(Assembled& assembled, ImportReport& report) {
    for (Channel& channel : assembled.channels) {
      if (channel.key.role != Role::kOther || channel.key.qualifier != "waist_R_WB") continue;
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
      report.notes.push_back(".waist: rotation matrix converted to roll-pitch-yaw");
    }
  }

  static void ConvertZmp(Assembled& assembled, ImportReport& report) {
    Channel* zmp = nullptr;
    const Channel* p_WB = nullptr;
    const Channel* rpy_WB = nullptr;
    for (Channel& channel : assembled.channels) {
      if (channel.key.role == Role::kOther && channel.key.qualifier == "zmp_B") zmp = &channel;
      if (channel.key.role == Role::kBasePosition) p_WB = &channel;
      if (channel.key.role == Role::kBaseRpy) rpy_WB = &channel;
    }
    if (!zmp) return;
    if (!p_WB || !rpy_WB) {
      report.notes.push_back(".zmp kept in the base frame (channel other:zmp_B): no .waist to convert it to world");
      return;
    }
    zmp->series = BaseFrameToWorld(zmp->series, p_WB->series, rpy_WB->series);
    zmp->key = {Role::kPlannedZmp, ""};
    zmp->frame = "W";
    zmp->source += " (base frame -> world with .waist)";
    report.notes.push_back(".zmp: base (WAIST) frame converted to world, p_WZmp = p_WB + R_WB(rpy) p_BZmp");
  }
};

}  // namespace

std::unique_ptr<Importer> MakeHrpsysSeqplayImporter() { return std::make_unique<HrpsysSeqplayImporter>(); }

}  // namespace zmpkit::io
