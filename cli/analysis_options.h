#pragma once
// The analysis settings as command-line options, shared by every verb that analyses a trial
// (`zmpkit analyze`, `zmpkit figures`, `zmpkit video`): one list of flags, one meaning, one place to document them.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "time_base_options.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/io/importer.h"

namespace zmpkit::cli {

struct AnalysisCommandLine {
  std::string path, format, model;
  std::string missing_joints{"error"};  ///< --missing-joints: error or zero
  bool no_savitzky_golay{false}, no_lowpass{false}, no_mass_compensation{false};
  double wrench_lowpass_hz{0.0};
  bool lowpass_given{false};
  double base_lowpass_hz{0.0};
  bool no_base_lowpass{false};
  bool lowpass_auto{false}, base_lowpass_auto{false};  ///< --lowpass-hz auto, --base-lowpass-hz auto
  TimeBaseCommandLine time_base;
  AnalysisOptions options;

  /// The options with the on/off flags applied.
  AnalysisOptions Resolved() const;
};

/// TRIAL, --format, --model and every analysis setting.
void AddAnalysisOptions(CLI::App* command, AnalysisCommandLine& line);

/// Imports and analyses the trial, printing diagnostics. nullopt with `exit_code` set (2 for a
/// setting wrong for the trial's rate, 3 for an input that cannot be read or analysed).
std::optional<ZmpAnalysis> ImportAndAnalyze(const AnalysisCommandLine& line, std::string_view verb, int& exit_code);
/// The same, keeping the imported trial in `trial` (the 3-D figure draws its model and poses).

/// The trial and its analysis, for the verbs that draw the robot too.
struct AnalyzedTrial {
  ImportedTrial imported;
  ZmpAnalysis analysis;
};
/// As ImportAndAnalyze, keeping the trial.
std::optional<AnalyzedTrial> ImportAndAnalyzeTrial(const AnalysisCommandLine& line, std::string_view verb,
                                                   int& exit_code);

}  // namespace zmpkit::cli
