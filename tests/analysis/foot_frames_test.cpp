// Feet by side and wrenches by frame (issue #18): the side from a manifest, a name or (last) the
// +y heuristic, which warns; a foot's wrench logged in the sensor frame, its link's frame, world
// axes at the sensor or world about the origin gives one CoP.
#include <cmath>

#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/analysis/wrench_frame.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/core/units.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

constexpr double kG = 9.80665;

RobotModel LoadZmpbot() {
  CollectingSink sink;
  std::optional<RobotModel> model = LoadRobotModel(testing::Samples("robot/zmpbot.wrl"), {}, sink);
  EXPECT_TRUE(model) << "zmpbot";
  return model ? std::move(*model) : RobotModel{};
}

Channel MakeChannel(Role role, std::string qualifier, std::string frame, std::vector<std::string> names,
                    Eigen::MatrixXd values) {
  return {{role, std::move(qualifier)}, std::move(frame), "foot_frames_test", Series::FromValues(std::move(names), std::move(values))};
}

// A trial of n samples of `model` with its base at X_WB, joints at q, and each sensor's floor
// wrench (F_floor at the point c_W of the floor) written in the frame `frame` gives.
Trial MakeTrial(std::shared_ptr<const RobotModel> model, const RigidTransform& X_WB, const std::vector<double>& q,
                const std::string& frame, std::size_t n = 20) {
  KinematicsData data = MakeKinematicsData(*model);
  CalcForwardKinematics(*model, X_WB, q, data);
  const auto N = static_cast<Eigen::Index>(n);
  TrialBuilder builder("feet");
  TimeBase time;
  for (std::size_t k = 0; k < n; ++k) time.t.push_back(0.01 * static_cast<double>(k));
  builder.SetTime(time).SetModel(model);
  Eigen::VectorXd qv(model->nq());
  for (int j = 0; j < model->nq(); ++j) qv[j] = q[static_cast<std::size_t>(j)];
  builder.AddChannel(MakeChannel(Role::kJointPositions, "", "", model->CoordinateNames(), qv.replicate(1, N)));
  builder.AddChannel(MakeChannel(Role::kBasePosition, "", "W", {"x", "y", "z"}, X_WB.p.replicate(1, N)));
  builder.AddChannel(MakeChannel(Role::kBaseRpy, "", "W", {"roll", "pitch", "yaw"}, RotationToRpy(X_WB.R).replicate(1, N)));
  int f = 0;
  for (const Sensor& sensor : model->sensors) {
    if (sensor.type != Sensor::Type::kForceTorque) continue;
    const RigidTransform X_WS = CalcSensorPose(*model, data, sensor);
    const RigidTransform& X_WL = data.X_WL[static_cast<std::size_t>(sensor.link)];
    // A wrench with every component non-zero, so that a wrong axis or point shows.
    const Eigen::Vector3d F_W(12.0 + f, -7.0, 180.0 + 40.0 * f);
    const Eigen::Vector3d c_W = X_WS.p + Eigen::Vector3d(0.03 - 0.01 * f, -0.02, -0.04);
    const Eigen::Vector3d M_W_origin = c_W.cross(F_W) + Eigen::Vector3d(0.1, -0.2, 0.7);  // plus a free moment
    Eigen::Vector3d F, M;
    if (frame == "world_at_sensor") {
      F = F_W, M = M_W_origin - X_WS.p.cross(F_W);
    } else if (frame == "W") {
      F = F_W, M = M_W_origin;
    } else if (frame.starts_with("link:")) {
      F = X_WL.R.transpose() * F_W, M = X_WL.R.transpose() * (M_W_origin - X_WL.p.cross(F_W));
    } else {
      F = X_WS.R.transpose() * F_W, M = X_WS.R.transpose() * (M_W_origin - X_WS.p.cross(F_W));
    }
    const std::string channel_frame =
        frame == "link:" ? "link:" + model->links[static_cast<std::size_t>(sensor.link)].name : frame;
    builder.AddChannel(MakeChannel(Role::kFootForce, sensor.name, channel_frame, {"x", "y", "z"}, F.replicate(1, N)));
    builder.AddChannel(MakeChannel(Role::kFootMoment, sensor.name, channel_frame, {"x", "y", "z"}, M.replicate(1, N)));
    ++f;
  }
  CollectingSink sink;
  std::optional<Trial> trial = builder.Build(sink);
  EXPECT_TRUE(trial) << "trial";
  return std::move(*trial);
}

