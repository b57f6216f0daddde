#pragma once
/// @file
/// The cross-trial page's figures, as Figures for our own renderer: histograms of the errors and
/// margins over the trials, and the step-normalized ZMP curves with mean ± SD bands over all the
/// steps of all the trials.

#include <string>
#include <vector>

#include "zmpkit/render/scene.h"
#include "zmpkit/reports/report.h"

namespace zmpkit::reports {

/// Mean and population SD at each point of one step curve over all trials' steps (NaN where fewer
/// than one, or for the SD fewer than two, steps have a value).
struct StepCurveStats {
  std::vector<double> mean, sd, count;
};
StepCurveStats CombineStepCurves(const std::vector<TrialEntry>& entries, std::size_t curve);

/// The figures, each with its file stem as name; a figure with no value to show is left out and
/// named in `skipped`.
std::vector<render::Figure> BuildCrossFigures(const std::vector<TrialEntry>& entries, std::vector<std::string>& skipped);

}  // namespace zmpkit::reports
