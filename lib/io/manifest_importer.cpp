// zmpkit_csv: delimited text described by a YAML trial manifest (docs/formats.md), which is also
// zmpkit's own export format. A manifest may instead name another format and its input
// (`format: hrpsys_datalogger`, `path: log`): it then supplies the model, sensor poses, soles,
// settings and port map, and that importer reads the data.

#include <fnmatch.h>

#include <cstring>
#include <map>
#include <regex>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/builtin.h"
#include "io/finish.h"
#include "io/manifest.h"
#include "io/missing_joints.h"
#include "io/vector_components.h"
#include "io/table_stream.h"
#include "zmpkit/core/units.h"
#include "zmpkit/model/loader.h"

namespace zmpkit::io {

namespace {

constexpr const char* kStampQualifier = "\x01stamp_ns";  // a private channel, removed after reading

std::filesystem::path ManifestPath(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return path / kManifestName;
  return path;
}

bool HasManifestKey(std::span<const std::byte> head) {
  const std::string_view text(reinterpret_cast<const char*>(head.data()), head.size());
  return text.starts_with("zmpkit_trial:") || text.find("\nzmpkit_trial:") != std::string_view::npos;
}

// The manifest's `robot:` names a file that is there; otherwise an error at its line saying where
// it was looked for (a relative path is read from the manifest's folder, so a trial copied away
// from its robot loses it) and how to give the model instead.
bool ModelFileExists(const Manifest& manifest, DiagnosticSink& sink) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(manifest.robot, ec)) return true;
  const std::filesystem::path absolute = std::filesystem::absolute(manifest.robot, ec).lexically_normal();
  const std::string where =
      std::filesystem::path(manifest.robot_as_written).is_absolute()
          ? fmt::format("looked at {}", absolute.string())
          : fmt::format("looked at {}, relative to the manifest's folder {}", absolute.string(),
                        std::filesystem::absolute(manifest.path.parent_path(), ec).lexically_normal().string());
  sink.Error(manifest.path.string(), manifest.robot_line, 0,
             fmt::format("robot model \"{}\" not found: {}; give the model with --model FILE, or export the trial "
                         "with its model (zmpkit export --with-model) so that it travels with it",
                         manifest.robot_as_written, where));
  return false;
}

char Delimiter(const std::string& spelling) {
  if (spelling == "whitespace") return kWhitespace;
  if (spelling == "\\t") return '\t';
  return spelling.empty() ? ',' : spelling[0];
}

class ManifestImporter final : public Importer {
 public:
  std::string_view name() const override { return "zmpkit_csv"; }
  std::string_view description() const override {
    return "delimited text with a YAML trial manifest (trial.yaml; zmpkit's own export)";
  }
  std::vector<std::string_view> extensions() const override { return {".yaml", ".yml"}; }
  int Probe(std::span<const std::byte> head) const override { return HasManifestKey(head) ? 100 : 0; }
  int ProbePath(const std::filesystem::path& path) const override {
    std::error_code ec;
    return std::filesystem::is_regular_file(path / kManifestName, ec) ? 100 : 0;
  }

