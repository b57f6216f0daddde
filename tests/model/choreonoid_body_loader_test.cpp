// The Choreonoid .body loader: the real SR1.body against OpenHRP's sample1.wrl (the same robot
// as drawn, with some numbers that genuinely differ: asserted and listed below), and hand-written
// fixtures in tests/data/models/body/ for each form of the format and each kind of bad input.

#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {
namespace {

constexpr double kTol = 1e-9;
constexpr const char* kSr1 = "choreonoid-sr1/SR1.body";
constexpr const char* kSample = "openhrp3-samplerobot/sample1.wrl";

struct Loaded {
  std::optional<RobotModel> model;
  CollectingSink sink;
  std::string Log() const {
    std::string log;
    for (const Diagnostic& d : sink.diagnostics()) log += Format(d) + "\n";
    return log;
  }
  int Count(Severity severity) const {
    int n = 0;
    for (const Diagnostic& d : sink.diagnostics()) n += d.severity == severity;
    return n;
  }
  // The first error, or nullptr.
  const Diagnostic* FirstError() const {
    for (const Diagnostic& d : sink.diagnostics()) {
      if (d.severity == Severity::kError) return &d;
    }
    return nullptr;
  }
};

Loaded Load(const std::filesystem::path& path, ModelLoadOptions options = {}) {
  Loaded loaded;
  loaded.model = LoadRobotModel(path, options, loaded.sink);
  return loaded;
}

Loaded LoadFixture(const std::string& name) { return Load(testing::TestData("models/body/" + name)); }

Eigen::Vector3d ComAt(const RobotModel& model, const RigidTransform& X_WB, const std::vector<double>& q) {
  KinematicsData data = MakeKinematicsData(model);
  CalcForwardKinematics(model, X_WB, q, data);
  return data.p_WCom;
}

// ---------------------------------------------------------------------------------------------
// SR1.body against sample1.wrl

// Where the two files genuinely differ (read off both files; SR1.body is Choreonoid's later
// rewrite of the OpenHRP sample): link masses [kg] in SR1.body vs sample1.wrl. Every other
// link's mass is the same in both.
const std::map<std::string, std::pair<double, double>> kMassDifferences = {
    {"LARM_SHOULDER_P", {3.0, 0.4}}, {"LARM_SHOULDER_R", {0.6, 2.2}}, {"LARM_ELBOW", {0.6, 2.2}},
    {"LARM_SHOULDER_Y", {1.0, 0.4}}, {"RARM_SHOULDER_P", {3.0, 0.4}}, {"RARM_SHOULDER_R", {0.6, 2.2}},
    {"RARM_ELBOW", {0.6, 2.2}},       {"RARM_SHOULDER_Y", {1.0, 0.4}},
};

class Sr1AgainstSampleRobot : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::filesystem::path body = testing::SharedData(kSr1);
    const std::filesystem::path wrl = testing::SharedData(kSample);
    if (body.empty() || wrl.empty()) GTEST_SKIP() << "../shared/data/" << kSr1 << " or " << kSample << " is absent";
    sr1_ = Load(body);
    sample_ = Load(wrl);
    ASSERT_TRUE(sr1_.model) << sr1_.Log();
    ASSERT_TRUE(sample_.model) << sample_.Log();
  }
  const RobotModel& sr1() const { return *sr1_.model; }
  const RobotModel& sample() const { return *sample_.model; }
  Loaded sr1_, sample_;
};

TEST_F(Sr1AgainstSampleRobot, LoadsWithoutErrorsOrWarnings) {
  EXPECT_EQ(sr1_.Count(Severity::kError), 0) << sr1_.Log();
  EXPECT_EQ(sr1_.Count(Severity::kWarning), 0) << sr1_.Log();
  EXPECT_EQ(CheckModelInvariants(sr1()), "");
  EXPECT_EQ(sr1().name, "SR1");
  EXPECT_TRUE(sr1().floating_base());
  EXPECT_EQ(sr1().links.size(), 30u);
  EXPECT_EQ(sr1().nq(), 29);
  // The keys zmpkit does not use are each noted with their line (standard_pose is at line 686).
  bool noted_pose = false;
  for (const Diagnostic& d : sr1_.sink.diagnostics()) {
    noted_pose = noted_pose || (d.message.find("'standard_pose'") != std::string::npos && d.line == 686);
  }
  EXPECT_TRUE(noted_pose) << sr1_.Log();
}

