// `zmpkit export TRIAL --out DIR`: any trial zmpkit reads, written as zmpkit's own CSV + manifest
// (docs/formats.md); importing DIR gives back the same trial, bit for bit.

#include <optional>
#include <string>

#include <fmt/format.h>

#include "exit_codes.h"
#include "time_base_options.h"
#include "verbs.h"
#include "zmpkit/io/export.h"
#include "zmpkit/io/importer.h"

namespace zmpkit::cli {

namespace {
struct ExportOptions {
  std::string path;
  std::string out;
  std::string format;
  std::string model;
  TimeBaseCommandLine time_base;
};
}  // namespace

void RegisterExportVerb(CLI::App& app, VerbRunner& runner) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand("export", "Write a trial as zmpkit CSV + trial.yaml");
  command->add_option("TRIAL", options->path, "A trial zmpkit can import")->required();
  command->add_option("--out", options->out, "The folder to write trial.csv and trial.yaml into")->required();
  command->add_option("--format", options->format, "Force an importer");
  command->add_option("--model", options->model, "A robot model for joint and sensor names");
  AddTimeBaseOptions(command, options->time_base);
  command->callback([options, &runner] {
    runner = [options] {
      std::optional<ImportedTrial> imported = ImportForCli(options->path, options->format, options->model, options->time_base);
      if (!imported) return static_cast<int>(kBadInput);
      CollectingSink sink;
      const bool ok = ExportTrial(imported->trial, options->out, sink);
      PrintDiagnostics(sink);
      if (!ok) return static_cast<int>(kOutputFailed);
      fmt::print("wrote {}/trial.yaml and trial.csv ({} samples, {} channels)\n", options->out, imported->trial.size(),
                 imported->trial.channels().size());
      return static_cast<int>(kSuccess);
    };
  });
}

}  // namespace zmpkit::cli
