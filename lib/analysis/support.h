#pragma once
// Analysis steps over a ZmpAnalysis in the making (lib/analysis only): the support polygon per
// sample with each series' margin to it, and the spike flags and force-threshold sweep.

#include "zmpkit/analysis/analysis.h"

namespace zmpkit {

/// A foot's sole polygon in world at every sample, projected on the ground (CCW); empty where
/// the sensor pose is unknown or the foot has no sole. The sole is on the sensor's link.
PolygonSeries SolePolygonsInWorld(const RobotModel& model, const FootGeometry& foot, const FootMotion& motion);

/// Fills support_W (the hull of the soles in contact) and margins (signed distance of the ZMPs and
/// the CoM's ground projection to the polygon's edge, positive inside).
void ComputeSupport(ZmpAnalysis& analysis);

/// Fills flags (near-zero force, jumps, CoPs outside their sole, ZMPs outside the support
/// polygon) and the per-foot threshold sweep.
void FlagSpikes(ZmpAnalysis& analysis);

}  // namespace zmpkit
