#include "zmpkit/analysis/contact.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> UniformTime(std::size_t n, double dt) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) * dt;
  return t;
}

/// f_z that is `high` on the given sample runs and 0 elsewhere.
std::vector<double> Plateaus(std::size_t n, std::vector<SampleInterval> runs, double high = 100.0) {
  std::vector<double> fz(n, 0.0);
  for (const SampleInterval& run : runs) std::fill(fz.begin() + run.begin, fz.begin() + run.end, high);
  return fz;
}

std::vector<std::uint8_t> FlagsOf(std::size_t n, std::vector<SampleInterval> runs) {
  std::vector<std::uint8_t> flags(n, 0);
  for (const SampleInterval& run : runs) std::fill(flags.begin() + run.begin, flags.begin() + run.end, 1);
  return flags;
}

// --- options ---------------------------------------------------------------------------------------

TEST(CheckContactOptionsTest, AcceptsTheDefaultsAndEqualThresholds) {
  EXPECT_EQ(CheckContactOptions({}), "");
  EXPECT_EQ(CheckContactOptions({.on_threshold_N = 20, .off_threshold_N = 20}), "");
  EXPECT_EQ(CheckContactOptions({.on_threshold_N = -5, .off_threshold_N = -10, .min_on_s = 0, .min_off_s = 0}), "");
}

TEST(CheckContactOptionsTest, RejectsOffAboveOnNamingBoth) {
  const std::string message = CheckContactOptions({.on_threshold_N = 15, .off_threshold_N = 30});
  EXPECT_NE(message.find("off_threshold_N"), std::string::npos) << message;
  EXPECT_NE(message.find("on_threshold_N"), std::string::npos) << message;
}

TEST(CheckContactOptionsTest, RejectsNonFiniteThresholdsAndBadDurations) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(CheckContactOptions({.on_threshold_N = kNaN}).find("on_threshold_N"), std::string::npos);
  EXPECT_NE(CheckContactOptions({.on_threshold_N = inf}).find("on_threshold_N"), std::string::npos);
  EXPECT_NE(CheckContactOptions({.off_threshold_N = kNaN}).find("off_threshold_N"), std::string::npos);
  EXPECT_NE(CheckContactOptions({.off_threshold_N = -inf}).find("off_threshold_N"), std::string::npos);
  EXPECT_NE(CheckContactOptions({.min_on_s = -0.001}).find("min_on_s"), std::string::npos);
  EXPECT_NE(CheckContactOptions({.min_on_s = inf}).find("min_on_s"), std::string::npos);
  EXPECT_NE(CheckContactOptions({.min_off_s = kNaN}).find("min_off_s"), std::string::npos);
  EXPECT_NE(CheckContactOptions({.min_off_s = -1}).find("min_off_s"), std::string::npos);
}

TEST(DetectContactTest, BadOptionsAndMismatchedLengthsAreTheCallersBug) {
  const std::vector<double> t{0, 1};
  const std::vector<double> fz{0, 100};
  EXPECT_THROW(DetectContact(t, fz, {.on_threshold_N = 10, .off_threshold_N = 20}), InternalError);
  EXPECT_THROW(DetectContact(t, std::vector<double>{0}, {}), InternalError);
}

// --- edge cases ------------------------------------------------------------------------------------

TEST(DetectContactTest, EmptyInputGivesNothing) {
  const ContactDetection detection = DetectContact({}, {}, {});
  EXPECT_TRUE(detection.in_contact.empty());
  EXPECT_TRUE(detection.contacts.empty());
  EXPECT_EQ(detection.dropped_short_contacts, 0u);
  EXPECT_EQ(detection.bridged_short_gaps, 0u);
  EXPECT_EQ(detection.unknown_samples, 0u);
  EXPECT_TRUE(ContactEvents({}, {}, detection, {}, 0).empty());
}

TEST(DetectContactTest, OneSample) {
  const std::vector<double> t{0.5};
  const std::vector<double> on{30.0};  // exactly the on threshold: >= makes contact
  ContactDetection detection = DetectContact(t, on, {});
  EXPECT_EQ(detection.in_contact, std::vector<std::uint8_t>{1});
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{0, 1}}));
  EXPECT_TRUE(ContactEvents(t, on, detection, {}, 0).empty());  // both edges of the log

  const std::vector<double> between{29.0};  // >= off but not >= on: starts off
  detection = DetectContact(t, between, {});
  EXPECT_EQ(detection.in_contact, std::vector<std::uint8_t>{0});
  EXPECT_TRUE(detection.contacts.empty());

  const std::vector<double> masked{kNaN};
  detection = DetectContact(t, masked, {});
  EXPECT_EQ(detection.in_contact, std::vector<std::uint8_t>{0});
  EXPECT_EQ(detection.unknown_samples, 1u);
  EXPECT_TRUE(ContactEvents(t, masked, detection, {}, 0).empty());
}

