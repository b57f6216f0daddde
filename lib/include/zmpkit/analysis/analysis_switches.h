#pragma once
/// @file
/// The analysis settings as a user gives them: AnalysisOptions' values plus the on/off switches and
/// "given or default" cut-offs that front ends spell as flags (`zmpkit analyze --no-lowpass`, the
/// Python module's `no_lowpass=True`). One resolution for every front end, so a setting means the
/// same thing from the command line and from Python.

#include "zmpkit/analysis/analysis.h"

namespace zmpkit {

struct AnalysisSwitches {
  bool no_lowpass{false};            ///< no motion smoothing before differentiation
  bool lowpass_given{false};         ///< the motion cut-off was given: taken as is, not scaled with the rate
  double base_lowpass_hz{0.0};       ///< > 0: the base pose's own cut-off [Hz]
  bool no_base_lowpass{false};       ///< no smoothing of the base pose
  bool lowpass_auto{false};          ///< --lowpass-hz auto: the motion's cut-off by residual analysis
  bool base_lowpass_auto{false};     ///< --base-lowpass-hz auto (also implied by lowpass_auto, unless the base has its own)
  bool no_savitzky_golay{false};     ///< central finite differences instead of Savitzky-Golay
  bool no_mass_compensation{false};  ///< do not add back the mass below the foot sensors
  double wrench_lowpass_hz{0.0};     ///< > 0: smooth the foot wrenches at this cut-off [Hz]
};

/// `options` with the switches applied. Validation stays with CheckAnalysisOptions (and Analyze).
AnalysisOptions ResolveAnalysisOptions(AnalysisOptions options, const AnalysisSwitches& switches);

}  // namespace zmpkit
