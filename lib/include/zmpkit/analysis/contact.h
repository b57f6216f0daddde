#pragma once
/// @file
/// Foot contact from a foot's vertical force f_z [N]: a Schmitt trigger (hysteresis) with minimum
/// durations, made offline. A causal trigger only knows that a switch happened after its switch time
/// has passed; here the whole log is known, so every state change is placed at the sample where the
/// force actually crossed, and the touchdown and lift-off instants are interpolated between samples.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "zmpkit/analysis/intervals.h"

namespace zmpkit {

/// Thresholds and minimum durations of contact detection.
struct ContactOptions {
  double on_threshold_N{30.0};   ///< f_z must rise to at least this to make contact
  double off_threshold_N{15.0};  ///< and fall below this to break it (off <= on)
  double min_on_s{0.03};         ///< contact intervals shorter than this are dropped (a bounce)
  double min_off_s{0.03};        ///< gaps shorter than this are bridged (a chatter)
};

/// "" when the options can be used, else a message naming the bad value and what is allowed:
/// both thresholds finite, off_threshold_N <= on_threshold_N (equal means no hysteresis), both
/// durations finite and >= 0. Negative thresholds are allowed (an uncalibrated sensor's offset).
std::string CheckContactOptions(const ContactOptions& options);

/// The contact state of one foot over a trial.
struct ContactDetection {
  std::vector<std::uint8_t> in_contact;   ///< per sample, 1 in contact
  std::vector<SampleInterval> contacts;   ///< maximal runs of in_contact, in order
  std::size_t dropped_short_contacts{0};  ///< how many on-intervals min_on_s removed
  std::size_t bridged_short_gaps{0};      ///< how many off-gaps min_off_s filled
  std::size_t unknown_samples{0};         ///< samples with a non-finite f_z
};

/// Detects contact from `fz` sampled at times `t` (strictly increasing, same length as `fz`).
///
/// 1. Hysteresis. The state turns on at a sample with fz >= on_threshold_N, stays on while
///    fz >= off_threshold_N and turns off at the first sample with fz < off_threshold_N. A
///    non-finite f_z (NaN where masked) keeps the previous state and is counted in unknown_samples.
///    The initial state is off unless the first finite sample is >= on_threshold_N; samples before
///    the first finite one take that initial state (offline, we may look ahead). All-NaN: all off.
/// 2. Bridging. Each off-gap between two contacts whose duration t[gap.end] - t[gap.begin] is
///    strictly less than min_off_s becomes contact. gap.begin is the lift-off sample and gap.end the
///    next touchdown sample, so the duration is the time from the one state change to the other at
///    sample resolution (the number of samples times the period for a uniform time base).
/// 3. Dropping. Each contact [begin, end) with end < size whose duration t[end] - t[begin] is
///    strictly less than min_on_s becomes off.
///
/// Only intervals bounded on both sides by the other state are judged by their duration: a contact
/// or gap touching the trial's first or last sample is cut by the edge of the log, its true duration
/// is unknown, so it is kept (for the same reason ContactEvents makes no event at the edges).
///
/// Bridge first, then drop: chatter at the threshold during a real stance splits it into pieces
/// that can each be shorter than min_on_s. Dropping first would delete the stance piece by piece
/// and make one long false gap; bridging first rebuilds the stance, so only isolated short contacts
/// (bounces) are left to drop. Dropping only merges gaps into longer ones, so after both passes every
/// interior gap lasts at least min_off_s and every interior contact at least min_on_s.
///
/// The options must pass CheckContactOptions and the lengths must match: both are the caller's
/// duty (violations throw InternalError, they are bugs, not bad input).
ContactDetection DetectContact(std::span<const double> t, std::span<const double> fz, const ContactOptions& options);

/// What happened to a foot at a contact event.
enum class ContactEventKind { kTouchdown, kLiftoff };

/// One touchdown or lift-off of one foot.
struct ContactEvent {
  ContactEventKind kind;
  std::size_t foot;    ///< the caller's foot index (0 left, 1 right in phases.h)
  std::size_t sample;  ///< the first sample of the new state: a contact's begin, or its end
  double time_s;       ///< the interpolated crossing [s]; NaN when it cannot be located
};

/// The touchdowns and lift-offs of `detection` (the result of DetectContact(t, fz, options)), in
/// time order, with sub-sample times. A touchdown's time is where f_z crossed on_threshold_N, a
/// lift-off's where it crossed off_threshold_N, by linear interpolation between the last finite
/// sample before `sample` (the sample before, unless that one is masked) and `sample` itself; so
/// a touchdown lies in (t[before], t[sample]] and a lift-off in [t[before], t[sample]).
/// A contact already present at sample 0 makes no touchdown and one still present at the last
/// sample makes no lift-off. When the two samples do not bracket the threshold (a detection made
/// from other data or options), time_s is NaN.
std::vector<ContactEvent> ContactEvents(std::span<const double> t, std::span<const double> fz,
                                        const ContactDetection& detection, const ContactOptions& options,
                                        std::size_t foot);

}  // namespace zmpkit