// --- hysteresis and sub-sample events ----------------------------------------------------------------

// A triangle: f_z = 1000 (t - 0.0025) up to 100 N at t = 0.1025, then down at -1000 N/s, floored at
// 0. Sampled every 10 ms, the 30 N crossing is at 0.0325 s (between samples 3 and 4) and the 15 N
// crossing at 0.1875 s (between samples 18 and 19). Sample 3 has 27.5 N (above off, below on: still
// off) and sample 18 has 22.5 N (below on, above off: still on).
TEST(DetectContactTest, TriangleSwitchesWithHysteresisAtTheAnalyticCrossings) {
  const double dt = 0.01;
  const std::vector<double> t = UniformTime(30, dt);
  std::vector<double> fz(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double rise = 1000.0 * (t[i] - 0.0025);
    const double fall = 100.0 - 1000.0 * (t[i] - 0.1025);
    fz[i] = std::max(0.0, t[i] <= 0.1025 ? rise : fall);
  }
  const ContactOptions options{};
  const ContactDetection detection = DetectContact(t, fz, options);
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{4, 19}}));
  EXPECT_EQ(detection.in_contact, FlagsOf(30, {{4, 19}}));
  EXPECT_EQ(detection.dropped_short_contacts, 0u);
  EXPECT_EQ(detection.bridged_short_gaps, 0u);
  EXPECT_EQ(detection.unknown_samples, 0u);

  const std::vector<ContactEvent> events = ContactEvents(t, fz, detection, options, 1);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, ContactEventKind::kTouchdown);
  EXPECT_EQ(events[0].foot, 1u);
  EXPECT_EQ(events[0].sample, 4u);
  EXPECT_NEAR(events[0].time_s, 0.0325, 1e-12);
  EXPECT_EQ(events[1].kind, ContactEventKind::kLiftoff);
  EXPECT_EQ(events[1].foot, 1u);
  EXPECT_EQ(events[1].sample, 19u);
  EXPECT_NEAR(events[1].time_s, 0.1875, 1e-12);
}

TEST(DetectContactTest, EqualThresholdsMeanNoHysteresis) {
  const std::vector<double> t = UniformTime(30, 0.01);
  std::vector<double> fz(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) fz[i] = std::max(0.0, 100.0 - 1000.0 * std::abs(t[i] - 0.1025));
  const ContactOptions options{.on_threshold_N = 30, .off_threshold_N = 30};
  const ContactDetection detection = DetectContact(t, fz, options);
  // 30 N at 0.0325 s rising and at 0.1725 s falling (sample 17 has 32.5 N, 18 has 22.5 N).
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{4, 18}}));
  const std::vector<ContactEvent> events = ContactEvents(t, fz, detection, options, 0);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_NEAR(events[0].time_s, 0.0325, 1e-12);
  EXPECT_NEAR(events[1].time_s, 0.1725, 1e-12);
}

// f_z = 50 + 50 sin(2 pi t): the 30 N touchdowns are at sin = -0.4 rising, the 15 N lift-offs at
// sin = -0.7 falling. Linear interpolation of a curve with |f''| <= M misses a value by at most
// M dt^2 / 8, that is a time by that over the slope at the crossing.
TEST(DetectContactTest, SinusoidEventsMatchTheAnalyticCrossingsWithinTheInterpolationBound) {
  const double dt = 1e-3;
  const double w = 2.0 * std::numbers::pi;
  const std::vector<double> t = UniformTime(3001, dt);  // 0 .. 3 s
  std::vector<double> fz(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) fz[i] = 50.0 + 50.0 * std::sin(w * t[i]);
  const ContactOptions options{};
  const ContactDetection detection = DetectContact(t, fz, options);
  const std::vector<ContactEvent> events = ContactEvents(t, fz, detection, options, 0);

  const double rise_phase = std::asin(-0.4);                    // in (-pi/2, 0)
  const double fall_phase = std::numbers::pi - std::asin(-0.7);  // in (pi, 3 pi / 2)
  const double curvature = 50.0 * w * w;
  // f(0) = 50 N: in contact from the start, so the events are lift-off, touchdown, ... per cycle.
  std::vector<std::pair<ContactEventKind, double>> expected;
  for (int cycle = 0; cycle < 3; ++cycle) {
    expected.push_back({ContactEventKind::kLiftoff, (fall_phase + w * cycle) / w});
    expected.push_back({ContactEventKind::kTouchdown, (rise_phase + w * (cycle + 1)) / w});
  }
  ASSERT_EQ(events.size(), expected.size());
  for (std::size_t e = 0; e < events.size(); ++e) {
    const auto [kind, time] = expected[e];
    const double slope = std::abs(50.0 * w * std::cos(w * time));
    const double bound = curvature * dt * dt / 8.0 / slope;
    EXPECT_EQ(events[e].kind, kind) << e;
    EXPECT_NEAR(events[e].time_s, time, bound) << e;
    EXPECT_LT(bound, 2e-6);  // the bound itself is tight enough to mean something
    // The new state starts at the first sample after the crossing.
    EXPECT_EQ(events[e].sample, static_cast<std::size_t>(std::ceil(time / dt))) << e;
  }
  // Contact from the start to the first lift-off, two full stances, and one still on at the end.
  ASSERT_EQ(detection.contacts.size(), 4u);
  EXPECT_EQ(detection.contacts.front().begin, 0u);
  EXPECT_EQ(detection.contacts.back().end, t.size());
}

