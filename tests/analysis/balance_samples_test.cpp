// The capture point, XCoM and CMP on the committed sample trials (zmpbot, simulated with its real
// payload): defined wherever the motion is, the CMP from the motion equal to Eq.5's point (the
// momentum form's identity, two computations), the CMP of the measured forces near it (Newton), and
// on the stabilized walk the capture point close to the ZMP and its summaries per step and phase.
// docs/analysis.md, "Balance", records the numbers.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

// The sample simulator's robot carries a payload 3 cm forward, 1 cm left of the torso's modelled
// CoM (samples/README.md): with the robot as simulated the CoM, and so the capture point, is right.
Trial SimulatedSample(const std::string& name) {
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(testing::Samples("trials/" + name), {}, sink);
  EXPECT_TRUE(imported.has_value()) << name;
  const Trial& trial = imported->trial;
  RobotModel model = *trial.model();
  model.links[static_cast<std::size_t>(model.FindLink("WAIST"))].p_LLcom += Eigen::Vector3d(0.03, 0.01, 0.0);
  TrialBuilder builder(trial.name());
  builder.SetTime(trial.time()).SetSettings(trial.settings()).SetModel(std::make_shared<const RobotModel>(model));
  for (const Channel& c : trial.channels()) builder.AddChannel(c);
  return std::move(*builder.Build(sink));
}

ZmpAnalysis AnalyzeOrFail(const Trial& trial, const AnalysisOptions& options = {}) {
  CollectingSink sink;
  std::optional<ZmpAnalysis> a = Analyze(trial, options, sink, trial.name());
  EXPECT_TRUE(a.has_value());
  return std::move(*a);
}

const std::vector<double>& Margin(const ZmpAnalysis& a, const std::string& name) {
  for (const auto& [series, margin] : a.margins) {
    if (series == name) return margin;
  }
  ADD_FAILURE() << "no margin " << name;
  static const std::vector<double> none;
  return none;
}

// RMS planar distance of two series over the samples where both are known, and how many.
std::pair<double, std::size_t> RmsDistance(const ZmpSeries& a, const ZmpSeries& b) {
  double sum = 0.0;
  std::size_t count = 0;
  for (Eigen::Index k = 0; k < a.p.cols(); ++k) {
    const double d = (a.p.col(k) - b.p.col(k)).norm();
    if (std::isfinite(d)) {
      sum += d * d;
      ++count;
    }
  }
  return {count ? std::sqrt(sum / static_cast<double>(count)) : NAN, count};
}

class BalanceSamplesTest : public ::testing::TestWithParam<std::string> {};

TEST_P(BalanceSamplesTest, EveryBalanceSeriesIsDefinedWhereTheMotionIs) {
  const ZmpAnalysis a = AnalyzeOrFail(SimulatedSample(GetParam()));
  const std::size_t n = a.t.size();
  for (const char* name : {"dcm", "dcm_raw", "xcom", "xcom_raw", "cmp", "cmp_raw", "cmp_actual"}) {
    const ZmpSeries* s = a.FindZmp(name);
    ASSERT_NE(s, nullptr) << name;
    ASSERT_EQ(static_cast<std::size_t>(s->p.cols()), n) << name;
    if (std::string(name) == "cmp_actual") continue;  // NaN in flight only; none here, checked below
    EXPECT_EQ(s->undefined, a.motion.invalid_samples) << name;
  }
  // The measured-force CMP is undefined exactly where no foot is in contact.
  std::size_t flight = 0;
  for (Phase p : a.phase) flight += p == Phase::kFlight ? 1 : 0;
  EXPECT_EQ(a.balance.cmp_actual.undefined, flight);
  // The margins exist and are finite wherever there is a support polygon.
  for (const char* name : {"dcm", "xcom", "cmp", "cmp_actual"}) {
    const std::vector<double>& margin = Margin(a, name);
    ASSERT_EQ(margin.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      if (a.support_W[k].size() >= 3) {
        ASSERT_TRUE(std::isfinite(margin[k])) << name << " at " << k;
      }
    }
  }
  // The time to the boundary: defined with the polygon, positive inside, 0 outside.
  const std::vector<double>& dcm_margin = Margin(a, "dcm");
  for (std::size_t k = 0; k < n; ++k) {
    const double ttb = a.balance.dcm_time_to_boundary[k];
    if (a.support_W[k].size() < 3) continue;
    ASSERT_FALSE(std::isnan(ttb)) << k;
    if (dcm_margin[k] > 0.0) {
      ASSERT_GT(ttb, 0.0) << k;
    }
    if (dcm_margin[k] < 0.0) {
      ASSERT_EQ(ttb, 0.0) << k;
    }
  }
  EXPECT_EQ(a.balance.steps.size(), a.steps.size());
}

