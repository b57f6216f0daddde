#pragma once
/// @file
/// The sample simulator: zmpbot (samples/robot/zmpbot.xml) in MuJoCo at 1 kHz, its joints
/// position-controlled to a walking pattern, with F/T and encoder sensor models, an optional
/// ZMP stabilizer, and ground truth from the contact forces, logged at the logging rate.
/// Deterministic: the same options (and seed) give the same samples, bit for bit.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/footstep_plan.h"
#include "sim/sensor_model.h"
#include "sim/stabilizer.h"
#include "sim/walking_pattern.h"
#include "zmpkit/core/diagnostics.h"

namespace zmpkit::sim {

/// How the simulated robot differs from the model the pattern generator plans with: without a
/// mismatch the open-loop walk is nearly perfect, and there is nothing for a stabilizer to do.
struct ModelMismatch {
  /// The true torso (WAIST) CoM minus the planner's: an unmodelled payload or a badly measured
  /// torso [m]. The default puts the real torso CoM 3 cm forward and 1 cm to the left.
  Eigen::Vector3d torso_com_offset{0.03, 0.01, 0.0};
};

/// The joint servos: PD on the commanded angle and its rate, τ = kp (q_cmd − q) + kd (q̇_cmd − q̇).
/// MuJoCo's position actuator gives the kp term; kd joins the joints' damping (integrated
/// implicitly, so a stiff servo stays stable at 1 ms) with the kd·q̇_cmd term fed forward in
/// ctrl. The file's kp = 600 with no kd lets a 36.6 kg robot wobble at 2 Hz, too soft to walk.
struct ServoGains {
  double kp{3000.0};  ///< [N·m/rad]
  double kd{60.0};    ///< [N·m·s/rad]
};

/// A horizontal shove on the base (WAIST) during [time, time + duration]; none if duration <= 0.
struct Push {
  double time{0.0};
  double duration{0.0};
  Eigen::Vector3d force_W{Eigen::Vector3d::Zero()};  ///< [N]
};

struct SimOptions {
  std::string robot_path;  ///< MJCF of zmpbot; empty: the bundled samples/robot/zmpbot.xml
  WalkParams walk;
  double com_height{0.54};       ///< planned CoM height h [m]
  double preview_horizon{1.6};   ///< [s]
  int multibody_passes{2};       ///< second-stage preview passes (PatternParams)
  bool stabilizer{false};
  StabilizerParams stabilizer_params;
  ForceSensorNoise sensor_noise;
  int encoder_bits{16};          ///< per joint revolution; 0 = exact angles
  ModelMismatch mismatch;
  ServoGains servo;
  /// Time constant of the sole-floor contact [s] (MuJoCo solref; the file leaves MuJoCo's soft
  /// 0.02 s default, under which a loaded foot sinks 2 mm and rolls on its edge).
  double contact_timeconst{0.004};
  Push push;
  std::uint64_t seed{1};
  double log_rate{200.0};        ///< [Hz]; a divisor of the 1 kHz simulation rate
  double fall_height{0.4};       ///< the run stops, fallen, when the base drops below this [m]
};

/// The bundled robot, samples/robot/zmpbot.xml.
std::string DefaultRobotPath();

inline constexpr double kSimDt = 0.001;  ///< the simulation and control period [s]

/// One logged sample. Wrenches are the sensors' readings in the sensor frames, with hrpsys's
/// sign (a standing foot reads +Fz). Ground truth is NaN where undefined.
struct LogSample {
  double t{0.0};
  JointVector q_meas{};  ///< encoder angles [rad]
  JointVector q_cmd{};   ///< commanded angles (pattern + stabilizer) [rad]
  JointVector tau{};     ///< actuator torques [N·m]
  Eigen::Vector3d p_WB, rpy_WB;          ///< true base pose
  Eigen::Vector3d p_WB_ref, rpy_WB_ref;  ///< the pattern's base pose
  std::array<Eigen::Vector3d, kSides> F_S, M_S;  ///< lfsensor, rfsensor readings [N], [N·m]
  Eigen::Vector3d zmp_planned;           ///< the plan's reference ZMP, world, z = 0
  Eigen::Vector3d com_planned;           ///< the plan's CoM, world
  Eigen::Vector3d zmp_pattern;           ///< the pattern's own multi-body ZMP (Eq.4), z = 0
  std::array<bool, kSides> contact_planned{};
  std::array<Eigen::Vector3d, kSides> cop_true;  ///< per-foot true CoP, world, z = 0
  Eigen::Vector3d cop_true_both;
  std::array<double, kSides> fz_true{};  ///< floor normal force on each sole [N]
  Eigen::Vector3d com_true;
  std::array<Eigen::Vector3d, kSides> p_WAnkle;  ///< true ankle-roll link origins
  Eigen::Vector3d zmp_sensor;            ///< the ZMP from the F/T readings (the stabilizer's input)
  Eigen::Vector2d stabilizer_offset{Eigen::Vector2d::Zero()};
};

struct SimResult {
  SimOptions options;
  FootstepPlan plan;
  double total_mass{0.0};  ///< [kg], of the simulated robot
  double gravity{9.80665};
  std::vector<std::string> joint_names;
  std::vector<LogSample> log;
  bool fell{false};
  double end_time{0.0};    ///< last simulated time [s]
  int ik_unreachable{0};   ///< pattern samples where a leg could not reach its ankle target
};

/// Progress: simulated time and the plan's duration [s].
using ProgressFn = std::function<void(double t, double duration)>;

/// Runs one trial. Returns nullopt after errors to `sink` (bad plan parameters, a robot file
/// MuJoCo cannot load or that is not zmpbot-shaped).
std::optional<SimResult> RunSimulation(const SimOptions& options, DiagnosticSink& sink,
                                       const ProgressFn& progress = {});

}  // namespace zmpkit::sim
