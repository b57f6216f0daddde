#include "zmpkit/analysis/phases.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "zmpkit/analysis/contact.h"
#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(PhaseTest, Names) {
  EXPECT_EQ(ToString(Phase::kFlight), "flight");
  EXPECT_EQ(ToString(Phase::kSingleLeft), "single_left");
  EXPECT_EQ(ToString(Phase::kSingleRight), "single_right");
  EXPECT_EQ(ToString(Phase::kDouble), "double");
}

TEST(ClassifyPhasesTest, TruthTableWithAnyNonzeroFlagInContact) {
  const std::vector<std::uint8_t> left{0, 1, 0, 1, 7};
  const std::vector<std::uint8_t> right{0, 0, 1, 1, 255};
  EXPECT_EQ(ClassifyPhases(left, right), (std::vector<Phase>{Phase::kFlight, Phase::kSingleLeft, Phase::kSingleRight,
                                                             Phase::kDouble, Phase::kDouble}));
}

TEST(ClassifyPhasesTest, EmptyAndMismatchedInputs) {
  EXPECT_TRUE(ClassifyPhases({}, {}).empty());
  EXPECT_TRUE(PhaseIntervals({}).empty());
  const std::vector<std::uint8_t> one{1};
  const std::vector<std::uint8_t> two{1, 0};
  EXPECT_THROW(ClassifyPhases(one, two), InternalError);
}

TEST(PhaseIntervalsTest, OneSampleAndMaximalRuns) {
  const std::vector<Phase> single{Phase::kDouble};
  const std::vector<PhaseInterval> one = PhaseIntervals(single);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].phase, Phase::kDouble);
  EXPECT_EQ(one[0].samples, (SampleInterval{0, 1}));

  const std::vector<Phase> phases{Phase::kFlight, Phase::kFlight, Phase::kSingleLeft, Phase::kFlight};
  const std::vector<PhaseInterval> runs = PhaseIntervals(phases);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].phase, Phase::kFlight);
  EXPECT_EQ(runs[0].samples, (SampleInterval{0, 2}));
  EXPECT_EQ(runs[1].phase, Phase::kSingleLeft);
  EXPECT_EQ(runs[1].samples, (SampleInterval{2, 3}));
  EXPECT_EQ(runs[2].phase, Phase::kFlight);
  EXPECT_EQ(runs[2].samples, (SampleInterval{3, 4}));
}

// --- a synthetic walk from force to steps ------------------------------------------------------------

/// One stance of a foot: touchdown and lift-off are the instants f_z crosses the on and off
/// thresholds of the default options; NaN touchdown means down since before the log.
struct Stance {
  double touchdown_s;
  double liftoff_s;
};

constexpr double kSlope = 20000.0;  // [N/s]: ramps of 20 ms to the 400 N plateau
constexpr double kPlateau = 400.0;

/// Trapezoids through the thresholds: f_z = on + slope (t - touchdown) on the way up and
/// off + slope (liftoff - t) on the way down, so linear interpolation between two samples of a ramp
/// finds the crossing exactly.
std::vector<double> StanceForce(const std::vector<double>& t, const std::vector<Stance>& stances) {
  const ContactOptions options{};
  std::vector<double> fz(t.size(), 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (const Stance& stance : stances) {
      const double up = std::isnan(stance.touchdown_s) ? kPlateau
                                                       : options.on_threshold_N + kSlope * (t[i] - stance.touchdown_s);
      const double down = options.off_threshold_N + kSlope * (stance.liftoff_s - t[i]);
      fz[i] = std::max(fz[i], std::clamp(std::min(up, down), 0.0, kPlateau));
    }
  }
  return fz;
}

// 1 kHz for 1.4 s. Every event is 0.4 ms after a sample, so its state starts at the next sample.
//   left  down from the start to 0.3004, 0.6004-0.9004, 1.2004-1.3004
//   right                                0.2004-0.7004, 0.8004-1.1004
class SyntheticWalkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    t.resize(1400);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) * 1e-3;
    left_fz = StanceForce(t, {{kNaN, 0.3004}, {0.6004, 0.9004}, {1.2004, 1.3004}});
    right_fz = StanceForce(t, {{0.2004, 0.7004}, {0.8004, 1.1004}});
    left = DetectContact(t, left_fz, options);
    right = DetectContact(t, right_fz, options);
  }
  ContactOptions options{};
  std::vector<double> t, left_fz, right_fz;
  ContactDetection left, right;
};

