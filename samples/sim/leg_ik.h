#pragma once
/// @file
/// Analytical inverse kinematics of one zmpbot leg: hip yaw (z), hip roll (x), hip pitch (y),
/// knee pitch (y), ankle pitch (y), ankle roll (x), with the roll and pitch axes of the hip
/// meeting at the hip point and those of the ankle at the ankle point (samples/robot/README.md).

#include <array>

#include "sim/footstep_plan.h"
#include "zmpkit/core/frames.h"

namespace zmpkit::sim {

/// zmpbot's leg dimensions [m].
struct LegGeometry {
  double hip_y{0.09};           ///< |y| of the hip joints in the WAIST frame
  double hip_yaw_z{-0.05};      ///< z of the hip yaw joint in WAIST
  double hip_point_z{-0.10};    ///< z of the hip point (roll/pitch axes) in WAIST
  double thigh{0.25};           ///< hip point to knee
  double shank{0.25};           ///< knee to ankle point
  double ankle_to_sole{0.10};   ///< ankle point above the sole plane
  double sole_ahead{0.02};      ///< sole centre ahead of the ankle point

  /// The hip point of a leg in the WAIST frame.
  Eigen::Vector3d HipPoint_B(Side side) const;
};

/// Joint angles of one leg in q order: HIP_Y, HIP_R, HIP_P, KNEE_P, ANKLE_P, ANKLE_R [rad].
using LegAngles = std::array<double, 6>;

struct LegIkResult {
  LegAngles q{};
  /// False when the ankle was out of reach: the knee is then straight (or folded) and the ankle
  /// as close to the target as the leg allows.
  bool reached{true};
};

/// The leg angles that put the ankle-roll link frame A (origin at the ankle point) at X_WA for
/// the base pose X_WB. Knee flexion is chosen positive; hip roll and ankle roll within ±π/2.
LegIkResult SolveLegIk(const LegGeometry& leg, Side side, const RigidTransform& X_WB, const RigidTransform& X_WA);

/// The forward map of the same chain (the test checks it against zmpkit's kinematics).
RigidTransform LegForward(const LegGeometry& leg, Side side, const RigidTransform& X_WB, const LegAngles& q);

}  // namespace zmpkit::sim
