// Analyze on the committed sample trials against the simulator's ground truth (true CoP from the
// contact forces): the exact actual ZMP within 2 mm RMS, the full multi-body ZMP within 10 mm
// RMS (with the robot as simulated), the paper's phenomena found. docs/analysis.md records the numbers.
#include <cmath>

#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

Trial ImportSample(const std::string& name) {
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(testing::Samples("trials/" + name), {}, sink);
  EXPECT_TRUE(imported.has_value()) << name;
  return std::move(imported->trial);
}

// The sample simulator runs zmpbot with an unmodelled payload: the torso's CoM 3 cm forward and
// 1 cm left of the model's (samples/README.md, "The imperfection"). The reference ZMP from the
// nominal model carries that error; to check the computation itself, use the robot as simulated.
Trial WithSimulatedRobot(const Trial& trial) {
  RobotModel model = *trial.model();
  model.links[static_cast<std::size_t>(model.FindLink("WAIST"))].p_LLcom += Eigen::Vector3d(0.03, 0.01, 0.0);
  TrialBuilder builder(trial.name());
  builder.SetTime(trial.time()).SetSettings(trial.settings()).SetModel(std::make_shared<const RobotModel>(model));
  for (const Channel& c : trial.channels()) builder.AddChannel(c);
  CollectingSink sink;
  return std::move(*builder.Build(sink));
}

const Comparison& FindComparison(const ZmpAnalysis& a, const std::string& x, const std::string& y,
                                 const std::string& scope = "all") {
  for (const Comparison& c : a.comparisons) {
    if (c.a == x && c.b == y && c.scope == scope) return c;
  }
  ADD_FAILURE() << "no comparison " << x << " vs " << y << " (" << scope << ")";
  static const Comparison none;
  return none;
}

ZmpAnalysis AnalyzeOrFail(const Trial& trial) {
  CollectingSink sink;
  std::optional<ZmpAnalysis> a = Analyze(trial, AnalysisOptions{}, sink, trial.name());
  EXPECT_TRUE(a.has_value());
  EXPECT_EQ(sink.error_count(), 0u);
  return std::move(*a);
}

class GroundTruthTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GroundTruthTest, ExactActualZmpIsWithin2mmOfTheTrueCoP) {
  const ZmpAnalysis a = AnalyzeOrFail(ImportSample(GetParam()));
  ASSERT_TRUE(a.has_true_cop);
  const Comparison& net = FindComparison(a, "zmp_actual", "true_cop");
  EXPECT_GT(net.planar.samples, a.t.size() * 9 / 10);
  EXPECT_LT(net.planar.rms, 0.002);
  const Trial trial = ImportSample(GetParam());
  for (const FootAnalysis& foot : a.feet) {
    // Per foot, where its F_z is above the contact threshold (between the off and on thresholds a
    // foot in contact carries a few newtons and the sensor's noise over F_z dominates).
    const Channel* truth = trial.Find(Role::kTrueCop, foot.geometry.sole);
    ASSERT_NE(truth, nullptr);
    std::vector<std::uint8_t> loaded(a.t.size());
    for (std::size_t k = 0; k < a.t.size(); ++k) loaded[k] = foot.fz[k] >= a.options.contact.on_threshold_N;
    std::vector<double> tx(a.t.size()), ty(a.t.size());
    for (std::size_t k = 0; k < a.t.size(); ++k) { tx[k] = truth->series.value(0, k); ty[k] = truth->series.value(1, k); }
    const ZmpSeries& cop = foot.cop.exact;
    const ErrorStats above = CompareSeries2({cop.p.row(0).data(), a.t.size()}, {cop.p.row(1).data(), a.t.size()}, tx,
                                            ty, a.t, loaded);
    EXPECT_GT(above.samples, 100u) << foot.geometry.sensor;
    EXPECT_LT(above.rms, 0.002) << foot.geometry.sensor;
    RecordProperty("cop_rms_mm_" + foot.geometry.sensor, std::to_string(above.rms * 1e3));
    const Comparison& c = FindComparison(a, "cop_exact:" + foot.geometry.sensor, "true_cop:" + foot.geometry.sole);
    // Eq.8 ignores the sensor's 4 cm above the sole: it errs by d·F_x/F_z wherever the floor
    // pushes sideways, so it is never better than the exact form.
    const Comparison& eq8 = FindComparison(a, "cop_eq8:" + foot.geometry.sensor, "true_cop:" + foot.geometry.sole);
    EXPECT_GE(eq8.planar.rms, c.planar.rms) << foot.geometry.sensor;
  }
  for (const SanityCheck& check : a.sanity) EXPECT_TRUE(check.passed) << check.name << ": " << check.detail;
  RecordProperty("actual_rms_mm", std::to_string(net.planar.rms * 1e3));
}

