// matlab_v73: a MATLAB v7.3 MAT-file (HDF5; lib/io/hdf5/ reads it) as a Trial (docs/formats.md,
// "MATLAB v7.3"). Two layouts:
//   - the YARP robot logger's (lib/io/hdf5/yarp_logger_layout.h), recognized without a manifest:
//     every group with `data` + `timestamps` is a signal on its own stamps; joints_state/positions,
//     velocities, accelerations and torques are the joint roles, named by `description_list` or
//     `elements_names`; every other signal is kept as other:<group path>;
//   - plain MATLAB arrays, mapped by a trial manifest's `datasets:` section
//     (lib/io/hdf5/mat_datasets.h), which may also map YARP signals (by group) to roles.
// Each time vector is one stream; the stream holding joint_positions is the master and the others
// are resampled onto it (lib/io/assemble.h). Stamps that look like Unix time (> 1e8 s) are shifted
// to start at 0, with a note. A foot logging only its normal force (role foot_normal_force) becomes
// foot_force (0, 0, F_n) and a zero foot_moment in its frame: the foot's CoP is *assumed* at the
// sensor's origin, and every verb says so (a warning; the channels' source says "assumed").

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/builtin.h"
#include "io/finish.h"
#include "io/hdf5/hdf5_file.h"
#include "io/hdf5/mat_arrays.h"
#include "io/hdf5/mat_datasets.h"
#include "io/hdf5/yarp_logger_layout.h"
#include "zmpkit/core/units.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::io {

namespace {

using hdf5::DatasetChannel;
using hdf5::Orientation;

// Stamps beyond this are taken as Unix time (1e8 s is 1973): shifted to start at 0.
constexpr double kUnixTimeThreshold = 1e8;

std::string Relative(const std::string& path) { return path.starts_with('/') ? path.substr(1) : path; }

std::vector<std::string> DefaultComponents(Role role, std::size_t n) {
  if (role == Role::kBaseQuaternion && n == 4) return {"w", "x", "y", "z"};
  if (role == Role::kBaseRpy && n == 3) return {"roll", "pitch", "yaw"};
  if (n == 3 && role != Role::kOther && role != Role::kJointPositions && role != Role::kJointVelocities &&
      role != Role::kJointTorques && role != Role::kJointAccelerations) {
    return {"x", "y", "z"};
  }
  if (n == 1) return {"value"};
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i) names.push_back(fmt::format("c{}", i + 1));
  return names;
}

bool IsJointRole(Role role) {
  return role == Role::kJointPositions || role == Role::kJointVelocities || role == Role::kJointTorques ||
         role == Role::kJointAccelerations;
}

// A YARP logger signal's role from its group's last two names.
Role YarpRole(const std::string& group) {
  static const std::map<std::string, Role> kRoles{{"joints_state/positions", Role::kJointPositions},
                                                  {"joints_state/velocities", Role::kJointVelocities},
                                                  {"joints_state/accelerations", Role::kJointAccelerations},
                                                  {"joints_state/torques", Role::kJointTorques}};
  for (const auto& [suffix, role] : kRoles) {
    if (group.ends_with("/" + suffix)) return role;
  }
  return Role::kOther;
}

// One time vector of the file and the channels read on it.
struct TimedStream {
  std::string time_path;
  Stream stream;
};

class MatReader {
 public:
  MatReader(const std::filesystem::path& path, const ImportOptions& options, DiagnosticSink& sink)
      : path_(path), where_(path.string()), options_(options), sink_(sink), file_(path) {}

