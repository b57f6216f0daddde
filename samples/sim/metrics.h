#pragma once
/// @file
/// The numbers the sample trials must show (issue #3): no fall, the feet's advance, the ZMP
/// tracking error from the ground-truth CoP, and the summed sensor Fz in quiet stance.

#include "sim/simulator.h"

namespace zmpkit::sim {

struct TrialMetrics {
  double min_base_height{0.0};   ///< lowest true base (WAIST) height over the run [m]
  /// How far each ankle moved forward (x), start to end [m].
  std::array<double, kSides> advance{};
  /// RMS over the walk (from the first step's start to the end) of the true net CoP minus the
  /// planned ZMP: per axis and of the horizontal distance [m].
  double rms_zmp_x{0.0}, rms_zmp_y{0.0}, rms_zmp{0.0};
  std::size_t rms_samples{0};
  /// Quiet stance (the last 0.5 s of the initial stance): mean summed sensor Fz, and its ratio
  /// to m·g.
  double quiet_sensor_fz{0.0};
  double quiet_fz_ratio{0.0};
  /// The least force either foot's sensor read while the plan had it in contact: the paper's
  /// near-zero force on the unloading foot at support changes [N].
  double min_planned_contact_fz{0.0};
};

TrialMetrics ComputeMetrics(const SimResult& result);

}  // namespace zmpkit::sim
