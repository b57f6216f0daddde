#pragma once
/// @file
/// A Trial: one walking experiment as an importer built it, then read-only. It holds the time
/// base, channels by role, the robot model and the trial's settings (DESIGN.md, "What a Trial
/// holds"). Analyses are free functions over a const Trial that return new data.

#include <compare>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/series.h"
#include "zmpkit/core/units.h"

namespace zmpkit {

struct RobotModel;

/// What a channel means. A role with a qualifier names its instance, e.g. kFootForce with the
/// sensor name "lfsensor".
enum class Role {
  kJointPositions,   ///< q [rad or m], one component per joint, matched to the model by name
  kJointVelocities,  ///< [rad/s or m/s]
  kJointTorques,     ///< [N·m or N]
  kJointAccelerations,      ///< [rad/s² or m/s²], logged (used instead of differentiating q: --derivatives)
  kBaseLinearVelocity,      ///< v_WB [m/s], the base origin's velocity in world
  kBaseAngularVelocity,     ///< ω_WB [rad/s], in world (frame W) or in the base frame (frame B)
  kBaseLinearAcceleration,  ///< a_WB [m/s²], the base origin's acceleration in world
  kBaseAngularAcceleration, ///< α_WB [rad/s²], in world (frame W) or in the base frame (frame B)
  kImuAngularVelocity,      ///< an IMU's gyroscope [rad/s] in its own frame; qualifier = IMU (sensor or link) name
  kImuLinearAcceleration,   ///< an IMU's accelerometer (specific force) [m/s²] in its frame; qualifier = IMU name
  kBasePosition,     ///< p_WB [m]
  kBaseRpy,          ///< roll, pitch, yaw of R_WB [rad]
  kBaseQuaternion,   ///< quat_WB (w, x, y, z)
  kFootForce,        ///< F_S [N] in the sensor frame; qualifier = sensor name
  kFootMoment,       ///< M_S [N·m] in the sensor frame about the sensor origin; qualifier = sensor
  kLinkPosition,     ///< p_W<link> [m] logged directly; qualifier = link name
  kComPosition,      ///< p_WCom [m] logged directly
  kPlannedZmp,       ///< a pattern generator's ZMP p_WZmp [m]
  kPlannedCom,       ///< a pattern generator's CoM p_WCom [m]
  kPlannedContact,   ///< planned contact state, 1 in contact / 0 not; qualifier = sensor or sole
  kTrueCop,          ///< simulator ground truth CoP [m] in world; qualifier = sole, or "" for both
  kTrueCom,          ///< simulator ground truth CoM [m] in world
  kOther,            ///< kept, but not used by any analysis; qualifier = its original name
};

std::string_view ToString(Role role);

struct ChannelKey {
  Role role{Role::kOther};
  std::string qualifier;
  auto operator<=>(const ChannelKey&) const = default;
};

/// One channel of a trial: what it is, in which frame, where it came from, and its samples on
/// the trial's time base.
struct Channel {
  ChannelKey key;
  std::string frame;   ///< expressed-in frame: "W", a sensor name, "B", ...
  std::string source;  ///< where it was read: "walk.csv: columns 5-7"
  Series series;
};

/// Settings that shape how a trial is analysed.
struct TrialSettings {
  double gravity{kStandardGravity};  ///< [m/s²]
  double zmp_plane_height{0.0};      ///< z of the ZMP plane in world [m]: the floor by default
  bool fixed_base{false};            ///< the base does not move (a fixed or absent base)
};

/// An immutable trial. Build one with TrialBuilder.
class Trial {
 public:
  const std::string& name() const { return name_; }
  const TimeBase& time() const { return time_; }
  std::size_t size() const { return time_.size(); }
  const std::vector<Channel>& channels() const { return channels_; }
  const std::shared_ptr<const RobotModel>& model() const { return model_; }
  const TrialSettings& settings() const { return settings_; }

  /// The channel with this role and qualifier, or nullptr.
  const Channel* Find(Role role, std::string_view qualifier = {}) const;

 private:
  friend class TrialBuilder;
  std::string name_;
  TimeBase time_;
  std::vector<Channel> channels_;
  std::shared_ptr<const RobotModel> model_;
  TrialSettings settings_;
};

/// Assembles a Trial and checks it once: time strictly increasing, every channel exactly as long
/// as the time base, no two channels with the same key.
class TrialBuilder {
 public:
  explicit TrialBuilder(std::string name);
  TrialBuilder& SetTime(TimeBase time);
  TrialBuilder& AddChannel(Channel channel);
  TrialBuilder& SetModel(std::shared_ptr<const RobotModel> model);
  TrialBuilder& SetSettings(TrialSettings settings);

  /// The trial, or nullopt after reporting every broken rule to `sink` (as errors about `path`).
  std::optional<Trial> Build(DiagnosticSink& sink, std::string_view path = {});  // leaves the builder empty

 private:
  Trial trial_;
};

}  // namespace zmpkit
