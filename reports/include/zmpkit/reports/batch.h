#pragma once
/// @file
/// A batch: the trials of a report, the analysis settings they share and the quality gates they
/// must pass. From a batch file (YAML, docs/user-guide.md "zmpkit report") or from trial paths on
/// the command line.

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/core/diagnostics.h"

namespace zmpkit::reports {

struct BatchTrial {
  std::string path;   ///< as the batch names it, resolved against the batch file's folder
  std::string label;  ///< the batch's name for it; empty: the trial's own name (its manifest's)
  std::string id;     ///< its folder in the report (SafeFileStem of the path)
};

/// Quality gates; NaN (or false) = not checked. A gate whose metric is undefined for a trial
/// (no foot sensors, no support polygon) fails: a gate cannot pass on a number nobody measured.
struct QualityGates {
  double max_rms_error_m{std::numeric_limits<double>::quiet_NaN()};  ///< RMS of zmp_full - zmp_actual, x and y
  double max_error_m{std::numeric_limits<double>::quiet_NaN()};      ///< largest |zmp_full - zmp_actual|, x and y
  double min_margin_m{std::numeric_limits<double>::quiet_NaN()};     ///< least margin of zmp_actual
  double max_outside_time_s{std::numeric_limits<double>::quiet_NaN()};  ///< zmp_actual outside the polygon
  double max_near_zero_force_time_s{std::numeric_limits<double>::quiet_NaN()};
  bool mass_check{false};  ///< the vertical force balance sanity check must pass
  bool any() const;
};

/// What each trial's page draws.
struct PageOptions {
  double figure_dpi{110.0};  ///< PNG resolution of the trial's figures
};

struct Batch {
  std::vector<BatchTrial> trials;
  AnalysisOptions analysis;
  QualityGates gates;
  PageOptions page;
  std::string source;  ///< the batch file, or "" for trials named on the command line
};

/// Reads a batch file. nullopt after errors to `sink` naming the file and line and what was
/// expected; an unknown key is an error (a misspelt gate must not pass silently).
std::optional<Batch> ReadBatchFile(const std::filesystem::path& path, DiagnosticSink& sink);

/// A batch of the trials named on the command line, default settings and no gates.
Batch BatchOfPaths(const std::vector<std::string>& paths);

/// Gives every trial its id; false after an error to `sink` when two entries name one trial.
bool AssignTrialIds(Batch& batch, DiagnosticSink& sink);

/// Every setting that shapes a trial's result, as canonical text (for the content hash).
std::string SettingsFingerprint(const AnalysisOptions& analysis, const PageOptions& page);

}  // namespace zmpkit::reports