  // Reads every channel into streams; throws hdf5::Error for a problem with the file.
  bool Read(const std::optional<hdf5::DatasetsSection>& section, const RobotModel* model) {
    model_ = model;
    const bool yarp = hdf5::HasYarpSignals(file_);
    if (yarp && section) {
      // With a manifest the layout only names the joints (description_list): a group it cannot read
      // as a signal is said, not fatal.
      try {
        layout_ = hdf5::FindYarpSignals(file_);
      } catch (const hdf5::Error& e) {
        report_.notes.push_back(fmt::format("YARP logger layout not used: {}", e.what()));
      }
    } else if (yarp) {
      layout_ = hdf5::FindYarpSignals(file_);
    }
    for (const std::string& skipped : layout_.skipped) report_.notes.push_back(fmt::format("YARP logger: {}; skipped", skipped));
    if (section) return ReadSection(*section);
    if (!yarp) {
      sink_.Error(where_, 0, 0, fmt::format("a MATLAB v7.3 file without the YARP robot logger's signals (groups with 'data' and "
                                            "'timestamps'): map its datasets to roles with a trial manifest's 'datasets:' section "
                                            "(docs/formats.md, \"MATLAB v7.3\"); its datasets: {}",
                                            fmt::join(TopDatasets(), ", ")));
      return false;
    }
    report_.notes.push_back(fmt::format("YARP robot logger layout: {} signals{}", layout_.signals.size(),
                                        layout_.description_list.empty()
                                            ? std::string()
                                            : fmt::format(", {} joints named by {}", layout_.description_list.size(),
                                                          layout_.description_list_path)));
    for (const hdf5::YarpSignal& signal : layout_.signals) {
      DatasetChannel channel;
      channel.dataset = signal.group;
      channel.role = YarpRole(signal.group);
      if (channel.role == Role::kOther) channel.qualifier = Relative(signal.group);
      AddChannel(channel, hdf5::DatasetsSection{});
    }
    return true;
  }

  std::vector<Stream> TakeStreams(std::size_t& master) {
    std::vector<Stream> streams;
    master = 0;
    for (TimedStream& s : streams_) {
      for (const Channel& c : s.stream.channels) {
        if (c.key.role == Role::kJointPositions) master = streams.size();
      }
      streams.push_back(std::move(s.stream));
    }
    return streams;
  }
  ImportReport& report() { return report_; }

 private:
  std::vector<std::string> TopDatasets() const {
    std::vector<std::string> names;
    for (const hdf5::Child& c : file_.Children("/")) {
      if (c.kind != hdf5::Kind::kDataset) continue;
      try {
        names.push_back(fmt::format("{} ({})", c.name, hdf5::DimsText(file_.ReadNumeric("/" + c.name).dims)));
      } catch (const hdf5::Error&) {
        const std::string cls = file_.StringAttribute("/" + c.name, "MATLAB_class");
        names.push_back(fmt::format("{} ({})", c.name, cls.empty() ? "not numeric" : cls));
      }
    }
    return names;
  }

  bool ReadSection(const hdf5::DatasetsSection& section) {
    bool ok = true;
    std::set<std::string> used;
    for (const DatasetChannel& channel : section.channels) {
      try {
        AddChannel(channel, section);
        used.insert(Relative(channel.dataset));
      } catch (const hdf5::Error& e) {
        sink_.Error(section.manifest.string(), channel.line, 0, e.what());
        ok = false;
      }
    }
    // What the section leaves out is listed, never silently dropped.
    used.insert(Relative(section.time));
    for (const TimedStream& s : streams_) used.insert(Relative(s.time_path));
    for (const hdf5::Child& c : file_.Children("/")) {
      if (c.kind == hdf5::Kind::kDataset && !used.contains(c.name)) report_.unknown.push_back(c.name);
    }
    return ok;
  }

  TimedStream& StreamFor(const std::string& time_path, double to_seconds) {
    for (TimedStream& s : streams_) {
      if (s.time_path == time_path) return s;
    }
    const std::string where = fmt::format("{}: time '{}'", where_, time_path);
    TimedStream s;
    s.time_path = time_path;
    s.stream.report.path = time_path;
    s.stream.t = hdf5::TimeVector(file_.ReadNumeric(time_path), to_seconds, where);
    streams_.push_back(std::move(s));
    return streams_.back();
  }

