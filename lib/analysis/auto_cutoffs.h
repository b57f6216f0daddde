#pragma once
// lib/analysis only. `--lowpass-hz auto` and `--base-lowpass-hz auto`: the motion's cut-offs chosen
// from the trial by Winter's residual analysis (zmpkit/analysis/residual_analysis.h), per group of
// signals that share a filter and a unit:
//   - "joints": every model joint's logged angle, pooled (one filter smooths them all, and the CoM
//     and the momenta that follow from them);
//   - "base_position" (m) and "base_angles" (rad, roll-pitch-yaw unwrapped, from the quaternion when
//     that is what was logged), each pooled on its own (metres and radians do not pool); the base
//     pose has one filter, so it takes the higher of the two: neither group loses signal to it.
// One cut-off per joint would give each joint's rate another smoothing, and the CoM and momenta sum
// over joints: a per-group cut-off keeps Eq.4's terms consistent with each other.

#include <string>
#include <vector>

#include "zmpkit/analysis/analysis.h"

namespace zmpkit {

/// The choices for the groups `options` asks for (lowpass_auto: joints; base_lowpass_auto: the
/// base groups, a floating base only), and `options` with the chosen cut-offs in place. A group
/// without a cut-off (no noise floor, too few samples) keeps the cut-off it had and its entry says
/// why (CutoffChoice::result.problem).
std::vector<CutoffChoice> ChooseCutoffs(const Trial& trial, double dt, DerivativeOptions& options);

}  // namespace zmpkit