TEST_P(GroundTruthTest, FullMultiBodyZmpIsWithin10mmOfTheTrueCoP) {
  const ZmpAnalysis a = AnalyzeOrFail(WithSimulatedRobot(ImportSample(GetParam())));
  const Comparison& full = FindComparison(a, "zmp_full", "true_cop");
  EXPECT_GT(full.planar.samples, a.t.size() * 9 / 10);
  EXPECT_LT(full.planar.rms, 0.010);
  const Comparison& raw = FindComparison(a, "zmp_full_raw", "true_cop");
  EXPECT_LT(raw.planar.rms, 0.010);
  // The simpler forms are worse: Eq.5 drops the links' own motion, Eq.6 also the CoM's height.
  const Comparison& eq6 = FindComparison(a, "zmp_eq6", "true_cop");
  EXPECT_GT(eq6.planar.rms, full.planar.rms);
  RecordProperty("full_rms_mm", std::to_string(full.planar.rms * 1e3));
}

TEST_P(GroundTruthTest, TheNominalModelCarriesThePayloadError) {
  // With the nominal torso, the reference ZMP sits behind the true CoP by about the payload's
  // moment arm: 18 kg of the 36.6 kg moved 3 cm is a 14.8 mm shift of the CoM (5 mm in y).
  const ZmpAnalysis a = AnalyzeOrFail(ImportSample(GetParam()));
  const Comparison& full = FindComparison(a, "zmp_full", "true_cop");
  EXPECT_NEAR(full.x.bias, -0.03 * 18.0 / 36.6, 0.004);
  EXPECT_NEAR(full.y.bias, -0.01 * 18.0 / 36.6, 0.004);
}

TEST_P(GroundTruthTest, SpikesAtSupportChangesAreFlagged) {
  if (GetParam() == "sway") GTEST_SKIP() << "a quiet double-support sway has no support changes";
  const ZmpAnalysis a = AnalyzeOrFail(ImportSample(GetParam()));
  for (std::size_t f = 0; f < a.feet.size(); ++f) {
    const FootAnalysis& foot = a.feet[f];
    ASSERT_FALSE(foot.events.empty());
    // The paper's Fig.6 spikes: Eq.8 with F → 0 jumps around every lift-off and touchdown. Every
    // flagged jump of the unmasked CoP lies where the foot is out of contact or within 50 ms of
    // one of its events, and every event has a flagged jump near it.
    std::vector<const Flag*> jumps;
    for (const Flag& flag : a.flags) {
      if (flag.cause == FlagCause::kJump && flag.series == "cop_eq8_unmasked:" + foot.geometry.sensor) jumps.push_back(&flag);
    }
    ASSERT_FALSE(jumps.empty());
    // A support change is either foot's touchdown or lift-off: when one foot lands, the other's
    // load falls and its CoP runs, and a hard landing rocks the new foot heel to toe for the rest of
    // the double support (the open-loop walk: F_z swings 30-230 N at 4.2-4.4 s). So "near" is within
    // 0.25 s. The simulation's first 0.1 s, while the robot settles onto the floor, counts as one.
    auto near_event = [&](std::size_t k) {
      if (a.t[k] < 0.1) return true;
      for (const FootAnalysis& any : a.feet) {
        for (const ContactEvent& e : any.events) {
          if (std::abs(a.t[k] - e.time_s) <= 0.25) return true;
        }
      }
      return false;
    };
    for (const Flag* jump : jumps) {
      for (std::size_t k = jump->samples.begin; k < jump->samples.end; ++k) {
        EXPECT_TRUE(!foot.contact.in_contact[k] || near_event(k)) << foot.geometry.sensor << " t = " << a.t[k];
      }
    }
    // The masked exact CoP keeps no jump of the spike kind (faster than 2 m/s) outside the events.
    for (const Flag& flag : a.flags) {
      if (flag.cause != FlagCause::kJump || flag.series != "cop_exact:" + foot.geometry.sensor) continue;
      EXPECT_TRUE(near_event(flag.samples.begin)) << "masked CoP jumps at t = " << a.t[flag.samples.begin];
    }
  }
}

