#pragma once
/// @file
/// The walking pattern: from a footstep plan, the reference ZMP, the CoM by cart-table preview
/// control, the swing feet, the base position that puts the whole-body CoM on the planned CoM,
/// and the joint angles by leg IK, all sampled at the controller's rate.

#include <array>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "sim/footstep_plan.h"
#include "sim/leg_ik.h"
#include "sim/preview_control.h"
#include "zmpkit/core/frames.h"

namespace zmpkit::sim {

inline constexpr int kLegJoints = 6;
inline constexpr int kJoints = 12;  ///< left leg then right leg, as zmpbot's q order
using JointVector = std::array<double, kJoints>;

/// The robot the planner believes in: its link masses, and the links' CoMs for a base pose and
/// joint angles. The simulator supplies one from its nominal MuJoCo model.
struct PlannerModel {
  std::vector<double> masses;  ///< [kg], one per link
  std::function<void(const RigidTransform& X_WB, const JointVector& q, std::vector<Eigen::Vector3d>& p_WLcom)> link_coms;

  /// The whole-body CoM.
  Eigen::Vector3d Com(const RigidTransform& X_WB, const JointVector& q) const;
};

struct PatternParams {
  PreviewParams preview;  ///< dt, the CoM height h, the horizon
  LegGeometry leg;
  /// Passes of Kajita's second-stage preview: the multi-body ZMP of the pattern (the paper's
  /// Eq.4, the legs' motion included) minus the reference is fed back through the preview
  /// controller as a CoM correction. 0 plans with the cart-table model alone.
  int multibody_passes{2};
};

/// The reference ZMP of the plan at time t: the middle of the soles while standing, the support
/// sole's centre in single support, moving linearly between them in double support.
Eigen::Vector2d PlannedZmpAt(const FootstepPlan& plan, const LegGeometry& leg, double t);
/// A foot's ankle point at time t (on its footstep, or on its swing path), in world.
Eigen::Vector3d PlannedAnkleAt(const FootstepPlan& plan, const LegGeometry& leg, Side side, double t);
/// Whether the plan has the foot on the floor at time t.
bool PlannedContactAt(const FootstepPlan& plan, Side side, double t);

struct WalkingPattern {
  double dt{0.001};
  std::vector<double> t;
  std::vector<Eigen::Vector2d> zmp_ref;   ///< the reference fed to the preview controller [m]
  std::vector<Eigen::Vector2d> zmp_multibody;  ///< the pattern's multi-body ZMP (Eq.4) [m]
  std::vector<Eigen::Vector3d> com;       ///< planned CoM, z = h [m]
  std::vector<std::array<Eigen::Vector3d, kSides>> ankle;  ///< ankle points [m]
  std::vector<std::array<bool, kSides>> contact;
  std::vector<Eigen::Vector3d> p_WB;      ///< base position (R_WB = I) [m]
  std::vector<JointVector> q;             ///< joint angles [rad]
  int unreachable_samples{0};             ///< samples where a leg IK was out of reach

  std::size_t size() const { return t.size(); }
};

/// Base position whose CoM (by `model`, with both legs solved by IK to the ankles) is p_WCom;
/// `guess` seeds the fixed-point iteration. Also returns the joint angles.
Eigen::Vector3d SolveBaseForCom(const LegGeometry& leg, const PlannerModel& model, const Eigen::Vector3d& p_WCom,
                                const std::array<Eigen::Vector3d, kSides>& ankles, const Eigen::Vector3d& guess,
                                JointVector& q, bool& reached);

/// Both legs' IK for a base position (R_WB = I) and flat feet at the ankle points.
JointVector SolveLegs(const LegGeometry& leg, const Eigen::Vector3d& p_WB,
                      const std::array<Eigen::Vector3d, kSides>& ankles, bool& reached);

WalkingPattern MakeWalkingPattern(const FootstepPlan& plan, const PatternParams& params, const PlannerModel& model);

}  // namespace zmpkit::sim
