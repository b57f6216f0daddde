#include "zmpkit/analysis/motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "zmpkit/core/frames.h"
#include "zmpkit/model/kinematics.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// For each model coordinate, the component of the joint-position channel that holds it.
std::optional<std::vector<int>> MapJointComponents(const RobotModel& model, const Channel* q_channel,
                                                   DiagnosticSink& sink, const std::string& path) {
  const std::vector<std::string> names = model.CoordinateNames();
  std::vector<int> component(names.size(), -1);
  if (names.empty()) return component;
  if (q_channel == nullptr) {
    sink.Error(path, 0, 0, fmt::format("the trial has no joint positions, and the model '{}' has {} joints to place",
                                       model.name, names.size()));
    return std::nullopt;
  }
  const std::vector<std::string>& logged = q_channel->series.component_names();
  std::vector<std::string> missing;
  for (std::size_t j = 0; j < names.size(); ++j) {
    auto it = std::find(logged.begin(), logged.end(), names[j]);
    if (it != logged.end()) {
      component[j] = static_cast<int>(it - logged.begin());
    } else {
      missing.push_back(names[j]);
    }
  }
  if (!missing.empty()) {
    sink.Error(path, 0, 0, fmt::format("{} of the model's {} joints are not in the joint positions: {}; "
                                       "expected every joint by name",
                                       missing.size(), names.size(), fmt::join(missing, ", ")));
    return std::nullopt;
  }
  return component;
}

// Adds or removes whole turns so consecutive angles differ by less than π: a yaw logged in
// [-π, π] that wraps would otherwise differentiate into a spike.
void UnwrapAngles(std::span<double> angle) {
  double offset = 0.0;
  double previous = kNaN;
  for (double& a : angle) {
    if (!std::isfinite(a)) continue;
    double value = a + offset;
    if (std::isfinite(previous)) {
      while (value - previous > std::numbers::pi) { value -= 2 * std::numbers::pi; offset -= 2 * std::numbers::pi; }
      while (value - previous < -std::numbers::pi) { value += 2 * std::numbers::pi; offset += 2 * std::numbers::pi; }
    }
    a = value;
    previous = value;
  }
}

// Angular velocity in world of R = Rz(yaw) Ry(pitch) Rx(roll) from the angles' rates.
Eigen::Vector3d RpyRateToAngularVelocity(const Eigen::Vector3d& rpy, const Eigen::Vector3d& rpy_dot) {
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  // ω = ẏaw e_z + Rz ṗitch e_y + Rz Ry ṙoll e_x
  return Eigen::Vector3d(-sy * rpy_dot.y() + cy * cp * rpy_dot.x(), cy * rpy_dot.y() + sy * cp * rpy_dot.x(),
                         rpy_dot.z() - sp * rpy_dot.x());
}

struct BaseSeries {
  bool fixed{false};
  SeriesRows p;    // 3 x n
  SeriesRows rpy;  // 3 x n, unwrapped
  std::string source;
};

std::optional<BaseSeries> ReadBase(const Trial& trial, const RobotModel& model, DiagnosticSink& sink,
                                   const std::string& path) {
  BaseSeries base;
  const bool model_floats = !model.links.empty() && model.links[0].joint.type == JointType::kFree;
  if (trial.settings().fixed_base || !model_floats) {
    base.fixed = true;
    base.source = trial.settings().fixed_base ? "fixed (trial setting)" : "fixed (the model's root is not free)";
    return base;
  }
  const std::size_t n = trial.size();
  const Channel* position = trial.Find(Role::kBasePosition);
  const Channel* rpy = trial.Find(Role::kBaseRpy);
  const Channel* quaternion = trial.Find(Role::kBaseQuaternion);
  if (position == nullptr || (rpy == nullptr && quaternion == nullptr)) {
    sink.Error(path, 0, 0,
               fmt::format("the model '{}' has a floating base but the trial has no {}; expected base_position and "
                           "base_rpy or base_quaternion (or the trial setting fixed_base)",
                           model.name, position == nullptr ? "base position" : "base orientation"));
    return std::nullopt;
  }
  base.p.resize(3, static_cast<Eigen::Index>(n));
  base.rpy.resize(3, static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    for (int i = 0; i < 3; ++i) base.p(i, static_cast<Eigen::Index>(k)) = position->series.value(static_cast<std::size_t>(i), k);
    if (rpy != nullptr) {
      for (int i = 0; i < 3; ++i) base.rpy(i, static_cast<Eigen::Index>(k)) = rpy->series.value(static_cast<std::size_t>(i), k);
    } else {
      const Eigen::VectorXd w = quaternion->series.sample(k);
      base.rpy.col(static_cast<Eigen::Index>(k)) =
          w.allFinite() ? RotationToRpy(QuaternionWxyzToRotation(w(0), w(1), w(2), w(3))) : Eigen::Vector3d::Constant(kNaN);
    }
  }
  for (int i = 0; i < 3; ++i) UnwrapAngles(std::span<double>(base.rpy.row(i).data(), n));
  base.source = rpy != nullptr ? "base_position + base_rpy" : "base_position + base_quaternion";
  return base;
}

