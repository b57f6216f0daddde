// --lowpass-hz auto (Winter's residual analysis) on real and sample logs: what it chooses, and that the
// reference ZMP it gives still follows the truth the trial has.
#include <cmath>

#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/analysis/analysis_lookup.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

AnalysisOptions Auto() {
  AnalysisOptions o;
  o.derivatives.lowpass_auto = o.derivatives.base_lowpass_auto = true;
  o.derivatives.lowpass_scales_with_rate = false;
  return o;
}

const CutoffChoice* Choice(const ZmpAnalysis& a, const std::string& group) {
  for (const CutoffChoice& c : a.cutoff_choices) {
    if (c.group == group) return &c;
  }
  return nullptr;
}

// The SampleRobot walk (hrpsys SequencePlayer files, 500 Hz): its angles are rounded to 1e-6 rad, so
// the noise the residual analysis finds is that rounding, uniform over ±0.5e-6: an RMS of 1e-6/√12.
TEST(LowpassAutoRealTest, SampleRobotWalkFindsTheRoundingAsItsNoise) {
  ZMPKIT_SHARED_DATA_OR_SKIP(walk, "hrpsys-samplerobot-walk/samplerobot-gopos000.pos");
  ZMPKIT_SHARED_DATA_OR_SKIP(robot, "openhrp3-samplerobot/sample1.wrl");
  CollectingSink sink;
  ImportOptions import;
  import.model = robot;
  std::optional<ImportedTrial> imported = ImportTrial(walk.parent_path() / "samplerobot-gopos000", import, sink);
  ASSERT_TRUE(imported.has_value());
  std::optional<ZmpAnalysis> a = Analyze(imported->trial, Auto(), sink, "samplerobot-gopos000");
  ASSERT_TRUE(a.has_value());
  const CutoffChoice* joints = Choice(*a, "joints");
  ASSERT_NE(joints, nullptr);
  ASSERT_TRUE(joints->result.found) << joints->result.problem;
  const double rounding = 1e-6 / std::sqrt(12.0);
  EXPECT_GT(joints->result.noise_rms, 0.5 * rounding);
  EXPECT_LT(joints->result.noise_rms, 2.0 * rounding);
  EXPECT_GT(joints->result.cutoff_hz, 1.0);
  EXPECT_LT(joints->result.cutoff_hz, 100.0);
  EXPECT_DOUBLE_EQ(a->options.derivatives.lowpass.cutoff_hz, joints->result.cutoff_hz);
  // The multi-body ZMP at that cut-off still follows the plan (the default's bound).
  const Comparison* full = FindOverallComparison(*a, "zmp_full", "planned_zmp");
  ASSERT_NE(full, nullptr);
  EXPECT_LT(full->planar.rms, 0.010);
  RecordProperty("joints_cutoff_hz", std::to_string(joints->result.cutoff_hz));
  RecordProperty("joints_noise_rms_nrad", std::to_string(joints->result.noise_rms * 1e9));
  RecordProperty("full_vs_planned_rms_mm", std::to_string(full->planar.rms * 1e3));
  for (const char* group : {"base_position", "base_angles"}) {
    const CutoffChoice* c = Choice(*a, group);
    ASSERT_NE(c, nullptr) << group;
    RecordProperty(std::string(group) + "_found", c->result.found ? "yes" : c->result.problem);
  }
}

// The bundled sample trial (zmpkit_sim: encoders with noise and quantization, a noisy base estimate): a
// cut-off is found for each group, and the full ZMP against the simulator's true CoP is not worse than
// the default's by more than a millimetre.
TEST(LowpassAutoRealTest, SampleTrialChoosesCutOffsThatKeepTheReferenceZmp) {
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(testing::Samples("trials/walk4-stabilized"), {}, sink);
  ASSERT_TRUE(imported.has_value());
  std::optional<ZmpAnalysis> chosen = Analyze(imported->trial, Auto(), sink, "walk4");
  std::optional<ZmpAnalysis> fixed = Analyze(imported->trial, AnalysisOptions{}, sink, "walk4");
  ASSERT_TRUE(chosen && fixed);
  const CutoffChoice* joints = Choice(*chosen, "joints");
  ASSERT_NE(joints, nullptr);
  ASSERT_TRUE(joints->result.found) << joints->result.problem;
  EXPECT_GT(joints->result.cutoff_hz, 1.0);
  EXPECT_LT(joints->result.cutoff_hz, 0.4 * 0.5 / chosen->dt);
  const Comparison* a = FindOverallComparison(*chosen, "zmp_full", "zmp_actual");
  const Comparison* b = FindOverallComparison(*fixed, "zmp_full", "zmp_actual");
  ASSERT_TRUE(a && b);
  EXPECT_LT(a->planar.rms, b->planar.rms + 0.001);
  RecordProperty("joints_cutoff_hz", std::to_string(joints->result.cutoff_hz));
  RecordProperty("full_vs_actual_auto_mm", std::to_string(a->planar.rms * 1e3));
  RecordProperty("full_vs_actual_default_mm", std::to_string(b->planar.rms * 1e3));
  for (const CutoffChoice& c : chosen->cutoff_choices) {
    RecordProperty(c.group + "_cutoff_hz", c.result.found ? std::to_string(c.result.cutoff_hz) : c.result.problem);
  }
}

}  // namespace
}  // namespace zmpkit
