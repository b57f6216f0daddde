#pragma once
/// @file
/// One trial's job in a report: import, analyse, metrics, the figure set as PNGs, and its
/// result.json, in `<report>/trials/<id>/`. Nothing is printed and nothing thrown: a trial that
/// cannot be imported or analysed gets a result with its error and every diagnostic, so the batch
/// goes on. A trial whose inputs, settings and zmpkit version hash as in the saved result is not
/// recomputed.

#include <filesystem>
#include <string>

#include "zmpkit/reports/batch.h"
#include "zmpkit/reports/trial_result.h"

namespace zmpkit::reports {

struct JobSettings {
  AnalysisOptions analysis;
  PageOptions page;
  std::string version;  ///< zmpkit's, part of the settings hash
  bool force{false};    ///< recompute even when nothing changed
};

struct JobOutcome {
  TrialResult result;
  bool reused{false};        ///< the saved result was still valid
  bool saved{true};          ///< result.json was written (false: see result.diagnostics)
};

/// The folder of a trial's outputs in a report.
std::filesystem::path TrialFolder(const std::filesystem::path& report_dir, const std::string& id);

/// The hash of the settings and version (TrialResult::settings_hash).
std::string SettingsHash(const JobSettings& settings);

/// Runs (or reuses) one trial's job and saves its result.json.
JobOutcome RunTrialJob(const BatchTrial& trial, const JobSettings& settings, const std::filesystem::path& report_dir);

}  // namespace zmpkit::reports
