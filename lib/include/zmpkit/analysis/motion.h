#pragma once
/// @file
/// The robot's motion over a trial, sample by sample: the whole-body CoM, the links' angular
/// momentum about it (as point masses, and their spin about their own CoMs), and the foot sensors'
/// poses, from the model and the logged base pose and joint positions. This is the one
/// place the analysis runs kinematics; everything after it works on series.

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zmpkit/analysis/differentiation.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/trial.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {

/// Rows are series (one coordinate over time), contiguous so filters run along them.
using SeriesRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Rows [first, first + count) of `rows` (all of them), as the spans the filters that take several
/// series at once read.
/// @pre the rows exist (ZMPKIT_DEMAND)
std::vector<std::span<const double>> RowsToRead(const SeriesRows& rows, Eigen::Index first, Eigen::Index count);
std::vector<std::span<const double>> RowsToRead(const SeriesRows& rows);
/// Every row of `rows`, as the spans the filters that take several series at once write.
std::vector<std::span<double>> RowsToWrite(SeriesRows& rows);

/// A foot as the analysis sees it: a force/torque sensor whose wrench was logged, and the sole on
/// the sensor's link (if the model has one).
struct FootGeometry {
  std::string sensor;     ///< the model's sensor name, also the wrench channels' qualifier
  std::string sole;       ///< the sole's name, empty when the model gives none
  int sensor_index{-1};   ///< into RobotModel::sensors
  int sole_index{-1};     ///< into RobotModel::soles, -1 when none
  bool left{false};       ///< side == "left"
  std::string side;       ///< "left" or "right" (FootSide: the manifest, else names, else +y)
  std::string side_source;  ///< how: "manifest trial.yaml:8", "sensor name 'lfsensor'", "+y heuristic ..."
  bool side_guessed{false};  ///< from the +y heuristic: the analysis warns
  /// Where the foot's moment came from (its channel's source): "... assumed: zero moment ..." for a
  /// foot that logs only its normal force (matlab_v73's foot_normal_force), so outputs say so.
  std::string moment_source;
  /// The mass below the sensor (the sensor's link, when its CoM is below the sensor) and its CoM in
  /// the sensor frame, for RemoveForceSensorLinkOffset-style compensation.
  double mass_below_sensor_kg{0.0};
  Eigen::Vector3d p_ScomBelow_S{Eigen::Vector3d::Zero()};
};

/// A foot's sensor pose over the trial (its sole is on the sensor's link, so the sole's pose is
/// the sensor's times a fixed transform).
struct FootMotion {
  SeriesRows p_WS;  ///< 3 x n sensor origin [m]
  SeriesRows R_WS;  ///< 9 x n sensor rotation, row-major entries R00 R01 ... R22
};

/// Where one of the motion's velocities came from (--derivatives), and how the logged one compares
/// with the differentiated one when both exist.
struct DerivativeChoice {
  std::string quantity;  ///< "joint velocities", "base linear velocity", "base angular velocity"
  std::string source;    ///< "logged joint_velocities", "differentiated", "logged imu_angular_velocity:imu ..."
  bool logged{false};    ///< the logged values are used
  /// Samples where a logged value is NaN while the positions are known: the quantities that need
  /// it are NaN there (masked, never filled from differentiated values).
  std::size_t masked_samples{0};
  /// Logged against differentiated (smoothed), over the samples both have: the RMS difference over
  /// every component [rad/s or m/s] and the logged one's lag behind the differentiated one [s]
  /// (positive: the logged one is late, as a filtered estimate is), of the component that moves most.
  double rms_difference{std::numeric_limits<double>::quiet_NaN()};
  double lag_s{std::numeric_limits<double>::quiet_NaN()};
  double rms_differentiated{std::numeric_limits<double>::quiet_NaN()};  ///< the differentiated one's RMS, for scale
};

struct TrialMotion {
  double dt{0.0};                    ///< the trial's sample step [s]
  std::vector<std::uint8_t> valid;   ///< 1 where base pose and every joint position were known
  std::size_t invalid_samples{0};
  SeriesRows p_WCom;                 ///< 3 x n whole-body CoM
  double total_mass{0.0};
  /// The links' angular momentum about the whole-body CoM [kg·m²/s], 3 x n each, in its two parts:
  /// the spin Σ_i R_i I_i R_iᵀ ω_i (each link about its own CoM) and the orbital part, the links as
  /// point masses at their CoMs. From the smoothed rates (the differentiator's first derivative of
  /// the joint angles and the base pose: low-pass, then Savitzky-Golay): `spin_W` and
  /// `orbital_W` = Σ_i m_i (p_i − p_CoM) × (v_i − v_CoM). From the raw ones (central differences):
  /// `spin_raw_W`; and `orbital_raw_W`, column k, is the orbital momentum between samples k − 1 and
  /// k from their positions, Σ_i m_i r_i(k − 1) × r_i(k) / dt with r = p − p_CoM (NaN at k = 0), whose
  /// difference is Eq.4's orbital term for central second differences of the links' positions,
  /// exactly (kinematics_lanes.h). The positions are the logged ones throughout.
  SeriesRows spin_W;
  SeriesRows spin_raw_W;
  SeriesRows orbital_W;
  SeriesRows orbital_raw_W;
  std::vector<FootGeometry> feet;    ///< left foot first
  std::vector<FootMotion> foot_motion;
  std::string base_source;           ///< "base_position + base_rpy", "fixed", ...
  /// The whole-body CoM's velocity from the kinematics of the smoothed rates (3 x n): used for the
  /// CoM's acceleration in place of its position's second derivative when `com_velocity_logged`
  /// (some rate was logged, DerivativeChoice); else only computed.
  SeriesRows v_WCom;
  bool com_velocity_logged{false};
  std::vector<DerivativeChoice> derivative_choices;  ///< joints, then the base's (floating base)
  std::vector<std::string> derivative_notes;         ///< what was logged but not used, and why
};

/// The feet of a trial: the model's force/torque sensors that have both foot_force and
/// foot_moment channels, each paired with the sole on its link; left first. Each foot's side
/// comes, in this order, from a manifest's `side:` on its sensor or sole, from a name (sensor,
/// sole, then link: a first token l/L/left or l+leg/foot/f/fsensor/sole/ankle, a token left; the
/// same for right), from the other foot's side when only one foot is decided, and last from
/// the +y heuristic (left is furthest to +y in the base frame at q = 0, `side_guessed`).
std::vector<FootGeometry> FindFeet(const Trial& trial, const RobotModel& model);

/// "left", "right", or empty when `name` does not say (see FindFeet).
std::string SideFromName(std::string_view name);

/// The sample step of a trial's time base, or an error when it is not uniform within 1 %
/// (kUniformStepTolerance: the filters and derivatives assume one step; importers resample).
std::optional<double> UniformStep(const TimeBase& time, DiagnosticSink& sink, const std::string& path);

/// For each model coordinate (q order), the component of the trial's joint-position channel that
/// holds it, matched by joint name. Errors (no channel while the model has joints, a joint not
/// logged: all of them named) go to `sink` and give nullopt.
std::optional<std::vector<int>> MapJointComponents(const RobotModel& model, const Channel* q_channel,
                                                   DiagnosticSink& sink, const std::string& path);

/// The channels that give a floating base's pose: the position and an orientation (roll-pitch-yaw
/// preferred, else a quaternion; the other is nullptr).
struct BaseChannels {
  const Channel* position{nullptr};
  const Channel* rpy{nullptr};
  const Channel* quaternion{nullptr};
};
/// The base channels of `trial` for a model with a floating base; when the position or every
/// orientation is missing, an error naming what is missing goes to `sink` and nullopt is returned.
std::optional<BaseChannels> FindBaseChannels(const Trial& trial, const RobotModel& model, DiagnosticSink& sink,
                                             const std::string& path);

/// Kinematics over every sample. Errors (no model, a joint of the model not logged, no base pose
/// for a floating base) go to `sink` and give nullopt; samples with a masked joint or base value
/// are invalid and NaN, and counted.
/// `base_differentiator` (when given) smooths and differentiates the base pose instead of
/// `differentiator` (DerivativeOptions::base_lowpass).
std::optional<TrialMotion> ComputeTrialMotion(const Trial& trial, const Differentiator& differentiator,
                                              DiagnosticSink& sink, const std::string& path,
                                              const Differentiator* base_differentiator = nullptr,
                                              DerivativeSource source = DerivativeSource::kAuto);

}  // namespace zmpkit