TEST_P(GroundTruthTest, SmoothingKeepsTheReferenceZmpOnTheTruth) {
  // The sample trials are clean (100 Hz, 16-bit encoders): here the raw finite differences are
  // already close to the truth and smoothing must not move the ZMP off it by more than 5 mm RMS
  // (a 6-10 Hz cut-off would: docs/analysis.md, "Choosing the smoothing").
  const ZmpAnalysis a = AnalyzeOrFail(WithSimulatedRobot(ImportSample(GetParam())));
  const Comparison& raw = FindComparison(a, "zmp_eq4_raw", "true_cop");
  const Comparison& smoothed = FindComparison(a, "zmp_eq4", "true_cop");
  EXPECT_LT(smoothed.planar.rms, raw.planar.rms + 0.005);
  RecordProperty("eq4_raw_rms_mm", std::to_string(raw.planar.rms * 1e3));
  RecordProperty("eq4_rms_mm", std::to_string(smoothed.planar.rms * 1e3));
}

INSTANTIATE_TEST_SUITE_P(SampleTrials, GroundTruthTest, ::testing::Values("walk4-open", "walk4-stabilized", "sway"),
                         ::zmpkit::testing::TestNameOf);

}  // namespace
}  // namespace zmpkit

namespace zmpkit {
namespace {

// The RMS of the sample-to-sample step of a ZMP series: how much it oscillates.
double Roughness(const ZmpSeries& s) {
  double sum = 0.0;
  std::size_t count = 0;
  for (Eigen::Index k = 1; k < s.p.cols(); ++k) {
    const double step = (s.p.col(k) - s.p.col(k - 1)).norm();
    if (std::isfinite(step)) { sum += step * step; ++count; }
  }
  return std::sqrt(sum / static_cast<double>(count));
}

// The shared SampleRobot walking pattern (hrpsys SequencePlayer files, 500 Hz, values rounded to
// 1e-6): the paper's OpenHRP setting. Its reference ZMP from the model and motion against the
// file's planned ZMP (docs/analysis.md records the numbers).
TEST(SampleRobotWalkTest, MultiBodyZmpFollowsThePlanAndSmoothingRemovesTheRawOscillation) {
  ZMPKIT_SHARED_DATA_OR_SKIP(walk, "hrpsys-samplerobot-walk/samplerobot-gopos000.pos");
  ZMPKIT_SHARED_DATA_OR_SKIP(robot, "openhrp3-samplerobot/sample1.wrl");
  CollectingSink sink;
  ImportOptions import;
  import.model = robot;
  std::optional<ImportedTrial> imported = ImportTrial(walk.parent_path() / "samplerobot-gopos000", import, sink);
  ASSERT_TRUE(imported.has_value());
  std::optional<ZmpAnalysis> a = Analyze(imported->trial, AnalysisOptions{}, sink, "samplerobot-gopos000");
  ASSERT_TRUE(a.has_value());
  ASSERT_TRUE(a->has_planned_zmp);
  const Comparison& eq4 = FindComparison(*a, "zmp_eq4", "planned_zmp");
  const Comparison& eq4_raw = FindComparison(*a, "zmp_eq4_raw", "planned_zmp");
  const Comparison& full = FindComparison(*a, "zmp_full", "planned_zmp");
  const Comparison& eq6 = FindComparison(*a, "zmp_eq6", "planned_zmp");
  EXPECT_EQ(full.planar.samples, a->t.size());
  // The pattern generator plans with the cart-table model, so its ZMP is Eq.6's within a few mm;
  // the multi-body ZMP differs by what the cart table leaves out (the legs' swing).
  EXPECT_LT(eq6.planar.rms, 0.003);
  EXPECT_LT(full.planar.rms, 0.010);
  EXPECT_GT(full.planar.rms, eq6.planar.rms);
  // Fig.3's oscillation: finite differences of 1e-6-rounded angles at 500 Hz; smoothing takes it away.
  EXPECT_GT(eq4_raw.planar.rms, 2.0 * eq4.planar.rms);
  EXPECT_GT(Roughness(*a->FindZmp("zmp_eq4_raw")), 3.0 * Roughness(*a->FindZmp("zmp_eq4")));
  RecordProperty("full_vs_planned_rms_mm", std::to_string(full.planar.rms * 1e3));
}

}  // namespace
}  // namespace zmpkit
