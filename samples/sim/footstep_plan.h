#pragma once
/// @file
/// The footstep plan of a straight walk (or of a quiet double-support sway): where each foot
/// lands and when, as a timeline of double- and single-support phases. Positions are of the
/// ankle point projected on the floor (x forward, y left, world frame W, floor z = 0).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::sim {

enum class Side { kLeft = 0, kRight = 1 };
inline constexpr int kSides = 2;
inline int Index(Side side) { return static_cast<int>(side); }
inline Side Other(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }

struct WalkParams {
  int steps{4};                     ///< footsteps; 0 = stand (and sway, if sway_amplitude > 0)
  double step_length{0.15};         ///< each footstep lands this far ahead of the previous one [m]
  double step_width{0.18};          ///< lateral distance between the two feet's ankles [m]
  double step_duration{0.8};        ///< one step: double support then single support [s]
  double double_support_ratio{0.2}; ///< share of a step spent in double support, in (0, 1)
  double step_height{0.04};         ///< swing-foot apex above the floor [m]
  /// The swing foot is planned this far above the floor at touch-down and set down in the first
  /// half of the next double support, so a robot sagging a few mm under its servos' compliance
  /// lands softly near the planned instant instead of striking the floor early [m].
  double landing_clearance{0.004};
  double initial_stance{1.0};       ///< standing still before the first step [s]
  double final_stance{1.5};         ///< standing after the last step, the CoM settling [s]
  Side first_swing{Side::kRight};   ///< the foot that moves first
  double sway_amplitude{0.0};       ///< steps == 0: lateral ZMP sway amplitude [m]
  double sway_period{2.0};          ///< [s]
  double sway_duration{6.0};        ///< [s], between initial_stance and final_stance
};

/// One footstep: the foot, where its ankle lands (x, y on the floor), and its single-support
/// (swing) interval.
struct Footstep {
  Side swing{Side::kRight};
  Eigen::Vector2d from{Eigen::Vector2d::Zero()};
  Eigen::Vector2d to{Eigen::Vector2d::Zero()};
  double t_double_start{0.0};  ///< the ZMP starts moving to the support foot
  double t_swing_start{0.0};   ///< lift-off
  double t_swing_end{0.0};     ///< touch-down
};

struct FootstepPlan {
  WalkParams params;
  Eigen::Vector2d start_left{Eigen::Vector2d::Zero()};
  Eigen::Vector2d start_right{Eigen::Vector2d::Zero()};
  std::vector<Footstep> steps;
  double duration{0.0};  ///< end of the final stance [s]

  /// Where each foot's ankle is at the end of the plan.
  Eigen::Vector2d FinalAnkle(Side side) const;
};

/// Checks the parameters and lays out the steps. On bad parameters (negative or zero durations,
/// a double-support ratio outside (0, 1), feet that would cross or touch, steps beyond the leg's
/// reach) reports every problem as an error about `what` ("--step-width", ...) and returns nullopt.
std::optional<FootstepPlan> MakeFootstepPlan(const WalkParams& params, DiagnosticSink& sink);

/// Smallest lateral distance between the ankles: the sole width (0.12 m) plus 2 cm clearance.
inline constexpr double kMinStepWidth = 0.14;
/// Longest footstep the 0.5 m leg reaches comfortably at the walking height [m].
inline constexpr double kMaxStepLength = 0.3;

}  // namespace zmpkit::sim
