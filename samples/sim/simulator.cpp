#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "sim/contact_truth.h"
#include "zmpkit/core/frames.h"

namespace zmpkit::sim {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
/// Below this normal force a foot's CoP is not defined (the ratio τ/F explodes).
constexpr double kCopMinForce = 5.0;
/// The F/T sensors sit this far below the ankle point (zmpbot.xml's lfsensor, rfsensor sites) [m].
constexpr double kSensorBelowAnkle = 0.06;

const char* const kJointNames[kJoints] = {
    "LLEG_HIP_Y", "LLEG_HIP_R", "LLEG_HIP_P", "LLEG_KNEE_P", "LLEG_ANKLE_P", "LLEG_ANKLE_R",
    "RLEG_HIP_Y", "RLEG_HIP_R", "RLEG_HIP_P", "RLEG_KNEE_P", "RLEG_ANKLE_P", "RLEG_ANKLE_R"};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Indices of what the simulator reads and writes, looked up by name once.
struct Layout {
  int waist_body{-1};
  std::array<int, kJoints> qpos{}, dof{}, actuator{};
  std::array<int, kSides> sole_geom{}, ankle_body{}, site{}, force_adr{}, torque_adr{};
  int floor_geom{-1};
};

bool FindLayout(const mjModel* m, const std::string& path, Layout& layout, DiagnosticSink& sink) {
  bool ok = true;
  auto find = [&](int type, const std::string& name) {
    const int id = mj_name2id(m, type, name.c_str());
    if (id < 0) {
      sink.Error(path, 0, 0, fmt::format("not a zmpbot model: it has no element named '{}'", name));
      ok = false;
    }
    return id;
  };
  layout.waist_body = find(mjOBJ_BODY, "WAIST");
  for (int j = 0; j < kJoints; ++j) {
    const int joint = find(mjOBJ_JOINT, kJointNames[j]);
    const int actuator = find(mjOBJ_ACTUATOR, kJointNames[j]);
    if (joint >= 0) {
      layout.qpos[static_cast<std::size_t>(j)] = m->jnt_qposadr[joint];
      layout.dof[static_cast<std::size_t>(j)] = m->jnt_dofadr[joint];
    }
    layout.actuator[static_cast<std::size_t>(j)] = actuator;
  }
  layout.floor_geom = find(mjOBJ_GEOM, "floor");
  const char* const prefix[kSides] = {"L", "R"};
  const char* const sensor[kSides] = {"lfsensor", "rfsensor"};
  for (std::size_t s = 0; s < kSides; ++s) {
    layout.sole_geom[s] = find(mjOBJ_GEOM, fmt::format("{}LEG_ANKLE_R_sole", prefix[s]));
    layout.ankle_body[s] = find(mjOBJ_BODY, fmt::format("{}LEG_ANKLE_R", prefix[s]));
    layout.site[s] = find(mjOBJ_SITE, sensor[s]);
    const int force = find(mjOBJ_SENSOR, fmt::format("{}_force", sensor[s]));
    const int torque = find(mjOBJ_SENSOR, fmt::format("{}_torque", sensor[s]));
    if (force >= 0) layout.force_adr[s] = m->sensor_adr[force];
    if (torque >= 0) layout.torque_adr[s] = m->sensor_adr[torque];
  }
  if (ok && m->body_jntnum[layout.waist_body] != 1) {
    sink.Error(path, 0, 0, "not a zmpbot model: WAIST must have one free joint");
    ok = false;
  }
  return ok;
}

ModelPtr LoadMujoco(const std::string& path, DiagnosticSink& sink) {
  char error[1000] = "";
  ModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  if (!m) sink.Error(path, 0, 0, fmt::format("MuJoCo cannot load the robot: {}", error));
  return m;
}

void SetConfiguration(const mjModel* m, mjData* d, const Layout& layout, const Eigen::Vector3d& p_WB,
                      const JointVector& q) {
  const int base = m->jnt_qposadr[m->body_jntadr[layout.waist_body]];
  for (int i = 0; i < 3; ++i) d->qpos[base + i] = p_WB[i];
  d->qpos[base + 3] = 1.0;
  d->qpos[base + 4] = d->qpos[base + 5] = d->qpos[base + 6] = 0.0;
  for (std::size_t j = 0; j < kJoints; ++j) d->qpos[layout.qpos[j]] = q[j];
}

Eigen::Vector3d Vec(const mjtNum* v) { return {v[0], v[1], v[2]}; }
Eigen::Matrix3d Mat(const mjtNum* R) {
  Eigen::Matrix3d M;
  M << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  return M;
}

}  // namespace

