#pragma once
// Analysis steps over a ZmpAnalysis in the making (lib/analysis only): the support polygon per
// sample with each series' margin to it, and the spike flags and force-threshold sweep.

#include "zmpkit/analysis/analysis.h"

namespace zmpkit {

/// Fills support_W (the hull of the soles in contact) and margins (signed distance of the ZMPs and
/// the CoM's ground projection to the polygon's edge, positive inside).
void ComputeSupport(ZmpAnalysis& analysis);

/// Fills flags (near-zero force, jumps, CoPs outside their sole, ZMPs outside the support
/// polygon) and the per-foot threshold sweep.
void FlagSpikes(ZmpAnalysis& analysis);

}  // namespace zmpkit
