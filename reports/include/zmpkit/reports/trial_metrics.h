#pragma once
/// @file
/// A trial's row of the report from its analysis: the index's metrics, the comparisons, events,
/// flagged intervals and the step-normalized ZMP curves.

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/reports/trial_result.h"

namespace zmpkit::reports {

/// The index's numbers (trial_result.h says what each is). NaN where the analysis has no data.
TrialMetrics ComputeTrialMetrics(const ZmpAnalysis& analysis);

/// Fills the comparisons (scope "all"), sanity checks, contact events and flagged intervals.
void FillAnalysisTables(const ZmpAnalysis& analysis, TrialResult& result);

/// Step-normalized curves: for every step (a swing, lift-off = 0 %, touchdown = 100 %), zmp_actual
/// and zmp_full interpolated at kStepPoints instants, relative to the stance sole's centre at
/// lift-off: x along world x, and lateral, positive towards the swinging foot's side. Needs two feet
/// with soles; otherwise no steps are summed.
StepCurveSums ComputeStepCurves(const ZmpAnalysis& analysis);

}  // namespace zmpkit::reports
