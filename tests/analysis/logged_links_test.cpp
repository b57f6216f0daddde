// Logged link positions (lib/analysis/logged_links.cpp): the check of each against the model's
// kinematics, and Eq.4 from them when every massive link is logged. On a trial made in the test
// (zmpbot swaying, its joints and base moving, every link's origin logged from the model's own
// kinematics) and on the sample trials, which log the ankles' true origins.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/analysis/analysis_output.h"
#include "zmpkit/analysis/filters.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

constexpr std::size_t kSamples = 400;
constexpr double kDt = 0.01;

Channel MakeChannel(Role role, std::string qualifier, std::vector<std::string> names, Eigen::MatrixXd values) {
  Channel c;
  c.key = {role, std::move(qualifier)};
  c.frame = "W";
  c.source = "logged_links_test";
  c.series = Series::FromValues(std::move(names), std::move(values));
  return c;
}

// zmpbot in the air (no feet logged: only the motion matters here), its base and every joint
// moving on sines of a few hertz, with every link's origin logged as the model's kinematics give
// it, `offset` added to the link named `offset_link`.
struct SwayingTrial {
  Trial trial;
  std::shared_ptr<const RobotModel> model;
};

SwayingTrial MakeSwayingTrial(const std::string& offset_link = {}, const Eigen::Vector3d& offset = Eigen::Vector3d::Zero(),
                              const std::string& extra_link = {}) {
  CollectingSink load_sink;
  std::optional<RobotModel> loaded = LoadRobotModel(testing::Samples("robot/zmpbot.wrl"), {}, load_sink);
  EXPECT_TRUE(loaded.has_value());
  auto model = std::make_shared<const RobotModel>(std::move(*loaded));
  const auto n = static_cast<Eigen::Index>(kSamples);
  const auto nq = static_cast<Eigen::Index>(model->nq());
  TimeBase time;
  Eigen::MatrixXd q(nq, n), p(3, n), rpy(3, n);
  std::vector<Eigen::MatrixXd> origins(model->links.size(), Eigen::MatrixXd(3, n));
  KinematicsData data = MakeKinematicsData(*model);
  std::vector<double> q_k(static_cast<std::size_t>(nq));
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * kDt;
    time.t.push_back(t);
    for (Eigen::Index j = 0; j < nq; ++j) {
      const double phase = 0.7 * static_cast<double>(j);
      q(j, k) = 0.2 * std::sin(2.0 * t + phase) + 0.1 * std::sin(5.3 * t + 2.0 * phase);
      q_k[static_cast<std::size_t>(j)] = q(j, k);
    }
    p.col(k) = Eigen::Vector3d(0.05 * std::sin(1.3 * t), 0.03 * std::sin(2.0 * t), 0.68 + 0.01 * std::cos(3.0 * t));
    rpy.col(k) = Eigen::Vector3d(0.05 * std::sin(t), 0.08 * std::sin(1.7 * t), 0.2 * std::sin(0.5 * t));
    RigidTransform X_WB;
    X_WB.p = p.col(k);
    X_WB.R = RpyToRotation(rpy.col(k));
    CalcForwardKinematics(*model, X_WB, q_k, data);
    for (std::size_t i = 0; i < model->links.size(); ++i) origins[i].col(k) = data.X_WL[i].p;
  }
  TrialBuilder builder("swaying");
  builder.SetTime(time).SetModel(model);
  builder.AddChannel(MakeChannel(Role::kJointPositions, "", model->CoordinateNames(), q));
  builder.AddChannel(MakeChannel(Role::kBasePosition, "", {"x", "y", "z"}, p));
  builder.AddChannel(MakeChannel(Role::kBaseRpy, "", {"roll", "pitch", "yaw"}, rpy));
  for (std::size_t i = 0; i < model->links.size(); ++i) {
    const std::string& name = model->links[i].name;
    if (name == offset_link) origins[i].colwise() += offset;
    builder.AddChannel(MakeChannel(Role::kLinkPosition, name, {"x", "y", "z"}, origins[i]));
  }
  if (!extra_link.empty()) builder.AddChannel(MakeChannel(Role::kLinkPosition, extra_link, {"x", "y", "z"}, origins[0]));
  CollectingSink sink;
  std::optional<Trial> trial = builder.Build(sink);
  EXPECT_TRUE(trial.has_value());
  return {std::move(*trial), model};
}

