#pragma once
/// @file
/// The analysis as files: every series as CSV with units in the header, the events and the
/// intervals (phases, contacts, flags) as CSV, the threshold sweep as CSV, and the metrics with
/// every setting as JSON. docs/user-guide.md describes each file's columns.

#include <filesystem>
#include <string>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/core/diagnostics.h"

namespace zmpkit {

/// The metrics, the settings and the counts of masked samples, as a JSON document.
std::string MetricsJson(const ZmpAnalysis& analysis);

/// A short summary (the settings, the counts, the headline comparisons) as a JSON document.
std::string SummaryJson(const ZmpAnalysis& analysis);

/// Writes series.csv, events.csv, intervals.csv, sweep.csv and metrics.json into `dir` (made if
/// missing). False after reporting to `sink` what could not be written.
bool WriteAnalysis(const ZmpAnalysis& analysis, const std::filesystem::path& dir, DiagnosticSink& sink);

}  // namespace zmpkit