// zmpbot with its base rolled, pitched and yawed and its left ankle turned: both feet rotated in world.
RigidTransform TiltedBase() {
  RigidTransform X_WB;
  X_WB.R = RpyToRotation(0.08, -0.05, 0.7);
  X_WB.p = {0.1, -0.2, 0.62};
  return X_WB;
}

std::vector<double> TurnedAnkles(const RobotModel& model) {
  std::vector<double> q(static_cast<std::size_t>(model.nq()), 0.0);
  const std::vector<std::string> names = model.CoordinateNames();
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (names[j] == "LLEG_ANKLE_R") q[j] = 0.2;
    if (names[j] == "LLEG_ANKLE_P") q[j] = -0.15;
    if (names[j] == "RLEG_HIP_Y") q[j] = 0.3;
  }
  return q;
}

TEST(WrenchFrames, EveryFrameGivesTheSameCop) {
  auto model = std::make_shared<const RobotModel>(LoadZmpbot());
  AnalysisOptions options;
  options.compensate_mass_below_sensor = true;
  std::optional<ZmpAnalysis> reference;
  for (const std::string frame : {"", "sensor", "link:", "world_at_sensor", "W"}) {
    const Trial trial = MakeTrial(model, TiltedBase(), TurnedAnkles(*model), frame);
    CollectingSink sink;
    std::optional<ZmpAnalysis> analysis = Analyze(trial, options, sink, "feet");
    ASSERT_TRUE(analysis) << frame;
    ASSERT_EQ(analysis->feet.size(), 2u);
    if (!reference) {
      reference = std::move(analysis);
      // The CoP is the floor point the wrench was made at, shifted by the free moment's share.
      continue;
    }
    for (std::size_t f = 0; f < 2; ++f) {
      const SeriesRows& a = reference->feet[f].cop.exact_unmasked.p;
      const SeriesRows& b = analysis->feet[f].cop.exact_unmasked.p;
      ASSERT_EQ(a.cols(), b.cols());
      for (Eigen::Index k = 0; k < a.cols(); ++k) {
        ASSERT_TRUE(std::isfinite(b(0, k))) << frame;
        EXPECT_NEAR(a(0, k), b(0, k), 1e-12) << frame << " foot " << f;
        EXPECT_NEAR(a(1, k), b(1, k), 1e-12) << frame << " foot " << f;
      }
      EXPECT_NEAR((reference->feet[f].cop.F_W - analysis->feet[f].cop.F_W).cwiseAbs().maxCoeff(), 0.0, 1e-10) << frame;
    }
  }
}

TEST(WrenchFrames, TheExactCopIsWhereTheWrenchWasMade) {
  // Without a free moment and without compensation: the CoP on the ZMP plane is the point of the
  // floor force's line of action there, whatever frame carried it.
  auto model = std::make_shared<const RobotModel>(LoadZmpbot());
  const RigidTransform X_WB = TiltedBase();
  const std::vector<double> q = TurnedAnkles(*model);
  KinematicsData data = MakeKinematicsData(*model);
  CalcForwardKinematics(*model, X_WB, q, data);
  const Sensor& sensor = *model->FindSensor("lfsensor");
  const RigidTransform X_WS = CalcSensorPose(*model, data, sensor);
  const Eigen::Vector3d F_W(0.0, 0.0, 200.0);
  const Eigen::Vector3d c_W(X_WS.p.x() + 0.03, X_WS.p.y() - 0.01, 0.0);
  const Eigen::Vector3d M_WS = (c_W - X_WS.p).cross(F_W);
  for (const std::string frame : {"world_at_sensor", "W"}) {
    const Eigen::Vector3d M = frame == "W" ? Eigen::Vector3d(c_W.cross(F_W)) : M_WS;
    FootMotion motion;
    motion.p_WS = X_WS.p;
    motion.R_WS.resize(9, 1);
    for (int i = 0; i < 9; ++i) motion.R_WS(i, 0) = X_WS.R(i / 3, i % 3);
    const Channel force = MakeChannel(Role::kFootForce, "lfsensor", frame, {"x", "y", "z"}, F_W);
    const Channel moment = MakeChannel(Role::kFootMoment, "lfsensor", frame, {"x", "y", "z"}, M);
    std::string problem;
    const std::optional<WrenchFrame> parsed = ParseWrenchFrame(frame, "lfsensor", problem);
    ASSERT_TRUE(parsed) << problem;
    Channel F_S, M_S;
    ExpressWrenchInSensorFrame(force, moment, *parsed, sensor.X_LS, motion, F_S, M_S);
    const Eigen::Vector2d cop = ExactCop(X_WS.p, X_WS.R * F_S.series.sample(0), X_WS.R * M_S.series.sample(0), 0.0);
    EXPECT_NEAR(cop.x(), c_W.x(), 1e-12) << frame;
    EXPECT_NEAR(cop.y(), c_W.y(), 1e-12) << frame;
  }
}