// The same trial with the value of some channels masked at some samples.
Trial WithMasked(const Trial& trial, Role role, const std::string& qualifier, std::size_t component,
                 std::vector<std::size_t> samples) {
  TrialBuilder builder(trial.name());
  builder.SetTime(trial.time()).SetSettings(trial.settings()).SetModel(trial.model());
  for (const Channel& c : trial.channels()) {
    Channel copy = c;
    if (c.key.role == role && c.key.qualifier == qualifier) {
      for (std::size_t k : samples) copy.series.Mask(component, k);
    }
    builder.AddChannel(std::move(copy));
  }
  CollectingSink sink;
  return std::move(*builder.Build(sink));
}

ZmpAnalysis AnalyzeOrFail(const Trial& trial, CollectingSink& sink) {
  std::optional<ZmpAnalysis> a = Analyze(trial, AnalysisOptions{}, sink, trial.name());
  EXPECT_TRUE(a.has_value());
  EXPECT_EQ(sink.error_count(), 0u);
  return std::move(*a);
}

const LoggedLinkCheck* FindCheck(const ZmpAnalysis& a, const std::string& link) {
  for (const LoggedLinkCheck& check : a.logged_links.checks) {
    if (check.link == link) return &check;
  }
  return nullptr;
}

// The largest planar distance between two series over samples [first, end).
double LargestDifference(const ZmpSeries& a, const ZmpSeries& b, Eigen::Index first, Eigen::Index end) {
  double largest = 0.0;
  for (Eigen::Index k = first; k < end; ++k) {
    const double d = (a.p.col(k) - b.p.col(k)).norm();
    if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
    largest = std::max(largest, d);
  }
  return largest;
}