  void AddChannel(const DatasetChannel& channel, const hdf5::DatasetsSection& section) {
    const std::string path = channel.dataset.starts_with('/') ? channel.dataset : "/" + channel.dataset;
    const hdf5::Kind kind = file_.KindOf(path);
    std::string data_path = path, time_path;
    std::vector<std::string> names;
    Orientation tie = Orientation::kAuto;
    double to_seconds = section.time_to_seconds;
    if (kind == hdf5::Kind::kGroup && file_.KindOf(path + "/data") == hdf5::Kind::kDataset) {
      // A YARP logger signal: its own timestamps [s], the samples last.
      data_path = path + "/data";
      if (file_.KindOf(path + "/timestamps") != hdf5::Kind::kDataset) {
        throw hdf5::Error(fmt::format("{}: '{}' has 'data' but no 'timestamps' dataset", where_, path));
      }
      time_path = channel.time.empty() ? path + "/timestamps" : channel.time;
      if (channel.time.empty()) to_seconds = 1.0;
      tie = Orientation::kSamplesInColumns;
      if (file_.KindOf(path + "/elements_names") == hdf5::Kind::kDataset) names = file_.ReadStrings(path + "/elements_names");
    } else if (kind == hdf5::Kind::kDataset) {
      time_path = !channel.time.empty() ? channel.time : section.time;
      if (time_path.empty()) {
        throw hdf5::Error(fmt::format("{}: no time for '{}': give the section's 'time:' or the channel's", where_, path));
      }
    } else {
      throw hdf5::Error(fmt::format("{}: no dataset or YARP signal '{}'{}", where_, path,
                                    kind == hdf5::Kind::kGroup ? " (a group without 'data')" : ""));
    }
    if (!time_path.starts_with('/')) time_path = "/" + time_path;
    TimedStream& timed = StreamFor(time_path, to_seconds);
    const std::size_t n = timed.stream.t.size();
    const std::string where = fmt::format("{}: '{}'", where_, data_path);
    const hdf5::NumericArray array = file_.ReadNumeric(data_path);
    Orientation used = Orientation::kAuto;
    Eigen::MatrixXd values =
        hdf5::ComponentsBySamples(array, n, channel.orientation.value_or(section.orientation), tie, where, &used);
    if (!channel.select.empty()) {
      if (channel.select_rows != (used == Orientation::kSamplesInColumns)) {
        throw hdf5::Error(fmt::format("{}: '{}' selects components, but here the samples are in {} ({}): use '{}'", where,
                                      channel.select_rows ? "rows" : "columns", channel.select_rows ? "rows" : "columns",
                                      hdf5::ToString(used), channel.select_rows ? "columns" : "rows"));
      }
      Eigen::MatrixXd picked(static_cast<Eigen::Index>(channel.select.size()), values.cols());
      for (std::size_t i = 0; i < channel.select.size(); ++i) {
        if (channel.select[i] > static_cast<std::size_t>(values.rows())) {
          throw hdf5::Error(fmt::format("{}: {} {} of a {} array with {} components", where, channel.select_rows ? "row" : "column",
                                        channel.select[i], hdf5::DimsText(array.dims), values.rows()));
        }
        picked.row(static_cast<Eigen::Index>(i)) = values.row(static_cast<Eigen::Index>(channel.select[i] - 1));
      }
      values = std::move(picked);
      if (names.size() != channel.select.size()) {
        std::vector<std::string> kept;
        for (std::size_t i : channel.select) {
          if (i <= names.size()) kept.push_back(names[i - 1]);
        }
        names = kept.size() == channel.select.size() ? kept : std::vector<std::string>{};
      }
    }
    const auto k = static_cast<std::size_t>(values.rows());
    if (!channel.unit.empty()) values *= LookUpUnit(channel.unit)->to_si;
    std::vector<std::string> components = ComponentNames(channel, k, names, where);
    const std::string source = fmt::format("{}: {} ({}, {})", path_.filename().string(), Relative(data_path),
                                           hdf5::DimsText(array.dims), hdf5::ToString(used));
    const std::size_t masked = static_cast<std::size_t>((!values.array().isFinite()).count());
    timed.stream.report.values_masked += masked;
    timed.stream.report.columns += k;
    if (channel.normal_force_only) {
      AddNormalForce(channel, values, source, timed.stream, where);
      return;
    }
    Channel out;
    out.key = {channel.role, channel.qualifier};
    out.frame = channel.frame;
    out.source = source;
    out.series = Series::FromValues(std::move(components), std::move(values));
    timed.stream.report.channels.push_back(fmt::format("{} ({} components, {})", ChannelLabel(out.key), k, Relative(data_path)));
    const Interpolation how = channel.how.value_or(DefaultInterpolation(channel.role));
    timed.stream.Add(std::move(out), how);
  }

