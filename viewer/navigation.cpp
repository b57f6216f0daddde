// The viewer's cursor moves (navigation.h).
#include "zmpkit/viewer/navigation.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <fmt/format.h>

#include "zmpkit/core/assert.h"

namespace zmpkit::viewer {
namespace {

std::string FootLabel(const FootAnalysis& foot) {
  return fmt::format("{} ({})", foot.geometry.sensor, foot.geometry.left ? "left" : "right");
}

void AddRuns(const std::vector<std::uint8_t>& mask, const std::string& what, std::vector<FlaggedInterval>& out) {
  for (const SampleInterval& run : RunsOf(mask)) out.push_back({run, what});
}

// Sorted distinct values of `samples`.
std::vector<std::size_t> Distinct(std::vector<std::size_t> samples) {
  std::sort(samples.begin(), samples.end());
  samples.erase(std::unique(samples.begin(), samples.end()), samples.end());
  return samples;
}

std::optional<std::size_t> After(const std::vector<std::size_t>& sorted, std::size_t k) {
  const auto it = std::upper_bound(sorted.begin(), sorted.end(), k);
  if (it == sorted.end()) return std::nullopt;
  return *it;
}

std::optional<std::size_t> Before(const std::vector<std::size_t>& sorted, std::size_t k) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), k);
  if (it == sorted.begin()) return std::nullopt;
  return *(it - 1);
}

}  // namespace

std::vector<FlaggedInterval> FlaggedIntervals(const ZmpAnalysis& a) {
  const std::size_t n = a.t.size();
  std::vector<FlaggedInterval> out;
  for (const FootAnalysis& foot : a.feet) {
    if (foot.fz.size() != n) continue;
    std::vector<std::uint8_t> unknown(n, 0);
    for (std::size_t k = 0; k < n; ++k) unknown[k] = std::isnan(foot.fz[k]) ? 1 : 0;
    AddRuns(unknown, "masked: f_z " + FootLabel(foot), out);
  }
  if (a.motion.valid.size() == n) {
    std::vector<std::uint8_t> unknown(n, 0);
    for (std::size_t k = 0; k < n; ++k) unknown[k] = a.motion.valid[k] == 0 ? 1 : 0;
    AddRuns(unknown, "masked: motion (base pose or a joint unknown)", out);
  }
  for (const Flag& flag : a.flags) {
    if (flag.samples.empty()) continue;
    out.push_back({flag.samples, fmt::format("{} {}", ToString(flag.cause), flag.series)});
  }
  std::sort(out.begin(), out.end(), [](const FlaggedInterval& l, const FlaggedInterval& r) {
    return std::tie(l.samples.begin, l.samples.end, l.what) < std::tie(r.samples.begin, r.samples.end, r.what);
  });
  return out;
}

Navigation::Navigation(const ZmpAnalysis& a) : t_(a.t), flagged_(FlaggedIntervals(a)) {
  ZMPKIT_DEMAND_MSG(!t_.empty(), "the viewer needs at least one sample");
  for (const FootAnalysis& foot : a.feet) {
    for (const ContactEvent& event : foot.events) {
      if (event.sample >= t_.size()) continue;
      events_.push_back({event.sample, fmt::format("{} {}", event.kind == ContactEventKind::kTouchdown ? "touchdown" : "lift-off",
                                                   FootLabel(foot))});
    }
  }
  std::stable_sort(events_.begin(), events_.end(),
                   [](const EventMark& l, const EventMark& r) { return l.sample < r.sample; });
  std::vector<std::size_t> samples;
  for (const EventMark& event : events_) samples.push_back(event.sample);
  event_samples_ = Distinct(std::move(samples));
  samples.clear();
  for (const FlaggedInterval& interval : flagged_) samples.push_back(interval.samples.begin);
  flag_starts_ = Distinct(std::move(samples));
}

std::size_t Navigation::Step(std::size_t k, long delta) const {
  const long last = static_cast<long>(t_.size()) - 1;
  return static_cast<std::size_t>(std::clamp(static_cast<long>(k) + delta, 0L, last));
}

std::optional<std::size_t> Navigation::NextEvent(std::size_t k) const { return After(event_samples_, k); }
std::optional<std::size_t> Navigation::PreviousEvent(std::size_t k) const { return Before(event_samples_, k); }
std::optional<std::size_t> Navigation::NextFlag(std::size_t k) const { return After(flag_starts_, k); }
std::optional<std::size_t> Navigation::PreviousFlag(std::size_t k) const { return Before(flag_starts_, k); }

std::optional<std::size_t> Navigation::SampleAt(double time) const {
  if (!std::isfinite(time)) return std::nullopt;
  // Half a step of slack at either end (the step of a one-sample trial is unknown: exactly t[0]).
  const double half = t_.size() > 1 ? 0.5 * (t_[1] - t_[0]) : 0.0;
  if (time < t_.front() - half || time > t_.back() + half) return std::nullopt;
  const auto next = static_cast<std::size_t>(std::lower_bound(t_.begin(), t_.end(), time) - t_.begin());
  if (next == 0) return 0;
  if (next == t_.size()) return t_.size() - 1;
  return time - t_[next - 1] <= t_[next] - time ? next - 1 : next;
}

std::vector<const FlaggedInterval*> Navigation::FlagsAt(std::size_t k) const {
  std::vector<const FlaggedInterval*> active;
  for (const FlaggedInterval& interval : flagged_) {
    if (interval.samples.begin > k) break;  // ordered by first sample
    if (k < interval.samples.end) active.push_back(&interval);
  }
  return active;
}

}  // namespace zmpkit::viewer
