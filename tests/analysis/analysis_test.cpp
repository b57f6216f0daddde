// Analyze end to end on a trial made in the test: zmpbot standing still on both feet, with the
// foot wrenches statics gives. Every ZMP must be the CoM's ground projection.
#include <cmath>

#include <gtest/gtest.h>

#include "support/random_tree.h"
#include "support/test_paths.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

constexpr double kG = 9.80665;

std::shared_ptr<const RobotModel> LoadZmpbot() {
  CollectingSink sink;
  std::optional<RobotModel> model = LoadRobotModel(testing::Samples("robot/zmpbot.wrl"), {}, sink);
  if (!model) return nullptr;
  return std::make_shared<const RobotModel>(std::move(*model));
}

Channel MakeChannel(Role role, std::string qualifier, std::vector<std::string> names, Eigen::MatrixXd values) {
  Channel c;
  c.key = {role, std::move(qualifier)};
  c.frame = role == Role::kFootForce || role == Role::kFootMoment ? c.key.qualifier : "W";
  c.source = "analysis_test";
  c.series = Series::FromValues(std::move(names), std::move(values));
  return c;
}

// zmpbot standing with legs straight; the floor carries it on both soles with the CoPs placed so
// their load-weighted mean is the CoM's projection. The sensors read the floor's wrench plus the
// weight of the sole plates below them.
struct StandingTrial {
  Trial trial;
  Eigen::Vector2d com_xy;
};

// `wrench_sign` -1 writes the sensors the other way (iDynTree's parent_to_child): the model's
// sensors say so and the logged wrenches are the opposite ones.
StandingTrial MakeStandingTrial(std::size_t n, double dt, double wrench_sign = 1.0) {
  std::shared_ptr<const RobotModel> model = LoadZmpbot();
  if (wrench_sign != 1.0) {
    auto reversed = std::make_shared<RobotModel>(*model);
    for (Sensor& sensor : reversed->sensors) sensor.wrench_sign = wrench_sign;
    model = reversed;
  }
  KinematicsData data = MakeKinematicsData(*model);
  const RigidTransform X_WB = DefaultBasePose(*model);
  const std::vector<double> q(static_cast<std::size_t>(model->nq()), 0.0);
  CalcForwardKinematics(*model, X_WB, q, data);
  const double M = model->TotalMass();
  const Eigen::Vector2d com = data.p_WCom.head<2>();

  TrialBuilder builder("standing");
  TimeBase time;
  for (std::size_t k = 0; k < n; ++k) time.t.push_back(static_cast<double>(k) * dt);
  builder.SetTime(time).SetModel(model);
  builder.AddChannel(MakeChannel(Role::kJointPositions, "", model->CoordinateNames(),
                                 Eigen::MatrixXd::Zero(model->nq(), static_cast<Eigen::Index>(n))));
  builder.AddChannel(MakeChannel(Role::kBasePosition, "", {"x", "y", "z"}, X_WB.p.replicate(1, static_cast<Eigen::Index>(n))));
  builder.AddChannel(MakeChannel(Role::kBaseRpy, "", {"roll", "pitch", "yaw"}, Eigen::MatrixXd::Zero(3, static_cast<Eigen::Index>(n))));

  // Loads w_l + w_r = M g with w_l y_l + w_r y_r = M g · com_y; CoPs at (com_x, y_f) on the floor.
  const Sensor* sensors[2] = {model->FindSensor("lfsensor"), model->FindSensor("rfsensor")};
  Eigen::Vector3d p_WS[2];
  for (int f = 0; f < 2; ++f) p_WS[f] = CalcSensorPose(*model, data, *sensors[f]).p;
  const double y_l = p_WS[0].y(), y_r = p_WS[1].y();
  const double w_l = M * kG * (com.y() - y_r) / (y_l - y_r);
  const double loads[2] = {w_l, M * kG - w_l};
  for (int f = 0; f < 2; ++f) {
    const Link& foot = model->links[static_cast<std::size_t>(sensors[f]->link)];
    const RigidTransform X_WS = CalcSensorPose(*model, data, *sensors[f]);
    const Eigen::Vector3d c_W(com.x(), p_WS[f].y(), 0.0);
    const Eigen::Vector3d F_floor(0.0, 0.0, loads[f]);
    const Eigen::Vector3d weight(0.0, 0.0, -foot.mass * kG);
    const Eigen::Vector3d p_Wplate = data.X_WL[static_cast<std::size_t>(sensors[f]->link)] * foot.p_LLcom;
    const Eigen::Vector3d F_W = F_floor + weight;
    const Eigen::Vector3d M_W = (c_W - X_WS.p).cross(F_floor) + (p_Wplate - X_WS.p).cross(weight);
    builder.AddChannel(MakeChannel(Role::kFootForce, sensors[f]->name, {"x", "y", "z"},
                                   (wrench_sign * (X_WS.R.transpose() * F_W)).replicate(1, static_cast<Eigen::Index>(n))));
    builder.AddChannel(MakeChannel(Role::kFootMoment, sensors[f]->name, {"x", "y", "z"},
                                   (wrench_sign * (X_WS.R.transpose() * M_W)).replicate(1, static_cast<Eigen::Index>(n))));
  }
  CollectingSink sink;
  std::optional<Trial> trial = builder.Build(sink);
  EXPECT_TRUE(trial.has_value());
  return {std::move(*trial), com};
}