// --- minimum durations -----------------------------------------------------------------------------

TEST(DetectContactTest, ChatterAtTheThresholdIsBridged) {
  // 1 kHz. A stance on [100, 300) whose force chatters 14 N / 31 N on [150, 160): the trigger drops
  // at each 14 N sample and rises at each 31 N sample, making 1 ms gaps at 150, 152, 154, 156, 158.
  const std::vector<double> t = UniformTime(400, 1e-3);
  std::vector<double> fz = Plateaus(400, {{100, 300}});
  for (std::size_t i = 150; i < 160; ++i) fz[i] = (i % 2 == 0) ? 14.0 : 31.0;
  ContactDetection detection = DetectContact(t, fz, {});
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{100, 300}}));
  EXPECT_EQ(detection.bridged_short_gaps, 5u);
  EXPECT_EQ(detection.dropped_short_contacts, 0u);

  // Without bridging the chatter is visible, which shows the counter counts real gaps.
  detection = DetectContact(t, fz, {.min_on_s = 0, .min_off_s = 0});
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{100, 150}, {151, 152}, {153, 154}, {155, 156},
                                                             {157, 158}, {159, 300}}));
  EXPECT_EQ(detection.bridged_short_gaps, 0u);
}

TEST(DetectContactTest, ForceBetweenTheThresholdsNeverToggles) {
  const std::vector<double> t = UniformTime(400, 1e-3);
  std::vector<double> fz = Plateaus(400, {{100, 300}});
  for (std::size_t i = 150; i < 200; ++i) fz[i] = (i % 2 == 0) ? 16.0 : 29.0;
  const ContactDetection detection = DetectContact(t, fz, {.min_on_s = 0, .min_off_s = 0});
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{100, 300}}));
}

TEST(DetectContactTest, ABounceIsDropped) {
  // A 10 ms bounce on [50, 60) and a 100 ms stance on [200, 300), at 1 kHz.
  const std::vector<double> t = UniformTime(400, 1e-3);
  const std::vector<double> fz = Plateaus(400, {{50, 60}, {200, 300}});
  const ContactDetection detection = DetectContact(t, fz, {});
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{200, 300}}));
  EXPECT_EQ(detection.in_contact, FlagsOf(400, {{200, 300}}));
  EXPECT_EQ(detection.dropped_short_contacts, 1u);
  EXPECT_EQ(detection.bridged_short_gaps, 0u);
  const std::vector<ContactEvent> events = ContactEvents(t, fz, detection, {}, 0);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].sample, 200u);
  EXPECT_EQ(events[1].sample, 300u);
}

TEST(DetectContactTest, BridgingBeforeDroppingKeepsAChatteringStance) {
  // A 100 ms stance on [100, 200) cut by 2 ms dips at 120, 140, 160, 180: every piece lasts 18 or
  // 20 ms, under min_on_s = 30 ms. Dropping first would erase the stance; bridging first keeps it.
  const std::vector<double> t = UniformTime(300, 1e-3);
  std::vector<double> fz = Plateaus(300, {{100, 200}});
  for (const std::size_t dip : {120u, 140u, 160u, 180u}) fz[dip] = fz[dip + 1] = 0.0;
  const ContactDetection detection = DetectContact(t, fz, {});
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{100, 200}}));
  EXPECT_EQ(detection.bridged_short_gaps, 4u);
  EXPECT_EQ(detection.dropped_short_contacts, 0u);
}

