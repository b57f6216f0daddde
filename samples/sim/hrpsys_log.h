#pragma once
/// @file
/// Writes a simulation as an hrpsys DataLogger log (reference/formats.md §1.1): one text file
/// per port, `<base>.<instance>_<port>`, each line `<time> <v0> <v1> ... ` with the time and
/// values in fixed-point with 6 decimals and a trailing space, no header.
///
/// Ports, as hrpsys's setupLogger names them for a simulated robot:
///   zmpbot(Robot)0_q         encoder angles [rad], VRML jointId order
///   zmpbot(Robot)0_tau       joint torques [N·m]
///   zmpbot(Robot)0_lfsensor, _rfsensor   Fx Fy Fz Mx My Mz in the sensor frame [N, N·m]
///   zmpbot(Robot)0_WAIST     the true base pose x y z r p y (hrpsys logs it in simulation)
///   sh_qOut                  commanded angles [rad]
///   sh_basePosOut, sh_baseRpyOut   the pattern's base position [m] and RPY [rad]
///   abc_zmpOut               the planned ZMP in the base frame, R_WBᵀ (p_WZmp − p_WB) [m]
///   abc_cogOut               the planned CoM in world [m]
///   abc_contactStates        planned contact of rleg, lleg (hrpsys's end-effector order), 1/0

#include <filesystem>
#include <string>
#include <vector>

#include "sim/simulator.h"
#include "zmpkit/core/diagnostics.h"

namespace zmpkit::sim {

inline constexpr const char* kRobotInstance = "zmpbot(Robot)0";

/// Writes every port file into `dir` (created if needed); returns the file names written, or an
/// empty list after an error to `sink`.
std::vector<std::filesystem::path> WriteHrpsysLog(const SimResult& result, const std::filesystem::path& dir,
                                                   const std::string& base, DiagnosticSink& sink);

}  // namespace zmpkit::sim