TEST(AnalysisTest, AStandingRobotHasEveryZmpAtItsCoMProjection) {
  const StandingTrial standing = MakeStandingTrial(300, 0.01);
  CollectingSink sink;
  std::optional<ZmpAnalysis> analysis = Analyze(standing.trial, AnalysisOptions{}, sink, "standing");
  ASSERT_TRUE(analysis.has_value());
  EXPECT_EQ(sink.error_count(), 0u);
  ASSERT_EQ(analysis->feet.size(), 2u);
  EXPECT_EQ(analysis->feet[0].geometry.sensor, "lfsensor");
  EXPECT_TRUE(analysis->feet[0].geometry.left);
  for (const char* name : {"zmp_eq4", "zmp_eq4_raw", "zmp_full", "zmp_full_raw", "zmp_eq5", "zmp_eq6", "zmp_actual",
                           "zmp_actual_eq8"}) {
    const ZmpSeries* s = analysis->FindZmp(name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_EQ(s->undefined, 0u) << name;
    for (Eigen::Index k = 0; k < s->p.cols(); ++k) {
      ASSERT_NEAR(s->p(0, k), standing.com_xy.x(), 1e-9) << name << " at " << k;
      ASSERT_NEAR(s->p(1, k), standing.com_xy.y(), 1e-9) << name << " at " << k;
    }
  }
  // Both feet down the whole time: one double-support phase, no events, no flags.
  ASSERT_EQ(analysis->phases.size(), 1u);
  EXPECT_EQ(analysis->phases[0].phase, Phase::kDouble);
  EXPECT_TRUE(analysis->steps.empty());
  EXPECT_TRUE(analysis->flags.empty());
  // The CoM is inside the hull of both soles: the margin is its distance to the nearest edge
  // (the soles' front or back edge: zmpbot's soles are 0.22 m long around x = 0.02).
  for (const auto& [name, margin] : analysis->margins) {
    EXPECT_GT(margin[0], 0.05) << name;
  }
  for (const SanityCheck& check : analysis->sanity) EXPECT_TRUE(check.passed) << check.name << ": " << check.detail;
  EXPECT_NEAR(analysis->sanity[0].value, 1.0, 1e-9);  // ΣF_z = m g
}

TEST(AnalysisTest, SensorsReadingTheOppositeWrenchGiveTheSameZmps) {
  const StandingTrial direct = MakeStandingTrial(100, 0.01);
  const StandingTrial reversed = MakeStandingTrial(100, 0.01, -1.0);
  for (const bool lowpass : {false, true}) {
    AnalysisOptions options;
    options.wrench_lowpass.enabled = lowpass;
    CollectingSink sink;
    const std::optional<ZmpAnalysis> a = Analyze(direct.trial, options, sink, "direct");
    const std::optional<ZmpAnalysis> b = Analyze(reversed.trial, options, sink, "reversed");
    ASSERT_TRUE(a && b);
    for (const char* name : {"zmp_actual", "zmp_actual_eq8"}) {
      const ZmpSeries* sa = a->FindZmp(name);
      const ZmpSeries* sb = b->FindZmp(name);
      ASSERT_TRUE(sa && sb) << name;
      ASSERT_EQ(sb->undefined, 0u) << name;
      for (Eigen::Index k = 0; k < sa->p.cols(); ++k) {
        ASSERT_NEAR(sb->p(0, k), reversed.com_xy.x(), 1e-9) << name << " at " << k;
        ASSERT_EQ(sa->p.col(k), sb->p.col(k)) << name << " at " << k;
      }
    }
    ASSERT_EQ(b->feet.size(), 2u);
    EXPECT_GT(b->feet[0].fz[0], 0.0);  // the floor pushes up, whichever way the sensor reads
  }
}

TEST(AnalysisTest, WithoutCompensationThePlatesWeightIsMissing) {
  const StandingTrial standing = MakeStandingTrial(100, 0.01);
  AnalysisOptions options;
  options.compensate_mass_below_sensor = false;
  CollectingSink sink;
  std::optional<ZmpAnalysis> analysis = Analyze(standing.trial, options, sink, "standing");
  ASSERT_TRUE(analysis.has_value());
  const double M = standing.trial.model()->TotalMass();
  const double plates = 2 * 0.1;  // zmpbot's two 0.1 kg sole plates
  EXPECT_NEAR(analysis->actual.fz_total[50], (M - plates) * kG, 1e-9);
}

TEST(AnalysisTest, ATrialWithoutAModelIsAnError) {
  TrialBuilder builder("no model");
  TimeBase time;
  time.t = {0.0, 0.01, 0.02};
  builder.SetTime(time);
  CollectingSink build_sink;
  std::optional<Trial> trial = builder.Build(build_sink);
  ASSERT_TRUE(trial);
  CollectingSink sink;
  EXPECT_FALSE(Analyze(*trial, AnalysisOptions{}, sink, "t.yaml").has_value());
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_NE(sink.diagnostics()[0].message.find("robot model"), std::string::npos);
}

TEST(AnalysisTest, BadOptionsAndTimeBasesAreErrorsThatSayWhy) {
  const StandingTrial standing = MakeStandingTrial(50, 0.01);
  AnalysisOptions options;
  options.derivatives.lowpass.cutoff_hz = 80.0;  // above Nyquist at 100 Hz
  options.derivatives.lowpass_scales_with_rate = false;  // given, as --lowpass-hz gives it: not scaled
  CollectingSink sink;
  EXPECT_FALSE(Analyze(standing.trial, options, sink, "standing").has_value());
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_NE(sink.diagnostics()[0].message.find("80"), std::string::npos) << sink.diagnostics()[0].message;

  options = AnalysisOptions{};
  options.contact.off_threshold_N = 50.0;  // above the on threshold
  sink.Clear();
  EXPECT_FALSE(Analyze(standing.trial, options, sink, "standing").has_value());
  EXPECT_EQ(sink.error_count(), 1u);
}

// A copy of a trial with one channel changed or left out, for the corrupt-input cases.
Trial Rebuilt(const Trial& trial, Role drop, const TimeBase* time = nullptr, std::string_view drop_component = {}) {
  TrialBuilder builder(trial.name());
  builder.SetTime(time ? *time : trial.time()).SetSettings(trial.settings()).SetModel(trial.model());
  for (const Channel& c : trial.channels()) {
    if (c.key.role == drop && drop_component.empty()) continue;
    if (c.key.role == drop) {
      // Keep every component but one.
      std::vector<std::string> names;
      std::vector<std::size_t> keep;
      for (std::size_t i = 0; i < c.series.components(); ++i) {
        if (c.series.component_names()[i] == drop_component) continue;
        names.push_back(c.series.component_names()[i]);
        keep.push_back(i);
      }
      Eigen::MatrixXd values(keep.size(), c.series.size());
      for (std::size_t r = 0; r < keep.size(); ++r) values.row(static_cast<Eigen::Index>(r)) = c.series.values().row(static_cast<Eigen::Index>(keep[r]));
      builder.AddChannel(MakeChannel(c.key.role, c.key.qualifier, names, values));
      continue;
    }
    builder.AddChannel(c);
  }
  CollectingSink sink;
  return std::move(*builder.Build(sink));
}

TEST(AnalysisTest, CorruptTrialsAreErrorsThatNameWhatIsMissing) {
  const StandingTrial standing = MakeStandingTrial(60, 0.01);
  struct Case {
    const char* what;
    Trial trial;
    const char* expected;
  };
  TimeBase uneven = standing.trial.time();
  uneven.t[30] += 0.004;  // one step of 14 ms, one of 6 ms among 10 ms steps
  std::vector<Case> cases;
  cases.push_back({"a joint not logged", Rebuilt(standing.trial, Role::kJointPositions, nullptr, "RLEG_KNEE_P"), "RLEG_KNEE_P"});
  cases.push_back({"no base pose", Rebuilt(standing.trial, Role::kBasePosition), "base position"});
  cases.push_back({"no joint positions", Rebuilt(standing.trial, Role::kJointPositions), "no joint positions"});
  cases.push_back({"an uneven time base", Rebuilt(standing.trial, Role::kOther, &uneven), "not uniform"});
  for (Case& c : cases) {
    CollectingSink sink;
    EXPECT_FALSE(Analyze(c.trial, AnalysisOptions{}, sink, "t.yaml").has_value()) << c.what;
    ASSERT_EQ(sink.error_count(), 1u) << c.what;
    EXPECT_NE(sink.diagnostics()[0].message.find(c.expected), std::string::npos) << c.what << ": " << sink.diagnostics()[0].message;
    EXPECT_EQ(sink.diagnostics()[0].path, "t.yaml");
  }
}

TEST(AnalysisTest, MaskedSamplesAreNaNAndCountedNotDropped) {
  // Two masked joint samples and a masked force sample: the motion is NaN there (and counted), the
  // reference ZMP is NaN there, and the foot's force is unknown there; nothing else moves.
  const StandingTrial standing = MakeStandingTrial(100, 0.01);
  TrialBuilder builder("masked");
  builder.SetTime(standing.trial.time()).SetModel(standing.trial.model());
  for (const Channel& c : standing.trial.channels()) {
    Channel copy = c;
    if (c.key.role == Role::kJointPositions) { copy.series.Mask(3, 40); copy.series.Mask(3, 41); }
    if (c.key.role == Role::kFootForce && c.key.qualifier == "lfsensor") copy.series.Mask(2, 70);
    builder.AddChannel(std::move(copy));
  }
  CollectingSink build_sink;
  const Trial trial = *builder.Build(build_sink);
  CollectingSink sink;
  std::optional<ZmpAnalysis> a = Analyze(trial, AnalysisOptions{}, sink, "masked");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->motion.invalid_samples, 2u);
  EXPECT_EQ(sink.warning_count(), 1u);  // the masked motion samples, counted where the user sees them
  EXPECT_TRUE(std::isnan(a->reference.eq4.p(0, 40)));
  EXPECT_TRUE(std::isnan(a->reference.eq4_raw.p(0, 41)));
  EXPECT_GE(a->reference.eq4.undefined, 2u);
  EXPECT_NEAR(a->reference.eq4.p(0, 20), standing.com_xy.x(), 1e-9);
  // The force in world needs the foot's pose too: the two masked joint samples and the masked force.
  EXPECT_EQ(a->feet[0].contact.unknown_samples, 3u);
  EXPECT_EQ(a->feet[1].contact.unknown_samples, 2u);
  EXPECT_TRUE(std::isnan(a->actual.exact.p(0, 70)));  // a foot in contact with an unknown wrench
  EXPECT_NEAR(a->actual.exact.p(0, 69), standing.com_xy.x(), 1e-9);
}

