#pragma once
/// @file
/// A simulation as a zmpkit Trial (sensor data, the plan and ground truth as channels by role),
/// ready for zmpkit's own export (trial.csv + trial.yaml, docs/formats.md).

#include <memory>
#include <optional>

#include "sim/simulator.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/trial.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::sim {

/// The trial named `name`. `model` (zmpbot, for the manifest's sensors and soles) may be null.
/// Channels, all on the log's time base:
///   joint_positions (encoders), joint_torques, base_position + base_rpy (the true base),
///   foot_force / foot_moment :lfsensor, :rfsensor (sensor frames), planned_zmp, planned_com,
///   planned_contact :lfsensor, :rfsensor, true_cop :<sole> per foot and "" for both, true_com,
///   link_position :LLEG_ANKLE_R, :RLEG_ANKLE_R (true ankles), and kOther channels
///   q_command, base_position_ref, sensor_zmp, stabilizer_offset, true_normal_force.
std::optional<Trial> MakeTrial(const SimResult& result, const std::string& name,
                               std::shared_ptr<const RobotModel> model, DiagnosticSink& sink);

}  // namespace zmpkit::sim