  std::optional<ImportedTrial> Read(const std::filesystem::path& path, const ImportOptions& options,
                                    DiagnosticSink& sink) const override {
    const std::filesystem::path manifest_path = ManifestPath(path);
    std::optional<Manifest> manifest = ReadManifest(manifest_path, sink);
    if (!manifest) return std::nullopt;

    ImportOptions resolved = options;
    resolved.format.clear();
    if (manifest->gap_factor) resolved.gap_factor = *manifest->gap_factor;
    // The command line's time-base options win over the manifest's.
    if (manifest->resample_hz && !(options.resample_hz > 0.0)) resolved.resample_hz = *manifest->resample_hz;
    if (manifest->time_jitter_tolerance_s && !(options.time_jitter_tolerance_s > 0.0)) {
      resolved.time_jitter_tolerance_s = *manifest->time_jitter_tolerance_s;
    }
    resolved.settings = manifest->settings;
    for (const auto& [port, role] : manifest->ports) resolved.port_roles.emplace(port, role);
    for (const auto& [joint, value] : manifest->fixed_joints) resolved.fixed_joints[joint] = value;
    const std::filesystem::path model_path = !options.model.empty() ? options.model : manifest->robot;
    if (!options.loaded_model && options.model.empty() && !model_path.empty() && !ModelFileExists(*manifest, sink)) {
      return std::nullopt;
    }
    if (!options.loaded_model && !model_path.empty()) {
      // The manifest's soles are applied below: the loader must not warn about feet they cover.
      ModelLoadOptions load_options;
      for (const ManifestPose& sole : manifest->soles) {
        load_options.supplied_soles.push_back({sole.name, sole.link, !sole.polygon.empty()});
      }
      std::optional<RobotModel> model = LoadRobotModel(model_path, load_options, sink);
      if (!model) return std::nullopt;
      if (!ApplyModelOverrides(*manifest, *model, sink)) return std::nullopt;
      resolved.loaded_model = std::make_shared<RobotModel>(std::move(*model));
    }

    if (manifest->format != name()) {
      const Importer* other = BuiltinImporters().Find(manifest->format);
      if (!other || other == this) {
        sink.Error(manifest_path.string(), 0, 0, fmt::format("format \"{}\" is not an importer zmpkit has", manifest->format));
        return std::nullopt;
      }
      if (manifest->input.empty()) {
        sink.Error(manifest_path.string(), 0, 0, fmt::format("format {} needs 'path': the input it reads", manifest->format));
        return std::nullopt;
      }
      // The other importer reads its own section of the manifest (matlab_v73's `datasets:`).
      resolved.manifest = manifest_path;
      std::optional<ImportedTrial> imported = other->Read(manifest->input, resolved, sink);
      if (imported) {
        imported->report.notes.push_back(fmt::format("read through the manifest {}", manifest_path.string()));
        ResolveJoints(*imported, resolved, manifest_path.string(), sink);
      }
      return imported;
    }
    if (!CheckWrenchPairs(*manifest, sink)) return std::nullopt;
    std::optional<ImportedTrial> imported = ReadCsv(*manifest, resolved, sink);
    if (imported) ResolveJoints(*imported, resolved, manifest_path.string(), sink);
    return imported;
  }