TEST_F(Sr1AgainstSampleRobot, SameJointsInTheSameOrderWithTheSameAxesAndFrames) {
  ASSERT_EQ(sr1().CoordinateNames(), sample().CoordinateNames());
  for (int q = 0; q < sr1().nq(); ++q) {
    const Link& a = sr1().links[static_cast<std::size_t>(sr1().LinkOfCoordinate(q))];
    const Link& b = sample().links[static_cast<std::size_t>(sample().LinkOfCoordinate(q))];
    SCOPED_TRACE(a.joint.name);
    EXPECT_EQ(a.joint.type, b.joint.type);
    EXPECT_LT((a.joint.axis_J - b.joint.axis_J).norm(), kTol);
    EXPECT_TRUE(a.joint.X_PJ.isApprox(b.joint.X_PJ, kTol));
    EXPECT_TRUE(a.joint.X_JL.isApprox(b.joint.X_JL, kTol));
    ASSERT_GE(a.parent, 0);
    ASSERT_GE(b.parent, 0);
    const int pa = a.parent, pb = b.parent;
    EXPECT_EQ(sr1().links[static_cast<std::size_t>(pa)].joint.name, sample().links[static_cast<std::size_t>(pb)].joint.name);
    // Ranges: SR1.body gives every joint one; sample1.wrl's differ (arms) or are absent, so
    // they are not compared; SR1's own are checked below against its degrees.
    EXPECT_TRUE(std::isfinite(a.joint.lower) && std::isfinite(a.joint.upper));
  }

  const double deg = std::numbers::pi / 180;
  const Joint& knee = sr1().links[static_cast<std::size_t>(sr1().FindJoint("LLEG_KNEE"))].joint;
  EXPECT_NEAR(knee.lower, 0.0, 1e-15);
  EXPECT_NEAR(knee.upper, 150 * deg, 1e-15);
  const Joint& ankle = sr1().links[static_cast<std::size_t>(sr1().FindJoint("RLEG_ANKLE_P"))].joint;
  EXPECT_NEAR(ankle.lower, -80 * deg, 1e-15);
  EXPECT_NEAR(ankle.upper, 45 * deg, 1e-15);
  // A genuine difference: the root's initial height, 0.7135 m in SR1.body, 0.7235 m in sample1.wrl.
  EXPECT_NEAR(sr1().links[0].joint.X_PJ.p.z(), 0.7135, 1e-12);
  EXPECT_NEAR(sample().links[0].joint.X_PJ.p.z(), 0.7235, 1e-12);
}

TEST_F(Sr1AgainstSampleRobot, MassesAgreeExceptTheListedArmLinks) {
  double sr1_total = 0, sample_total = 0;
  for (const Link& a : sr1().links) {
    const int j = sample().FindJoint(a.joint.name);
    ASSERT_GE(j, 0) << a.joint.name;
    const Link& b = sample().links[static_cast<std::size_t>(j)];
    SCOPED_TRACE(a.name);
    if (const auto it = kMassDifferences.find(a.name); it != kMassDifferences.end()) {
      EXPECT_DOUBLE_EQ(a.mass, it->second.first);
      EXPECT_DOUBLE_EQ(b.mass, it->second.second);
    } else {
      EXPECT_NEAR(a.mass, b.mass, kTol);
    }
    sr1_total += a.mass;
    sample_total += b.mass;
  }
  // The data README's 130.8 kg, in both: per arm the differences cancel (+2.6 - 1.6 - 1.6 + 0.6).
  EXPECT_NEAR(sr1().TotalMass(), 130.8, kTol);
  EXPECT_NEAR(sample().TotalMass(), 130.8, kTol);
  EXPECT_NEAR(sr1_total, sr1().TotalMass(), kTol);
  EXPECT_NEAR(sample_total, sample().TotalMass(), kTol);
}