TEST_P(BalanceSamplesTest, TheCmpOfTheMotionIsEq5sPointAndNearTheCmpOfTheForces) {
  const ZmpAnalysis a = AnalyzeOrFail(SimulatedSample(GetParam()));
  // zmp_full shifted back by the whole momentum's rate is Eq.5's point, by the momentum form of
  // Eq.4: two computations (one from the links' momenta, one from the CoM's acceleration alone).
  const auto [identity, identity_samples] = RmsDistance(a.balance.cmp, a.reference.eq5);
  EXPECT_LT(identity, 1e-12);
  EXPECT_EQ(identity_samples, a.t.size() - a.motion.invalid_samples);
  const auto [identity_raw, raw_samples] = RmsDistance(a.balance.cmp_raw, a.reference.eq5_raw);
  EXPECT_LT(identity_raw, 1e-12);
  // The measured forces give the CMP through the same CoM: it differs by what the sensors' horizontal
  // forces differ from M c̈ (noise, smoothing, the payload's model): millimetres.
  const auto [newton, newton_samples] = RmsDistance(a.balance.cmp_actual, a.balance.cmp);
  EXPECT_GT(newton_samples, a.t.size() * 9 / 10);
  EXPECT_LT(newton, 0.015);
  RecordProperty("cmp_actual_vs_cmp_rms_mm", std::to_string(newton * 1e3));
  // The CMP and the ZMP of the forces differ by the body's angular momentum rate over F_z.
  const auto [cmp_zmp, cmp_zmp_samples] = RmsDistance(a.balance.cmp_actual, *a.FindZmp("zmp_actual"));
  RecordProperty("cmp_actual_vs_zmp_actual_rms_mm", std::to_string(cmp_zmp * 1e3));
  EXPECT_LT(cmp_zmp, 0.05);
}

TEST_P(BalanceSamplesTest, TheCapturePointStaysNearTheZmpOfAStableWalk) {
  const ZmpAnalysis a = AnalyzeOrFail(SimulatedSample(GetParam()));
  // ξ̇ = ω (ξ − p): a walk that neither falls nor stops keeps its capture point a few centimetres
  // from its ZMP (55-66 mm RMS on the walks, 21 mm swaying), running ahead towards the next foothold.
  const auto [dcm_zmp, samples] = RmsDistance(a.balance.dcm, *a.FindZmp("zmp_actual"));
  EXPECT_GT(samples, a.t.size() * 9 / 10);
  EXPECT_LT(dcm_zmp, 0.08);
  RecordProperty("dcm_vs_zmp_actual_rms_mm", std::to_string(dcm_zmp * 1e3));
  // In single support it leaves the stance foot (the step is what catches it: negative margins are
  // walking, not falling); each touchdown brings it back inside, and in double support it is inside.
  for (const BalanceStepSummary& step : a.balance.steps) {
    EXPECT_GT(step.dcm_margin_at_touchdown_m, 0.02) << "step " << step.step << " at " << step.touchdown_s << " s";
    EXPECT_GT(step.xcom_margin_at_touchdown_m, 0.02) << "step " << step.step;
  }
  for (const BalanceMarginSummary& s : a.balance.margin_summaries) {
    if (s.series == "dcm" && s.scope == "double") {
      EXPECT_GT(s.min_margin_m, 0.03);
    }
  }
  // The smoothed and raw forms agree to a fraction of a millimetre (clean 100 Hz encoders).
  const auto [smoothed_raw, raw_samples] = RmsDistance(a.balance.dcm, a.balance.dcm_raw);
  EXPECT_LT(smoothed_raw, 0.001);
  // ω from the CoM height: zmpbot's CoM sits near 0.54 m, ω ≈ √(9.81 / 0.54) ≈ 4.3 /s.
  for (double w : a.balance.dcm_omega) {
    if (std::isfinite(w)) {
      ASSERT_NEAR(w, 4.26, 0.1);
    }
  }
  EXPECT_NEAR(a.balance.xcom_omega0, std::sqrt(a.gravity / a.balance.xcom_length_m), 1e-12);
}