TEST_F(SyntheticWalkTest, ContactsStartAtTheFirstSampleAfterEachCrossing) {
  EXPECT_EQ(left.contacts, (std::vector<SampleInterval>{{0, 301}, {601, 901}, {1201, 1301}}));
  EXPECT_EQ(right.contacts, (std::vector<SampleInterval>{{201, 701}, {801, 1101}}));
  EXPECT_EQ(left.dropped_short_contacts + left.bridged_short_gaps + left.unknown_samples, 0u);
  EXPECT_EQ(right.dropped_short_contacts + right.bridged_short_gaps + right.unknown_samples, 0u);
}

TEST_F(SyntheticWalkTest, PhasesHaveExactBoundaries) {
  const std::vector<Phase> phases = ClassifyPhases(left.in_contact, right.in_contact);
  ASSERT_EQ(phases.size(), t.size());
  const std::vector<PhaseInterval> intervals = PhaseIntervals(phases);
  const std::vector<PhaseInterval> expected{
      {Phase::kSingleLeft, {0, 201}},    {Phase::kDouble, {201, 301}},      {Phase::kSingleRight, {301, 601}},
      {Phase::kDouble, {601, 701}},      {Phase::kSingleLeft, {701, 801}},  {Phase::kDouble, {801, 901}},
      {Phase::kSingleRight, {901, 1101}}, {Phase::kFlight, {1101, 1201}},   {Phase::kSingleLeft, {1201, 1301}},
      {Phase::kFlight, {1301, 1400}},
  };
  ASSERT_EQ(intervals.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(intervals[k].phase, expected[k].phase) << k << " " << ToString(intervals[k].phase);
    EXPECT_EQ(intervals[k].samples, expected[k].samples) << k;
  }
}

TEST_F(SyntheticWalkTest, StepsFromTheEventsOfBothFeet) {
  std::vector<ContactEvent> events = ContactEvents(t, left_fz, left, options, 0);
  const std::vector<ContactEvent> right_events = ContactEvents(t, right_fz, right, options, 1);
  ASSERT_EQ(events.size(), 5u);  // no touchdown at the start of the log
  ASSERT_EQ(right_events.size(), 4u);
  const std::vector<double> left_times{0.3004, 0.6004, 0.9004, 1.2004, 1.3004};
  for (std::size_t e = 0; e < events.size(); ++e) EXPECT_NEAR(events[e].time_s, left_times[e], 1e-12) << e;
  const std::vector<double> right_times{0.2004, 0.7004, 0.8004, 1.1004};
  for (std::size_t e = 0; e < right_events.size(); ++e) {
    EXPECT_NEAR(right_events[e].time_s, right_times[e], 1e-12) << e;
  }
  events.insert(events.begin() + 2, right_events.begin(), right_events.end());  // mixed, out of order
  std::reverse(events.begin(), events.end());

  const std::vector<Step> steps = FindSteps(events);
  // Left swings 0.3004-0.6004 and 0.9004-1.2004, right swings 0.7004-0.8004. The last lift-offs
  // of both feet have no touchdown in the log, and the right foot's first touchdown no lift-off.
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].foot, 0u);
  EXPECT_NEAR(steps[0].liftoff_s, 0.3004, 1e-12);
  EXPECT_NEAR(steps[0].touchdown_s, 0.6004, 1e-12);
  EXPECT_EQ(steps[0].swing, (SampleInterval{301, 601}));
  EXPECT_EQ(steps[0].stance_before, (SampleInterval{0, 301}));
  EXPECT_TRUE(std::isnan(steps[0].stance_begin_s));  // down since before the log

  EXPECT_EQ(steps[1].foot, 1u);
  EXPECT_NEAR(steps[1].liftoff_s, 0.7004, 1e-12);
  EXPECT_NEAR(steps[1].touchdown_s, 0.8004, 1e-12);
  EXPECT_EQ(steps[1].swing, (SampleInterval{701, 801}));
  EXPECT_EQ(steps[1].stance_before, (SampleInterval{201, 701}));
  EXPECT_NEAR(steps[1].stance_begin_s, 0.2004, 1e-12);

  EXPECT_EQ(steps[2].foot, 0u);
  EXPECT_NEAR(steps[2].liftoff_s, 0.9004, 1e-12);
  EXPECT_NEAR(steps[2].touchdown_s, 1.2004, 1e-12);
  EXPECT_EQ(steps[2].swing, (SampleInterval{901, 1201}));
  EXPECT_EQ(steps[2].stance_before, (SampleInterval{601, 901}));
  EXPECT_NEAR(steps[2].stance_begin_s, 0.6004, 1e-12);
}