// The centre-of-mass points [m, link frame] genuinely differ for 27 of the 30 links (SR1.body
// moved them, e.g. WAIST_R (0.11, 0, 0.25) vs (0, 0, 0.16), LLEG_KNEE (0, 0, -0.3) vs
// (0, 0, -0.12)); only these three links have the same point in both files.
const std::set<std::string> kSameCom = {"WAIST", "LARM_SHOULDER_R", "RARM_SHOULDER_R"};

TEST_F(Sr1AgainstSampleRobot, CentresOfMassAgreeOnlyOnTheListedLinks) {
  std::set<std::string> same;
  for (const Link& a : sr1().links) {
    const Link& b = sample().links[static_cast<std::size_t>(sample().FindJoint(a.joint.name))];
    if ((a.p_LLcom - b.p_LLcom).norm() <= kTol) same.insert(a.name);
    // Inertias: every SR1.body link has the identity placeholder (1 kg m^2 about each axis).
    EXPECT_TRUE(a.I_Lcom_L.isApprox(Eigen::Matrix3d::Identity(), kTol)) << a.name;
  }
  EXPECT_EQ(same, kSameCom);
  const Link& waist_r = sr1().links[static_cast<std::size_t>(sr1().FindLink("WAIST_R"))];
  EXPECT_LT((waist_r.p_LLcom - Eigen::Vector3d(0.11, 0, 0.25)).norm(), kTol);
  // The whole-body CoM at q = 0, base at the origin, against a sum by hand: no SR1 link is rotated
  // in its parent, so a link's origin is the sum of the translations up its chain.
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const Link& link : sr1().links) {
    Eigen::Vector3d p_WL = link.p_LLcom;
    for (const Link* l = &link; l->parent >= 0; l = &sr1().links[static_cast<std::size_t>(l->parent)]) {
      ASSERT_TRUE(l->joint.X_PJ.R.isIdentity(0)) << l->name;
      p_WL += l->joint.X_PJ.p;
    }
    moment += link.mass * p_WL;
  }
  const std::vector<double> zero(29, 0.0);
  const Eigen::Vector3d a = ComAt(sr1(), RigidTransform{}, zero);
  EXPECT_LT((a - moment / 130.8).norm(), kTol) << a.transpose();
  // Measured, the genuine difference: SR1.body (0.031606, 0, 0.041347) m, sample1.wrl (0.002324,
  // 0, 0.068442) m: 29 mm ahead and 27 mm lower.
  const Eigen::Vector3d b = ComAt(sample(), RigidTransform{}, zero);
  EXPECT_NEAR(a.x() - b.x(), 0.029281, 1e-6);
  EXPECT_NEAR(a.z() - b.z(), -0.027095, 1e-6);
}

// The CoMs differ with the masses and the centre-of-mass points (SR1.body places several links'
// CoMs elsewhere), so the oracle for the .body frames is sample1.wrl's kinematics with SR1's mass
// properties put on it link by link: both must give the same whole-body CoM at any q.
TEST_F(Sr1AgainstSampleRobot, SameComAsSampleRobotKinematicsCarryingSr1Masses) {
  RobotModel oracle = sample();
  for (Link& link : oracle.links) {
    const Link& a = sr1().links[static_cast<std::size_t>(sr1().FindJoint(link.joint.name))];
    link.mass = a.mass;
    link.p_LLcom = a.p_LLcom;
    link.I_Lcom_L = a.I_Lcom_L;
  }
  oracle.links[0].joint.X_PJ = sr1().links[0].joint.X_PJ;
  std::mt19937 random(17);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q(static_cast<std::size_t>(sr1().nq()), 0.0);
    RigidTransform X_WB = RigidTransform::FromTranslation({0.1, -0.2, 0.7135});
    if (trial > 0) {
      for (double& v : q) v = angle(random);
      X_WB.R = RpyToRotation(angle(random), angle(random), angle(random));
    }
    const Eigen::Vector3d a = ComAt(sr1(), X_WB, q);
    const Eigen::Vector3d b = ComAt(oracle, X_WB, q);
    EXPECT_LT((a - b).norm(), kTol) << "trial " << trial;
  }
}

