#pragma once
/// @file
/// Sample intervals: the one currency of events, phases and flags. An interval is the half-open
/// range of sample indices [begin, end) on a trial's time base, so adjacent intervals touch
/// without overlapping and an interval's length is end - begin samples.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace zmpkit {

struct SampleInterval {
  std::size_t begin{0};  ///< first sample inside
  std::size_t end{0};    ///< first sample after
  std::size_t size() const { return end - begin; }
  bool empty() const { return end <= begin; }
  auto operator<=>(const SampleInterval&) const = default;
};

/// The maximal runs of samples where `flags[i] != 0`, in order.
std::vector<SampleInterval> RunsOf(std::span<const std::uint8_t> flags);

/// How many samples the intervals cover (they must not overlap).
std::size_t CoveredSamples(std::span<const SampleInterval> intervals);

}  // namespace zmpkit
