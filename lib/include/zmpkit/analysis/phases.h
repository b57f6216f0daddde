#pragma once
/// @file
/// Gait phases of a biped from its two feet's contact flags, and steps (swings) from the feet's
/// contact events (contact.h). Left is foot 0, right is foot 1.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "zmpkit/analysis/contact.h"
#include "zmpkit/analysis/intervals.h"

namespace zmpkit {

/// Which feet are on the ground.
enum class Phase : std::uint8_t {
  kFlight,       ///< neither foot
  kSingleLeft,   ///< only the left foot (the right one swings)
  kSingleRight,  ///< only the right foot
  kDouble,       ///< both feet
};

/// "flight", "single_left", "single_right", "double".
std::string_view ToString(Phase phase);

/// The phase of every sample from the two feet's contact flags (nonzero is in contact), which
/// must have the same length.
std::vector<Phase> ClassifyPhases(std::span<const std::uint8_t> left, std::span<const std::uint8_t> right);

/// A maximal run of samples in one phase.
struct PhaseInterval {
  Phase phase;
  SampleInterval samples;
};

/// The maximal runs of equal phase, in order; they cover every sample.
std::vector<PhaseInterval> PhaseIntervals(std::span<const Phase> phases);

/// One swing of one foot, from a lift-off to that foot's next touchdown, with the stance before it.
struct Step {
  std::size_t foot;     ///< the swinging foot
  double liftoff_s;     ///< time of the lift-off that starts the swing [s]
  double touchdown_s;   ///< time of the touchdown that ends it [s]
  SampleInterval swing; ///< [lift-off sample, touchdown sample): the samples the foot is off the ground
  /// [sample of the touchdown before, lift-off sample): the foot's stance that the swing ends. It
  /// begins at sample 0 when the foot was already down when the log began.
  SampleInterval stance_before;
  /// Time of the touchdown that began stance_before [s]; NaN when the foot was already down at the
  /// log's start (that stance's start is not in the log).
  double stance_begin_s;
};

/// The steps in `events`, the events of any number of feet as ContactEvents makes them (all of
/// each foot's events, in any order, mixed). Ordered by lift-off sample, then foot. A swing the log
/// cuts (a lift-off with no later touchdown, a touchdown with no earlier lift-off) is no step.
/// Each foot's events must alternate between touchdown and lift-off at strictly increasing samples
/// (ContactEvents guarantees it; a violation throws InternalError).
std::vector<Step> FindSteps(std::span<const ContactEvent> events);

}  // namespace zmpkit