TEST(BalanceHeightTest, AConstantHeightIsUsedAsGiven) {
  AnalysisOptions options;
  options.balance.dcm_height_m = 0.5;
  options.balance.xcom_length_m = 0.5;
  const ZmpAnalysis a = AnalyzeOrFail(SimulatedSample("walk4-stabilized"), options);
  EXPECT_EQ(a.balance.dcm_height_source, "given");
  for (double w : a.balance.dcm_omega) ASSERT_NEAR(w, std::sqrt(a.gravity / 0.5), 1e-12);
  // With h_ref = l, the capture point is Hof's XCoM, sample for sample.
  const auto [same, samples] = RmsDistance(a.balance.dcm, a.balance.xcom);
  EXPECT_EQ(same, 0.0);
  EXPECT_GT(samples, 0u);
  // With h = Eq.6's h_ref too, the capture point's dynamics ξ̇ = ω (ξ − p) hold exactly about
  // the cart-table ZMP p = c − h c̈ / g: ω (ξ − p) = ċ + ω h c̈ / g = ċ + c̈ / ω = ξ̇. Two
  // computations (Eq.6's series and the capture point's velocity), sample for sample.
  AnalysisOptions cart_table = options;
  cart_table.h_ref_m = 0.5;
  const ZmpAnalysis c = AnalyzeOrFail(SimulatedSample("walk4-stabilized"), cart_table);
  const double omega = std::sqrt(c.gravity / 0.5);
  double worst = 0.0;
  for (Eigen::Index k = 0; k < c.balance.dcm.p.cols(); ++k) {
    const Eigen::Vector2d expected = omega * (c.balance.dcm.p.col(k) - c.reference.eq6.p.col(k));
    worst = std::max(worst, (c.balance.dcm_vel.col(k) - expected).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
  AnalysisOptions bad;
  bad.balance.dcm_height_m = 0.0;
  CollectingSink sink;
  EXPECT_FALSE(Analyze(SimulatedSample("walk4-stabilized"), bad, sink, "t").has_value());
  EXPECT_EQ(sink.error_count(), 1u);
}

TEST(BalanceSampleRobotWalkTest, TheCapturePointFollowsThePlanAndNeedsNoSmoothing) {
  // The shared hrpsys SampleRobot walk (500 Hz, angles rounded to 1e-6 rad, no foot sensors).
  ZMPKIT_SHARED_DATA_OR_SKIP(walk, "hrpsys-samplerobot-walk/samplerobot-gopos000.pos");
  ZMPKIT_SHARED_DATA_OR_SKIP(robot, "openhrp3-samplerobot/sample1.wrl");
  CollectingSink sink;
  ImportOptions import;
  import.model = robot;
  std::optional<ImportedTrial> imported = ImportTrial(walk.parent_path() / "samplerobot-gopos000", import, sink);
  ASSERT_TRUE(imported.has_value());
  const ZmpAnalysis a = AnalyzeOrFail(imported->trial);
  ASSERT_TRUE(a.has_planned_zmp);
  EXPECT_EQ(a.FindZmp("cmp_actual"), nullptr);  // no foot sensors: no measured force
  EXPECT_EQ(a.balance.dcm.undefined, 0u);
  // The preview controller keeps the capture point a few centimetres from its planned ZMP (43.8 mm RMS).
  const auto [dcm_plan, samples] = RmsDistance(a.balance.dcm, a.planned_zmp);
  EXPECT_EQ(samples, a.t.size());
  EXPECT_LT(dcm_plan, 0.06);
  RecordProperty("dcm_vs_planned_rms_mm", std::to_string(dcm_plan * 1e3));
  // The raw Eq.4 ZMP oscillates 35 mm sample to sample here (two differences of rounded angles);
  // the capture point needs one, and its raw form is within 0.04 mm RMS of the smoothed one.
  const auto [smoothed_raw, raw_samples] = RmsDistance(a.balance.dcm, a.balance.dcm_raw);
  EXPECT_LT(smoothed_raw, 0.0002);
  // Its CoM stands about 0.75 m above the floor: ω ≈ 3.6 /s.
  for (double w : a.balance.dcm_omega) {
    ASSERT_NEAR(w, 3.62, 0.05);
  }
}

INSTANTIATE_TEST_SUITE_P(SampleTrials, BalanceSamplesTest,
                         ::testing::Values("walk4-open", "walk4-stabilized", "walk8-push", "sway"));

}  // namespace
}  // namespace zmpkit
