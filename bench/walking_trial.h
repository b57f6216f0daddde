#pragma once
// A synthetic walking-like trial of a robot model for the benchmarks: every joint swings, the base
// moves forward, the feet take turns carrying the robot (each foot's load goes to zero for 0.4 s of
// every 1 s cycle, so contact, phases and flags all have work), with sensor noise. The same recipe as
// bench/analysis_bench.cpp's (which keeps its own copy while the analysis benchmark is being tuned).

#include <memory>
#include <optional>

#include "zmpkit/core/trial.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::bench {

/// `seconds` of it at `rate_hz`, with foot wrenches for every force/torque sensor of `model`;
/// nullopt when the builder refuses it.
std::optional<Trial> MakeWalkingTrial(const std::shared_ptr<const RobotModel>& model, double seconds, double rate_hz);

}  // namespace zmpkit::bench
