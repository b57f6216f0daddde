#pragma once
/// @file
/// Where a ZMP cannot be trusted, as intervals with their cause: a foot's force near zero (the
/// paper's Fig.6 spikes: x = τ/F with F → 0), a CoP or ZMP that jumps faster than a body can move
/// it, a foot's CoP outside its own sole. And a sweep over the force threshold, so a user sees what
/// each threshold costs in masked time and what it leaves through.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "zmpkit/analysis/intervals.h"
#include "zmpkit/analysis/motion.h"
#include "zmpkit/analysis/polygon.h"
#include "zmpkit/analysis/reference_zmp.h"

namespace zmpkit {

struct SpikeOptions {
  double max_speed_mps{2.0};        ///< a ZMP moving faster than this between two samples jumps [m/s]
  double max_outside_sole_m{0.01};  ///< a foot's CoP further than this outside its sole is implausible [m]
};

enum class FlagCause { kNearZeroForce, kJump, kOutsideSole, kOutsideSupport };
std::string_view ToString(FlagCause cause);  // "near_zero_force", "jump", "outside_sole", "outside_support"

struct Flag {
  std::string series;      ///< the series (or foot) flagged: "cop_exact:lfsensor", "zmp_eq4_raw", ...
  FlagCause cause{FlagCause::kJump};
  SampleInterval samples;
  double worst{0.0};       ///< the largest speed [m/s] or distance [m] (kNearZeroForce: the least |F_z| [N])
};

/// Samples where the step to the next sample moves the point faster than max_speed (both samples
/// flagged), merged into intervals.
std::vector<Flag> FlagJumps(std::string_view series, const SeriesRows& p, double dt, double max_speed_mps);

/// Intervals where a foot's force is finite but the foot is out of contact (its CoP masked).
std::vector<Flag> FlagNearZeroForce(std::string_view foot, std::span<const double> fz,
                                    std::span<const std::uint8_t> in_contact);

/// Intervals where a point's signed distance to its sample's polygon (positive inside, NaN where
/// unknown or not checked) is below -tolerance: FlagOutside from distances already at hand (a
/// margin series).
std::vector<Flag> FlagOutsideDistance(std::string_view series, FlagCause cause, std::span<const double> signed_distance,
                                      double tolerance);

/// Intervals where a point lies further than `tolerance` outside a per-sample polygon, on the samples
/// where `use` is set (empty: all). polygons(k) gives sample k's polygon; an empty one skips it.
/// For kOutsideSupport `tolerance` is 0.
template <typename PolygonAt>
std::vector<Flag> FlagOutside(std::string_view series, FlagCause cause, const SeriesRows& p, PolygonAt polygons,
                              double tolerance, std::span<const std::uint8_t> use = {});

/// One row of the force-threshold sweep, for one foot: a plain threshold on F_z (no hysteresis).
struct ThresholdSweepRow {
  double threshold_N{0.0};
  std::size_t masked_samples{0};    ///< samples with F_z below the threshold (or unknown)
  double masked_time_s{0.0};
  double max_cop_speed_mps{0.0};    ///< the fastest Eq.8 CoP step among the samples kept
  std::size_t outside_sole_samples{0};  ///< kept samples whose Eq.8 CoP lies outside the sole (+ tolerance)
};
/// `sole_polygons(k)` gives the foot's sole in world at sample k (may be empty).
template <typename PolygonAt>
std::vector<ThresholdSweepRow> SweepForceThreshold(std::span<const double> fz, const SeriesRows& cop_eq8,
                                                   PolygonAt sole_polygons, std::span<const double> thresholds,
                                                   double dt, double outside_tolerance);
/// The same from the Eq.8 CoP's signed distance to the sole at every sample (positive inside, NaN
/// where the CoP is unknown or the foot has no sole), when the caller has them at hand.
std::vector<ThresholdSweepRow> SweepForceThresholdOfDistances(std::span<const double> fz, const SeriesRows& cop_eq8,
                                                              std::span<const double> sole_signed_distance,
                                                              std::span<const double> thresholds, double dt,
                                                              double outside_tolerance);

}  // namespace zmpkit

#include "zmpkit/analysis/spikes_inl.h"