TEST(DetectContactTest, DurationsAreStrictlyShorterThanTheMinimumByTimeOfTheBoundarySamples) {
  // dt = 0.25 s (exact in binary), minimums 0.5 s: a 1-sample interval (0.25 s) is short, a 2-sample
  // one (exactly 0.5 s) is not.
  const std::vector<double> t = UniformTime(21, 0.25);
  const ContactOptions options{.min_on_s = 0.5, .min_off_s = 0.5};
  // Contacts [2, 6), [7, 10) (gap of 1 sample: bridged), [12, 14) (gap of 2: kept; 2 samples:
  // kept), [17, 18) (1 sample between gaps of 3 and 2: dropped), [20, 21) (1 sample, but cut by
  // the end of the log: kept).
  const std::vector<double> fz = Plateaus(21, {{2, 6}, {7, 10}, {12, 14}, {17, 18}, {20, 21}});
  const ContactDetection detection = DetectContact(t, fz, options);
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{2, 10}, {12, 14}, {20, 21}}));
  EXPECT_EQ(detection.bridged_short_gaps, 1u);
  EXPECT_EQ(detection.dropped_short_contacts, 1u);
}

TEST(DetectContactTest, IntervalsCutByTheLogsEdgesAreKept) {
  // A 2 ms contact at the start, a 1 ms gap at the start of another log, a 2 ms contact at the end.
  const std::vector<double> t = UniformTime(100, 1e-3);
  ContactDetection detection = DetectContact(t, Plateaus(100, {{0, 2}, {98, 100}}), {});
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{0, 2}, {98, 100}}));
  EXPECT_EQ(detection.dropped_short_contacts, 0u);
  detection = DetectContact(t, Plateaus(100, {{1, 60}}), {});
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{1, 60}}));  // gap [0, 1) not bridged
  EXPECT_EQ(detection.bridged_short_gaps, 0u);
}

TEST(DetectContactTest, ADroppedBounceMergesGapsThatAreNotBridgedAgain) {
  // Stances [0, 100) and [200, 300) with a 5 ms bounce at [150, 155): the bounce is dropped, the
  // gap becomes [100, 200), and the two stances stay apart.
  const std::vector<double> t = UniformTime(300, 1e-3);
  const ContactDetection detection = DetectContact(t, Plateaus(300, {{0, 100}, {150, 155}, {200, 300}}), {});
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{0, 100}, {200, 300}}));
  EXPECT_EQ(detection.dropped_short_contacts, 1u);
  EXPECT_EQ(detection.bridged_short_gaps, 0u);
}

// --- masked force ----------------------------------------------------------------------------------

TEST(DetectContactTest, MaskedSamplesHoldTheStateAndAreCounted) {
  const std::vector<double> t = UniformTime(300, 1e-3);
  std::vector<double> fz = Plateaus(300, {{100, 200}});
  for (std::size_t i = 140; i < 150; ++i) fz[i] = kNaN;  // inside the stance: stays on
  for (std::size_t i = 240; i < 245; ++i) fz[i] = kNaN;  // inside the gap: stays off
  fz[260] = std::numeric_limits<double>::infinity();     // not a force either
  const ContactDetection detection = DetectContact(t, fz, {});
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{100, 200}}));
  EXPECT_EQ(detection.unknown_samples, 16u);
  EXPECT_EQ(detection.bridged_short_gaps, 0u);
}