 private:
  std::optional<ImportedTrial> ReadCsv(const Manifest& manifest, const ImportOptions& options, DiagnosticSink& sink) const {
    ImportReport report;
    std::vector<Stream> streams;
    std::size_t master = 0;
    bool ok = true;
    const std::string where = manifest.path.string();
    for (const ManifestFile& file : manifest.files) {
      TableLayout layout;
      layout.auto_delimiter = file.delimiter == "auto";
      layout.delimiter = layout.auto_delimiter ? ',' : Delimiter(file.delimiter);
      layout.header = file.header;
      layout.skip_lines = file.skip_lines;
      layout.comment = file.comment;
      const std::optional<TableShape> shape = ScanTable(file.path, layout, sink);
      if (!shape) {
        ok = false;
        continue;
      }
      std::vector<bool> used(shape->columns, false);
      const auto resolve = [&](const ColumnRef& ref, std::size_t& column) {
        if (ref.index > 0) {
          if (ref.index > shape->columns) {
            sink.Error(where, ref.line, 0, fmt::format("column {} of {}, which has {} columns", ref.index, file.path.string(), shape->columns));
            return false;
          }
          column = ref.index - 1;
        } else {
          const auto it = std::find(shape->names.begin(), shape->names.end(), ref.name);
          if (it == shape->names.end()) {
            sink.Error(where, ref.line, 0, fmt::format("column \"{}\" is not in the header of {}{}", ref.name, file.path.string(),
                                                       shape->names.empty() ? " (it has no header: name columns by index)" : ""));
            return false;
          }
          column = static_cast<std::size_t>(it - shape->names.begin());
        }
        if (used[column]) {
          sink.Error(where, ref.line, 0, fmt::format("column {} of {} is given twice", column + 1, file.path.string()));
          return false;
        }
        used[column] = true;
        return true;
      };
      StreamSpec spec;
      spec.format = std::string(name());
      spec.gap_factor = options.gap_factor;
      bool file_ok = true;
      if (file.time) {
        std::size_t column = 0;
        file_ok = resolve(*file.time, column) && file_ok;
        spec.time_column = column;
        spec.time_to_si = LookUpUnit(file.time_unit) ? LookUpUnit(file.time_unit)->to_si : 1.0;
      } else {
        sink.Error(where, file.line, 0, fmt::format("{}: no 'time' column", file.path.string()));
        file_ok = false;
      }
      if (file.stamp_ns) {
        ChannelColumns stamps;
        stamps.key = {Role::kOther, kStampQualifier};
        stamps.components = {"stamp_ns"};
        stamps.columns.resize(1);
        file_ok = resolve(*file.stamp_ns, stamps.columns[0]) && file_ok;
        spec.channels.push_back(std::move(stamps));
      }
      for (const ManifestChannel& mc : file.channels) {
        ChannelColumns channel;
        channel.key = {mc.role, mc.qualifier};
        channel.frame = mc.frame;
        channel.source = mc.source;
        channel.how = mc.how.value_or(DefaultInterpolation(mc.role));
        channel.to_si = mc.unit.empty() ? 1.0 : LookUpUnit(mc.unit)->to_si;
        std::vector<ColumnRef> refs = mc.columns;
        if (mc.selection && !Select(*mc.selection, *shape, file.path, where, refs, sink)) {
          file_ok = false;
          continue;
        }
        for (std::size_t k = 0; k < refs.size(); ++k) {
          std::size_t column = 0;
          if (!resolve(refs[k], column)) {
            file_ok = false;
            continue;
          }
          channel.columns.push_back(column);
          channel.components.push_back(!mc.components.empty() ? mc.components[k]
                                       : column < shape->names.size() ? shape->names[column]
                                                                      : fmt::format("c{}", k));
        }
        if (!OrderComponents(mc, where, channel, sink)) file_ok = false;
        spec.channels.push_back(std::move(channel));
      }
      if (!file_ok) {
        ok = false;
        continue;
      }
      std::optional<Stream> stream = ReadStream(file.path, *shape, spec, sink);
      if (!stream) {
        ok = false;
        continue;
      }
      for (std::size_t c = 0; c < shape->columns; ++c) {
        if (!used[c]) {
          report.unknown.push_back(fmt::format("{}: column {}{} (not in the manifest)", file.path.string(), c + 1,
                                               c < shape->names.size() ? " '" + shape->names[c] + "'" : std::string()));
        }
      }
      TakeStamps(*stream);
      if (file.master) master = streams.size();
      streams.push_back(std::move(*stream));
    }
    if (!ok) return std::nullopt;
    std::optional<Assembled> assembled_or = AssembleOnMaster(streams, master, options, report, sink);
    if (!assembled_or) return std::nullopt;
    Assembled& assembled = *assembled_or;
    bool model_failed = false;
    std::shared_ptr<const RobotModel> model = ResolveModel(options, sink, model_failed);
    if (model_failed) return std::nullopt;
    return FinishTrial(manifest.name, std::move(assembled), std::move(model), options.settings.value_or(TrialSettings{}),
                       std::move(report), manifest.path.string(), sink);
  }

  // A wrench is a force and a moment: one without the other would drop its foot from the analysis
  // without a word, so it is an error at the channel's line.
  static bool CheckWrenchPairs(const Manifest& manifest, DiagnosticSink& sink) {
    std::map<std::string, std::pair<int, int>> lines;  // sensor -> (force line, moment line)
    for (const ManifestFile& file : manifest.files) {
      for (const ManifestChannel& mc : file.channels) {
        if (mc.role == Role::kFootForce) lines[mc.qualifier].first = mc.line;
        if (mc.role == Role::kFootMoment) lines[mc.qualifier].second = mc.line;
      }
    }
    bool ok = true;
    for (const auto& [sensor, line] : lines) {
      if (line.first > 0 && line.second > 0) continue;
      const bool has_force = line.first > 0;
      sink.Error(manifest.path.string(), has_force ? line.first : line.second, 0,
                 fmt::format("{} of sensor \"{}\" without its {}: a foot needs both foot_force and foot_moment "
                             "with the same qualifier",
                             has_force ? "foot_force" : "foot_moment", sensor, has_force ? "foot_moment" : "foot_force"));
      ok = false;
    }
    return ok;
  }

