#pragma once
// One master time base per trial. Every other stream is put onto the master's stamps explicitly
// (linear for continuous values, unwrapped angles for roll-pitch-yaw, slerp for quaternions, hold
// for discrete ones such as contact flags), and each such resampling is recorded in the
// ImportReport. A master whose steps are not uniform is first replaced by a uniform grid (the
// median step, or ImportOptions::resample_hz), or its stamps shifted onto one when they are within
// ImportOptions::time_jitter_tolerance_s of it. A target stamp that falls in a gap of the source,
// or outside its span, stays missing: a gap is never bridged.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/series.h"
#include "zmpkit/core/trial.h"
#include "zmpkit/io/import_report.h"
#include "zmpkit/io/importer.h"

namespace zmpkit::io {

enum class Interpolation {
  kLinear,      ///< straight lines between samples
  kHold,        ///< the last sample at or before the target (discrete values)
  kAngle,       ///< each component unwrapped (UnwrapAngles), then linear: never across ±π
  kQuaternion,  ///< (w, x, y, z) slerped the short way, signs aligned (SlerpWxyz)
};

/// "linear", "hold", "angle", "slerp", as the report and manifests spell them.
const char* ToString(Interpolation how);

/// The channels read from one file, on that file's own stamps.
struct Stream {
  std::vector<double> t;                ///< strictly increasing [s]
  std::vector<std::int64_t> stamp_ns;   ///< optional original integer stamps
  std::vector<Channel> channels;
  std::vector<Interpolation> interpolation;  ///< one per channel
  FileReport report;

  void Add(Channel channel, Interpolation how) {
    channels.push_back(std::move(channel));
    interpolation.push_back(how);
  }
};

/// The default for a role: hold for flags (planned contacts), angles for base_rpy, slerp for
/// base_quaternion, linear for the rest (joint angles are logged continuous, not wrapped).
Interpolation DefaultInterpolation(Role role);

/// `src` (on stamps `t_src`) sampled at `t_dst`. Steps of the source longer than `max_step` are
/// gaps: targets inside them are masked, as are targets outside the source span. `masked` counts
/// target samples left masked that way.
Series Resample(std::span<const double> t_src, const Series& src, std::span<const double> t_dst,
                Interpolation how, double max_step, std::size_t& masked);

/// The time base of streams[master] and every stream's channels on it (moved out of the
/// streams). File reports are appended to report.files, resamplings to report.resamplings.
struct Assembled {
  TimeBase time;
  std::vector<Channel> channels;
};
/// options.gap_factor, resample_hz and time_jitter_tolerance_s shape the time base; what was done
/// to it goes to report.time_base and a line in report.notes. nullopt, with an error on the
/// master's file, when the time base would have to be resampled onto a grid PlanTimeBase refuses.
std::optional<Assembled> AssembleOnMaster(std::vector<Stream>& streams, std::size_t master,
                                          const ImportOptions& options, ImportReport& report, DiagnosticSink& sink);

/// A resampled grid may hold at most kMaxGridGrowth times the samples the log has at the grid's
/// step (n x median step / grid step), unless it is shorter than kMinGridLimit, and never more
/// than kMaxGridSamples: beyond that the stamps are mostly one gap (a clock jump) or the asked rate
/// is absurd, and the grid would only hold masked samples or exhaust memory.
inline constexpr double kMaxGridGrowth = 16.0;
inline constexpr double kMinGridLimit = 4096.0;
inline constexpr double kMaxGridSamples = 50e6;

/// The time base a trial gets from its master's stamps `t` (see AssembleOnMaster), and what was
/// done in `change` (`note` says it in words; empty when the stamps stay as logged). nullopt, with
/// `error` saying why, for a grid beyond the limits above.
std::optional<std::vector<double>> PlanTimeBase(std::span<const double> t, const ImportOptions& options,
                                                TimeBaseChange& change, std::string& note, std::string& error);

/// Median step of strictly increasing stamps (0 with fewer than two).
double MedianStep(std::span<const double> t);

/// p_W = p_WB + R_WB(rpy) p_B for each sample of a base-frame point series; masked where any
/// input is. Used for hrpsys ZMPs, which are logged relative to the base link.
Series BaseFrameToWorld(const Series& p_B, const Series& p_WB, const Series& rpy_WB);

/// "foot_force:lfsensor" for messages and reports.
std::string ChannelLabel(const ChannelKey& key);

/// Integer nanosecond stamps from seconds, for sources whose stamps are decimal fixed-point.
std::vector<std::int64_t> StampsNs(std::span<const double> t);

}  // namespace zmpkit::io
