// Logged velocities in place of differentiated ones (--derivatives, DerivativeOptions::source) on a
// trial made in the test: a free body with one arm, moving along closed forms, so the CoM's
// acceleration and Eq.5's ZMP are known exactly.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "support/diagnostics_text.h"
#include "support/random_tree.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/core/frames.h"

namespace zmpkit {
namespace {

constexpr double kG = 9.80665;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kArm = 0.3, kShoulder = 0.2, kBodyMass = 3.0, kArmMass = 1.0;

// A 3 kg body (CoM at its origin) with a 1 kg arm turning about y at 0.2 m above it, its CoM 0.3 m
// out along x: the arm's CoM is p + R (0, 0, 0.2) + R R_y(q) (0.3, 0, 0).
std::shared_ptr<const RobotModel> BodyWithArm(const RigidTransform& X_LS_imu = RigidTransform::Identity()) {
  auto model = std::make_shared<RobotModel>();
  model->name = "body_with_arm";
  model->links.push_back(testing::MakeLink("body", -1, JointType::kFree, {0, 0, 0}, {0, 0, 1}, -1, kBodyMass, {0, 0, 0}));
  model->links.push_back(testing::MakeLink("arm", 0, JointType::kRevolute, {0, 0, kShoulder}, {0, 1, 0}, 0, kArmMass,
                                           {kArm, 0, 0}));
  model->links[0].I_Lcom_L = Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal();
  model->links[1].I_Lcom_L = Eigen::Vector3d(0.001, 0.01, 0.01).asDiagonal();
  model->links[1].joint.name = "shoulder";
  Sensor imu;
  imu.name = "imu";
  imu.type = Sensor::Type::kGyro;
  imu.link = 0;
  imu.X_LS = X_LS_imu;
  model->sensors.push_back(imu);
  return model;
}

// The closed-form motion: base position p(t), no turning of the base, arm angle q(t), with their
// first and second derivatives.
struct Motion {
  static Eigen::Vector3d P(double t) { return {0.1 * std::sin(2 * t), 0.05 * t, 0.6 + 0.02 * std::cos(3 * t)}; }
  static Eigen::Vector3d V(double t) { return {0.2 * std::cos(2 * t), 0.05, -0.06 * std::sin(3 * t)}; }
  static Eigen::Vector3d A(double t) { return {-0.4 * std::sin(2 * t), 0.0, -0.18 * std::cos(3 * t)}; }
  static double Q(double t) { return 0.5 * std::sin(2.5 * t); }
  static double Qd(double t) { return 1.25 * std::cos(2.5 * t); }
  static double Qdd(double t) { return -3.125 * std::sin(2.5 * t); }
  // Eq.5 for the whole-body CoM c = (m_b p + m_a (p + (0.3 cos q, 0, 0.2 − 0.3 sin q))) / M.
  static Eigen::Vector2d Zmp(double t) {
    const double M = kBodyMass + kArmMass, s = kArmMass / M;
    const double q = Q(t), qd = Qd(t), qdd = Qdd(t);
    const Eigen::Vector3d c = P(t) + s * Eigen::Vector3d(kArm * std::cos(q), 0, kShoulder - kArm * std::sin(q));
    const Eigen::Vector3d a = A(t) + s * Eigen::Vector3d(kArm * (-std::sin(q) * qdd - std::cos(q) * qd * qd), 0,
                                                       kArm * (-std::cos(q) * qdd + std::sin(q) * qd * qd));
    return {c.x() - a.x() * c.z() / (a.z() + kG), c.y() - a.y() * c.z() / (a.z() + kG)};
  }
};

Channel MakeChannel(Role role, std::string qualifier, std::string frame, std::vector<std::string> names, Eigen::MatrixXd values) {
  Channel c;
  c.key = {role, std::move(qualifier)};
  c.frame = std::move(frame);
  c.source = "logged_derivatives_test";
  c.series = Series::FromValues(std::move(names), std::move(values));
  return c;
}

struct Options {
  double position_noise_m{0.0}, angle_noise_rad{0.0};
  bool log_joint_velocity{true}, log_base_velocity{true};
  int velocity_delay_samples{0};
};

// n samples at dt of the closed-form motion, positions with white noise, velocities exact.
Trial MakeTrial(const Options& o, std::size_t n = 2000, double dt = 0.002,
                std::shared_ptr<const RobotModel> model = BodyWithArm()) {
  std::mt19937 random(5);
  std::normal_distribution<double> unit(0.0, 1.0);
  const auto N = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd p(3, N), rpy = Eigen::MatrixXd::Zero(3, N), q(1, N), v(3, N), w = Eigen::MatrixXd::Zero(3, N), qd(1, N);
  TimeBase time;
  for (Eigen::Index k = 0; k < N; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double late = t - o.velocity_delay_samples * dt;
    time.t.push_back(t);
    p.col(k) = Motion::P(t) + o.position_noise_m * Eigen::Vector3d(unit(random), unit(random), unit(random));
    q(0, k) = Motion::Q(t) + o.angle_noise_rad * unit(random);
    v.col(k) = Motion::V(late);
    qd(0, k) = Motion::Qd(late);
  }
  TrialBuilder builder("arm");
  builder.SetTime(time).SetModel(std::move(model));
  builder.AddChannel(MakeChannel(Role::kBasePosition, "", "W", {"x", "y", "z"}, p));
  builder.AddChannel(MakeChannel(Role::kBaseRpy, "", "W", {"roll", "pitch", "yaw"}, rpy));
  builder.AddChannel(MakeChannel(Role::kJointPositions, "", "", {"shoulder"}, q));
  if (o.log_joint_velocity) builder.AddChannel(MakeChannel(Role::kJointVelocities, "", "", {"shoulder"}, qd));
  if (o.log_base_velocity) {
    builder.AddChannel(MakeChannel(Role::kBaseLinearVelocity, "", "W", {"x", "y", "z"}, v));
    builder.AddChannel(MakeChannel(Role::kBaseAngularVelocity, "", "W", {"x", "y", "z"}, w));
  }
  CollectingSink sink;
  std::optional<Trial> trial = builder.Build(sink);
  EXPECT_TRUE(trial.has_value()) << testing::AllDiagnostics(sink);
  return std::move(*trial);
}

ZmpAnalysis AnalyzeAs(const Trial& trial, DerivativeSource source, CollectingSink& sink) {
  AnalysisOptions options;
  options.derivatives.source = source;
  std::optional<ZmpAnalysis> a = Analyze(trial, options, sink, "arm");
  EXPECT_TRUE(a.has_value()) << testing::AllDiagnostics(sink);
  return std::move(*a);
}

// RMS distance of a ZMP from the closed form over the middle 80 % (the filters' edges aside).
double ZmpError(const ZmpAnalysis& a, const char* name) {
  const ZmpSeries* s = a.FindZmp(name);
  const std::size_t n = a.t.size();
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t k = n / 10; k < n - n / 10; ++k) {
    const Eigen::Vector2d truth = Motion::Zmp(a.t[k]);
    const Eigen::Vector2d got = s->p.col(static_cast<Eigen::Index>(k));
    if (!got.allFinite()) continue;
    sum += (got - truth).squaredNorm();
    ++count;
  }
  return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : kNaN;
}

TEST(LoggedDerivatives, ExactLoggedVelocitiesGiveTheClosedFormZmpBetterThanNoisyPositions) {
  const Trial trial = MakeTrial({.position_noise_m = 2e-4, .angle_noise_rad = 1e-3});
  CollectingSink sink;
  const ZmpAnalysis logged = AnalyzeAs(trial, DerivativeSource::kAuto, sink);
  const ZmpAnalysis differentiated = AnalyzeAs(trial, DerivativeSource::kDifferentiate, sink);
  ASSERT_TRUE(logged.motion.com_velocity_logged);
  ASSERT_FALSE(differentiated.motion.com_velocity_logged);
  const double e_logged = ZmpError(logged, "zmp_eq5"), e_diff = ZmpError(differentiated, "zmp_eq5");
  RecordProperty("eq5_rms_error_logged_m", std::to_string(e_logged));
  RecordProperty("eq5_rms_error_differentiated_m", std::to_string(e_diff));
  // One derivative of exact velocities against two of noisy positions.
  EXPECT_LT(e_logged, 0.5 * e_diff) << "logged " << e_logged << " m, differentiated " << e_diff << " m";
  EXPECT_LT(e_logged, 2e-3);
  // Eq.4 and the full ZMP use the logged rates too (the momenta): better as well.
  EXPECT_LT(ZmpError(logged, "zmp_eq4"), ZmpError(differentiated, "zmp_eq4"));
  // The choice is reported per quantity.
  ASSERT_EQ(logged.motion.derivative_choices.size(), 3u);
  for (const DerivativeChoice& c : logged.motion.derivative_choices) EXPECT_TRUE(c.logged) << c.quantity;
  for (const DerivativeChoice& c : differentiated.motion.derivative_choices) EXPECT_FALSE(c.logged) << c.quantity;
}

// --derivatives differentiate ignores the logged velocities: the numbers of a trial without them, to the bit.
TEST(LoggedDerivatives, DifferentiateIgnoresTheLoggedOnes) {
  const Trial with = MakeTrial({.position_noise_m = 1e-4, .angle_noise_rad = 1e-3}, 600);
  const Trial without =
      MakeTrial({.position_noise_m = 1e-4, .angle_noise_rad = 1e-3, .log_joint_velocity = false, .log_base_velocity = false}, 600);
  CollectingSink sink;
  const ZmpAnalysis a = AnalyzeAs(with, DerivativeSource::kDifferentiate, sink);
  const ZmpAnalysis b = AnalyzeAs(without, DerivativeSource::kAuto, sink);
  for (const char* name : {"zmp_eq5", "zmp_eq4", "zmp_full", "dcm"}) {
    const ZmpSeries *x = a.FindZmp(name), *y = b.FindZmp(name);
    for (Eigen::Index k = 0; k < x->p.cols(); ++k) {
      ASSERT_EQ(x->p(0, k), y->p(0, k)) << name << " at " << k;
      ASSERT_EQ(x->p(1, k), y->p(1, k)) << name << " at " << k;
    }
  }
  EXPECT_NE(testing::AllDiagnostics(sink).find("--derivatives differentiate: the logged joint_velocities are not used"), std::string::npos)
      << testing::AllDiagnostics(sink);
}

// --derivatives logged on a trial without them: differentiated, and a warning per quantity.
TEST(LoggedDerivatives, LoggedWithoutLoggedValuesWarns) {
  const Trial trial = MakeTrial({.log_joint_velocity = false, .log_base_velocity = false}, 300);
  CollectingSink sink;
  const ZmpAnalysis a = AnalyzeAs(trial, DerivativeSource::kLogged, sink);
  EXPECT_FALSE(a.motion.com_velocity_logged);
  EXPECT_NE(testing::AllDiagnostics(sink).find("--derivatives logged: the trial has no joint velocities"), std::string::npos) << testing::AllDiagnostics(sink);
  EXPECT_NE(testing::AllDiagnostics(sink).find("no base angular velocity"), std::string::npos) << testing::AllDiagnostics(sink);
}

// A logged velocity that lags (a filtered estimate: 4 samples) is found out by the comparison.
TEST(LoggedDerivatives, TheComparisonFindsALaggedLog) {
  const Trial trial = MakeTrial({.velocity_delay_samples = 4});
  CollectingSink sink;
  const ZmpAnalysis a = AnalyzeAs(trial, DerivativeSource::kAuto, sink);
  const DerivativeChoice& joints = a.motion.derivative_choices[0];
  ASSERT_EQ(joints.quantity, "joint velocities");
  EXPECT_NEAR(joints.lag_s, 4 * a.dt, 0.5 * a.dt);
  // A noise-free log on time: no lag, and the logged and differentiated ones agree.
  const ZmpAnalysis on_time = AnalyzeAs(MakeTrial({}), DerivativeSource::kAuto, sink);
  EXPECT_NEAR(on_time.motion.derivative_choices[0].lag_s, 0.0, 0.2 * a.dt);
  EXPECT_LT(on_time.motion.derivative_choices[0].rms_difference, 0.01 * on_time.motion.derivative_choices[0].rms_differentiated);
  EXPECT_NE(testing::AllDiagnostics(sink).find("joint velocities: logged joint_velocities"), std::string::npos) << testing::AllDiagnostics(sink);
}

// Masked logged samples are masked downstream, never filled from a differentiated value.
TEST(LoggedDerivatives, MaskedLoggedVelocitiesStayMasked) {
  Trial base = MakeTrial({}, 600);
  TrialBuilder builder("masked");
  builder.SetTime(base.time()).SetModel(base.model());
  for (const Channel& c : base.channels()) {
    Channel copy = c;
    if (c.key.role == Role::kJointVelocities) {
      Eigen::MatrixXd values = c.series.values();
      for (Eigen::Index k = 300; k < 310; ++k) values(0, k) = kNaN;
      copy.series = Series::FromValues(c.series.component_names(), values);
    }
    builder.AddChannel(copy);
  }
  CollectingSink build_sink;
  const Trial trial = *builder.Build(build_sink);
  CollectingSink sink;
  const ZmpAnalysis a = AnalyzeAs(trial, DerivativeSource::kAuto, sink);
  EXPECT_EQ(a.motion.derivative_choices[0].masked_samples, 10u);
  for (Eigen::Index k = 300; k < 310; ++k) EXPECT_TRUE(std::isnan(a.FindZmp("zmp_eq4")->p(0, k))) << k;
  EXPECT_TRUE(std::isfinite(a.FindZmp("zmp_eq4")->p(0, 100)));
  EXPECT_NE(testing::AllDiagnostics(sink).find("10 samples have a masked logged value"), std::string::npos) << testing::AllDiagnostics(sink);
}

// The base's angular velocity in world, in the base frame, or from a gyro on the base's link (its
// mounting turned 90° about z and 30° about x) give one result.
TEST(LoggedDerivatives, AngularVelocityFramesAndABaseImuAgree) {
  const std::size_t n = 800;
  const double dt = 0.002;
  const RigidTransform X_LS{RpyToRotation(0.5236, 0.0, 1.5708), Eigen::Vector3d(0.05, 0, 0.1)};
  std::shared_ptr<const RobotModel> model = BodyWithArm(X_LS);
  // A turning base: rpy(t), ω_W from the angles' rates (the analysis's formula), ω_B = R_WBᵀ ω_W.
  const auto N = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd rpy(3, N), w_W(3, N), w_B(3, N), w_S(3, N);
  for (Eigen::Index k = 0; k < N; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Eigen::Vector3d a(0.1 * std::sin(t), 0.2 * std::sin(1.5 * t), 0.3 * t);
    const Eigen::Vector3d ad(0.1 * std::cos(t), 0.3 * std::cos(1.5 * t), 0.3);
    rpy.col(k) = a;
    const double sp = std::sin(a(1)), cp = std::cos(a(1)), sy = std::sin(a(2)), cy = std::cos(a(2));
    w_W.col(k) = Eigen::Vector3d(-sy * ad(1) + cy * cp * ad(0), cy * ad(1) + sy * cp * ad(0), ad(2) - sp * ad(0));
    const Eigen::Matrix3d R_WB = RpyToRotation(a);
    w_B.col(k) = R_WB.transpose() * w_W.col(k);
    w_S.col(k) = X_LS.R.transpose() * w_B.col(k);
  }
  const auto make = [&](Role role, const std::string& qualifier, const std::string& frame, const Eigen::MatrixXd& w) {
    const Trial plain = MakeTrial({.log_base_velocity = false}, n, dt, model);
    TrialBuilder builder("turning");
    builder.SetTime(plain.time()).SetModel(model);
    for (const Channel& c : plain.channels()) {
      if (c.key.role == Role::kBaseRpy) {
        builder.AddChannel(MakeChannel(Role::kBaseRpy, "", "W", {"roll", "pitch", "yaw"}, rpy));
      } else {
        builder.AddChannel(c);
      }
    }
    builder.AddChannel(MakeChannel(role, qualifier, frame, {"x", "y", "z"}, w));
    CollectingSink sink;
    return std::move(*builder.Build(sink));
  };
  CollectingSink sink;
  const ZmpAnalysis world = AnalyzeAs(make(Role::kBaseAngularVelocity, "", "W", w_W), DerivativeSource::kAuto, sink);
  const ZmpAnalysis body = AnalyzeAs(make(Role::kBaseAngularVelocity, "", "B", w_B), DerivativeSource::kAuto, sink);
  const ZmpAnalysis gyro = AnalyzeAs(make(Role::kImuAngularVelocity, "imu", "", w_S), DerivativeSource::kAuto, sink);
  ASSERT_TRUE(world.motion.derivative_choices[2].logged);
  ASSERT_TRUE(gyro.motion.derivative_choices[2].logged) << testing::AllDiagnostics(sink);
  EXPECT_EQ(gyro.motion.derivative_choices[2].source, "logged imu_angular_velocity:imu in the base frame");
  for (const ZmpAnalysis* other : {&body, &gyro}) {
    for (Eigen::Index k = 0; k < N; ++k) {
      ASSERT_NEAR(other->FindZmp("zmp_full")->p(0, k), world.FindZmp("zmp_full")->p(0, k), 1e-9) << k;
      ASSERT_NEAR(other->FindZmp("zmp_full")->p(1, k), world.FindZmp("zmp_full")->p(1, k), 1e-9) << k;
    }
  }
  // The exact rates agree with the angles' differentiated ones (no lag, a small difference).
  EXPECT_LT(world.motion.derivative_choices[2].rms_difference, 0.01 * world.motion.derivative_choices[2].rms_differentiated);
}

}  // namespace
}  // namespace zmpkit
