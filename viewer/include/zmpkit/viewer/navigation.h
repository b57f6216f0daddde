#pragma once
/// @file
/// Where the viewer's cursor can go in one analysed trial: by samples, to the feet's contact events,
/// to the flagged intervals (masked samples and the analysis's spike flags), to a time. Pure: no
/// drawing, no window, so every key's landing place is tested without X.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "zmpkit/analysis/analysis.h"

namespace zmpkit::viewer {

/// A contact event at a sample: "touchdown lfsensor (left)".
struct EventMark {
  std::size_t sample{0};
  std::string what;
};

/// An interval the next-flag key visits: samples where something is unknown or untrustworthy.
struct FlaggedInterval {
  SampleInterval samples;
  /// "masked: f_z lfsensor", "masked: motion" (base pose or a joint unknown), or a flag of the
  /// analysis: "near_zero_force cop_exact:lfsensor", "jump zmp_eq4_raw", ...
  std::string what;
};

/// Every masked interval of `analysis` (a foot's f_z unknown; the motion unknown) and every flag,
/// ordered by first sample, then by name.
std::vector<FlaggedInterval> FlaggedIntervals(const ZmpAnalysis& analysis);

class Navigation {
 public:
  /// @pre the analysis has at least one sample; it outlives this object.
  explicit Navigation(const ZmpAnalysis& analysis);

  std::size_t size() const { return t_.size(); }
  double TimeOf(std::size_t k) const { return t_[k]; }

  /// k moved by `delta` samples, held within the trial.
  std::size_t Step(std::size_t k, long delta) const;
  /// The first event sample after k (before k); nullopt when there is none.
  std::optional<std::size_t> NextEvent(std::size_t k) const;
  std::optional<std::size_t> PreviousEvent(std::size_t k) const;
  /// The first sample of the next flagged interval starting after k (the last one starting before
  /// k): each key press lands on the next interval's start in turn; intervals starting at the same
  /// sample are one landing place.
  std::optional<std::size_t> NextFlag(std::size_t k) const;
  std::optional<std::size_t> PreviousFlag(std::size_t k) const;
  /// The sample nearest `time` (the earlier one on a tie); nullopt when `time` is not finite or lies
  /// more than half a sample step outside the trial.
  std::optional<std::size_t> SampleAt(double time) const;

  const std::vector<EventMark>& events() const { return events_; }
  const std::vector<FlaggedInterval>& flagged() const { return flagged_; }
  /// The distinct first samples of the flagged intervals, ascending (the next-flag key's stops).
  const std::vector<std::size_t>& flag_starts() const { return flag_starts_; }
  /// The flagged intervals that hold sample k.
  std::vector<const FlaggedInterval*> FlagsAt(std::size_t k) const;

 private:
  std::vector<double> t_;
  std::vector<EventMark> events_;           // by sample
  std::vector<std::size_t> event_samples_;  // distinct, ascending
  std::vector<FlaggedInterval> flagged_;
  std::vector<std::size_t> flag_starts_;
};

}  // namespace zmpkit::viewer
