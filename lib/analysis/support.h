#pragma once
// Analysis steps over a ZmpAnalysis in the making (lib/analysis only): the support polygon per
// sample with each series' margin to it, and the spike flags and force-threshold sweep.

#include "zmpkit/analysis/analysis.h"

namespace zmpkit {

/// A foot's sole polygon in world at every sample, projected on the ground (CCW); empty where
/// the sensor pose is unknown or the foot has no sole. The sole is on the sensor's link.
PolygonSeries SolePolygonsInWorld(const RobotModel& model, const FootGeometry& foot, const FootMotion& motion);

/// Signed distances to the support polygon per sample, by series name.
using NamedDistances = std::vector<std::pair<std::string, std::vector<double>>>;

/// Fills support_W (the hull of the soles in contact) and margins (signed distance of the ZMPs and
/// the CoM's ground projection to the polygon's edge, positive inside). Returns the distances of
/// the series FlagSpikes flags against the polygon that have no margin series (measured in the
/// same walks over the polygons as the margins); empty without feet.
NamedDistances ComputeSupport(ZmpAnalysis& analysis);

/// Fills flags (near-zero force, jumps, CoPs outside their sole, ZMPs outside the support
/// polygon) and the per-foot threshold sweep; `distances` from ComputeSupport.
void FlagSpikes(ZmpAnalysis& analysis, const NamedDistances& distances);

}  // namespace zmpkit
