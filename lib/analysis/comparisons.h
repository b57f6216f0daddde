#pragma once
// Analysis step (lib/analysis only): the comparisons of the ZMPs with each other, with the planned
// ZMP and with the simulator's ground truth, and the sanity checks of the sensors.

#include "zmpkit/analysis/analysis.h"

namespace zmpkit {

/// Fills comparisons (overall and per phase, with the lag overall) and sanity.
void CompareAll(ZmpAnalysis& analysis, const Trial& trial);

}  // namespace zmpkit