  std::vector<std::string> ComponentNames(const DatasetChannel& channel, std::size_t k, const std::vector<std::string>& names,
                                          const std::string& where) {
    if (!channel.components.empty()) {
      if (channel.components.size() != k) {
        throw hdf5::Error(fmt::format("{}: 'components' names {}, but the array holds {} per sample", where,
                                      channel.components.size(), k));
      }
      return channel.components;
    }
    if (IsJointRole(channel.role)) {
      if (layout_.description_list.size() == k) return layout_.description_list;
      if (names.size() == k) return names;
      sink_.Warning(where_, 0, 0, fmt::format("{}: {} joints and no names for them (no 'components', description_list or "
                                              "elements_names of that length)", where, k));
      return JointNames(model_, k, where_, sink_);
    }
    if (!names.empty() && names.size() != k) {
      sink_.Warning(where_, 0, 0, fmt::format("{}: elements_names has {} names for {} components; not used", where, names.size(), k));
    }
    if (names.size() == k && (channel.role == Role::kOther || k != 3)) return names;
    return DefaultComponents(channel.role, k);
  }

  // F_n along the sensor's z through its origin: foot_force (0, 0, F_n) and a zero foot_moment.
  void AddNormalForce(const DatasetChannel& channel, const Eigen::MatrixXd& values, const std::string& source, Stream& stream,
                      const std::string& where) {
    if (values.rows() != 1) {
      throw hdf5::Error(fmt::format("{}: {} takes one value per sample (the normal force), the array holds {}", where,
                                    hdf5::kFootNormalForceRole, values.rows()));
    }
    Eigen::MatrixXd force = Eigen::MatrixXd::Zero(3, values.cols()), moment = Eigen::MatrixXd::Zero(3, values.cols());
    for (Eigen::Index s = 0; s < values.cols(); ++s) {
      const double fn = values(0, s);
      force(2, s) = fn;
      if (!std::isfinite(fn)) force.col(s).setConstant(NAN), moment.col(s).setConstant(NAN);
    }
    const std::string assumed = fmt::format("{} (normal force only; assumed: zero moment, the CoP at the origin of {})", source,
                                            channel.qualifier);
    Channel f{{Role::kFootForce, channel.qualifier}, channel.frame, assumed, Series::FromValues({"x", "y", "z"}, std::move(force))};
    Channel m{{Role::kFootMoment, channel.qualifier}, channel.frame, assumed, Series::FromValues({"x", "y", "z"}, std::move(moment))};
    stream.report.channels.push_back(fmt::format("{} and {} from the normal force {} (moment assumed zero)", ChannelLabel(f.key),
                                                 ChannelLabel(m.key), Relative(channel.dataset)));
    stream.Add(std::move(f), Interpolation::kLinear);
    stream.Add(std::move(m), Interpolation::kLinear);
    const std::string message =
        fmt::format("foot {}: '{}' logs only the normal force; its CoP is assumed at the origin of {} (force along its z, "
                    "moment zero), not measured: the foot's CoP, and the net ZMP as their force-weighted mean, are assumed",
                    channel.qualifier, Relative(channel.dataset), channel.qualifier);
    report_.notes.push_back("assumed: " + message);
    sink_.Warning(where_, 0, 0, message);
  }

  std::filesystem::path path_;
  std::string where_;
  const ImportOptions& options_;
  DiagnosticSink& sink_;
  hdf5::File file_;
  hdf5::YarpLayout layout_;
  std::vector<TimedStream> streams_;
  ImportReport report_;
  const RobotModel* model_{nullptr};
};

// Gaps, span and rate of one stream, as the text importers report them.
void FillFileReport(Stream& stream, const std::string& file, const std::string& time_path, double gap_factor) {
  FileReport& r = stream.report;
  r.path = fmt::format("{} ({})", file, time_path);
  r.format = "matlab_v73";
  r.rows_read = r.rows_kept = stream.t.size();
  r.t_first = stream.t.front();
  r.t_last = stream.t.back();
  const double median = MedianStep(stream.t);
  r.rate_hz = median > 0 ? 1.0 / median : 0.0;
  for (std::size_t k = 1; k < stream.t.size(); ++k) {
    if (median > 0 && stream.t[k] - stream.t[k - 1] > gap_factor * median) {
      r.gaps.push_back({stream.t[k - 1], stream.t[k], static_cast<int>(k + 1)});
    }
  }
}