void StoreRotation(SeriesRows& rows, Eigen::Index k, const Eigen::Matrix3d& R) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows(3 * r + c, k) = R(r, c);
}

}  // namespace

std::vector<FootGeometry> FindFeet(const Trial& trial, const RobotModel& model) {
  std::vector<FootGeometry> feet;
  KinematicsData data = MakeKinematicsData(model);
  const std::vector<double> q(static_cast<std::size_t>(model.nq()), 0.0);
  const RigidTransform X_WB = DefaultBasePose(model);
  CalcForwardKinematics(model, X_WB, q, data);
  std::vector<double> y_in_base;
  for (std::size_t s = 0; s < model.sensors.size(); ++s) {
    const Sensor& sensor = model.sensors[s];
    if (sensor.type != Sensor::Type::kForceTorque) continue;
    if (trial.Find(Role::kFootForce, sensor.name) == nullptr || trial.Find(Role::kFootMoment, sensor.name) == nullptr) continue;
    FootGeometry foot;
    foot.sensor = sensor.name;
    foot.sensor_index = static_cast<int>(s);
    if (const Sole* sole = model.FindSoleOnLink(sensor.link)) {
      foot.sole = sole->name;
      foot.sole_index = static_cast<int>(sole - model.soles.data());
    }
    const Link& link = model.links[static_cast<std::size_t>(sensor.link)];
    const Eigen::Vector3d p_SLcom = sensor.X_LS.inverse() * link.p_LLcom;
    if (link.mass > 0.0 && p_SLcom.z() < 0.0) {
      foot.mass_below_sensor_kg = link.mass;
      foot.p_ScomBelow_S = p_SLcom;
    }
    const RigidTransform X_WS = CalcSensorPose(model, data, sensor);
    y_in_base.push_back((X_WB.inverse() * X_WS.p).y());
    feet.push_back(foot);
  }
  // Left is the foot furthest to +y in the base frame, at the model's default pose.
  std::vector<std::size_t> order(feet.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return y_in_base[a] > y_in_base[b]; });
  std::vector<FootGeometry> sorted;
  for (std::size_t i = 0; i < order.size(); ++i) {
    sorted.push_back(feet[order[i]]);
    sorted.back().left = (i == 0 && order.size() >= 2) || (order.size() == 1 && y_in_base[order[i]] > 0.0);
  }
  return sorted;
}

std::optional<double> UniformStep(const TimeBase& time, DiagnosticSink& sink, const std::string& path) {
  if (time.size() < 2) {
    sink.Error(path, 0, 0, fmt::format("the trial has {} sample{}; the analysis needs at least 2", time.size(),
                                       time.size() == 1 ? "" : "s"));
    return std::nullopt;
  }
  const double dt = (time.t.back() - time.t.front()) / static_cast<double>(time.size() - 1);
  for (std::size_t k = 1; k < time.size(); ++k) {
    const double step = time.t[k] - time.t[k - 1];
    if (std::abs(step - dt) > 0.01 * dt) {
      sink.Error(path, 0, 0,
                 fmt::format("the time base is not uniform: the step before t = {:.6f} s is {:.6g} s against a mean of "
                             "{:.6g} s; the analysis expects one step within 1 % (resample the trial on import)",
                             time.t[k], step, dt));
      return std::nullopt;
    }
  }
  return dt;
}

