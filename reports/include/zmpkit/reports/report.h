#pragma once
/// @file
/// Assembling a report from trial results: the index, one page per trial, the cross-trial page,
/// metrics.csv and metrics.json. It reads only the trials' saved result.json files (and copies
/// their figures), so one run, shards merged, or a re-run all give the same bytes.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/reports/batch.h"
#include "zmpkit/reports/gates.h"
#include "zmpkit/reports/trial_result.h"

namespace zmpkit::reports {

/// A trial as the report shows it.
struct TrialEntry {
  TrialResult result;
  std::vector<GateResult> gates;
  bool gates_passed{true};  ///< every configured gate passed (true for a failed trial: it fails on its own)
};

struct ReportSummary {
  std::size_t trials{0};
  std::size_t failed{0};       ///< could not be imported or analysed, or no result was found
  std::size_t missing{0};      ///< of those, trials no shard had a result for
  std::size_t gate_failed{0};  ///< analysed trials with a failed gate
};

/// Reads every batch trial's result from `out`'s trials/<id>/ or, when `shard_dirs` is not
/// empty, from the first of those that has it (copying the trial's folder into `out`), then
/// writes the site into `out`. A trial without a result gets a failed row saying so. nullopt after
/// an error to `sink` when an output cannot be written.
std::optional<ReportSummary> AssembleReport(const Batch& batch, const std::filesystem::path& out,
                                            const std::vector<std::filesystem::path>& shard_dirs,
                                            DiagnosticSink& sink);

/// The pages and tables, as text (pages.cpp, metrics_tables.cpp).
std::string IndexPage(const Batch& batch, const std::vector<TrialEntry>& entries, const ReportSummary& summary);
std::string TrialPage(const Batch& batch, const TrialEntry& entry);
std::string CrossPage(const std::vector<TrialEntry>& entries, const std::vector<std::string>& figure_files);
std::string MetricsCsv(const std::vector<TrialEntry>& entries);
std::string MetricsJsonText(const Batch& batch, const std::vector<TrialEntry>& entries, const ReportSummary& summary);

}  // namespace zmpkit::reports