// --- FindSteps on hand-made events -----------------------------------------------------------------

ContactEvent Touchdown(std::size_t foot, std::size_t sample) {
  return {ContactEventKind::kTouchdown, foot, sample, 0.01 * static_cast<double>(sample)};
}
ContactEvent Liftoff(std::size_t foot, std::size_t sample) {
  return {ContactEventKind::kLiftoff, foot, sample, 0.01 * static_cast<double>(sample)};
}

TEST(FindStepsTest, NoEventsNoSteps) {
  EXPECT_TRUE(FindSteps({}).empty());
  const std::vector<ContactEvent> only_touchdown{Touchdown(0, 5)};
  EXPECT_TRUE(FindSteps(only_touchdown).empty());
  const std::vector<ContactEvent> only_liftoff{Liftoff(1, 5)};
  EXPECT_TRUE(FindSteps(only_liftoff).empty());
}

TEST(FindStepsTest, SimultaneousLiftoffsAreOrderedByFoot) {
  // A hop: both feet leave at sample 10 and land at 20 (feet 1 and 0 given in that order).
  const std::vector<ContactEvent> events{Liftoff(1, 10), Touchdown(1, 20), Touchdown(0, 20), Liftoff(0, 10)};
  const std::vector<Step> steps = FindSteps(events);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].foot, 0u);
  EXPECT_EQ(steps[1].foot, 1u);
  for (const Step& step : steps) {
    EXPECT_EQ(step.swing, (SampleInterval{10, 20}));
    EXPECT_DOUBLE_EQ(step.liftoff_s, 0.10);
    EXPECT_DOUBLE_EQ(step.touchdown_s, 0.20);
    EXPECT_EQ(step.stance_before, (SampleInterval{0, 10}));
    EXPECT_TRUE(std::isnan(step.stance_begin_s));
  }
}

TEST(FindStepsTest, TimesAreCarriedOverEvenWhenUndefined) {
  const std::vector<ContactEvent> events{Touchdown(0, 3), {ContactEventKind::kLiftoff, 0, 8, kNaN}, Touchdown(0, 12)};
  const std::vector<Step> steps = FindSteps(events);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_TRUE(std::isnan(steps[0].liftoff_s));
  EXPECT_DOUBLE_EQ(steps[0].touchdown_s, 0.12);
  EXPECT_EQ(steps[0].swing, (SampleInterval{8, 12}));
  EXPECT_EQ(steps[0].stance_before, (SampleInterval{3, 8}));
  EXPECT_DOUBLE_EQ(steps[0].stance_begin_s, 0.03);
}

TEST(FindStepsTest, EventsThatDoNotAlternateAreABug) {
  const std::vector<ContactEvent> two_liftoffs{Liftoff(0, 5), Liftoff(0, 9)};
  EXPECT_THROW(FindSteps(two_liftoffs), InternalError);
  const std::vector<ContactEvent> same_sample{Liftoff(0, 5), Touchdown(0, 5)};
  EXPECT_THROW(FindSteps(same_sample), InternalError);
  const std::vector<ContactEvent> other_feet_are_independent{Liftoff(0, 5), Liftoff(1, 6), Touchdown(0, 9)};
  EXPECT_EQ(FindSteps(other_feet_are_independent).size(), 1u);
}

}  // namespace
}  // namespace zmpkit
