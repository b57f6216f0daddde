// ResolveAnalysisOptions: each front-end switch (the CLI's flags, the Python module's keywords) lands on
// the one AnalysisOptions field it names, and nothing else moves.

#include <gtest/gtest.h>

#include "zmpkit/analysis/analysis_switches.h"

namespace zmpkit {
namespace {

TEST(AnalysisSwitches, NoSwitchKeepsTheDefaultsAndLetsTheCutoffScale) {
  const AnalysisOptions defaults;
  const AnalysisOptions resolved = ResolveAnalysisOptions(defaults, {});
  EXPECT_TRUE(resolved.derivatives.lowpass.enabled);
  EXPECT_TRUE(resolved.derivatives.lowpass_scales_with_rate);
  EXPECT_FALSE(resolved.derivatives.base_lowpass.has_value());
  EXPECT_TRUE(resolved.derivatives.savitzky_golay.enabled);
  EXPECT_TRUE(resolved.compensate_mass_below_sensor);
  EXPECT_FALSE(resolved.wrench_lowpass.enabled);
  EXPECT_EQ(resolved.derivatives.lowpass.cutoff_hz, defaults.derivatives.lowpass.cutoff_hz);
}

TEST(AnalysisSwitches, EachSwitchSetsItsField) {
  AnalysisOptions given;
  given.derivatives.lowpass.order = 3;
  AnalysisSwitches s;
  s.no_lowpass = true;
  s.lowpass_given = true;
  s.base_lowpass_hz = 5.0;
  s.no_savitzky_golay = true;
  s.no_mass_compensation = true;
  s.wrench_lowpass_hz = 15.0;
  const AnalysisOptions r = ResolveAnalysisOptions(given, s);
  EXPECT_FALSE(r.derivatives.lowpass.enabled);
  EXPECT_FALSE(r.derivatives.lowpass_scales_with_rate);
  ASSERT_TRUE(r.derivatives.base_lowpass.has_value());
  EXPECT_TRUE(r.derivatives.base_lowpass->enabled);
  EXPECT_EQ(r.derivatives.base_lowpass->cutoff_hz, 5.0);
  EXPECT_EQ(r.derivatives.base_lowpass->order, 3);  // the motion's order
  EXPECT_FALSE(r.derivatives.savitzky_golay.enabled);
  EXPECT_FALSE(r.compensate_mass_below_sensor);
  EXPECT_TRUE(r.wrench_lowpass.enabled);
  EXPECT_EQ(r.wrench_lowpass.cutoff_hz, 15.0);
}

TEST(AnalysisSwitches, NoBaseLowpassTurnsTheBaseFilterOffUnlessACutoffIsGiven) {
  AnalysisSwitches s;
  s.no_base_lowpass = true;
  const AnalysisOptions off = ResolveAnalysisOptions({}, s);
  ASSERT_TRUE(off.derivatives.base_lowpass.has_value());
  EXPECT_FALSE(off.derivatives.base_lowpass->enabled);
  s.base_lowpass_hz = 4.0;  // a cut-off given wins, as on the command line
  const AnalysisOptions on = ResolveAnalysisOptions({}, s);
  ASSERT_TRUE(on.derivatives.base_lowpass.has_value());
  EXPECT_TRUE(on.derivatives.base_lowpass->enabled);
  EXPECT_EQ(on.derivatives.base_lowpass->cutoff_hz, 4.0);
}

// --lowpass-hz auto: the motion's cut-off and the base's (unless the base has its own, or none) by
// residual analysis, no rate scaling of a default it replaces; --base-lowpass-hz auto alone: the base's only.
TEST(AnalysisSwitches, LowpassAutoReachesTheBaseUnlessItHasItsOwn) {
  AnalysisSwitches s;
  s.lowpass_auto = true;
  AnalysisOptions r = ResolveAnalysisOptions({}, s);
  EXPECT_TRUE(r.derivatives.lowpass_auto);
  EXPECT_TRUE(r.derivatives.base_lowpass_auto);
  EXPECT_FALSE(r.derivatives.lowpass_scales_with_rate);
  s.base_lowpass_hz = 4.0;
  r = ResolveAnalysisOptions({}, s);
  EXPECT_FALSE(r.derivatives.base_lowpass_auto);
  EXPECT_EQ(r.derivatives.base_lowpass->cutoff_hz, 4.0);
  s = {};
  s.lowpass_auto = true;
  s.no_base_lowpass = true;
  EXPECT_FALSE(ResolveAnalysisOptions({}, s).derivatives.base_lowpass_auto);
  s = {};
  s.base_lowpass_auto = true;
  r = ResolveAnalysisOptions({}, s);
  EXPECT_FALSE(r.derivatives.lowpass_auto);
  EXPECT_TRUE(r.derivatives.base_lowpass_auto);
  EXPECT_TRUE(r.derivatives.lowpass_scales_with_rate);
  // --no-lowpass wins over auto.
  s = {};
  s.lowpass_auto = true;
  s.no_lowpass = true;
  EXPECT_FALSE(ResolveAnalysisOptions({}, s).derivatives.lowpass_auto);
}

}  // namespace
}  // namespace zmpkit
