#include "zmpkit/analysis/intervals.h"

namespace zmpkit {

std::vector<SampleInterval> RunsOf(std::span<const std::uint8_t> flags) {
  std::vector<SampleInterval> runs;
  std::size_t i = 0;
  while (i < flags.size()) {
    if (flags[i] == 0) {
      ++i;
      continue;
    }
    const std::size_t begin = i;
    while (i < flags.size() && flags[i] != 0) ++i;
    runs.push_back({begin, i});
  }
  return runs;
}

std::size_t CoveredSamples(std::span<const SampleInterval> intervals) {
  std::size_t total = 0;
  for (const SampleInterval& interval : intervals) total += interval.size();
  return total;
}

}  // namespace zmpkit
