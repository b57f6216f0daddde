#include "zmpkit/reports/report.h"

#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "zmpkit/render/cairo_renderer.h"
#include "zmpkit/reports/cross_figures.h"
#include "zmpkit/reports/trial_job.h"

namespace zmpkit::reports {
namespace {

namespace fs = std::filesystem;

bool WriteText(const fs::path& path, const std::string& text, DiagnosticSink& sink) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) sink.Error(path.string(), 0, 0, "cannot write the report's file");
  return static_cast<bool>(out);
}

// The trial's saved result from the first folder that has one for this very trial (same id and
// path); a result that cannot be read counts as none, with the reason.
std::optional<TrialResult> FindResult(const BatchTrial& trial, const fs::path& out, const std::vector<fs::path>& dirs,
                                      fs::path& found_in, std::string& problem) {
  std::vector<fs::path> search = dirs;
  if (search.empty()) search.push_back(out);
  for (const fs::path& dir : search) {
    const fs::path file = TrialFolder(dir, trial.id) / "result.json";
    std::error_code error;
    if (!fs::exists(file, error)) continue;
    std::string why;
    std::optional<TrialResult> result = ReadResultFile(file, why);
    if (!result) {
      problem = file.string() + ": " + why;
      continue;
    }
    if (result->path != trial.path || result->id != trial.id) {
      problem = fmt::format("{}: the result is of '{}', not of '{}'", file.string(), result->path, trial.path);
      continue;
    }
    found_in = dir;
    return result;
  }
  return std::nullopt;
}

TrialResult MissingResult(const BatchTrial& trial, const std::string& problem) {
  TrialResult r;
  r.id = trial.id;
  r.path = trial.path;
  r.name = trial.label.empty() ? trial.path : trial.label;
  r.error = problem.empty() ? "no result: no run or shard processed this trial (trials/" + trial.id + "/result.json is missing)"
                            : "no usable result: " + problem;
  r.diagnostics.push_back(r.error);
  return r;
}

}  // namespace

std::optional<ReportSummary> AssembleReport(const Batch& batch, const fs::path& out, const std::vector<fs::path>& shard_dirs,
                                            DiagnosticSink& sink) {
  std::error_code error;
  fs::create_directories(out / "trials", error);
  if (error) {
    sink.Error(out.string(), 0, 0, "cannot make the report's folder: " + error.message());
    return std::nullopt;
  }
  ReportSummary summary;
  std::vector<TrialEntry> entries;
  for (const BatchTrial& trial : batch.trials) {
    fs::path found_in;
    std::string problem;
    std::optional<TrialResult> result = FindResult(trial, out, shard_dirs, found_in, problem);
    TrialEntry entry;
    const fs::path target = TrialFolder(out, trial.id);
    if (result) {
      if (fs::weakly_canonical(found_in, error) != fs::weakly_canonical(out, error)) {
        fs::remove_all(target, error);
        fs::copy(TrialFolder(found_in, trial.id), target, fs::copy_options::recursive, error);
        if (error) {
          sink.Error(target.string(), 0, 0, "cannot copy the shard's trial folder: " + error.message());
          return std::nullopt;
        }
      }
      entry.result = std::move(*result);
    } else {
      entry.result = MissingResult(trial, problem);
      ++summary.missing;
      fs::create_directories(target, error);
    }
    entry.gates = EvaluateGates(batch.gates, entry.result);
    for (const GateResult& g : entry.gates) entry.gates_passed = entry.gates_passed && g.passed;
    ++summary.trials;
    if (!entry.result.ok) ++summary.failed;
    if (entry.result.ok && !entry.gates_passed) ++summary.gate_failed;
    entries.push_back(std::move(entry));
  }
  bool ok = true;
  for (const TrialEntry& entry : entries) {
    ok = WriteText(TrialFolder(out, entry.result.id) / "index.html", TrialPage(batch, entry), sink) && ok;
  }
  std::vector<std::string> skipped;
  const std::vector<render::Figure> figures = BuildCrossFigures(entries, skipped);
  std::vector<std::string> files;
  fs::create_directories(out / "cross", error);
  render::RenderOptions render_options;
  render_options.dpi = 110.0;
  for (const render::Figure& figure : figures) {
    const std::string file = "cross/" + figure.name + ".png";
    if (render::RenderFigure(figure, render::ImageFormat::kPng, out / file, render_options, sink)) {
      files.push_back(file);
    } else {
      ok = false;
    }
  }
  ok = WriteText(out / "cross.html", CrossPage(entries, files), sink) && ok;
  ok = WriteText(out / "metrics.csv", MetricsCsv(entries), sink) && ok;
  ok = WriteText(out / "metrics.json", MetricsJsonText(batch, entries, summary), sink) && ok;
  ok = WriteText(out / "index.html", IndexPage(batch, entries, summary), sink) && ok;
  if (!ok) return std::nullopt;
  return summary;
}

}  // namespace zmpkit::reports
