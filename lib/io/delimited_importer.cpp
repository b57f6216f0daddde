// delimited: a bare table with no manifest. The first column is time [s] (or the column named
// t/time); headers written as zmpkit exports them ("foot_force:lfsensor.x") map to roles, any
// other column is kept as an `other` channel named after its header.

#include <map>

#include <fmt/format.h>

#include "io/builtin.h"
#include "io/finish.h"
#include "io/manifest.h"
#include "io/table_stream.h"

namespace zmpkit::io {

namespace {

bool IsTimeName(const std::string& name) { return name == "t" || name == "time" || name == "t[s]" || name == "time[s]"; }

class DelimitedImporter final : public Importer {
 public:
  std::string_view name() const override { return "delimited"; }
  std::string_view description() const override {
    return "a bare delimited table (any separator, header or none): time first, other columns kept by name";
  }
  std::vector<std::string_view> extensions() const override { return {".csv", ".tsv", ".txt", ".dat"}; }
  int Probe(std::span<const std::byte> head) const override {
    const std::string_view text(reinterpret_cast<const char*>(head.data()), head.size());
    const std::string_view first = text.substr(0, text.find('\n'));
    if (first.empty()) return 0;
    for (char c : text) {
      if (c == '\0') return 0;
    }
    return first.find_first_of(",;\t") != std::string_view::npos ? 20 : 5;
  }
  int ProbePath(const std::filesystem::path& path) const override {
    const std::string ext = path.extension().string();
    return (ext == ".csv" || ext == ".tsv") ? 20 : 0;
  }

  std::optional<ImportedTrial> Read(const std::filesystem::path& path, const ImportOptions& options,
                                    DiagnosticSink& sink) const override {
    // Header or not: a first row whose cells are not all numbers is a header.
    TableLayout probe;
    probe.auto_delimiter = true;
    std::optional<TableShape> shape = ScanTable(path, probe, sink);
    if (!shape) return std::nullopt;
    TableLayout layout = shape->layout;
    layout.auto_delimiter = false;
    layout.comment.assign(1, '#');  // not = "#": GCC 12 gives a false -Wrestrict for that
    {
      std::optional<TableShape> with_header;
      CountingSink quiet;
      TableLayout h = layout;
      h.header = true;
      with_header = ScanTable(path, h, quiet);
      bool header = false;
      if (with_header) {
        for (const std::string& cell : with_header->names) {
          bool number = false;
          ParseCell(cell, number);
          header = header || !number;
        }
      }
      layout.header = header;
      shape = ScanTable(path, layout, sink);
      if (!shape) return std::nullopt;
    }
    StreamSpec spec;
    spec.format = std::string(name());
    spec.gap_factor = options.gap_factor;
    spec.time_column = 0;
    for (std::size_t c = 0; c < shape->names.size(); ++c) {
      if (IsTimeName(shape->names[c])) spec.time_column = c;
    }
    ImportReport report;
    std::map<std::string, std::size_t> by_label;  // export-style "role:qualifier.component" headers group
    for (std::size_t c = 0; c < shape->columns; ++c) {
      if (c == spec.time_column) continue;
      const std::string header = c < shape->names.size() ? shape->names[c] : fmt::format("column{}", c + 1);
      const std::size_t dot = header.rfind('.');
      std::optional<Role> role;
      std::string qualifier, component = "value";
      if (dot != std::string::npos) {
        const std::string label = header.substr(0, dot);
        const std::size_t colon = label.find(':');
        role = RoleFromString(label.substr(0, colon));
        if (role) {
          qualifier = colon == std::string::npos ? "" : label.substr(colon + 1);
          component = header.substr(dot + 1);
        }
      }
      if (!role) {
        role = Role::kOther;
        qualifier = header;
      }
      const std::string key = fmt::format("{}:{}", ToString(*role), qualifier);
      auto it = by_label.find(key);
      if (it == by_label.end()) {
        ChannelColumns channel;
        channel.key = {*role, qualifier};
        channel.how = DefaultInterpolation(*role);
        it = by_label.emplace(key, spec.channels.size()).first;
        spec.channels.push_back(std::move(channel));
      }
      spec.channels[it->second].columns.push_back(c);
      spec.channels[it->second].components.push_back(component);
    }
    std::optional<Stream> stream = ReadStream(path, *shape, spec, sink);
    if (!stream) return std::nullopt;
    report.notes.push_back(fmt::format("no manifest: column {} taken as time [s]; describe the columns in a trial.yaml "
                                       "to give them roles and units", spec.time_column + 1));
    std::vector<Stream> streams;
    streams.push_back(std::move(*stream));
    std::optional<Assembled> assembled_or = AssembleOnMaster(streams, 0, options, report, sink);
    if (!assembled_or) return std::nullopt;
    Assembled& assembled = *assembled_or;
    bool model_failed = false;
    std::shared_ptr<const RobotModel> model = ResolveModel(options, sink, model_failed);
    if (model_failed) return std::nullopt;
    return FinishTrial(path.stem().string(), std::move(assembled), std::move(model), options.settings.value_or(TrialSettings{}),
                       std::move(report), path.string(), sink);
  }
};

}  // namespace

std::unique_ptr<Importer> MakeDelimitedImporter() { return std::make_unique<DelimitedImporter>(); }

}  // namespace zmpkit::io
