#pragma once
// What `zmpkit analyze` prints: first the few numbers a reader looks for, each on a labelled line
// (SummaryBlock), then, with --verbose, every comparison and check (ComparisonTable). Every
// number in either is also in metrics.json (analysis_output.h), under the names the lines give.

#include <string>

#include "zmpkit/analysis/analysis.h"

namespace zmpkit::cli {

/// The trial's size, then one labelled line each: the actual ZMP against the ground truth, the full
/// reference ZMP against the actual, the time outside the support polygon and the least margin,
/// the masked time, and the checks that failed. A line whose numbers the trial cannot give says why.
std::string SummaryBlock(const ZmpAnalysis& analysis);

/// Every overall comparison (RMS in the plane and per axis) and every sanity check, one a line.
std::string ComparisonTable(const ZmpAnalysis& analysis);

}  // namespace zmpkit::cli