TEST(AnalysisTest, ATrialOfOneSampleIsAnError) {
  const StandingTrial standing = MakeStandingTrial(1, 0.01);
  CollectingSink sink;
  EXPECT_FALSE(Analyze(standing.trial, AnalysisOptions{}, sink, "one.yaml").has_value());
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_NE(sink.diagnostics()[0].message.find("1 sample"), std::string::npos) << sink.diagnostics()[0].message;
}

// A model without joints (one free body, a thrown box): no joint channel is needed, the motion is
// the base's alone, and one body has no orbital momentum, so Eq.4 is Eq.5.
TEST(AnalysisTest, AModelWithoutJointsIsTheBaseAlone) {
  auto model = std::make_shared<RobotModel>();
  model->name = "box";
  model->links.push_back(testing::MakeLink("box", -1, JointType::kFree, {0, 0, 0}, {0, 0, 1}, -1, 3.0, {0.01, 0.0, 0.0}));
  model->links[0].I_Lcom_L = Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal();
  const std::size_t n = 200;
  const double dt = 0.01;
  TrialBuilder builder("box");
  TimeBase time;
  Eigen::MatrixXd p(3, static_cast<Eigen::Index>(n)), rpy(3, static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    time.t.push_back(t);
    p.col(static_cast<Eigen::Index>(k)) = Eigen::Vector3d(0.1 * std::sin(2.0 * t), 0.05 * t, 0.6 + 0.02 * std::cos(3.0 * t));
    rpy.col(static_cast<Eigen::Index>(k)) = Eigen::Vector3d(0.1 * std::sin(t), 0.2 * std::sin(1.5 * t), 0.3 * t);
  }
  builder.SetTime(time).SetModel(model);
  builder.AddChannel(MakeChannel(Role::kBasePosition, "", {"x", "y", "z"}, p));
  builder.AddChannel(MakeChannel(Role::kBaseRpy, "", {"roll", "pitch", "yaw"}, rpy));
  CollectingSink sink;
  std::optional<Trial> trial = builder.Build(sink);
  ASSERT_TRUE(trial.has_value());
  std::optional<ZmpAnalysis> a = Analyze(*trial, AnalysisOptions{}, sink, "box");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(sink.error_count(), 0u);
  for (const auto& [eq4, eq5] : {std::pair{"zmp_eq4", "zmp_eq5"}, std::pair{"zmp_eq4_raw", "zmp_eq5_raw"}}) {
    const ZmpSeries* four = a->FindZmp(eq4);
    const ZmpSeries* five = a->FindZmp(eq5);
    ASSERT_NE(four, nullptr);
    ASSERT_NE(five, nullptr);
    EXPECT_EQ(four->undefined, 0u) << eq4;
    for (Eigen::Index k = 0; k < four->p.cols(); ++k) {
      ASSERT_NEAR(four->p(0, k), five->p(0, k), 1e-12) << eq4 << " at " << k;
      ASSERT_NEAR(four->p(1, k), five->p(1, k), 1e-12) << eq4 << " at " << k;
    }
  }
  // Turning, the box's spin moves the full ZMP off Eq.4.
  double largest_spin_shift = 0.0;
  for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(n); ++k) {
    largest_spin_shift = std::max(largest_spin_shift, (a->FindZmp("zmp_full")->p.col(k) - a->FindZmp("zmp_eq4")->p.col(k)).norm());
  }
  EXPECT_GT(largest_spin_shift, 1e-5);
}

