#include "zmpkit/analysis/contact.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The raw Schmitt trigger, before any minimum duration.
std::vector<std::uint8_t> Hysteresis(std::span<const double> fz, const ContactOptions& options,
                                     std::size_t& unknown_samples) {
  std::vector<std::uint8_t> state(fz.size(), 0);
  bool on = false;
  for (const double f : fz) {
    if (std::isfinite(f)) {
      on = f >= options.on_threshold_N;  // offline: leading masked samples take the first finite state
      break;
    }
  }
  unknown_samples = 0;
  for (std::size_t i = 0; i < fz.size(); ++i) {
    const double f = fz[i];
    if (!std::isfinite(f)) {
      ++unknown_samples;
    } else if (on) {
      on = f >= options.off_threshold_N;
    } else {
      on = f >= options.on_threshold_N;
    }
    state[i] = on ? 1 : 0;
  }
  return state;
}

void Fill(std::vector<std::uint8_t>& flags, SampleInterval interval, std::uint8_t value) {
  for (std::size_t i = interval.begin; i < interval.end; ++i) flags[i] = value;
}

/// Fills the gaps between consecutive contacts that last less than min_off_s; returns how many.
std::size_t BridgeShortGaps(std::span<const double> t, double min_off_s, std::vector<std::uint8_t>& in_contact) {
  const std::vector<SampleInterval> contacts = RunsOf(in_contact);
  std::size_t bridged = 0;
  for (std::size_t c = 1; c < contacts.size(); ++c) {
    const SampleInterval gap{contacts[c - 1].end, contacts[c].begin};
    if (t[gap.end] - t[gap.begin] < min_off_s) {
      Fill(in_contact, gap, 1);
      ++bridged;
    }
  }
  return bridged;
}

/// Clears the contacts off the trial's edges that last less than min_on_s; returns how many.
std::size_t DropShortContacts(std::span<const double> t, double min_on_s, std::vector<std::uint8_t>& in_contact) {
  std::size_t dropped = 0;
  for (const SampleInterval& contact : RunsOf(in_contact)) {
    const bool interior = contact.begin > 0 && contact.end < in_contact.size();
    if (interior && t[contact.end] - t[contact.begin] < min_on_s) {
      Fill(in_contact, contact, 0);
      ++dropped;
    }
  }
  return dropped;
}

/// Where f_z crossed `threshold` on its way into the state that starts at `sample`: interpolated
/// from the last finite sample before. NaN unless that sample and `sample` bracket the threshold
/// the way the trigger would have switched (rising: before < threshold <= at; falling:
/// before >= threshold > at).
double CrossingTime(std::span<const double> t, std::span<const double> fz, std::size_t sample, double threshold,
                    bool rising) {
  std::size_t before = sample;
  while (before > 0 && !std::isfinite(fz[before - 1])) --before;
  if (before == 0) return kNaN;
  --before;
  const double f0 = fz[before];
  const double f1 = fz[sample];
  const bool bracketed = rising ? (f0 < threshold && threshold <= f1) : (f0 >= threshold && threshold > f1);
  if (!bracketed) return kNaN;  // also false for a non-finite f1
  const double fraction = (threshold - f0) / (f1 - f0);
  return t[before] + fraction * (t[sample] - t[before]);
}

}  // namespace

std::string CheckContactOptions(const ContactOptions& options) {
  if (!std::isfinite(options.on_threshold_N)) {
    return fmt::format("on_threshold_N is {}, it must be a finite force [N]", options.on_threshold_N);
  }
  if (!std::isfinite(options.off_threshold_N)) {
    return fmt::format("off_threshold_N is {}, it must be a finite force [N]", options.off_threshold_N);
  }
  if (options.off_threshold_N > options.on_threshold_N) {
    return fmt::format("off_threshold_N ({} N) is above on_threshold_N ({} N), it must be at most equal to it",
                       options.off_threshold_N, options.on_threshold_N);
  }
  if (!std::isfinite(options.min_on_s) || options.min_on_s < 0) {
    return fmt::format("min_on_s is {}, it must be a finite duration >= 0 [s]", options.min_on_s);
  }
  if (!std::isfinite(options.min_off_s) || options.min_off_s < 0) {
    return fmt::format("min_off_s is {}, it must be a finite duration >= 0 [s]", options.min_off_s);
  }
  return {};
}

ContactDetection DetectContact(std::span<const double> t, std::span<const double> fz, const ContactOptions& options) {
  ZMPKIT_DEMAND(t.size() == fz.size());
  ZMPKIT_DEMAND_MSG(CheckContactOptions(options).empty(), CheckContactOptions(options));
  ContactDetection detection;
  detection.in_contact = Hysteresis(fz, options, detection.unknown_samples);
  detection.bridged_short_gaps = BridgeShortGaps(t, options.min_off_s, detection.in_contact);
  detection.dropped_short_contacts = DropShortContacts(t, options.min_on_s, detection.in_contact);
  detection.contacts = RunsOf(detection.in_contact);
  return detection;
}

std::vector<ContactEvent> ContactEvents(std::span<const double> t, std::span<const double> fz,
                                        const ContactDetection& detection, const ContactOptions& options,
                                        std::size_t foot) {
  ZMPKIT_DEMAND(t.size() == fz.size() && detection.in_contact.size() == fz.size());
  ZMPKIT_DEMAND_MSG(CheckContactOptions(options).empty(), CheckContactOptions(options));
  std::vector<ContactEvent> events;
  events.reserve(2 * detection.contacts.size());
  for (const SampleInterval& contact : detection.contacts) {
    ZMPKIT_DEMAND(!contact.empty() && contact.end <= fz.size());
    if (contact.begin > 0) {
      events.push_back({ContactEventKind::kTouchdown, foot, contact.begin,
                        CrossingTime(t, fz, contact.begin, options.on_threshold_N, true)});
    }
    if (contact.end < fz.size()) {
      events.push_back({ContactEventKind::kLiftoff, foot, contact.end,
                        CrossingTime(t, fz, contact.end, options.off_threshold_N, false)});
    }
  }
  return events;
}

}  // namespace zmpkit
