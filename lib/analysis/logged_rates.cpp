#include "analysis/logged_rates.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "zmpkit/analysis/metrics.h"

namespace zmpkit {
namespace {

// Rows = the channel's components `component` (one row each), and how many samples have a NaN.
std::size_t CopyRows(const Channel& channel, const std::vector<std::size_t>& component, SeriesRows& rows) {
  const std::size_t n = channel.series.size();
  rows.resize(static_cast<Eigen::Index>(component.size()), static_cast<Eigen::Index>(n));
  std::size_t masked = 0;
  for (std::size_t k = 0; k < n; ++k) {
    bool any = false;
    for (std::size_t r = 0; r < component.size(); ++r) {
      const double v = channel.series.value(component[r], k);
      rows(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = v;
      any = any || !std::isfinite(v);
    }
    masked += any ? 1 : 0;
  }
  return masked;
}

const std::vector<std::size_t> kXyz = {0, 1, 2};

void Differentiated(DerivativeChoice& choice, const char* quantity, DerivativeSource source, const char* role,
                    DiagnosticSink& sink, const std::string& path) {
  choice.quantity = quantity;
  choice.source = "differentiated";
  if (source == DerivativeSource::kLogged) {
    sink.Warning(path, 0, 0, fmt::format("--derivatives logged: the trial has no {} ({}): differentiated", quantity, role));
  }
}

}  // namespace

LoggedRates ReadLoggedRates(const Trial& trial, const RobotModel& model, DerivativeSource source, bool floating,
                            DiagnosticSink& sink, const std::string& path) {
  LoggedRates out;
  const bool use = source != DerivativeSource::kDifferentiate;
  const auto ignored = [&](Role role, const std::string& qualifier) {
    if (trial.Find(role, qualifier) != nullptr) {
      out.notes.push_back(fmt::format("--derivatives differentiate: the logged {}{} are not used",
                                      ToString(role), qualifier.empty() ? "" : ":" + qualifier));
    }
  };

  // The joints, all of them or none.
  Differentiated(out.joints, "joint velocities", use ? source : DerivativeSource::kAuto, "joint_velocities", sink, path);
  const std::vector<std::string> names = model.CoordinateNames();
  if (const Channel* dq = trial.Find(Role::kJointVelocities); use && dq != nullptr && !names.empty()) {
    const std::vector<std::string>& logged = dq->series.component_names();
    std::vector<std::size_t> component;
    std::vector<std::string> missing;
    for (const std::string& name : names) {
      const auto it = std::find(logged.begin(), logged.end(), name);
      if (it == logged.end()) missing.push_back(name);
      else component.push_back(static_cast<std::size_t>(it - logged.begin()));
    }
    if (missing.empty()) {
      out.joints.masked_samples = CopyRows(*dq, component, out.joint);
      out.joints.logged = true;
      out.joints.source = "logged joint_velocities";
    } else {
      out.notes.push_back(fmt::format("joint_velocities lack {} of the model's {} joints ({}): every joint's rate is "
                                      "differentiated", missing.size(), names.size(), fmt::join(missing, ", ")));
    }
  } else if (!use) {
    ignored(Role::kJointVelocities, "");
  }
  if (!use) {
    for (Role role : {Role::kBaseLinearVelocity, Role::kBaseAngularVelocity}) ignored(role, "");
  }
  for (Role role : {Role::kJointAccelerations, Role::kBaseLinearAcceleration, Role::kBaseAngularAcceleration}) {
    if (trial.Find(role) != nullptr) {
      out.notes.push_back(fmt::format("the logged {} are not used: the CoM's acceleration is the derivative of its "
                                      "velocity (from the logged velocities when there are some)", ToString(role)));
    }
  }
  if (!floating) return out;

  Differentiated(out.base_linear, "base linear velocity", use ? source : DerivativeSource::kAuto, "base_linear_velocity",
                 sink, path);
  if (const Channel* v = trial.Find(Role::kBaseLinearVelocity); use && v != nullptr) {
    out.base_linear.masked_samples = CopyRows(*v, kXyz, out.base_v_W);
    out.base_linear.logged = true;
    out.base_linear.source = "logged base_linear_velocity";
  }
  Differentiated(out.base_angular, "base angular velocity", DerivativeSource::kAuto, "", sink, path);
  if (const Channel* w = trial.Find(Role::kBaseAngularVelocity); use && w != nullptr) {
    out.omega_in_base = w->frame == "B" || w->frame == "base";
    if (w->frame.empty()) {
      out.notes.push_back("base_angular_velocity has no frame: read as world (frame: W); give frame: B for the base frame");
    }
    out.base_angular.masked_samples = CopyRows(*w, kXyz, out.base_omega);
    out.base_angular.logged = true;
    out.base_angular.source = fmt::format("logged base_angular_velocity (frame {})", out.omega_in_base ? "B" : "W");
  } else if (use) {
    // An IMU's gyro on the base's own link: ω_B = R_BS ω_S, R_BS = R_JL R_LS (the base pose is the free
    // joint's frame; its link may be offset from it).
    for (const Channel& channel : trial.channels()) {
      if (channel.key.role != Role::kImuAngularVelocity) continue;
      const std::string& imu = channel.key.qualifier;
      Eigen::Matrix3d R_LS = Eigen::Matrix3d::Identity();
      int link = -1;
      if (const Sensor* sensor = model.FindSensor(imu)) {
        link = sensor->link;
        R_LS = sensor->X_LS.R;
      } else {
        link = model.FindLink(imu);
      }
      if (link != 0) {
        out.notes.push_back(fmt::format("imu_angular_velocity:{} is not used: {}", imu,
                                        link < 0 ? "the model has no sensor or link of that name"
                                                 : "its link is not the base's (only a base-fixed IMU gives the base's rate)"));
        continue;
      }
      const Eigen::Matrix3d R_BS = model.links[0].joint.X_JL.R * R_LS;
      SeriesRows omega_S;
      out.base_angular.masked_samples = CopyRows(channel, kXyz, omega_S);
      out.base_omega = R_BS * omega_S;  // rows x, y, z: ω in B
      out.omega_in_base = true;
      out.base_angular.logged = true;
      out.base_angular.source = fmt::format("logged imu_angular_velocity:{} in the base frame", imu);
      break;
    }
  }
  if (!out.base_angular.logged && source == DerivativeSource::kLogged) {
    sink.Warning(path, 0, 0, "--derivatives logged: the trial has no base angular velocity (base_angular_velocity, or "
                             "imu_angular_velocity of an IMU on the base's link): differentiated");
  }
  return out;
}

void CompareRates(const SeriesRows& logged, const SeriesRows& differentiated, double dt, DerivativeChoice& choice) {
  double sum = 0.0, sum_ref = 0.0;
  std::size_t count = 0;
  Eigen::Index most = 0;
  double most_variance = -1.0;
  for (Eigen::Index r = 0; r < logged.rows(); ++r) {
    double s = 0.0, s2 = 0.0;
    std::size_t c = 0;
    for (Eigen::Index k = 0; k < logged.cols(); ++k) {
      const double a = logged(r, k), b = differentiated(r, k);
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      sum += (a - b) * (a - b);
      sum_ref += b * b;
      s += b, s2 += b * b;
      ++c, ++count;
    }
    const double variance = c > 0 ? s2 / static_cast<double>(c) - (s / static_cast<double>(c)) * (s / static_cast<double>(c)) : 0.0;
    if (variance > most_variance) most_variance = variance, most = r;
  }
  if (count == 0) return;
  choice.rms_difference = std::sqrt(sum / static_cast<double>(count));
  choice.rms_differentiated = std::sqrt(sum_ref / static_cast<double>(count));
  // A filtered or delayed estimate lags by a few samples (Eurobench's README: about 4); 25 samples
  // either side finds that and keeps the search cheap on a long trial.
  const auto n = static_cast<std::size_t>(logged.cols());
  const LagEstimate lag = EstimateLag({logged.row(most).data(), n}, {differentiated.row(most).data(), n}, dt, 25 * dt);
  choice.lag_s = lag.lag_s;
}

}  // namespace zmpkit