// A logged link position is checked against the model's kinematics; with only some massive links
// logged, Eq.4 comes from the kinematics alone, and a note names the links that lack a position.
TEST(AnalysisTest, LoggedLinkPositionsAreCheckedAndTheUnloggedMassiveLinksNamed) {
  const StandingTrial standing = MakeStandingTrial(50, 0.01);
  TrialBuilder builder("standing");
  builder.SetTime(standing.trial.time()).SetSettings(standing.trial.settings()).SetModel(standing.trial.model());
  for (const Channel& c : standing.trial.channels()) builder.AddChannel(c);
  // The base link's origin logged at the world's origin, 0.7 m below where the base stands.
  builder.AddChannel(MakeChannel(Role::kLinkPosition, "WAIST", {"x", "y", "z"}, Eigen::MatrixXd::Zero(3, 50)));
  CollectingSink sink;
  std::optional<Trial> trial = builder.Build(sink);
  ASSERT_TRUE(trial.has_value());
  std::optional<ZmpAnalysis> a = Analyze(*trial, AnalysisOptions{}, sink, "standing");
  ASSERT_TRUE(a.has_value());
  bool named = false;
  for (const Diagnostic& d : sink.diagnostics()) {
    named = named || (d.severity == Severity::kNote && d.message.find("(WAIST)") != std::string::npos &&
                      d.message.find("12 of the model's 13 massive links") != std::string::npos &&
                      d.message.find("LLEG_HIP_Y") != std::string::npos &&
                      d.message.find("kinematics alone") != std::string::npos);
  }
  EXPECT_TRUE(named);
  EXPECT_FALSE(a->logged_links.has_eq4);
  EXPECT_EQ(a->FindZmp("zmp_eq4_logged"), nullptr);
  ASSERT_EQ(a->logged_links.checks.size(), 1u);
  const LoggedLinkCheck& check = a->logged_links.checks[0];
  const double height = DefaultBasePose(*standing.trial.model()).p.norm();
  EXPECT_EQ(check.compared, 50u);
  EXPECT_NEAR(check.rms_m, height, 1e-12);
  EXPECT_NEAR(check.max_m, height, 1e-12);
  ASSERT_FALSE(a->sanity.empty());
  EXPECT_EQ(a->sanity.back().name, "logged_link_position:WAIST");
  EXPECT_FALSE(a->sanity.back().passed);
}

}  // namespace
}  // namespace zmpkit