TEST(DetectContactTest, LeadingMaskedSamplesTakeTheFirstFiniteState) {
  const std::vector<double> t = UniformTime(6, 0.1);
  ContactDetection detection = DetectContact(t, std::vector<double>{kNaN, kNaN, 40, 40, 40, 40}, {});
  EXPECT_EQ(detection.in_contact, (std::vector<std::uint8_t>{1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(detection.unknown_samples, 2u);
  detection = DetectContact(t, std::vector<double>{kNaN, kNaN, 20, 40, 40, 40}, {.min_on_s = 0});
  EXPECT_EQ(detection.in_contact, (std::vector<std::uint8_t>{0, 0, 0, 1, 1, 1}));
  detection = DetectContact(t, std::vector<double>(6, kNaN), {});
  EXPECT_EQ(detection.in_contact, std::vector<std::uint8_t>(6, 0));
  EXPECT_TRUE(detection.contacts.empty());
  EXPECT_EQ(detection.unknown_samples, 6u);
}

TEST(ContactEventsTest, CrossingsInterpolateOverMaskedSamples) {
  // dt = 0.1 s. 0 N at sample 0, masked 1-2, 60 N at 3: 30 N is reached half way, at 0.15 s.
  // 60 N at 6, masked 7, 0 N at 8: 15 N at three quarters of the way, at 0.75 s.
  const std::vector<double> t = UniformTime(10, 0.1);
  const std::vector<double> fz{0, kNaN, kNaN, 60, 60, 60, 60, kNaN, 0, 0};
  const ContactOptions options{.min_on_s = 0, .min_off_s = 0};
  const ContactDetection detection = DetectContact(t, fz, options);
  EXPECT_EQ(detection.contacts, (std::vector<SampleInterval>{{3, 8}}));
  EXPECT_EQ(detection.unknown_samples, 3u);
  const std::vector<ContactEvent> events = ContactEvents(t, fz, detection, options, 0);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].sample, 3u);
  EXPECT_NEAR(events[0].time_s, 0.15, 1e-12);
  EXPECT_EQ(events[1].sample, 8u);
  EXPECT_NEAR(events[1].time_s, 0.75, 1e-12);
}

TEST(ContactEventsTest, ACrossingThatTheForceDoesNotShowIsNaN) {
  // A detection from elsewhere (say a plan) claims contact on [2, 4) while f_z is flat 50 N.
  const std::vector<double> t = UniformTime(6, 0.1);
  const std::vector<double> fz(6, 50.0);
  ContactDetection detection;
  detection.in_contact = FlagsOf(6, {{2, 4}});
  detection.contacts = {{2, 4}};
  const std::vector<ContactEvent> events = ContactEvents(t, fz, detection, {}, 0);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, ContactEventKind::kTouchdown);
  EXPECT_TRUE(std::isnan(events[0].time_s));
  EXPECT_EQ(events[1].kind, ContactEventKind::kLiftoff);
  EXPECT_TRUE(std::isnan(events[1].time_s));
}

// --- invariants on an irregular signal -------------------------------------------------------------

TEST(DetectContactTest, InvariantsHoldOnAnIrregularSignal) {
  // A deterministic pseudo-random walk of f_z around the thresholds with masked stretches, on a
  // jittered time base.
  std::uint64_t state = 12345;
  auto next = [&state]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;  // [0, 1)
  };
  const std::size_t n = 5000;
  std::vector<double> t(n), fz(n);
  double time = 0.0, force = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    time += 0.0005 + 0.001 * next();
    force = std::clamp(force + 12.0 * (next() - 0.5), -10.0, 60.0);
    t[i] = time;
    fz[i] = next() < 0.02 ? kNaN : force;
  }
  const ContactOptions options{};
  const ContactDetection detection = DetectContact(t, fz, options);
  EXPECT_EQ(detection.contacts, RunsOf(detection.in_contact));
  EXPECT_EQ(detection.unknown_samples, static_cast<std::size_t>(std::count_if(fz.begin(), fz.end(), [](double f) {
              return std::isnan(f);
            })));
  EXPECT_GT(detection.contacts.size(), 5u);  // the signal is rich enough to test something
  EXPECT_GT(detection.bridged_short_gaps, 0u);
  EXPECT_GT(detection.dropped_short_contacts, 0u);
  for (std::size_t c = 0; c < detection.contacts.size(); ++c) {
    const SampleInterval contact = detection.contacts[c];
    if (contact.begin > 0 && contact.end < n) {
      EXPECT_GE(t[contact.end] - t[contact.begin], options.min_on_s);
    }
    if (c > 0) {
      EXPECT_GE(t[contact.begin] - t[detection.contacts[c - 1].end], options.min_off_s);
    }
  }
  const std::vector<ContactEvent> events = ContactEvents(t, fz, detection, options, 0);
  for (std::size_t e = 0; e < events.size(); ++e) {
    const ContactEvent& event = events[e];
    if (e > 0) {
      EXPECT_NE(event.kind, events[e - 1].kind);
      EXPECT_GT(event.time_s, events[e - 1].time_s);
    }
    ASSERT_TRUE(std::isfinite(event.time_s)) << e;
    ASSERT_TRUE(std::isfinite(fz[event.sample])) << e;  // states change only at a measured force
    std::size_t before = event.sample - 1;
    while (before > 0 && std::isnan(fz[before])) --before;
    EXPECT_GE(event.time_s, t[before]);
    EXPECT_LE(event.time_s, t[event.sample]);
    if (event.kind == ContactEventKind::kTouchdown) {
      EXPECT_GE(fz[event.sample], options.on_threshold_N);
    } else {
      EXPECT_LT(fz[event.sample], options.off_threshold_N);
      EXPECT_LT(event.time_s, t[event.sample]);
    }
  }
}

}  // namespace
}  // namespace zmpkit
