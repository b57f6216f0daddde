// zmpkit.report: a batch report (reports/: `zmpkit report`'s library) of many trials, run on a pool
// of threads with the GIL released, progress to a Python callback, assembled into the static site.

#include <cmath>
#include <thread>

#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "zmpkit/reports/batch.h"
#include "zmpkit/reports/report.h"
#include "zmpkit/reports/run_batch.h"

namespace zmpkit::python {
namespace {

std::vector<std::string> Strings(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::string> out;
  for (const std::filesystem::path& p : paths) out.push_back(p.string());
  return out;
}

py::dict Report(const std::vector<std::filesystem::path>& trials, const std::filesystem::path& out,
                const std::optional<std::filesystem::path>& batch_file, std::optional<unsigned> jobs, bool force,
                const py::object& progress) {
  if (trials.empty() == !batch_file) throw py::value_error("name the trials or a batch file, not both or neither");
  if (jobs && *jobs == 0) throw py::value_error("jobs: at least 1");
  CollectingSink sink;
  std::optional<reports::Batch> batch = batch_file ? reports::ReadBatchFile(*batch_file, sink) : reports::BatchOfPaths(Strings(trials));
  if (batch && !reports::AssignTrialIds(*batch, sink)) batch.reset();
  if (!batch) RaiseWithDiagnostics("cannot read the batch", sink.diagnostics());
  EmitWarnings(sink.diagnostics());
  std::filesystem::create_directories(out);

  reports::JobSettings settings;
  settings.analysis = batch->analysis;
  settings.page = batch->page;
  settings.version = ZMPKIT_VERSION;  // the CLI's, so each saves results the other reuses
  settings.force = force;
  std::vector<std::size_t> positions;
  for (std::size_t k = 0; k < batch->trials.size(); ++k) positions.push_back(k);
  const unsigned threads = jobs.value_or(std::max(1u, std::thread::hardware_concurrency()));
  // RunJobs calls back one call at a time from its workers: the GIL is taken for the call. An
  // exception in the callback stops further calls and is raised when the jobs are done.
  std::optional<py::error_already_set> callback_error;
  std::vector<reports::JobOutcome> outcomes;
  {
    py::gil_scoped_release unlocked;
    outcomes = reports::RunJobs(*batch, positions, settings, out, threads, [&](const reports::Progress& p) {
      if (progress.is_none()) return;
      py::gil_scoped_acquire locked;
      if (callback_error) return;
      try {
        const reports::TrialResult& r = p.outcome->result;
        progress(py::dict(py::arg("done") = p.done, py::arg("total") = p.total, py::arg("trial") = r.name,
                          py::arg("ok") = r.ok, py::arg("reused") = p.outcome->reused, py::arg("error") = r.error,
                          py::arg("elapsed_s") = p.elapsed_s, py::arg("eta_s") = p.eta_s));
      } catch (py::error_already_set& e) {
        callback_error = std::move(e);
      }
    });
  }
  if (callback_error) throw std::move(*callback_error);
  std::vector<Diagnostic> unsaved;
  for (const reports::JobOutcome& outcome : outcomes) {
    if (outcome.saved) continue;
    for (const std::string& line : outcome.result.diagnostics) unsaved.push_back({Severity::kError, out.string(), 0, 0, "", line});
  }
  if (!unsaved.empty()) RaiseWithDiagnostics("cannot save the trials' results in " + out.string(), unsaved);
  std::optional<reports::ReportSummary> summary;
  {
    py::gil_scoped_release unlocked;
    summary = reports::AssembleReport(*batch, out, {}, sink);
  }
  if (!summary) RaiseWithDiagnostics("cannot write the report in " + out.string(), sink.diagnostics());
  py::list failed;
  for (const reports::JobOutcome& outcome : outcomes) {
    if (!outcome.result.ok) failed.append(py::dict(py::arg("trial") = outcome.result.name, py::arg("error") = outcome.result.error));
  }
  return py::dict(py::arg("index") = (out / "index.html").string(), py::arg("trials") = summary->trials,
                  py::arg("failed") = summary->failed, py::arg("gate_failed") = summary->gate_failed,
                  py::arg("failures") = failed);
}

}  // namespace

void RegisterReport(py::module_& m) {
  m.def("report", &Report, py::arg("trials") = std::vector<std::filesystem::path>{}, py::arg("out") = std::filesystem::path("report"),
        py::kw_only(), py::arg("batch") = py::none(), py::arg("jobs") = py::none(), py::arg("force") = false,
        py::arg("progress") = py::none(),
        "Runs a batch report (zmpkit report): the trials named (or those of a batch file, batch=) imported, "
        "analysed and drawn on jobs threads (default: one per core), reusing unchanged results in out, then the "
        "static site written there. progress, when given, is called once per finished trial with a dict (done, "
        "total, trial, ok, reused, error, elapsed_s, eta_s). Returns index (the site's index.html), trials, failed, "
        "gate_failed and failures (trial, error). A trial that fails is a row of the report, not an exception; a "
        "batch file that cannot be read raises ZmpkitError.");
}

}  // namespace zmpkit::python
