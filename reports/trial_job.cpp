#include "zmpkit/reports/trial_job.h"

#include <algorithm>
#include <exception>
#include <fstream>
#include <set>
#include <system_error>

#include <fmt/format.h>

#include "zmpkit/core/assert.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/render/cairo_renderer.h"
#include "zmpkit/render/figures.h"
#include "zmpkit/reports/content_hash.h"
#include "zmpkit/reports/trial_metrics.h"

namespace zmpkit::reports {
namespace {

namespace fs = std::filesystem;

// Written next to the target and renamed over it, so a killed job never leaves half a result
// that a later run would trust.
bool WriteAtomically(const fs::path& path, const std::string& text) {
  fs::path temporary = path;
  temporary += ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) return false;
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  return !error;
}

// The files a trial is read from: the named file, or every file of the named folder, plus what the
// import says it read and the robot model. Sorted, so the list (and the hash) does not depend on
// the order a directory lists in.
std::vector<InputFile> HashInputs(const std::string& trial_path, const std::vector<std::string>& also_read) {
  std::set<std::string> paths;
  std::error_code error;
  if (fs::is_directory(trial_path, error)) {
    for (const fs::directory_entry& entry : fs::directory_iterator(trial_path, error)) {
      if (entry.is_regular_file(error)) paths.insert(entry.path().lexically_normal().string());
    }
  } else {
    paths.insert(fs::path(trial_path).lexically_normal().string());
  }
  for (const std::string& path : also_read) {
    if (!path.empty()) paths.insert(fs::path(path).lexically_normal().string());
  }
  std::vector<InputFile> inputs;
  for (const std::string& path : paths) inputs.push_back({path, HashFile(path).value_or("unreadable")});
  return inputs;
}

bool StillValid(const TrialResult& saved, const BatchTrial& trial, const std::string& settings_hash,
                const fs::path& folder) {
  if (saved.path != trial.path || saved.id != trial.id || saved.settings_hash != settings_hash || saved.inputs.empty()) {
    return false;
  }
  std::vector<std::string> listed;
  for (const InputFile& input : saved.inputs) listed.push_back(input.path);
  const std::vector<InputFile> now = HashInputs(trial.path, listed);
  if (now.size() != saved.inputs.size()) return false;  // a file was added to the trial's folder
  for (std::size_t k = 0; k < now.size(); ++k) {
    if (now[k].path != saved.inputs[k].path || now[k].hash != saved.inputs[k].hash) return false;
  }
  for (const std::string& figure : saved.figures) {
    if (!fs::exists(folder / figure)) return false;
  }
  return true;
}

void CollectDiagnostics(const CollectingSink& sink, TrialResult& result) {
  for (const Diagnostic& d : sink.diagnostics()) result.diagnostics.push_back(Format(d));
}

std::string FirstError(const CollectingSink& sink, const std::string& fallback) {
  for (const Diagnostic& d : sink.diagnostics()) {
    if (d.severity == Severity::kError) return Format(d);
  }
  return fallback;
}

// Import, analysis, tables and figures; on failure `result.error` says what stopped it.
void Compute(const BatchTrial& trial, const JobSettings& settings, const fs::path& folder, TrialResult& result,
             std::vector<std::string>& also_read) {
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(trial.path, ImportOptions{}, sink);
  if (!imported) {
    CollectDiagnostics(sink, result);
    result.error = FirstError(sink, "the trial could not be imported");
    return;
  }
  for (const FileReport& file : imported->report.files) also_read.push_back(file.path);
  if (imported->trial.model()) also_read.push_back(imported->trial.model()->source_path);
  result.import_report = DescribeReport(imported->report);
  if (trial.label.empty() && !imported->trial.name().empty()) result.name = imported->trial.name();
  const TimeBase& time = imported->trial.time();
  result.samples = static_cast<double>(time.size());
  if (time.size() >= 2) {
    const double dt = time.duration() / static_cast<double>(time.size() - 1);
    result.rate_hz = 1.0 / dt;
    const std::string problem = CheckAnalysisOptions(settings.analysis, dt);
    if (!problem.empty()) sink.Error(trial.path, 0, 0, "the batch's analysis settings do not suit this trial: " + problem);
  }
  std::optional<ZmpAnalysis> analysis;
  if (!sink.has_errors()) analysis = Analyze(imported->trial, settings.analysis, sink, trial.path);
  if (!analysis) {
    CollectDiagnostics(sink, result);
    result.error = FirstError(sink, "the trial could not be analysed");
    return;
  }
  result.ok = true;
  result.metrics = ComputeTrialMetrics(*analysis);
  FillAnalysisTables(*analysis, result);
  result.step_curves = ComputeStepCurves(*analysis);
  // The 2-D figure set as PNG only (Fig.1's 3-D view and the vector formats cost more than the
  // whole rest of a trial; `zmpkit figures` makes them for the trials a reader picks).
  const render::FigureSet set = render::BuildFigureSet(*analysis, render::FigureSetOptions{});
  for (const std::string& reason : set.skipped) sink.Note(trial.path, 0, 0, "figure skipped: " + reason);
  render::RenderOptions render_options;
  render_options.dpi = settings.page.figure_dpi;
  for (const render::FigureWithData& figure : set.figures) {
    const std::string file = figure.figure.name + ".png";
    if (render::RenderFigure(figure.figure, render::ImageFormat::kPng, folder / file, render_options, sink)) {
      result.figures.push_back(file);
    }
  }
  CollectDiagnostics(sink, result);
}

}  // namespace

