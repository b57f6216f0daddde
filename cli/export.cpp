// `zmpkit export TRIAL --out DIR [--with-model]`: any trial zmpkit reads, written as zmpkit's own CSV +
// manifest (docs/formats.md); importing DIR gives back the same trial, bit for bit. With --with-model
// the robot model and the files it refers to are copied into DIR/model/ and the manifest names that
// copy, so DIR analyses wherever it is moved.

#include <optional>
#include <string>

#include <fmt/format.h>

#include "exit_codes.h"
#include "time_base_options.h"
#include "verbs.h"
#include "zmpkit/io/export.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/io/model_bundle.h"

namespace zmpkit::cli {

namespace {
struct ExportOptions {
  std::string path;
  std::string out;
  std::string format;
  std::string model;
  bool with_model{false};
  TimeBaseCommandLine time_base;
};

// The trial with its model's file now the copy in `out` (so the manifest names the copy), or
// nullopt after the copy failed (diagnostics printed).
std::optional<Trial> WithBundledModel(const Trial& trial, const std::string& out) {
  CollectingSink sink;
  std::optional<std::filesystem::path> copied;
  if (!trial.model()) {
    sink.Error(out, 0, 0, "--with-model: the trial has no robot model to copy (give one with --model)");
  } else {
    copied = BundleModel(*trial.model(), out, sink);
  }
  std::optional<Trial> moved;
  if (copied) {
    auto model = std::make_shared<RobotModel>(*trial.model());
    model->source_path = copied->string();
    TrialBuilder builder(trial.name());
    builder.SetTime(trial.time()).SetModel(std::move(model)).SetSettings(trial.settings());
    for (const Channel& channel : trial.channels()) builder.AddChannel(channel);
    moved = builder.Build(sink, out);
  }
  PrintDiagnostics(sink);
  return moved;
}

int RunExport(const ExportOptions& options) {
  std::optional<ImportedTrial> imported = ImportForCli(options.path, options.format, options.model, "error", options.time_base);
  if (!imported) return kBadInput;
  std::optional<Trial> bundled;
  if (options.with_model) {
    bundled = WithBundledModel(imported->trial, options.out);
    if (!bundled) return imported->trial.model() ? kOutputFailed : kBadInput;
  }
  const Trial& trial = bundled ? *bundled : imported->trial;
  CollectingSink sink;
  const bool ok = ExportTrial(trial, options.out, sink);
  PrintDiagnostics(sink);
  if (!ok) return kOutputFailed;
  fmt::print("wrote {}/trial.yaml and trial.csv ({} samples, {} channels){}\n", options.out, trial.size(),
             trial.channels().size(), bundled ? fmt::format(", the model as {}", trial.model()->source_path) : "");
  return kSuccess;
}

}  // namespace

void RegisterExportVerb(CLI::App& app, VerbRunner& runner) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand("export", "Write a trial as zmpkit CSV + trial.yaml");
  command->add_option("TRIAL", options->path, "A trial zmpkit can import")->required();
  command->add_option("--out", options->out, "The folder to write trial.csv and trial.yaml into")->required();
  command->add_option("--format", options->format, "Force an importer");
  command->add_option("--model", options->model, "A robot model for joint and sensor names");
  command->add_flag("--with-model", options->with_model,
                    "Copy the robot model and its meshes into DIR/model/ and name that copy in trial.yaml");
  AddTimeBaseOptions(command, options->time_base);
  command->callback([options, &runner] { runner = [options] { return RunExport(*options); }; });
}

}  // namespace zmpkit::cli