  // The columns a selection names, in file order, each by its header name (or index).
  static bool Select(const ColumnSelection& selection, const TableShape& shape, const std::filesystem::path& file,
                     const std::string& where, std::vector<ColumnRef>& refs, DiagnosticSink& sink) {
    refs.clear();
    std::string what;
    if (selection.kind == ColumnSelection::Kind::kRange) {
      what = fmt::format("range {}-{}", selection.first, selection.last);
      if (selection.last > shape.columns) {
        sink.Error(where, selection.line, selection.column,
                   fmt::format("column {} of {}, which has {} columns", what, file.string(), shape.columns));
        return false;
      }
      for (std::size_t c = selection.first; c <= selection.last; ++c) refs.push_back({{}, c, selection.line});
      return true;
    }
    if (shape.names.empty()) {
      sink.Error(where, selection.line, selection.column,
                 fmt::format("{} has no header to match columns against: select them by a range, e.g. 8-109", file.string()));
      return false;
    }
    std::regex pattern;
    if (selection.kind == ColumnSelection::Kind::kRegex) {
      what = fmt::format("regex \"{}\"", selection.pattern);
      try {
        pattern = std::regex(selection.pattern, std::regex::ECMAScript);
      } catch (const std::regex_error& e) {
        sink.Error(where, selection.line, selection.column, fmt::format("{} is not a regular expression: {}", what, e.what()));
        return false;
      }
    } else {
      what = fmt::format("match \"{}\"", selection.pattern);
    }
    for (std::size_t c = 0; c < shape.names.size(); ++c) {
      const std::string& name = shape.names[c];
      const bool hit = selection.kind == ColumnSelection::Kind::kRegex
                           ? std::regex_match(name, pattern)
                           : fnmatch(selection.pattern.c_str(), name.c_str(), 0) == 0;
      if (hit) refs.push_back({name, 0, selection.line});
    }
    if (refs.empty()) {
      sink.Error(where, selection.line, selection.column,
                 fmt::format("{} selects no column of {} (a whole header name must match)", what, file.string()));
      return false;
    }
    return true;
  }

  // A vector role's columns put in its canonical order by their names (vector_components.h): the
  // manifest's `components:`, else the header names. Explicit names that do not map are an error;
  // header names that do not are taken in the order given, with a warning.
  static bool OrderComponents(const ManifestChannel& mc, const std::string& where, ChannelColumns& channel,
                              DiagnosticSink& sink) {
    const std::vector<std::string> canonical = CanonicalComponents(mc.role);
    if (canonical.empty() || channel.columns.size() != channel.components.size()) return true;
    std::string problem;
    const std::optional<std::vector<std::size_t>> holder = MapComponents(mc.role, channel.components, problem);
    if (!holder) {
      const bool two_of_three = AcceptsXyOnly(mc.role) && channel.columns.size() == 2;
      if (!mc.components.empty() || (channel.columns.size() != canonical.size() && !two_of_three)) {
        sink.Error(where, mc.line, 0, fmt::format("{}; name them with 'components:' ({})", problem, fmt::join(canonical, ", ")));
        return false;
      }
      sink.Warning(where, mc.line, 0, fmt::format("{}: the column names ({}) do not say which is which, taken in the order "
                                                  "given as {}; say it with 'components:'",
                                                  ToString(mc.role), fmt::join(channel.components, ", "),
                                                  fmt::join(canonical, ", ")));
      channel.components.assign(canonical.begin(), canonical.begin() + static_cast<std::ptrdiff_t>(channel.columns.size()));
      return true;
    }
    std::vector<std::size_t> columns;
    for (const std::size_t k : *holder) columns.push_back(channel.columns[k]);
    channel.columns = std::move(columns);
    channel.components.assign(canonical.begin(), canonical.begin() + static_cast<std::ptrdiff_t>(holder->size()));
    return true;
  }

  // The stamp_ns column becomes the stream's original stamps instead of a channel.
  static void TakeStamps(Stream& stream) {
    for (std::size_t c = 0; c < stream.channels.size(); ++c) {
      if (stream.channels[c].key.qualifier != kStampQualifier) continue;
      const Series& series = stream.channels[c].series;
      stream.stamp_ns.resize(series.size());
      for (std::size_t k = 0; k < series.size(); ++k) stream.stamp_ns[k] = std::llround(series.value(0, k));
      stream.channels.erase(stream.channels.begin() + static_cast<std::ptrdiff_t>(c));
      stream.interpolation.erase(stream.interpolation.begin() + static_cast<std::ptrdiff_t>(c));
      std::erase_if(stream.report.channels, [](const std::string& s) { return s.find(kStampQualifier) != std::string::npos; });
      return;
    }
  }
};

}  // namespace

std::unique_ptr<Importer> MakeManifestImporter() { return std::make_unique<ManifestImporter>(); }

}  // namespace zmpkit::io