fs::path TrialFolder(const fs::path& report_dir, const std::string& id) { return report_dir / "trials" / id; }

std::string SettingsHash(const JobSettings& settings) {
  ContentHash hash;
  hash.AddField(SettingsFingerprint(settings.analysis, settings.page));
  hash.AddField(settings.version);
  return hash.Hex();
}

JobOutcome RunTrialJob(const BatchTrial& trial, const JobSettings& settings, const fs::path& report_dir) {
  JobOutcome outcome;
  TrialResult& result = outcome.result;
  const fs::path folder = TrialFolder(report_dir, trial.id);
  const fs::path result_file = folder / "result.json";
  // The batch's label is part of the hash: a renamed trial's result must show its new name.
  ContentHash trial_hash;
  trial_hash.AddField(SettingsHash(settings));
  trial_hash.AddField(trial.label);
  const std::string settings_hash = trial_hash.Hex();
  std::error_code error;
  if (!settings.force && fs::exists(result_file, error)) {
    std::string why;
    std::optional<TrialResult> saved = ReadResultFile(result_file, why);
    if (saved && StillValid(*saved, trial, settings_hash, folder)) {
      outcome.result = std::move(*saved);
      outcome.reused = true;
      return outcome;
    }
  }
  result.id = trial.id;
  result.path = trial.path;
  result.name = trial.label.empty() ? trial.path : trial.label;
  result.settings_hash = settings_hash;
  // A fresh folder: figures a changed trial no longer has must not linger on its page.
  fs::remove_all(folder, error);
  fs::create_directories(folder, error);
  if (error) {
    result.error = fmt::format("{}: error: cannot make the trial's output folder: {}", folder.string(), error.message());
    result.diagnostics.push_back(result.error);
    outcome.saved = false;
    return outcome;
  }
  std::vector<std::string> also_read;
  try {
    Compute(trial, settings, folder, result, also_read);
  } catch (const std::exception& e) {
    // A bug of ours on one trial must not take the batch down: the trial shows it and fails.
    result.ok = false;
    result.error = fmt::format("{}: error: internal error in zmpkit (please report it): {}", trial.path, e.what());
    result.diagnostics.push_back(result.error);
  }
  result.inputs = HashInputs(trial.path, also_read);
  if (!WriteAtomically(result_file, ResultToJson(result))) {
    result.diagnostics.push_back(fmt::format("{}: error: cannot write the trial's result", result_file.string()));
    outcome.saved = false;
  }
  return outcome;
}

}  // namespace zmpkit::reports