std::optional<TrialMotion> ComputeTrialMotion(const Trial& trial, const Differentiator& differentiator,
                                              DiagnosticSink& sink, const std::string& path) {
  if (!trial.model()) {
    sink.Error(path, 0, 0, "the trial names no robot model; the reference ZMP and the feet's poses need one "
                           "(give it with --model)");
    return std::nullopt;
  }
  const RobotModel& model = *trial.model();
  const std::size_t n = trial.size();
  const auto N = static_cast<Eigen::Index>(n);
  const Channel* q_channel = trial.Find(Role::kJointPositions);
  std::optional<std::vector<int>> q_component = MapJointComponents(model, q_channel, sink, path);
  if (!q_component) return std::nullopt;
  std::optional<BaseSeries> base = ReadBase(trial, model, sink, path);
  if (!base) return std::nullopt;

  TrialMotion motion;
  motion.dt = differentiator.dt();
  motion.base_source = base->source;
  motion.feet = FindFeet(trial, model);

  // Joint positions in model order, and their rates (smoothed and raw).
  const auto nq = static_cast<Eigen::Index>(model.nq());
  SeriesRows q(nq, N), qdot(nq, N), qdot_raw(nq, N);
  for (Eigen::Index j = 0; j < nq; ++j) {
    const auto c = static_cast<std::size_t>((*q_component)[static_cast<std::size_t>(j)]);
    for (std::size_t k = 0; k < n; ++k) q(j, static_cast<Eigen::Index>(k)) = q_channel->series.value(c, k);
    differentiator.Derivative({q.row(j).data(), n}, 1, {qdot.row(j).data(), n});
    differentiator.RawDerivative({q.row(j).data(), n}, 1, {qdot_raw.row(j).data(), n});
  }
  // The base's angular velocity from its angles' rates (the spin needs no linear velocity).
  SeriesRows rpy_dot, rpy_dot_raw;
  if (!base->fixed) {
    rpy_dot.resize(3, N);
    rpy_dot_raw.resize(3, N);
    for (int i = 0; i < 3; ++i) {
      differentiator.Derivative({base->rpy.row(i).data(), n}, 1, {rpy_dot.row(i).data(), n});
      differentiator.RawDerivative({base->rpy.row(i).data(), n}, 1, {rpy_dot_raw.row(i).data(), n});
    }
  }

  for (std::size_t i = 0; i < model.links.size(); ++i) {
    if (model.links[i].mass > 0.0) {
      motion.links.push_back(static_cast<int>(i));
      motion.link_mass.push_back(model.links[i].mass);
    }
  }
  motion.total_mass = model.TotalMass();
  const auto nb = static_cast<Eigen::Index>(motion.links.size());
  motion.p_WLcom.setConstant(3 * nb, N, kNaN);
  motion.p_WCom.setConstant(3, N, kNaN);
  motion.spin_W.setConstant(3, N, kNaN);
  motion.spin_raw_W.setConstant(3, N, kNaN);
  motion.valid.assign(n, 0);
  motion.foot_motion.resize(motion.feet.size());
  for (FootMotion& fm : motion.foot_motion) {
    fm.p_WS.setConstant(3, N, kNaN); fm.R_WS.setConstant(9, N, kNaN);
    fm.p_WF.setConstant(3, N, kNaN); fm.R_WF.setConstant(9, N, kNaN);
  }

  KinematicsData data = MakeKinematicsData(model);
  std::vector<double> q_k(static_cast<std::size_t>(nq));
  RigidTransform X_WB = DefaultBasePose(model);
  // The links' spin Σ R I Rᵀ ω needs only angular velocities: ω_i = ω_parent + axis_W q̇ for a
  // revolute joint, with axis_W = R_WP (R_PJ axis_J) (turning about an axis leaves it in place).
  // A pass of its own, without the CoM velocities CalcLinkVelocities also makes.
  const std::size_t nl = model.links.size();
  std::vector<Eigen::Vector3d> axis_P(nl, Eigen::Vector3d::Zero());
  std::vector<int> rate_index(nl, -1);
  for (std::size_t i = 0; i < nl; ++i) {
    const Joint& joint = model.links[i].joint;
    axis_P[i] = joint.X_PJ.R * joint.axis_J;
    if (joint.type == JointType::kRevolute && joint.q_index >= 0) rate_index[i] = joint.q_index;
  }
  std::vector<Eigen::Vector3d> w_WL(nl);
  auto spin = [&](const Eigen::Vector3d& w_WB, const SeriesRows& rates, Eigen::Index k) {
    const bool free = model.links[0].joint.type == JointType::kFree;
    w_WL[0] = free ? w_WB : Eigen::Vector3d::Zero();
    for (std::size_t i = 1; i < nl; ++i) {
      const auto parent = static_cast<std::size_t>(model.links[i].parent);
      w_WL[i] = w_WL[parent];
      if (rate_index[i] >= 0) w_WL[i] += (data.X_WL[parent].R * axis_P[i]) * rates(rate_index[i], k);
    }
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (int link : motion.links) {
      const auto l = static_cast<std::size_t>(link);
      const Eigen::Matrix3d& R = data.X_WL[l].R;
      total.noalias() += R * (model.links[l].I_Lcom_L * (R.transpose() * w_WL[l]));
    }
    return total;
  };
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    bool known = true;
    for (Eigen::Index j = 0; j < nq; ++j) {
      q_k[static_cast<std::size_t>(j)] = q(j, K);
      known = known && std::isfinite(q(j, K));
    }
    if (!base->fixed) {
      known = known && base->p.col(K).allFinite() && base->rpy.col(K).allFinite();
      if (known) X_WB = RigidTransform{RpyToRotation(base->rpy.col(K)), base->p.col(K)};
    }
    if (!known) {
      ++motion.invalid_samples;
      continue;
    }
    motion.valid[k] = 1;
    CalcForwardKinematics(model, X_WB, q_k, data);
    for (Eigen::Index b = 0; b < nb; ++b) {
      motion.p_WLcom.block<3, 1>(3 * b, K) = data.p_WLcom[static_cast<std::size_t>(motion.links[static_cast<std::size_t>(b)])];
    }
    motion.p_WCom.col(K) = data.p_WCom;
    for (std::size_t f = 0; f < motion.feet.size(); ++f) {
      const FootGeometry& foot = motion.feet[f];
      FootMotion& fm = motion.foot_motion[f];
      const RigidTransform X_WS = CalcSensorPose(model, data, model.sensors[static_cast<std::size_t>(foot.sensor_index)]);
      fm.p_WS.col(K) = X_WS.p;
      StoreRotation(fm.R_WS, K, X_WS.R);
      if (foot.sole_index >= 0) {
        const RigidTransform X_WF = CalcSolePose(model, data, model.soles[static_cast<std::size_t>(foot.sole_index)]);
        fm.p_WF.col(K) = X_WF.p;
        StoreRotation(fm.R_WF, K, X_WF.R);
      }
    }
    // The links' spin needs velocities: smoothed and raw. A sample whose rates are unknown (the
    // ends of a masked run) keeps NaN.
    Eigen::Vector3d w_WB = Eigen::Vector3d::Zero(), w_WB_raw = Eigen::Vector3d::Zero();
    if (!base->fixed) {
      w_WB = RpyRateToAngularVelocity(base->rpy.col(K), rpy_dot.col(K));
      w_WB_raw = RpyRateToAngularVelocity(base->rpy.col(K), rpy_dot_raw.col(K));
    }
    motion.spin_W.col(K) = spin(w_WB, qdot, K);
    motion.spin_raw_W.col(K) = spin(w_WB_raw, qdot_raw, K);
  }
  return motion;
}

}  // namespace zmpkit