// A measured value for the test's XML/JSON report, in three significant digits.
std::string Measured(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

bool HasDiagnostic(const CollectingSink& sink, Severity severity, std::initializer_list<const char*> parts) {
  for (const Diagnostic& d : sink.diagnostics()) {
    if (d.severity != severity) continue;
    bool all = true;
    for (const char* part : parts) all = all && d.message.find(part) != std::string::npos;
    if (all) return true;
  }
  return false;
}

TEST(LoggedLinksTest, OriginsFromTheModelsOwnKinematicsGiveTheKinematicsEq4) {
  const SwayingTrial swaying = MakeSwayingTrial();
  CollectingSink sink;
  const ZmpAnalysis a = AnalyzeOrFail(swaying.trial, sink);
  EXPECT_EQ(sink.warning_count(), 0u);
  EXPECT_TRUE(HasDiagnostic(sink, Severity::kNote, {"every massive link is logged", "zmp_eq4_logged"}));

  // The check: every link, every sample, no distance beyond rounding.
  ASSERT_EQ(a.logged_links.checks.size(), swaying.model->links.size());
  for (const LoggedLinkCheck& check : a.logged_links.checks) {
    EXPECT_EQ(check.compared, kSamples) << check.link;
    EXPECT_EQ(check.skipped, 0u) << check.link;
    EXPECT_LT(check.max_m, 1e-12) << check.link;
    EXPECT_LE(check.rms_m, check.max_m) << check.link;
  }
  for (const SanityCheck& s : a.sanity) EXPECT_TRUE(s.passed) << s.name << ": " << s.detail;
  EXPECT_TRUE(a.logged_links.unlogged_massive_links.empty());

  // Eq.4 from the logged origins is in the index, and so in the CSV and the counts.
  ASSERT_TRUE(a.logged_links.has_eq4);
  const ZmpSeries* logged = a.FindZmp("zmp_eq4_logged");
  const ZmpSeries* logged_raw = a.FindZmp("zmp_eq4_logged_raw");
  ASSERT_NE(logged, nullptr);
  ASSERT_NE(logged_raw, nullptr);
  EXPECT_EQ(logged->undefined, 0u);
  EXPECT_EQ(logged_raw->undefined, 0u);

  // Raw: the sum over the links' central second differences equals the kinematics' momentum form
  // to rounding, except at the run's two ends, where each extrapolates a different quantity (the
  // links' accelerations here, the orbital momentum's rate there; docs/analysis.md).
  const auto n = static_cast<Eigen::Index>(kSamples);
  const double raw_inside = LargestDifference(*logged_raw, a.reference.eq4_raw, 1, n - 1);
  EXPECT_LT(raw_inside, 1e-9);
  const double raw_ends = std::max(LargestDifference(*logged_raw, a.reference.eq4_raw, 0, 1),
                                   LargestDifference(*logged_raw, a.reference.eq4_raw, n - 1, n));
  EXPECT_LT(raw_ends, 1e-3);
  // Smoothed: the two smooth different signals (every link's CoM here; the whole-body CoM and the
  // joint angles, whose smoothed rates give the orbital momentum, there), so they agree only to
  // about what smoothing changes. Measured: 1.9e-5 m apart inside (leaving out the first and last
  // 0.3 s, the filters' settling time), 9.5e-4 m at the first and last two samples, where both
  // filters extrapolate; the kinematics' smoothed Eq.4 is itself 2.9e-5 m and 2.8e-3 m from its raw
  // one there. Bounds: 2-3 times what was measured, and less than that change of the kinematics' own.
  const Eigen::Index settle = static_cast<Eigen::Index>(std::lround(0.3 / kDt));
  const double smoothed_inside = LargestDifference(*logged, a.reference.eq4, settle, n - settle);
  const double smoothed_all = LargestDifference(*logged, a.reference.eq4, 0, n);
  EXPECT_LT(smoothed_inside, 5e-5);
  EXPECT_LT(smoothed_all, 2e-3);
  EXPECT_LT(smoothed_inside, LargestDifference(a.reference.eq4, a.reference.eq4_raw, settle, n - settle));
  EXPECT_LT(smoothed_all, LargestDifference(a.reference.eq4, a.reference.eq4_raw, 0, n));
  RecordProperty("raw_inside_m", Measured(raw_inside));
  RecordProperty("raw_ends_m", Measured(raw_ends));
  RecordProperty("smoothed_inside_m", Measured(smoothed_inside));
  RecordProperty("smoothed_all_m", Measured(smoothed_all));
  // The motion is not so slow that any of this holds trivially: the ZMP moves by centimetres.
  EXPECT_GT(LargestDifference(*logged_raw, a.reference.eq5_raw, 1, n - 1), 1e-3);

  // Compared with the kinematics' Eq.4, and written with the other series and the checks.
  bool compared = false;
  for (const Comparison& c : a.comparisons) compared = compared || (c.a == "zmp_eq4_logged" && c.b == "zmp_eq4");
  EXPECT_TRUE(compared);
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "logged_links_test";
  CollectingSink write_sink;
  ASSERT_TRUE(WriteAnalysis(a, dir, write_sink));
  std::ifstream csv(dir / "series.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",zmp_eq4_logged.x [m],zmp_eq4_logged.y [m],zmp_eq4_logged_raw.x [m]"), std::string::npos);
  const std::string metrics = MetricsJson(a);
  EXPECT_NE(metrics.find("\"logged_links\""), std::string::npos);
  EXPECT_NE(metrics.find("\"eq4_from_logged_positions\": true"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(LoggedLinksTest, AConstantOffsetOfOneLinkIsItsDistanceAndShiftsRawEq4ByItsMoment) {
  const std::string link = "LLEG_KNEE_P";
  const Eigen::Vector3d d(0.01, -0.02, 0.03);
  const SwayingTrial base = MakeSwayingTrial();
  const SwayingTrial shifted = MakeSwayingTrial(link, d);
  CollectingSink base_sink, sink;
  const ZmpAnalysis a0 = AnalyzeOrFail(base.trial, base_sink);
  const ZmpAnalysis a = AnalyzeOrFail(shifted.trial, sink);

  const LoggedLinkCheck* check = FindCheck(a, link);
  ASSERT_NE(check, nullptr);
  EXPECT_EQ(check->compared, kSamples);
  EXPECT_NEAR(check->rms_m, d.norm(), 1e-12);
  EXPECT_NEAR(check->max_m, d.norm(), 1e-12);
  EXPECT_LT(FindCheck(a, "RLEG_KNEE_P")->max_m, 1e-12);
  // 3.7 cm is beyond the default 1 cm tolerance: the link's sanity check fails, the others pass.
  for (const SanityCheck& s : a.sanity) EXPECT_EQ(s.passed, s.name != "logged_link_position:" + link) << s.name;

  // A constant offset d of one mass m_i leaves every acceleration as it was and adds
  // m_i (d_xy (z̈_i + g) − d_z ẍ_i,xy) to Eq.4's numerators: the ZMP moves by that over Σ m (z̈ + g),
  // with the raw accelerations of the link's CoM and of the whole-body CoM (Σ m z̈ = M z̈_CoM).
  const RobotModel& model = *base.model;
  const auto i = static_cast<std::size_t>(model.FindLink(link));
  const double m_i = model.links[i].mass;
  const double M = model.TotalMass(), g = a.gravity;
  std::vector<double> link_com[3], com[3];
  for (auto& row : link_com) row.resize(kSamples);
  for (auto& row : com) row.resize(kSamples);
  KinematicsData data = MakeKinematicsData(model);
  const Channel* q = base.trial.Find(Role::kJointPositions);
  const Channel* p = base.trial.Find(Role::kBasePosition);
  const Channel* rpy = base.trial.Find(Role::kBaseRpy);
  for (std::size_t k = 0; k < kSamples; ++k) {
    RigidTransform X_WB;
    X_WB.p = p->series.sample(k);
    X_WB.R = RpyToRotation(Eigen::Vector3d(rpy->series.sample(k)));
    const Eigen::VectorXd q_k = q->series.sample(k);
    CalcForwardKinematics(model, X_WB, {q_k.data(), static_cast<std::size_t>(q_k.size())}, data);
    for (int r = 0; r < 3; ++r) {
      link_com[r][k] = data.p_WLcom[i](r);
      com[r][k] = data.p_WCom(r);
    }
  }
  std::vector<double> link_acc[3], com_acc_z(kSamples);
  for (int r = 0; r < 3; ++r) {
    link_acc[r].resize(kSamples);
    FiniteDifference(link_com[r], kDt, 2, link_acc[r]);
  }
  FiniteDifference(com[2], kDt, 2, com_acc_z);
  double largest_error = 0.0, largest_shift = 0.0;
  for (std::size_t k = 0; k < kSamples; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    const double vertical = M * (com_acc_z[k] + g);
    const Eigen::Vector2d expected =
        m_i * (d.head<2>() * (link_acc[2][k] + g) - d.z() * Eigen::Vector2d(link_acc[0][k], link_acc[1][k])) / vertical;
    const Eigen::Vector2d shift = a.logged_links.eq4_raw.p.col(K) - a0.logged_links.eq4_raw.p.col(K);
    largest_error = std::max(largest_error, (shift - expected).norm());
    largest_shift = std::max(largest_shift, shift.norm());
  }
  EXPECT_LT(largest_error, 1e-9);
  // Standing still it would be m_i d_xy / M = 1.5 mm; the sway's accelerations change it a little.
  EXPECT_NEAR(largest_shift, m_i * d.head<2>().norm() / M, 0.5e-3);
  RecordProperty("largest_shift_m", Measured(largest_shift));
  RecordProperty("largest_error_m", Measured(largest_error));
}

TEST(LoggedLinksTest, AChannelOfALinkTheModelLacksIsAWarningAndCounted) {
  const SwayingTrial swaying = MakeSwayingTrial({}, Eigen::Vector3d::Zero(), "NO_SUCH_LINK");
  CollectingSink sink;
  const ZmpAnalysis a = AnalyzeOrFail(swaying.trial, sink);
  EXPECT_EQ(sink.warning_count(), 1u);
  EXPECT_TRUE(HasDiagnostic(sink, Severity::kWarning, {"link_position:NO_SUCH_LINK", "'NO_SUCH_LINK'", "zmpbot",
                                                       "skipped"}));
  ASSERT_EQ(a.logged_links.skipped_channels.size(), 1u);
  EXPECT_EQ(a.logged_links.skipped_channels[0], "NO_SUCH_LINK");
  EXPECT_EQ(FindCheck(a, "NO_SUCH_LINK"), nullptr);
  // The other channels are checked as before, and Eq.4 from them still computed.
  EXPECT_EQ(a.logged_links.checks.size(), swaying.model->links.size());
  EXPECT_TRUE(a.logged_links.has_eq4);
}

TEST(LoggedLinksTest, MaskedLoggedValuesAndUnknownMotionAreSkippedAndCounted) {
  const SwayingTrial swaying = MakeSwayingTrial();
  // The knee's logged y at sample 100; a joint at sample 200 (the motion is unknown there).
  const Trial masked_link = WithMasked(swaying.trial, Role::kLinkPosition, "LLEG_KNEE_P", 1, {100});
  const Trial masked = WithMasked(masked_link, Role::kJointPositions, "", 3, {200});
  CollectingSink sink;
  const ZmpAnalysis a = AnalyzeOrFail(masked, sink);
  const LoggedLinkCheck* knee = FindCheck(a, "LLEG_KNEE_P");
  ASSERT_NE(knee, nullptr);
  EXPECT_EQ(knee->skipped, 2u);
  EXPECT_EQ(knee->compared, kSamples - 2);
  const LoggedLinkCheck* waist = FindCheck(a, "WAIST");
  ASSERT_NE(waist, nullptr);
  EXPECT_EQ(waist->skipped, 1u);
  EXPECT_EQ(waist->compared, kSamples - 1);
  // Eq.4 from the logged origins is undefined at both samples, and only there: each splits the
  // positions into runs that are differentiated apart, whose ends are extrapolated from inside.
  ASSERT_TRUE(a.logged_links.has_eq4);
  for (const ZmpSeries* s : {&a.logged_links.eq4_raw, &a.logged_links.eq4}) {
    EXPECT_EQ(s->undefined, 2u);
    EXPECT_TRUE(std::isnan(s->p(0, 100)));
    EXPECT_TRUE(std::isnan(s->p(1, 200)));
    EXPECT_TRUE(std::isfinite(s->p(0, 99)) && std::isfinite(s->p(0, 101)));
  }
}

// The sample simulator logs the true origins of the ankle-roll links (MuJoCo's body positions of
// the robot it simulates). The kinematics over the logged joints, which the simulator rounds to
// 16-bit encoders (σ 2.8e-5 rad each, over some 0.5 m of leg), and the true base pose put them
// within tens of micrometres, with no bias (the mean error is below 1 µm). Measured over the four
// trials: RMS 17.7-19.6 µm, max 33.9-36.8 µm. The bounds leave half as much again; a wrong joint
// sign, offset or link length would be millimetres.
class SampleTrialLinksTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SampleTrialLinksTest, TheLoggedAnklesAreWhereTheKinematicsPutThem) {
  CollectingSink import_sink;
  std::optional<ImportedTrial> imported = ImportTrial(testing::Samples("trials/" + GetParam()), {}, import_sink);
  ASSERT_TRUE(imported.has_value());
  CollectingSink sink;
  const ZmpAnalysis a = AnalyzeOrFail(imported->trial, sink);
  ASSERT_EQ(a.logged_links.checks.size(), 2u);
  for (const char* link : {"LLEG_ANKLE_R", "RLEG_ANKLE_R"}) {
    const LoggedLinkCheck* check = FindCheck(a, link);
    ASSERT_NE(check, nullptr) << link;
    EXPECT_EQ(check->compared, a.t.size()) << link;
    EXPECT_LT(check->rms_m, 30e-6) << link;
    EXPECT_LT(check->max_m, 55e-6) << link;
    RecordProperty(std::string("rms_um_") + link, Measured(check->rms_m * 1e6));
    RecordProperty(std::string("max_um_") + link, Measured(check->max_m * 1e6));
  }
  for (const SanityCheck& s : a.sanity) EXPECT_TRUE(s.passed) << s.name << ": " << s.detail;
  // Only the ankles are logged, so Eq.4 comes from the kinematics alone, and the note says why.
  EXPECT_FALSE(a.logged_links.has_eq4);
  EXPECT_EQ(a.FindZmp("zmp_eq4_logged"), nullptr);
  EXPECT_EQ(a.logged_links.unlogged_massive_links.size(), 11u);
  EXPECT_TRUE(HasDiagnostic(sink, Severity::kNote, {"LLEG_ANKLE_R", "11 of the model's 13 massive links", "WAIST",
                                                    "kinematics alone"}));
}

INSTANTIATE_TEST_SUITE_P(SampleTrials, SampleTrialLinksTest,
                         ::testing::Values("walk4-open", "walk4-stabilized", "walk8-push", "sway"),
                         ::zmpkit::testing::TestNameOf);

}  // namespace
}  // namespace zmpkit
