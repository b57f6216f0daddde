// `zmpkit info TRIAL [--json]`: what an import read, file by file (rows read and dropped and why,
// values masked, time span, rate, gaps, channels), the resamplings onto the time base, and the
// inputs it could not map; the model joints the log lacks and the logged joints no model joint
// has; what the trial resolved (zmpkit/io/import_report.h); a ROS bag's topics (bag_info.cpp). Also registers
// `zmpkit export` (export.cpp).

#include <string>

#include <fmt/format.h>

#include "bag_info.h"
#include "exit_codes.h"
#include "time_base_options.h"
#include "verbs.h"
#include "zmpkit/io/bag_info.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::cli {

void RegisterExportVerb(CLI::App& app, VerbRunner& runner);  // export.cpp

namespace {

struct InfoOptions {
  std::string path;
  std::string format;
  std::string model;
  std::string missing_joints{"error"};
  bool json{false};
  TimeBaseCommandLine time_base;
};

// The trial's channels as imported (after resampling onto the time base), each with its masked
// count, as the JSON's "channels" gives them.
std::string DescribeChannels(const Trial& trial) {
  std::string out = fmt::format("trial '{}': {} samples, {} channels\n", trial.name(), trial.size(), trial.channels().size());
  for (const Channel& c : trial.channels()) {
    const std::size_t values = c.series.size() * c.series.components();
    out += fmt::format("  {}{}{}: {} component{}, {} of {} values masked{}{}\n", ToString(c.key.role),
                       c.key.qualifier.empty() ? "" : ":", c.key.qualifier, c.series.components(),
                       c.series.components() == 1 ? "" : "s", c.series.masked_count(), values,
                       c.frame.empty() ? "" : ", frame " + c.frame, c.source.empty() ? "" : ", from " + c.source);
  }
  return out;
}

}  // namespace

void AddMissingJointsOption(CLI::App* command, std::string& policy) {
  command->add_option("--missing-joints", policy,
                      "Model joints the log lacks: error (the analysis refuses) or zero (held at 0, with a warning)")
      ->check(CLI::IsMember({"error", "zero"}))
      ->capture_default_str();
}

/// Imports a trial for a verb; prints diagnostics; nullopt means "exit with kBadInput".
std::optional<ImportedTrial> ImportForCli(const std::string& path, const std::string& format, const std::string& model,
                                          const std::string& missing_joints, const TimeBaseCommandLine& time_base) {
  CollectingSink sink;
  ImportOptions options;
  time_base.ApplyTo(options);
  options.format = format;
  options.model = model;
  options.missing_joints = missing_joints == "zero" ? ImportOptions::MissingJoints::kZero : ImportOptions::MissingJoints::kError;
  std::optional<ImportedTrial> imported = ImportTrial(path, options, sink);
  PrintDiagnostics(sink);
  return imported;
}

void RegisterIoVerbs(CLI::App& app, VerbRunner& runner) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* info = app.add_subcommand("info", "Import a trial and summarize what was read, per file");
  info->add_option("TRIAL", options->path, "A trial: a folder with trial.yaml, a manifest, or a log file / base name")->required();
  info->add_flag("--json", options->json, "Print the summary as JSON on stdout");
  info->add_option("--format", options->format, "Force an importer (zmpkit_csv, delimited, hrpsys_seqplay, hrpsys_datalogger, openhrp_log, grxui_csv)");
  info->add_option("--model", options->model, "A robot model for joint and sensor names");
  AddMissingJointsOption(info, options->missing_joints);
  AddTimeBaseOptions(info, options->time_base);
  info->callback([options, &runner] {
    runner = [options] {
      // A ROS bag is listed by its topics until the bag importer maps them to a trial (issue 19).
      if (options->format.empty() && IsBag(options->path)) return RunBagInfo(options->path, options->json);
      std::optional<ImportedTrial> imported = ImportForCli(options->path, options->format, options->model, options->missing_joints,
                                                             options->time_base);
      if (!imported) return static_cast<int>(kBadInput);
      if (options->json) {
        fmt::print("{}\n", ImportReportJson(imported->report, imported->trial));
      } else {
        fmt::print("{}", DescribeReport(imported->report));
        fmt::print("{}", DescribeChannels(imported->trial));
        fmt::print("{}", DescribeResolved(imported->trial));
      }
      return static_cast<int>(kSuccess);
    };
  });
  RegisterExportVerb(app, runner);
}

}  // namespace zmpkit::cli
