// zmpkit_csv: delimited text described by a YAML trial manifest (docs/formats.md), which is also
// zmpkit's own export format. A manifest may instead name another format and its input
// (`format: hrpsys_datalogger`, `path: log`): it then supplies the model, sensor poses, soles,
// settings and port map, and that importer reads the data.

#include <cstring>

#include <fmt/format.h>

#include "io/builtin.h"
#include "io/finish.h"
#include "io/manifest.h"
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
    resolved.settings = manifest->settings;
    for (const auto& [port, role] : manifest->ports) resolved.port_roles.emplace(port, role);
    const std::filesystem::path model_path = !options.model.empty() ? options.model : manifest->robot;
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
      std::optional<ImportedTrial> imported = other->Read(manifest->input, resolved, sink);
      if (imported) imported->report.notes.push_back(fmt::format("read through the manifest {}", manifest_path.string()));
      return imported;
    }
    return ReadCsv(*manifest, resolved, sink);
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
        for (std::size_t k = 0; k < mc.columns.size(); ++k) {
          std::size_t column = 0;
          if (!resolve(mc.columns[k], column)) {
            file_ok = false;
            continue;
          }
          channel.columns.push_back(column);
          channel.components.push_back(!mc.components.empty() ? mc.components[k]
                                       : column < shape->names.size() ? shape->names[column]
                                                                      : fmt::format("c{}", k));
        }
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
    Assembled assembled = AssembleOnMaster(streams, master, options.gap_factor, report);
    bool model_failed = false;
    std::shared_ptr<const RobotModel> model = ResolveModel(options, sink, model_failed);
    if (model_failed) return std::nullopt;
    return FinishTrial(manifest.name, std::move(assembled), std::move(model), options.settings.value_or(TrialSettings{}),
                       std::move(report), manifest.path.string(), sink);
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
