#pragma once
// lib/analysis only. The velocities a trial logs, read for ComputeTrialMotion in place of the
// differentiated ones (--derivatives, DerivativeOptions::source): the joints' (joint_velocities, by
// joint name), the base's linear velocity (base_linear_velocity, world) and angular velocity
// (base_angular_velocity in world or the base frame; else an IMU's gyro, imu_angular_velocity, on
// the base's own link, turned into the base frame by the IMU's fixed mounting). A quantity is used
// whole or not at all: a joint the velocities lack means every joint is differentiated (mixing the
// two would give the momenta rates of two kinds), said in a note.

#include <string>
#include <vector>

#include "zmpkit/analysis/motion.h"

namespace zmpkit {

struct LoggedRates {
  SeriesRows joint;       ///< nq x n in model order; empty: differentiated
  SeriesRows base_v_W;    ///< 3 x n; empty: differentiated
  SeriesRows base_omega;  ///< 3 x n; empty: differentiated
  bool omega_in_base{false};  ///< base_omega is ω_WB in B (rotate by R_WB), else in W
  DerivativeChoice joints, base_linear, base_angular;  ///< source, logged and masked_samples set
  std::vector<std::string> notes;  ///< what was logged and not used, and guesses (a missing frame)
};

/// The logged rates `source` asks for. `floating`: the model's base is free (no base rates else).
/// Warnings for kLogged's quantities that have none go to `sink`.
LoggedRates ReadLoggedRates(const Trial& trial, const RobotModel& model, DerivativeSource source, bool floating,
                            DiagnosticSink& sink, const std::string& path);

/// `choice`'s comparison (RMS difference, the logged one's lag) of logged against differentiated
/// rows, over the samples both have.
void CompareRates(const SeriesRows& logged, const SeriesRows& differentiated, double dt, DerivativeChoice& choice);

}  // namespace zmpkit