std::string DefaultRobotPath() { return ZMPKIT_SIM_DEFAULT_ROBOT; }

std::optional<SimResult> RunSimulation(const SimOptions& options, DiagnosticSink& sink, const ProgressFn& progress) {
  bool ok = true;
  if (!(options.log_rate > 0.0) || std::abs(1.0 / (options.log_rate * kSimDt) - std::round(1.0 / (options.log_rate * kSimDt))) > 1e-9) {
    sink.Error("--log-rate", 0, 0, fmt::format("the log rate must divide the 1000 Hz simulation rate, not {} Hz", options.log_rate));
    ok = false;
  }
  if (!(options.com_height >= 0.45 && options.com_height <= 0.6)) {
    sink.Error("--com-height", 0, 0, fmt::format("the CoM height must be 0.45-0.6 m for zmpbot's legs, not {} m", options.com_height));
    ok = false;
  }
  if (!(options.preview_horizon >= 0.5 && options.preview_horizon <= 5.0)) {
    sink.Error("--preview", 0, 0, fmt::format("the preview horizon must be 0.5-5 s, not {} s", options.preview_horizon));
    ok = false;
  }
  std::optional<FootstepPlan> plan = MakeFootstepPlan(options.walk, sink);
  if (!plan || !ok) return std::nullopt;

  const std::string path = options.robot_path.empty() ? DefaultRobotPath() : options.robot_path;
  // Two copies: the planner's (nominal) model, and the true robot with the mismatch applied.
  ModelPtr m_plan = LoadMujoco(path, sink);
  if (!m_plan) return std::nullopt;
  ModelPtr m = LoadMujoco(path, sink);
  Layout layout;
  if (!m || !FindLayout(m.get(), path, layout, sink)) return std::nullopt;
  if (std::abs(m->opt.timestep - kSimDt) > 1e-12) {
    sink.Error(path, 0, 0, fmt::format("the simulator runs at 1 kHz; the model's timestep is {} s", m->opt.timestep));
    return std::nullopt;
  }
  for (int i = 0; i < 3; ++i) m->body_ipos[3 * layout.waist_body + i] += options.mismatch.torso_com_offset[i];
  if (!(options.servo.kp > 0.0) || !(options.servo.kd >= 0.0)) {
    sink.Error("--servo-kp", 0, 0, fmt::format("servo gains must be kp > 0, kd >= 0, not {}, {}", options.servo.kp, options.servo.kd));
    return std::nullopt;
  }
  if (!(options.contact_timeconst >= 2 * kSimDt)) {
    sink.Error("--contact-timeconst", 0, 0, fmt::format("the contact time constant must be at least 2 ms, not {} s", options.contact_timeconst));
    return std::nullopt;
  }
  for (int g : {layout.floor_geom, layout.sole_geom[0], layout.sole_geom[1]}) {
    m->geom_solref[g * mjNREF] = options.contact_timeconst;
    m->geom_solimp[g * mjNIMP] = 0.95;      // impedance at zero penetration
    m->geom_solimp[g * mjNIMP + 1] = 0.99;  // ... and beyond the width below
  }
  for (std::size_t j = 0; j < kJoints; ++j) {
    const int a = layout.actuator[j];
    m->actuator_gainprm[a * mjNGAIN] = options.servo.kp;
    m->actuator_biasprm[a * mjNBIAS + 1] = -options.servo.kp;
    m->dof_damping[layout.dof[j]] += options.servo.kd;
  }

  DataPtr d_plan(mj_makeData(m_plan.get()));
  PlannerModel planner;
  for (int b = 1; b < m_plan->nbody; ++b) planner.masses.push_back(m_plan->body_mass[b]);
  planner.link_coms = [&](const RigidTransform& X_WB, const JointVector& q, std::vector<Eigen::Vector3d>& p_WLcom) {
    SetConfiguration(m_plan.get(), d_plan.get(), layout, X_WB.p, q);
    mj_kinematics(m_plan.get(), d_plan.get());
    p_WLcom.resize(static_cast<std::size_t>(m_plan->nbody - 1));
    for (int b = 1; b < m_plan->nbody; ++b) p_WLcom[static_cast<std::size_t>(b - 1)] = Vec(d_plan->xipos + 3 * b);
  };
  PatternParams pattern_params;
  pattern_params.preview.dt = kSimDt;
  pattern_params.preview.com_height = options.com_height;
  pattern_params.preview.gravity = -m->opt.gravity[2];
  pattern_params.preview.horizon = options.preview_horizon;
  pattern_params.multibody_passes = options.multibody_passes;
  const WalkingPattern pattern = MakeWalkingPattern(*plan, pattern_params, planner);

  SimResult result;
  result.options = options;
  result.plan = *plan;
  result.gravity = -m->opt.gravity[2];
  result.ik_unreachable = pattern.unreachable_samples;
  for (int b = 1; b < m->nbody; ++b) result.total_mass += m->body_mass[b];
  result.joint_names.assign(std::begin(kJointNames), std::end(kJointNames));

  DataPtr data(mj_makeData(m.get()));
  mjData* d = data.get();
  SetConfiguration(m.get(), d, layout, pattern.p_WB[0], pattern.q[0]);
  for (std::size_t j = 0; j < kJoints; ++j) d->ctrl[layout.actuator[j]] = pattern.q[0][j];
  mj_forward(m.get(), d);

  const LegGeometry& leg = pattern_params.leg;
  ZmpStabilizer stabilizer(options.stabilizer_params);
  FootStabilizer feet(options.stabilizer_params);
  std::array<FootWrench, kSides> foot_wrench{};
  bool wrench_measured = false;
  NormalSource rng(options.seed);
  const int log_every = static_cast<int>(std::lround(1.0 / (options.log_rate * kSimDt)));
  Eigen::Vector2d zmp_sensor = Eigen::Vector2d::Zero();
  bool zmp_measured = false;
  double next_progress = 0.0;
  JointVector q_cmd_prev = pattern.q[0];

  for (std::size_t k = 0; k < pattern.size(); ++k) {
    const double t = pattern.t[k];
    mj_step1(m.get(), d);  // positions, velocities and their sensors at t

    // Control from what the robot measured one period ago.
    Eigen::Vector3d p_WB_cmd = pattern.p_WB[k];
    JointVector q_cmd = pattern.q[k];
    if (options.stabilizer) {
      const Eigen::Vector2d offset = stabilizer.Update(zmp_sensor, zmp_measured, pattern.zmp_ref[k], kSimDt);
      p_WB_cmd.head<2>() += offset;
      // The load split the reference ZMP asks for: its position from the left sole centre to
      // the right one (the plan moves it along that segment in double support).
      const Eigen::Vector2d sole_ahead(leg.sole_ahead, 0.0);
      const Eigen::Vector2d c_L = pattern.ankle[k][0].head<2>() + sole_ahead;
      const Eigen::Vector2d c_R = pattern.ankle[k][1].head<2>() + sole_ahead;
      const Eigen::Vector2d span = c_R - c_L;
      const double alpha = std::clamp((pattern.zmp_ref[k] - c_L).dot(span) / span.squaredNorm(), 0.0, 1.0);
      feet.Update(foot_wrench, pattern.contact[k], alpha, wrench_measured, kSimDt);
      std::array<Eigen::Vector3d, kSides> ankles = pattern.ankle[k];
      ankles[0].z() += 0.5 * feet.length_difference();
      ankles[1].z() -= 0.5 * feet.length_difference();
      bool reached = true;
      q_cmd = SolveLegs(leg, p_WB_cmd, ankles, reached);
      for (std::size_t s = 0; s < kSides; ++s) {
        q_cmd[s * kLegJoints + 4] += feet.ankle()[s].x();  // ankle pitch
        q_cmd[s * kLegJoints + 5] += feet.ankle()[s].y();  // ankle roll
      }
    }
    // kd q̇_cmd through the position actuator: kp (ctrl − q) − kd q̇ = kp (q_cmd − q) + kd (q̇_cmd − q̇).
    for (std::size_t j = 0; j < kJoints; ++j) {
      const double qd_cmd = k == 0 ? 0.0 : (q_cmd[j] - q_cmd_prev[j]) / kSimDt;
      d->ctrl[layout.actuator[j]] = q_cmd[j] + options.servo.kd / options.servo.kp * qd_cmd;
    }
    q_cmd_prev = q_cmd;
    const bool pushing = options.push.duration > 0 && t >= options.push.time && t < options.push.time + options.push.duration;
    for (int i = 0; i < 3; ++i) d->xfrc_applied[6 * layout.waist_body + i] = pushing ? options.push.force_W[i] : 0.0;

    const bool logging = k % static_cast<std::size_t>(log_every) == 0;
    LogSample sample;
    if (logging) {
      sample.t = t;
      for (std::size_t j = 0; j < kJoints; ++j) {
        sample.q_meas[j] = QuantizeAngle(d->qpos[layout.qpos[j]], options.encoder_bits);
        sample.q_cmd[j] = q_cmd[j];
      }
      sample.p_WB = Vec(d->xpos + 3 * layout.waist_body);
      sample.rpy_WB = RotationToRpy(Mat(d->xmat + 9 * layout.waist_body));
      sample.p_WB_ref = pattern.p_WB[k];
      sample.rpy_WB_ref = Eigen::Vector3d::Zero();
      sample.zmp_planned = {pattern.zmp_ref[k].x(), pattern.zmp_ref[k].y(), 0.0};
      sample.com_planned = pattern.com[k];
      sample.zmp_pattern = {pattern.zmp_multibody[k].x(), pattern.zmp_multibody[k].y(), 0.0};
      sample.com_true = Vec(d->subtree_com);  // body 0's subtree: the whole robot
      for (std::size_t s = 0; s < kSides; ++s) {
        sample.contact_planned[s] = pattern.contact[k][s];
        sample.p_WAnkle[s] = Vec(d->xpos + 3 * layout.ankle_body[s]);
      }
      sample.stabilizer_offset = options.stabilizer ? stabilizer.offset() : Eigen::Vector2d::Zero();
    }

    mj_step2(m.get(), d);  // actuation, contact forces and force sensors at t; then integrates

    // The F/T readings. MuJoCo's force/torque sensor gives the wrench the parent exerts on the
    // sensor's body; the foot pushes back on the ankle with the opposite one, which is what an
    // hrpsys log records (+Fz for a standing foot).
    Eigen::Vector2d numerator = Eigen::Vector2d::Zero();
    double fz_total = 0.0;
    for (std::size_t s = 0; s < kSides; ++s) {
      Eigen::Vector3d F_S = -Vec(d->sensordata + layout.force_adr[s]);
      Eigen::Vector3d M_S = -Vec(d->sensordata + layout.torque_adr[s]);
      AddSensorErrors(options.sensor_noise, static_cast<int>(s), rng, F_S, M_S);
      // The ZMP on z = 0 from the sensor wrench (formats.md §1.3, hrpsys's calcZMP), with the
      // sensor's pose from the simulator's kinematics (an ideal IMU and encoders).
      const Eigen::Matrix3d R_WS = Mat(d->site_xmat + 9 * layout.site[s]);
      const Eigen::Vector3d p_WS = Vec(d->site_xpos + 3 * layout.site[s]);
      const Eigen::Vector3d f = R_WS * F_S, n = R_WS * M_S;
      // The floor's moment about the foot's sole centre (0.02 m ahead of and 0.04 m below the
      // sensor), for the ankle damping control.
      const Eigen::Vector3d p_WC = p_WS + R_WS * Eigen::Vector3d(leg.sole_ahead, 0.0, -(leg.ankle_to_sole - kSensorBelowAnkle));
      const Eigen::Vector3d n_C = n + (p_WS - p_WC).cross(f);
      foot_wrench[s].fz = f.z();
      foot_wrench[s].moment = n_C.head<2>();
      numerator += Eigen::Vector2d(f.z() * p_WS.x() - p_WS.z() * f.x() - n.y(), f.z() * p_WS.y() - p_WS.z() * f.y() + n.x());
      fz_total += f.z();
      if (logging) {
        sample.F_S[s] = F_S;
        sample.M_S[s] = M_S;
      }
    }
    wrench_measured = true;
    zmp_measured = fz_total >= options.stabilizer_params.min_force;
    if (zmp_measured) zmp_sensor = numerator / fz_total;

    if (logging) {
      const ContactTruth truth = MeasureContacts(m.get(), d, layout.floor_geom, layout.sole_geom, kCopMinForce);
      for (std::size_t s = 0; s < kSides; ++s) {
        sample.cop_true[s] = truth.cop_W[s];
        sample.fz_true[s] = truth.force_W[s].z();
      }
      sample.cop_true_both = truth.cop_both_W;
      sample.zmp_sensor = zmp_measured ? Eigen::Vector3d(zmp_sensor.x(), zmp_sensor.y(), 0.0) : Eigen::Vector3d::Constant(kNan);
      for (std::size_t j = 0; j < kJoints; ++j) sample.tau[j] = d->actuator_force[layout.actuator[j]];
      result.log.push_back(sample);
    }
    result.end_time = t;
    if (d->xpos[3 * layout.waist_body + 2] < options.fall_height) {
      result.fell = true;
      break;
    }
    if (progress && t >= next_progress) {
      progress(t, plan->duration);
      next_progress += 0.5;
    }
  }
  if (progress) progress(result.end_time, plan->duration);
  return result;
}

}  // namespace zmpkit::sim