namespace zmpkit {
namespace {

// A copy of a trial with one channel's values replaced.
Trial WithValues(const Trial& trial, Role role, std::string_view qualifier, const Eigen::MatrixXd& values) {
  TrialBuilder builder(trial.name());
  builder.SetTime(trial.time()).SetSettings(trial.settings()).SetModel(trial.model());
  for (const Channel& c : trial.channels()) {
    if (c.key.role == role && c.key.qualifier == qualifier) {
      builder.AddChannel(MakeChannel(role, c.key.qualifier, c.series.component_names(), values));
    } else {
      builder.AddChannel(c);
    }
  }
  CollectingSink sink;
  return std::move(*builder.Build(sink));
}

const SanityCheck& Check(const ZmpAnalysis& a, const std::string& name) {
  for (const SanityCheck& check : a.sanity) {
    if (check.name == name) return check;
  }
  throw std::runtime_error("no sanity check " + name);
}

ZmpAnalysis AnalyzeOrFail(const Trial& trial, const AnalysisOptions& options = {}) {
  CollectingSink sink;
  std::optional<ZmpAnalysis> a = Analyze(trial, options, sink, "standing");
  if (!a) throw std::runtime_error("the analysis failed");
  return std::move(*a);
}

// The standing robot passes every check (AStandingRobotHasEveryZmpAtItsCoMProjection); each case
// below breaks one thing and the check made for it fires.
TEST(SanityChecks, ABasePoseThatJumpsFires) {
  const StandingTrial standing = MakeStandingTrial(300, 0.01);
  EXPECT_TRUE(Check(AnalyzeOrFail(standing.trial), "base_pose_jump").passed);
  Eigen::MatrixXd p = standing.trial.Find(Role::kBasePosition)->series.values();
  p.rightCols(150).row(0).array() += 0.05;  // 5 cm in one sample: an estimator's reset
  const ZmpAnalysis a = AnalyzeOrFail(WithValues(standing.trial, Role::kBasePosition, "", p));
  const SanityCheck& jump = Check(a, "base_pose_jump");
  EXPECT_FALSE(jump.passed);
  EXPECT_GT(jump.value, 10.0) << jump.detail;  // [g]
}

TEST(SanityChecks, AReferenceZmpOutsideTheSupportForMuchOfTheStanceFires) {
  const StandingTrial standing = MakeStandingTrial(300, 0.01);
  const SanityCheck pass = Check(AnalyzeOrFail(standing.trial), "reference_zmp_in_support");  // a copy: the analysis is a temporary
  EXPECT_TRUE(pass.passed);
  EXPECT_EQ(pass.value, 0.0);
  // The base swaying 2 cm at 3 Hz: the CoM's acceleration (0.7 g, no jump) swings the reference ZMP
  // by z ẍ / g, some 0.3 m, off the soles.
  Eigen::MatrixXd p = standing.trial.Find(Role::kBasePosition)->series.values();
  for (Eigen::Index k = 0; k < p.cols(); ++k) p(0, k) += 0.02 * std::sin(2 * M_PI * 3.0 * 0.01 * static_cast<double>(k));
  const ZmpAnalysis a = AnalyzeOrFail(WithValues(standing.trial, Role::kBasePosition, "", p));
  EXPECT_TRUE(Check(a, "base_pose_jump").passed) << Check(a, "base_pose_jump").detail;
  const SanityCheck& outside = Check(a, "reference_zmp_in_support");
  EXPECT_FALSE(outside.passed);
  EXPECT_GT(outside.value, 0.3) << outside.detail;
}

TEST(SanityChecks, SolesFarFromTheZmpPlaneFire) {
  const StandingTrial standing = MakeStandingTrial(100, 0.01);
  const SanityCheck pass = Check(AnalyzeOrFail(standing.trial), "sole_on_plane:lfsensor");  // a copy: the analysis is a temporary
  EXPECT_TRUE(pass.passed);
  EXPECT_LT(pass.value, 1e-9);
  AnalysisOptions options;
  options.plane_z_m = 0.1;
  const SanityCheck fire = Check(AnalyzeOrFail(standing.trial, options), "sole_on_plane:lfsensor");  // a copy: the analysis is a temporary
  EXPECT_FALSE(fire.passed);
  EXPECT_NEAR(fire.value, 0.1, 1e-9);
}

TEST(SanityChecks, StanceForceSignCountsLoadedSamplesOnly) {
  const StandingTrial standing = MakeStandingTrial(200, 0.01);
  const Eigen::MatrixXd F = standing.trial.Find(Role::kFootForce, "lfsensor")->series.values();
  // Half the time in the air with a bias of -40 N (below -30 N, the on threshold): a healthy foot.
  // Counting every sample, half of them would read "upside down".
  Eigen::MatrixXd biased = F;
  biased.rightCols(100).setZero();
  biased.rightCols(100).row(2).setConstant(-40.0);
  const ZmpAnalysis healthy = AnalyzeOrFail(WithValues(standing.trial, Role::kFootForce, "lfsensor", biased));
  const SanityCheck& pass = Check(healthy, "stance_force_sign:lfsensor");
  EXPECT_TRUE(pass.passed) << pass.detail;
  EXPECT_EQ(pass.value, 0.0);
  // A sensor upside down: every loaded sample negative.
  const ZmpAnalysis flipped = AnalyzeOrFail(WithValues(standing.trial, Role::kFootForce, "lfsensor", -F));
  const SanityCheck& fire = Check(flipped, "stance_force_sign:lfsensor");
  EXPECT_FALSE(fire.passed);
  EXPECT_EQ(fire.value, 1.0);
}

TEST(SanityChecks, ForceBalanceOverContactAndOverAllSamples) {
  const StandingTrial standing = MakeStandingTrial(200, 0.01);
  const ZmpAnalysis good = AnalyzeOrFail(standing.trial);
  EXPECT_NEAR(Check(good, "vertical_force_balance_all").value, 1.0, 1e-9);
  EXPECT_TRUE(Check(good, "vertical_force_balance_all").passed);
  // The right foot carries the whole weight; the left reads +25 N, under the contact threshold: in
  // contact the balance is right, over all samples the left foot's 25 N show.
  const RobotModel& model = *standing.trial.model();
  const double M = model.TotalMass();
  const double plate = model.links[static_cast<std::size_t>(model.FindSensor("rfsensor")->link)].mass;
  Eigen::MatrixXd left = Eigen::MatrixXd::Zero(3, 200), right = Eigen::MatrixXd::Zero(3, 200);
  left.row(2).setConstant(25.0);
  right.row(2).setConstant((M - plate) * kG);
  Trial one_foot = WithValues(standing.trial, Role::kFootForce, "lfsensor", left);
  one_foot = WithValues(one_foot, Role::kFootForce, "rfsensor", right);
  const ZmpAnalysis a = AnalyzeOrFail(one_foot);
  const SanityCheck& contact = Check(a, "vertical_force_balance");
  const SanityCheck& all = Check(a, "vertical_force_balance_all");
  EXPECT_NEAR(contact.value, 1.0, 1e-6) << contact.detail;
  EXPECT_TRUE(contact.passed);
  // The left plate's weight is added back too (compensation), so the left reads 25 N + its plate.
  const double left_plate = model.links[static_cast<std::size_t>(model.FindSensor("lfsensor")->link)].mass;
  EXPECT_NEAR(all.value, 1.0 + (25.0 + left_plate * kG) / (M * kG), 1e-6) << all.detail;
  EXPECT_FALSE(all.passed);
}

}  // namespace
}  // namespace zmpkit