TEST_F(Sr1AgainstSampleRobot, AnkleForceSensorsAndSoles) {
  for (const char* name : {"LeftAnkleForceSensor", "RightAnkleForceSensor"}) {
    const Sensor* sensor = sr1().FindSensor(name);
    ASSERT_NE(sensor, nullptr) << name;
    EXPECT_EQ(sensor->type, Sensor::Type::kForceTorque);
    EXPECT_TRUE(sensor->X_LS.isApprox(RigidTransform{}, kTol));  // at the ankle-roll origin
  }
  EXPECT_EQ(sr1().FindSensor("LeftAnkleForceSensor")->id, 0);
  EXPECT_EQ(sr1().links[static_cast<std::size_t>(sr1().FindSensor("LeftAnkleForceSensor")->link)].name, "LLEG_ANKLE_R");
  // sample1.wrl's lfsensor sits 0.07 m below its ankle origin, SR1's force sensors at it.
  EXPECT_NEAR(sample().FindSensor("lfsensor")->X_LS.p.z(), -0.07, 1e-12);
  EXPECT_NE(sr1().FindSensor("WaistGyro"), nullptr);
  EXPECT_NE(sr1().FindSensor("WaistAccelSensor"), nullptr);

  ASSERT_EQ(sr1().soles.size(), 2u);
  for (const char* link : {"LLEG_ANKLE_R", "RLEG_ANKLE_R"}) {
    const Sole* sole = sr1().FindSoleOnLink(sr1().FindLink(link));
    ASSERT_NE(sole, nullptr) << link;
    const Sole* twin = sample().FindSoleOnLink(sample().FindLink(link));
    ASSERT_NE(twin, nullptr);
    EXPECT_EQ(sole->name, twin->name);
    // The same 0.25 x 0.14 m sole box in both; SR1's is at (0.055, 0, -0.055) in the ankle frame.
    EXPECT_TRUE(sole->X_LF.p.isApprox(Eigen::Vector3d(0.055, 0, -0.055), kTol)) << sole->X_LF.p.transpose();
    ASSERT_EQ(sole->polygon_F.size(), twin->polygon_F.size());
    for (std::size_t i = 0; i < sole->polygon_F.size(); ++i) {
      EXPECT_LT((sole->polygon_F[i] - twin->polygon_F[i]).norm(), kTol);
    }
    EXPECT_NE(sole->origin.find("SR1.body:"), std::string::npos) << sole->origin;
  }
}

// ---------------------------------------------------------------------------------------------
// Hand-written fixtures

const Link& LinkNamed(const RobotModel& model, const std::string& name) {
  const int i = model.FindLink(name);
  EXPECT_GE(i, 0) << name;
  return model.links[static_cast<std::size_t>(std::max(i, 0))];
}

TEST(ChoreonoidBodyLoader, DetectsTheFormatByContentAndExtension) {
  CollectingSink sink;
  EXPECT_EQ(DetectModelFormat(testing::TestData("models/body/axes.body"), sink), ModelFormat::kChoreonoidBody);
  EXPECT_EQ(ToString(ModelFormat::kChoreonoidBody), "choreonoid-body");
}