TEST(WrenchFrames, UnknownFramesAndMixedFramesAreErrors) {
  std::string problem;
  EXPECT_FALSE(ParseWrenchFrame("B", "lfsensor", problem));
  EXPECT_NE(problem.find("wrench frame \"B\" of lfsensor, expected sensor"), std::string::npos) << problem;
  EXPECT_EQ(ParseWrenchFrame("lfsensor", "lfsensor", problem)->kind, WrenchFrame::Kind::kSensor);
  EXPECT_EQ(ParseWrenchFrame("link:FOOT", "lfsensor", problem)->link, "FOOT");

  auto model = std::make_shared<const RobotModel>(LoadZmpbot());
  const Trial trial = MakeTrial(model, TiltedBase(), TurnedAnkles(*model), "link:NOT_THE_FOOT");
  CollectingSink sink;
  EXPECT_FALSE(Analyze(trial, AnalysisOptions{}, sink, "feet"));
  EXPECT_NE(sink.diagnostics().empty() ? std::string::npos
                                       : sink.diagnostics().front().message.find("is in the frame of link NOT_THE_FOOT"),
            std::string::npos);
}

TEST(FootSides, NamesSayTheSide) {
  for (const char* name : {"lfsensor", "L_ANKLE_P_S", "LLEG_ANKLE_R", "left", "LeftFoot", "leftfoot", "leg_left_6_link",
                           "l_sole", "lf", "l_foot_ft"}) {
    EXPECT_EQ(SideFromName(name), "left") << name;
  }
  for (const char* name : {"rfsensor", "R_ANKLE_P_S", "RLEG_ANKLE_R", "right", "RightFoot", "leg_right_6_link", "r_sole",
                           "RF"}) {
    EXPECT_EQ(SideFromName(name), "right") << name;
  }
  // LLEG_ANKLE_R ends in R (roll): only the first token's single letter counts.
  for (const char* name : {"", "foot", "sensor1", "rotation", "leg", "left_right", "ANKLE_R", "lamp"}) {
    EXPECT_EQ(SideFromName(name), "") << name;
  }
}