namespace zmpkit {
namespace {

// Defaults that scale with the rate: a 50 Hz log analyses with no options, at a cut-off of half
// Nyquist, and says so; 100 Hz keeps 25 Hz; a cut-off given explicitly is taken as given.
TEST(RateScaledDefaults, A50HzLogWorksWithoutOptionsAndSaysWhatChanged) {
  const StandingTrial at50 = MakeStandingTrial(150, 0.02);
  CollectingSink sink;
  std::optional<ZmpAnalysis> a = Analyze(at50.trial, AnalysisOptions{}, sink, "standing50");
  ASSERT_TRUE(a.has_value());
  EXPECT_DOUBLE_EQ(a->options.derivatives.lowpass.cutoff_hz, 12.5);
  EXPECT_EQ(a->savitzky_golay_window_samples, 5);
  ASSERT_EQ(a->setting_notes.size(), 2u);
  EXPECT_NE(a->setting_notes[0].find("12.5 Hz used"), std::string::npos) << a->setting_notes[0];
  EXPECT_NE(a->setting_notes[1].find("5 samples"), std::string::npos) << a->setting_notes[1];
  EXPECT_GE(sink.diagnostics().size(), 2u);
  for (const SanityCheck& check : a->sanity) EXPECT_TRUE(check.passed) << check.name;

  const StandingTrial at100 = MakeStandingTrial(150, 0.01);
  CollectingSink sink100;
  std::optional<ZmpAnalysis> b = Analyze(at100.trial, AnalysisOptions{}, sink100, "standing100");
  ASSERT_TRUE(b.has_value());
  EXPECT_DOUBLE_EQ(b->options.derivatives.lowpass.cutoff_hz, 25.0);

  AnalysisOptions explicit_cutoff;
  explicit_cutoff.derivatives.lowpass_scales_with_rate = false;  // --lowpass-hz 25
  EXPECT_NE(CheckAnalysisOptions(explicit_cutoff, 0.02), "");
  EXPECT_EQ(CheckAnalysisOptions(explicit_cutoff, 0.01), "");
}

TEST(RateScaledDefaults, TheBaseHasItsOwnSmoothing) {
  const StandingTrial standing = MakeStandingTrial(300, 0.01);
  Eigen::MatrixXd rpy = standing.trial.Find(Role::kBaseRpy)->series.values();
  for (Eigen::Index k = 0; k < rpy.cols(); ++k) rpy(2, k) += 0.05 * std::sin(2 * M_PI * 4.0 * 0.01 * static_cast<double>(k));
  const Trial swaying = WithValues(standing.trial, Role::kBaseRpy, "", rpy);
  AnalysisOptions options;
  const ZmpAnalysis same = AnalyzeOrFail(swaying, options);
  options.derivatives.base_lowpass = ButterworthOptions{true, 1.0, 2};
  const ZmpAnalysis smooth = AnalyzeOrFail(swaying, options);
  // The joints do not move, so only the base's smoothing acts on the links' spin: a 1 Hz low-pass
  // takes most of the 4 Hz yaw sway's rate away (the 25 Hz one keeps it).
  ASSERT_EQ(same.motion.spin_W.cols(), smooth.motion.spin_W.cols());
  const Eigen::Index mid = same.motion.spin_W.cols() / 2;
  const double kept = same.motion.spin_W.row(2).segment(mid - 50, 100).cwiseAbs().maxCoeff();
  const double left = smooth.motion.spin_W.row(2).segment(mid - 50, 100).cwiseAbs().maxCoeff();
  EXPECT_GT(kept, 0.0);
  EXPECT_LT(left, 0.1 * kept) << left << " of " << kept;
  options.derivatives.base_lowpass = ButterworthOptions{true, 80.0, 2};  // above Nyquist at 100 Hz
  EXPECT_NE(CheckAnalysisOptions(options, 0.01).find("base smoothing"), std::string::npos);
}

}  // namespace
}  // namespace zmpkit