TEST(ChoreonoidBodyLoader, AxisFormsAndJointOrder) {
  const Loaded loaded = LoadFixture("axes.body");
  ASSERT_TRUE(loaded.model) << loaded.Log();
  const RobotModel& model = *loaded.model;
  EXPECT_EQ(CheckModelInvariants(model), "");
  // Parents first although TIP is written before its parent MIDDLE.
  ASSERT_EQ(model.links.size(), 4u);
  EXPECT_EQ(model.links[0].name, "BASE");
  EXPECT_EQ(model.links[1].name, "MIDDLE");
  EXPECT_EQ(model.links[2].name, "TIP");
  EXPECT_EQ(model.links[3].name, "SIDE");
  // q: jointId 0, jointId 1, then the joint without an id (with a warning saying so).
  EXPECT_EQ(model.CoordinateNames(), (std::vector<std::string>{"SIDE", "MIDDLE", "TIP"}));
  EXPECT_EQ(LinkNamed(model, "SIDE").joint.type, JointType::kPrismatic);  // `slide`
  EXPECT_LT((LinkNamed(model, "SIDE").joint.axis_J - Eigen::Vector3d::UnitX()).norm(), 1e-15);  // `x`
  EXPECT_LT((LinkNamed(model, "MIDDLE").joint.axis_J + Eigen::Vector3d::UnitY()).norm(), 1e-15);  // `-Y`
  EXPECT_LT((LinkNamed(model, "TIP").joint.axis_J - Eigen::Vector3d(0, 0.6, 0.8)).norm(), 1e-15);  // [0, 3, 4]
  bool normalised = false, unnumbered = false;
  for (const Diagnostic& d : loaded.sink.diagnostics()) {
    normalised = normalised || (d.severity == Severity::kWarning && d.line == 12 &&
                                d.message.find("has length 5; normalised") != std::string::npos);
    unnumbered = unnumbered || (d.severity == Severity::kWarning && d.message.find("without a jointId (TIP)") != std::string::npos);
  }
  EXPECT_TRUE(normalised) << loaded.Log();
  EXPECT_TRUE(unnumbered) << loaded.Log();
}

TEST(ChoreonoidBodyLoader, DegreesAndRadiansGiveTheSamePose) {
  const Loaded degrees = LoadFixture("degrees.body");
  const Loaded radians = LoadFixture("radians.body");
  ASSERT_TRUE(degrees.model) << degrees.Log();
  ASSERT_TRUE(radians.model) << radians.Log();
  const Joint& a = LinkNamed(*degrees.model, "ARM").joint;
  const Joint& b = LinkNamed(*radians.model, "ARM").joint;
  EXPECT_TRUE(a.X_PJ.isApprox(b.X_PJ, 1e-12));
  const double deg = std::numbers::pi / 180;
  // A list of rotations composes left to right, a list of translations sums.
  const Eigen::Matrix3d R = AxisAngleToRotation(Eigen::Vector3d::UnitZ(), 90 * deg) *
                            AxisAngleToRotation(Eigen::Vector3d::UnitX(), 30 * deg);
  EXPECT_TRUE(a.X_PJ.R.isApprox(R, 1e-12));
  EXPECT_TRUE(a.X_PJ.p.isApprox(Eigen::Vector3d(0.1, 0.2, 0), 1e-15));
  EXPECT_NEAR(a.lower, -45 * deg, 1e-15);
  EXPECT_NEAR(a.upper, 120 * deg, 1e-15);
  EXPECT_NEAR(b.lower, a.lower, 1e-15);
  EXPECT_NEAR(b.upper, a.upper, 1e-15);
  EXPECT_NEAR(a.velocity_limit, std::numbers::pi, 1e-15);
  EXPECT_NEAR(b.velocity_limit, std::numbers::pi, 1e-15);
  EXPECT_FALSE(degrees.model->floating_base());  // the root's jointType: fixed
}

