#include "zmpkit/core/trial.h"

#include <cmath>

#include <fmt/format.h>

namespace zmpkit {

std::string_view ToString(Role role) {
  switch (role) {
    case Role::kJointPositions: return "joint_positions";
    case Role::kJointVelocities: return "joint_velocities";
    case Role::kJointTorques: return "joint_torques";
    case Role::kJointAccelerations: return "joint_accelerations";
    case Role::kBaseLinearVelocity: return "base_linear_velocity";
    case Role::kBaseAngularVelocity: return "base_angular_velocity";
    case Role::kBaseLinearAcceleration: return "base_linear_acceleration";
    case Role::kBaseAngularAcceleration: return "base_angular_acceleration";
    case Role::kImuAngularVelocity: return "imu_angular_velocity";
    case Role::kImuLinearAcceleration: return "imu_linear_acceleration";
    case Role::kBasePosition: return "base_position";
    case Role::kBaseRpy: return "base_rpy";
    case Role::kBaseQuaternion: return "base_quaternion";
    case Role::kFootForce: return "foot_force";
    case Role::kFootMoment: return "foot_moment";
    case Role::kLinkPosition: return "link_position";
    case Role::kComPosition: return "com_position";
    case Role::kPlannedZmp: return "planned_zmp";
    case Role::kPlannedCom: return "planned_com";
    case Role::kPlannedContact: return "planned_contact";
    case Role::kTrueCop: return "true_cop";
    case Role::kTrueCom: return "true_com";
    case Role::kOther: return "other";
  }
  return "other";
}

const Channel* Trial::Find(Role role, std::string_view qualifier) const {
  for (const Channel& channel : channels_) {
    if (channel.key.role == role && channel.key.qualifier == qualifier) return &channel;
  }
  return nullptr;
}

TrialBuilder::TrialBuilder(std::string name) { trial_.name_ = std::move(name); }

TrialBuilder& TrialBuilder::SetTime(TimeBase time) {
  trial_.time_ = std::move(time);
  return *this;
}
TrialBuilder& TrialBuilder::AddChannel(Channel channel) {
  trial_.channels_.push_back(std::move(channel));
  return *this;
}
TrialBuilder& TrialBuilder::SetModel(std::shared_ptr<const RobotModel> model) {
  trial_.model_ = std::move(model);
  return *this;
}
TrialBuilder& TrialBuilder::SetSettings(TrialSettings settings) {
  trial_.settings_ = settings;
  return *this;
}

std::optional<Trial> TrialBuilder::Build(DiagnosticSink& sink, std::string_view path) {
  bool ok = true;
  const auto error = [&](std::string message) {
    sink.Error(std::string(path), 0, 0, std::move(message));
    ok = false;
  };
  const TimeBase& time = trial_.time_;
  for (std::size_t i = 0; i < time.t.size(); ++i) {
    if (!std::isfinite(time.t[i])) {
      error(fmt::format("time of sample {} is {}, expected a finite time", i, time.t[i]));
      break;
    }
  }
  if (const std::size_t i = time.FirstNonIncreasing(); i < time.size()) {
    error(fmt::format("time is not strictly increasing at sample {}: {} s after {} s", i, time.t[i],
                      time.t[i - 1]));
  }
  if (!time.stamp_ns.empty() && time.stamp_ns.size() != time.size()) {
    error(fmt::format("{} original stamps for {} samples", time.stamp_ns.size(), time.size()));
  }
  const auto& channels = trial_.channels_;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const Channel& channel = channels[i];
    const std::string label = fmt::format("{}{}{}", ToString(channel.key.role),
                                          channel.key.qualifier.empty() ? "" : ":", channel.key.qualifier);
    if (channel.series.size() != time.size()) {
      error(fmt::format("channel '{}' has {} samples, the time base {}", label, channel.series.size(), time.size()));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (channels[j].key == channel.key) error(fmt::format("channel '{}' is given twice", label));
    }
  }
  if (!ok) return std::nullopt;
  return std::move(trial_);
}

}  // namespace zmpkit