class MatImporter final : public Importer {
 public:
  std::string_view name() const override { return "matlab_v73"; }
  std::string_view description() const override {
    return "MATLAB v7.3 MAT-files (HDF5): the YARP robot logger's layout, or plain arrays mapped by a manifest's datasets:";
  }
  std::vector<std::string_view> extensions() const override { return {".mat", ".h5", ".hdf5"}; }
  int Probe(std::span<const std::byte> head) const override {
    const auto* bytes = reinterpret_cast<const unsigned char*>(head.data());
    if (hdf5::LooksLikeMat73(bytes, head.size())) return 95;
    return hdf5::LooksLikeHdf5(bytes, head.size()) ? 60 : 0;
  }
  int ProbePath(const std::filesystem::path& path) const override {
    const std::string ext = path.extension().string();
    return ext == ".mat" || ext == ".MAT" ? 20 : 0;
  }

  std::optional<ImportedTrial> Read(const std::filesystem::path& path, const ImportOptions& options,
                                    DiagnosticSink& sink) const override {
    const std::string where = path.string();
    if (IsOlderMat(path)) {
      sink.Error(where, 0, 0, "a MATLAB v5/v7 MAT-file (not HDF5): zmpkit reads v7.3 files; save it again with "
                              "save(FILE, '-v7.3')");
      return std::nullopt;
    }
    bool section_ok = true;
    std::optional<hdf5::DatasetsSection> section;
    if (!options.manifest.empty()) section = hdf5::ReadDatasetsSection(options.manifest, sink, section_ok);
    if (!section_ok) return std::nullopt;
    bool model_failed = false;
    std::shared_ptr<const RobotModel> model = ResolveModel(options, sink, model_failed);
    if (model_failed) return std::nullopt;
    std::optional<MatReader> reader;
    std::vector<Stream> streams;
    std::size_t master = 0;
    ImportReport report;
    try {
      reader.emplace(path, options, sink);
      if (!reader->Read(section, model.get())) return std::nullopt;
      streams = reader->TakeStreams(master);
      report = std::move(reader->report());
    } catch (const hdf5::Error& e) {
      // The message names the file for errors reported elsewhere (at a manifest line); here the
      // diagnostic's path does.
      const std::string_view message = e.what();
      sink.Error(where, 0, 0, std::string(message.starts_with(where + ": ") ? message.substr(where.size() + 2) : message));
      return std::nullopt;
    }
    if (streams.empty()) {
      sink.Error(where, 0, 0, "no channels read");
      return std::nullopt;
    }
    // Unix-time stamps: every stream shifted by the earliest, so that they stay aligned.
    double t0 = streams.front().t.front();
    for (const Stream& s : streams) t0 = std::min(t0, s.t.front());
    if (t0 > kUnixTimeThreshold) {
      for (Stream& s : streams) {
        for (double& t : s.t) t -= t0;
      }
      report.notes.push_back(fmt::format("time: Unix stamps, shifted to start at 0 (t0 = {:.6f} s)", t0));
    }
    for (Stream& s : streams) FillFileReport(s, path.filename().string(), s.report.path, options.gap_factor);
    std::optional<Assembled> assembled = AssembleOnMaster(streams, master, options, report, sink);
    if (!assembled) return std::nullopt;
    return FinishTrial(path.stem().string(), std::move(*assembled), std::move(model), options.settings.value_or(TrialSettings{}),
                       std::move(report), where, sink);
  }

 private:
  static bool IsOlderMat(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char head[20] = {};
    in.read(head, sizeof head);
    return std::string_view(head, static_cast<std::size_t>(in.gcount())).starts_with("MATLAB 5.0 MAT-file");
  }
};

}  // namespace

std::unique_ptr<Importer> MakeMatImporter() { return std::make_unique<MatImporter>(); }

}  // namespace zmpkit::io
