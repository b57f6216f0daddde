// The viewer's navigation and keys on a hand-made analysis whose events and flags are known: each
// key lands where it must, the next-flag key visits every flagged interval in turn.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "zmpkit/viewer/navigation.h"
#include "zmpkit/viewer/numbers_panel.h"
#include "zmpkit/viewer/viewer_state.h"

namespace zmpkit::viewer {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 100 samples at 10 ms from t = 2 s. Left f_z masked on [20, 25); the motion unknown on [90, 93);
// flags near_zero_force [50, 60) and jump [50, 52) (one landing place), jump [70, 72); contact
// events at 10 and 40 (left), 40 and 65 (right).
ZmpAnalysis KnownAnalysis() {
  ZmpAnalysis a;
  a.trial_name = "known";
  a.dt = 0.01;
  for (int k = 0; k < 100; ++k) a.t.push_back(2.0 + 0.01 * k);
  a.phase.assign(100, Phase::kDouble);
  a.motion.valid.assign(100, 1);
  for (int k = 90; k < 93; ++k) a.motion.valid[k] = 0;
  for (int f = 0; f < 2; ++f) {
    FootAnalysis& foot = a.feet.emplace_back();
    foot.geometry.sensor = f == 0 ? "lfsensor" : "rfsensor";
    foot.geometry.left = f == 0;
    foot.fz.assign(100, 200.0 + f);
    foot.contact.in_contact.assign(100, 1);
  }
  for (int k = 20; k < 25; ++k) a.feet[0].fz[k] = kNaN;
  a.feet[0].fz[5] = 123.4;
  a.feet[0].events = {{ContactEventKind::kTouchdown, 0, 10, 2.095}, {ContactEventKind::kLiftoff, 0, 40, 2.395}};
  a.feet[1].events = {{ContactEventKind::kLiftoff, 1, 40, 2.399}, {ContactEventKind::kTouchdown, 1, 65, 2.645}};
  a.flags = {{"cop_exact:lfsensor", FlagCause::kNearZeroForce, {50, 60}, 1.0},
             {"zmp_eq4_raw", FlagCause::kJump, {70, 72}, 3.0},
             {"zmp_eq4", FlagCause::kJump, {50, 52}, 2.5}};
  return a;
}

TEST(ViewerNavigation, FlaggedIntervalsAreMaskedRunsAndFlagsInOrder) {
  const ZmpAnalysis a = KnownAnalysis();
  const std::vector<FlaggedInterval> flagged = FlaggedIntervals(a);
  ASSERT_EQ(flagged.size(), 5u);
  EXPECT_EQ(flagged[0].samples, (SampleInterval{20, 25}));
  EXPECT_EQ(flagged[0].what, "masked: f_z lfsensor (left)");
  EXPECT_EQ(flagged[1].samples, (SampleInterval{50, 52}));
  EXPECT_EQ(flagged[1].what, "jump zmp_eq4");
  EXPECT_EQ(flagged[2].samples, (SampleInterval{50, 60}));
  EXPECT_EQ(flagged[2].what, "near_zero_force cop_exact:lfsensor");
  EXPECT_EQ(flagged[3].samples, (SampleInterval{70, 72}));
  EXPECT_EQ(flagged[4].samples, (SampleInterval{90, 93}));
  EXPECT_EQ(flagged[4].what, "masked: motion (base pose or a joint unknown)");
}

TEST(ViewerNavigation, NextFlagKeyVisitsEachIntervalInTurnThenSaysThereIsNone) {
  const ZmpAnalysis a = KnownAnalysis();
  const Navigation nav(a);
  ViewerState state;
  std::vector<std::size_t> visited;
  for (int press = 0; press < 4; ++press) {
    EXPECT_EQ(HandleKey("f", false, state, nav), Effect::kRedraw);
    visited.push_back(state.sample);
    EXPECT_TRUE(state.message.empty());
  }
  EXPECT_EQ(visited, (std::vector<std::size_t>{20, 50, 70, 90}));
  HandleKey("f", false, state, nav);
  EXPECT_EQ(state.sample, 90u);  // stays, and says why
  EXPECT_EQ(state.message, "no flagged interval after t = 2.900 s");
  // Back again with Shift+F, each in turn.
  visited.clear();
  for (int press = 0; press < 3; ++press) {
    HandleKey("F", true, state, nav);
    visited.push_back(state.sample);
  }
  EXPECT_EQ(visited, (std::vector<std::size_t>{70, 50, 20}));
  // From inside an interval the next key goes to the next start, not back to this one's.
  Seek(state, nav, 55);
  HandleKey("f", false, state, nav);
  EXPECT_EQ(state.sample, 70u);
}

TEST(ViewerNavigation, ContactEventKeysVisitEachDistinctEventSample) {
  const ZmpAnalysis a = KnownAnalysis();
  const Navigation nav(a);
  ViewerState state;
  std::vector<std::size_t> visited;
  for (int press = 0; press < 3; ++press) {
    HandleKey("e", false, state, nav);
    visited.push_back(state.sample);
  }
  EXPECT_EQ(visited, (std::vector<std::size_t>{10, 40, 65}));
  ASSERT_EQ(nav.events().size(), 4u);
  EXPECT_EQ(nav.events()[0].what, "touchdown lfsensor (left)");
  HandleKey("E", true, state, nav);
  EXPECT_EQ(state.sample, 40u);
  EXPECT_EQ(nav.PreviousEvent(10), std::nullopt);
  EXPECT_EQ(nav.NextEvent(65), std::nullopt);
}

TEST(ViewerNavigation, StepKeysMoveByOneAndTenAndStopAtTheEnds) {
  const ZmpAnalysis a = KnownAnalysis();
  const Navigation nav(a);
  ViewerState state;
  HandleKey("Right", false, state, nav);
  EXPECT_EQ(state.sample, 1u);
  HandleKey("Up", false, state, nav);
  EXPECT_EQ(state.sample, 11u);
  HandleKey("Right", true, state, nav);
  EXPECT_EQ(state.sample, 21u);
  HandleKey("Left", true, state, nav);
  HandleKey("Down", false, state, nav);
  EXPECT_EQ(state.sample, 1u);
  HandleKey("Down", false, state, nav);
  EXPECT_EQ(state.sample, 0u);  // held at the first sample
  HandleKey("Left", false, state, nav);
  EXPECT_EQ(state.sample, 0u);
  HandleKey("End", false, state, nav);
  EXPECT_EQ(state.sample, 99u);
  HandleKey("Right", false, state, nav);
  EXPECT_EQ(state.sample, 99u);
  HandleKey("Home", false, state, nav);
  EXPECT_EQ(state.sample, 0u);
}

TEST(ViewerNavigation, SampleAtIsTheNearestSampleWithinHalfAStep) {
  const ZmpAnalysis a = KnownAnalysis();
  const Navigation nav(a);
  EXPECT_EQ(nav.SampleAt(2.0), 0u);
  EXPECT_EQ(nav.SampleAt(2.5), 50u);
  EXPECT_EQ(nav.SampleAt(2.504), 50u);
  EXPECT_EQ(nav.SampleAt(2.506), 51u);
  EXPECT_EQ(nav.SampleAt(2.995), 99u);       // half a step past the last
  EXPECT_EQ(nav.SampleAt(1.996), 0u);
  EXPECT_EQ(nav.SampleAt(3.0), std::nullopt);  // more than half a step past
  EXPECT_EQ(nav.SampleAt(1.99), std::nullopt);
  EXPECT_EQ(nav.SampleAt(kNaN), std::nullopt);
}

TEST(ViewerNavigation, GoToTimePromptSeeksOrSaysWhy) {
  const ZmpAnalysis a = KnownAnalysis();
  const Navigation nav(a);
  ViewerState state;
  HandleKey("g", false, state, nav);
  ASSERT_TRUE(state.prompt.has_value());
  for (const char* key : {"2", "period", "4", "9", "9", "BackSpace", "KP_1"}) HandleKey(key, false, state, nav);
  EXPECT_EQ(*state.prompt, "2.491");
  HandleKey("q", false, state, nav);  // typing, not quitting
  EXPECT_FALSE(state.quit);
  HandleKey("Return", false, state, nav);
  EXPECT_FALSE(state.prompt.has_value());
  EXPECT_EQ(state.sample, 49u);
  EXPECT_TRUE(state.message.empty());

  HandleKey("g", false, state, nav);
  for (const char* key : {"9", "Return"}) HandleKey(key, false, state, nav);
  EXPECT_EQ(state.sample, 49u);
  EXPECT_EQ(state.message, "t = 9 s is outside the trial (2.000 to 2.990 s)");

  HandleKey("g", false, state, nav);
  for (const char* key : {"minus", "Return"}) HandleKey(key, false, state, nav);
  EXPECT_EQ(state.message, "'-' is not a time in seconds");

  HandleKey("g", false, state, nav);
  HandleKey("5", false, state, nav);
  HandleKey("Escape", false, state, nav);
  EXPECT_FALSE(state.prompt.has_value());
  EXPECT_FALSE(state.quit);
  EXPECT_EQ(state.sample, 49u);
}

TEST(ViewerNavigation, PlaybackFollowsWallTimeAtTheSpeedAndStopsAtTheEnd) {
  const ZmpAnalysis a = KnownAnalysis();
  const Navigation nav(a);
  ViewerState state;
  HandleKey("space", false, state, nav);
  ASSERT_TRUE(state.playing);
  EXPECT_EQ(AdvancePlayback(state, nav, 0.1), Effect::kRedraw);
  EXPECT_EQ(state.sample, 10u);
  HandleKey("plus", false, state, nav);
  EXPECT_DOUBLE_EQ(state.speed, 2.0);
  AdvancePlayback(state, nav, 0.1);
  EXPECT_EQ(state.sample, 30u);
  AdvancePlayback(state, nav, 10.0);
  EXPECT_EQ(state.sample, 99u);
  EXPECT_FALSE(state.playing);
  for (int i = 0; i < 20; ++i) HandleKey("minus", false, state, nav);
  EXPECT_DOUBLE_EQ(state.speed, kMinSpeed);
  for (int i = 0; i < 20; ++i) HandleKey("plus", false, state, nav);
  EXPECT_DOUBLE_EQ(state.speed, kMaxSpeed);
  HandleKey("space", false, state, nav);  // at the end: plays again from the start
  EXPECT_TRUE(state.playing);
  EXPECT_EQ(state.sample, 0u);
  HandleKey("Right", false, state, nav);  // a step pauses
  EXPECT_FALSE(state.playing);
}

TEST(ViewerKeys, EveryKeyInTheTableDoesSomethingAndHelpAndQuitWork) {
  for (const KeyBinding& binding : KeyBindings()) {
    for (const std::string& keysym : binding.keysyms) {
      const bool shift = keysym.rfind("Shift+", 0) == 0;
      EXPECT_NE(CommandForKey(shift ? keysym.substr(6) : keysym, shift), Command::kNone) << keysym;
    }
  }
  EXPECT_EQ(CommandForKey("x", false), Command::kNone);
  EXPECT_NE(KeyHelpText().find("next / previous flagged interval"), std::string::npos);
  const ZmpAnalysis a = KnownAnalysis();
  const Navigation nav(a);
  ViewerState state;
  HandleKey("question", false, state, nav);
  EXPECT_TRUE(state.help);
  HandleKey("h", false, state, nav);
  EXPECT_FALSE(state.help);
  EXPECT_EQ(HandleKey("s", false, state, nav), Effect::kSaveFrame);
  EXPECT_EQ(HandleKey("Escape", false, state, nav), Effect::kQuit);
  EXPECT_TRUE(state.quit);
}

TEST(ViewerNumbers, PanelShowsValuesAndMaskedNeverAsANumber) {
  const ZmpAnalysis a = KnownAnalysis();
  const Navigation nav(a);
  const auto text_at = [&](std::size_t k) {
    std::string all;
    for (const PanelLine& line : NumbersAt(a, nav, k)) all += line.text + "\n";
    return all;
  };
  const std::string at5 = text_at(5);
  EXPECT_NE(at5.find("t = 2.0500 s   sample 5 / 99"), std::string::npos) << at5;
  EXPECT_NE(at5.find("phase      double"), std::string::npos) << at5;
  EXPECT_NE(at5.find("f_z left    123.4 N  contact"), std::string::npos) << at5;
  EXPECT_NE(at5.find("flags here: 0"), std::string::npos) << at5;
  const std::string at22 = text_at(22);
  EXPECT_NE(at22.find("f_z left   masked  contact"), std::string::npos) << at22;
  EXPECT_NE(at22.find("2.20-2.25 s masked: f_z lfsensor (left)"), std::string::npos) << at22;
  const std::string at51 = text_at(51);
  EXPECT_NE(at51.find("flags here: 2"), std::string::npos) << at51;
  EXPECT_NE(at51.find("2.50-2.52 s jump zmp_eq4"), std::string::npos) << at51;
  EXPECT_NE(at51.find("2.50-2.60 s near_zero_force cop_exact:lfsensor"), std::string::npos) << at51;
  // The ZMPs of this analysis have no values: each reads masked.
  EXPECT_NE(at5.find("zmp_actual"), std::string::npos) << at5;
  EXPECT_EQ(at5.find("nan"), std::string::npos) << at5;
}

}  // namespace
}  // namespace zmpkit::viewer
