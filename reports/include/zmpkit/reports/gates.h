#pragma once
/// @file
/// The batch's quality gates checked against one trial's metrics.

#include <string>
#include <vector>

#include "zmpkit/reports/batch.h"
#include "zmpkit/reports/trial_result.h"

namespace zmpkit::reports {

struct GateResult {
  std::string gate;    ///< the batch file's key: "max_rms_error_m", ...
  double limit{kNaN};  ///< the batch's value (1 for mass_check)
  double value{kNaN};  ///< the trial's (NaN: undefined, which fails)
  bool passed{false};
};

/// One row per configured gate, in the batch file's documented order; empty for a trial that
/// failed (its gates are not evaluated: it has no metrics; it counts as failed on its own).
std::vector<GateResult> EvaluateGates(const QualityGates& gates, const TrialResult& result);

}  // namespace zmpkit::reports