TEST(ChoreonoidBodyLoader, RigidBodiesCombineWithTheLinksOwnMass) {
  const Loaded loaded = LoadFixture("rigid_bodies.body");
  ASSERT_TRUE(loaded.model) << loaded.Log();
  const Link& body = loaded.model->links[0];
  // RigidBody: 2 kg, CoM (0, 0.1, 0) under Transform {p (0, 0, 0.1), Rx(90°)} -> (0, 0, 0.2) in the
  // link; its inertia diag(1, 2, 3) turned by Rx(90°) -> diag(1, 3, 2). The link's own 1 kg at 0.
  // Total 3 kg at z = 0.4/3; parallel axis: + 2 (0.2/3)² + 1 (0.4/3)² = 0.24/9 about x and y.
  EXPECT_NEAR(body.mass, 3.0, 1e-15);
  EXPECT_LT((body.p_LLcom - Eigen::Vector3d(0, 0, 0.4 / 3)).norm(), 1e-15);
  Eigen::Matrix3d I = Eigen::Vector3d(1 + 0.24 / 9, 3 + 0.24 / 9, 2).asDiagonal();
  EXPECT_LT((body.I_Lcom_L - I).cwiseAbs().maxCoeff(), 1e-14) << body.I_Lcom_L;
  // The box under the RigidBody takes the same transform.
  ASSERT_EQ(body.visuals.size(), 1u);
  EXPECT_EQ(body.visuals[0].kind, VisualShape::Kind::kBox);
  EXPECT_TRUE(body.visuals[0].X_LG.p.isApprox(Eigen::Vector3d(0, 0, 0.1), 1e-15));
  // ForceSensor: its own translation after the Transform's: (0.1, 0, 0) + Rz(90°) (0, 0, -0.05).
  const Sensor* fs = loaded.model->FindSensor("fs");
  ASSERT_NE(fs, nullptr);
  EXPECT_EQ(fs->type, Sensor::Type::kForceTorque);
  EXPECT_EQ(fs->id, 3);
  EXPECT_LT((fs->X_LS.p - Eigen::Vector3d(0.1, 0, -0.05)).norm(), 1e-15);
  EXPECT_TRUE(fs->X_LS.R.isApprox(AxisAngleToRotation(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2), 1e-15));
}

TEST(ChoreonoidBodyLoader, ModelFileWrapperLoadsTheFileItNames) {
  const Loaded loaded = LoadFixture("model_file.body");
  ASSERT_TRUE(loaded.model) << loaded.Log();
  EXPECT_EQ(loaded.model->name, "Axes");
  const Loaded loop = LoadFixture("model_file_loop.body");
  EXPECT_FALSE(loop.model);
  ASSERT_NE(loop.FirstError(), nullptr);
  EXPECT_NE(loop.FirstError()->message.find("chains more than"), std::string::npos) << loop.Log();
}

struct BadInput {
  const char* file;
  int line;
  const char* message;  // a part of the error's message
};

class ChoreonoidBodyBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(ChoreonoidBodyBadInput, FailsWithTheLineAndWhatIsExpected) {
  const Loaded loaded = LoadFixture(GetParam().file);
  EXPECT_FALSE(loaded.model);
  const Diagnostic* error = loaded.FirstError();
  ASSERT_NE(error, nullptr) << loaded.Log();
  EXPECT_EQ(error->line, GetParam().line) << Format(*error);
  EXPECT_NE(error->message.find(GetParam().message), std::string::npos) << Format(*error);
  EXPECT_NE(error->path.find(GetParam().file), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, ChoreonoidBodyBadInput,
    ::testing::Values(BadInput{"unknown_parent.body", 7, "parent 'BAES' of link 'ARM' is not a link of this file"},
                      BadInput{"bad_joint_type.body", 8, "jointType \"hinge\" of link 'ARM'; expected revolute"},
                      BadInput{"negative_mass.body", 10, "mass -1.5 kg of link 'ARM' is negative"},
                      BadInput{"non_numeric_translation.body", 9, "'translation' is \"zero\", expected a finite number"},
                      BadInput{"truncated.body", 7, "not valid YAML"}),
    [](const ::testing::TestParamInfo<BadInput>& param_info) {
      std::string name = param_info.param.file;
      return name.substr(0, name.find('.'));
    });

}  // namespace
}  // namespace zmpkit