// zmpbot turned round: its base frame's x points backward, so its left foot is at −y in the base
// frame. The names still give the sides; renamed sensors fall to the heuristic, which is wrong here
// and says it is a guess.
TEST(FootSides, ABaseFrameWithXBackwardKeepsTheNamedSides) {
  RobotModel model = LoadZmpbot();
  // Yaw the model's root by π in its own file pose, and turn each leg's place round with it: the
  // left leg is now at −y of the base frame.
  for (Link& link : model.links) {
    if (link.parent == 0) link.joint.X_PJ = RigidTransform{RpyToRotation(0, 0, kPi), Eigen::Vector3d::Zero()} * link.joint.X_PJ;
  }
  const auto named = std::make_shared<const RobotModel>(model);
  {
    const Trial trial = MakeTrial(named, RigidTransform{}, std::vector<double>(static_cast<std::size_t>(model.nq()), 0.0), "");
    const std::vector<FootGeometry> feet = FindFeet(trial, *named);
    ASSERT_EQ(feet.size(), 2u);
    EXPECT_EQ(feet[0].sensor, "lfsensor");
    EXPECT_EQ(feet[0].side, "left");
    EXPECT_EQ(feet[0].side_source, "sensor name 'lfsensor'");
    EXPECT_FALSE(feet[0].side_guessed);
    EXPECT_EQ(feet[1].side, "right");
  }
  // Sensors, soles and links without a side in their names.
  for (Sensor& sensor : model.sensors) sensor.name = sensor.name == "lfsensor" ? "ft_a" : sensor.name == "rfsensor" ? "ft_b" : sensor.name;
  for (Sole& sole : model.soles) sole.name = "sole_" + std::to_string(&sole - model.soles.data());
  for (Link& link : model.links) {
    if (link.name.starts_with("LLEG")) link.name = "A" + link.name.substr(4);
    if (link.name.starts_with("RLEG")) link.name = "B" + link.name.substr(4);
  }
  const auto unnamed = std::make_shared<const RobotModel>(model);
  const Trial trial = MakeTrial(unnamed, RigidTransform{}, std::vector<double>(static_cast<std::size_t>(model.nq()), 0.0), "");
  const std::vector<FootGeometry> feet = FindFeet(trial, *unnamed);
  ASSERT_EQ(feet.size(), 2u);
  EXPECT_TRUE(feet[0].side_guessed);
  EXPECT_EQ(feet[0].sensor, "ft_b");  // the true right foot, at +y of the turned base: swapped
  EXPECT_NE(feet[0].side_source.find("+y heuristic"), std::string::npos) << feet[0].side_source;
  CollectingSink sink;
  ASSERT_TRUE(Analyze(trial, AnalysisOptions{}, sink, "turned"));
  bool warned = false;
  for (const Diagnostic& d : sink.diagnostics()) {
    warned |= d.severity == Severity::kWarning && d.message.find("the side of foot ft_b is a guess") != std::string::npos;
  }
  EXPECT_TRUE(warned);
  // A manifest's side (here set as ApplyModelOverrides sets it) overrides the guess.
  model.sensors[static_cast<std::size_t>(unnamed->FindSensor("ft_a") - unnamed->sensors.data())].side = "left";
  model.sensors[static_cast<std::size_t>(unnamed->FindSensor("ft_a") - unnamed->sensors.data())].side_origin = "manifest trial.yaml:9";
  const auto sided = std::make_shared<const RobotModel>(model);
  const std::vector<FootGeometry> fixed = FindFeet(MakeTrial(sided, RigidTransform{}, std::vector<double>(static_cast<std::size_t>(model.nq()), 0.0), ""), *sided);
  EXPECT_EQ(fixed[0].sensor, "ft_a");
  EXPECT_EQ(fixed[0].side_source, "manifest trial.yaml:9");
  EXPECT_EQ(fixed[1].side, "right");
  EXPECT_EQ(fixed[1].side_source, "the other foot (ft_a) is left");
}

// The real models: OpenHRP's SampleRobot (lfsensor, rfsensor) and JVRC-1 (sensors lfsensor and
// rfsensor, soles L_ANKLE_P_S and R_ANKLE_P_S from its rsdf files). Each foot sensor's name gives
// its side, and it agrees with where the foot is (+y in the base frame for left).
void ExpectNamedSidesAgreeWithTheirPlace(const std::filesystem::path& file) {
  CollectingSink sink;
  std::optional<RobotModel> model = LoadRobotModel(file, {}, sink);
  ASSERT_TRUE(model) << file;
  KinematicsData data = MakeKinematicsData(*model);
  const RigidTransform X_WB = DefaultBasePose(*model);
  CalcForwardKinematics(*model, X_WB, std::vector<double>(static_cast<std::size_t>(model->nq()), 0.0), data);
  int feet = 0;
  for (const char* name : {"lfsensor", "rfsensor"}) {
    const Sensor* sensor = model->FindSensor(name);
    ASSERT_NE(sensor, nullptr) << name;
    const std::string side = SideFromName(sensor->name);
    const double y = (X_WB.inverse() * CalcSensorPose(*model, data, *sensor).p).y();
    EXPECT_EQ(side, y > 0 ? "left" : "right") << file << " " << name;
    if (const Sole* sole = model->FindSoleOnLink(sensor->link)) {
      EXPECT_EQ(SideFromName(sole->name), side) << sole->name;
    }
    ++feet;
  }
  EXPECT_EQ(feet, 2);
}

TEST(FootSides, RealModelsNameTheirFeet) {
  ZMPKIT_SHARED_DATA_OR_SKIP(sample1, "openhrp3-samplerobot/sample1.wrl");
  ExpectNamedSidesAgreeWithTheirPlace(sample1);
  ZMPKIT_SHARED_DATA_OR_SKIP(jvrc1, "jvrc1/jvrc1.urdf");
  ExpectNamedSidesAgreeWithTheirPlace(jvrc1);
}

}  // namespace
}  // namespace zmpkit
