// The MJCF loader (zmpkit's own reader): small committed models (a floating biped, a fixed-base
// arm, a hinge at the top, the features fixture, a MuJoCo 3.x Menagerie-style humanoid) checked
// against closed forms and what MuJoCo itself compiles, and a corpus of broken files that must
// each give one clear error with file and line. mjcf_oracle_test compares masses and frames with
// MuJoCo 2.2.2 on every file it compiles.

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "support/diagnostics_text.h"
#include "support/test_paths.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

using ::zmpkit::testing::TestData;
using ::zmpkit::testing::AllDiagnostics;
using ::zmpkit::testing::HasDiagnostic;
using ::zmpkit::testing::LineOf;

constexpr double kTol = 1e-12;
constexpr double kDeg = std::numbers::pi / 180.0;

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
std::unique_ptr<mjModel, MjModelDeleter> LoadWithMujoco(const std::filesystem::path& path) {
  char error[1000] = "";
  std::unique_ptr<mjModel, MjModelDeleter> m(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  EXPECT_TRUE(m) << error;
  return m;
}

class MjcfSmallBiped : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = TestData("models/mjcf/small_biped.xml");
    model_ = LoadMjcfModel(path_, {}, sink_);
    ASSERT_TRUE(model_) << AllDiagnostics(sink_);
  }
  const Link& L(const std::string& name) const {
    const int i = model_->FindLink(name);
    EXPECT_GE(i, 0) << name;
    return model_->links[static_cast<std::size_t>(std::max(i, 0))];
  }
  std::filesystem::path path_;
  CollectingSink sink_;
  std::optional<RobotModel> model_;
};

TEST_F(MjcfSmallBiped, StructureAndQOrder) {
  EXPECT_EQ(CheckModelInvariants(*model_), "");
  EXPECT_EQ(sink_.error_count(), 0u);
  EXPECT_EQ(sink_.warning_count(), 0u) << AllDiagnostics(sink_);
  EXPECT_EQ(model_->name, "small_biped");
  std::vector<std::string> order;
  for (const Link& link : model_->links) order.push_back(link.name);
  EXPECT_EQ(order, (std::vector<std::string>{"pelvis", "l_hip/l_hip_yaw", "l_hip", "l_thigh", "l_shin", "l_foot",
                                             "r_thigh", "r_shin", "r_foot", "torso", "head"}));
  // q is qpos order, less the free joint's seven.
  const auto m = LoadWithMujoco(path_);
  std::vector<std::string> qpos_order;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) {
      EXPECT_EQ(m->jnt_qposadr[j], 7 + static_cast<int>(qpos_order.size()));
      qpos_order.emplace_back(mj_id2name(m.get(), mjOBJ_JOINT, j));
    }
  }
  EXPECT_EQ(model_->CoordinateNames(), qpos_order);
  EXPECT_EQ(model_->nq(), 10);
}

TEST_F(MjcfSmallBiped, FreeRootAtItsPoseInTheFile) {
  const Joint& root = model_->links[0].joint;
  EXPECT_EQ(root.type, JointType::kFree);
  EXPECT_EQ(root.name, "root");
  EXPECT_TRUE(root.X_PJ.p.isApprox(Eigen::Vector3d(0.1, -0.2, 0.9), kTol));
  EXPECT_TRUE(root.X_PJ.R.isApprox(RpyToRotation(0, 0, 30 * kDeg), 1e-12));
}

TEST_F(MjcfSmallBiped, JointOffsetsRefsChainsAndRanges) {
  // A body with two joints: a massless link for the first, the body's link for the second.
  const Link& yaw = L("l_hip/l_hip_yaw");
  EXPECT_EQ(yaw.mass, 0.0);
  EXPECT_EQ(yaw.parent, 0);
  EXPECT_EQ(yaw.joint.name, "l_hip_yaw");
  EXPECT_TRUE(yaw.joint.X_JL.p.isApprox(Eigen::Vector3d(0, 0, -0.02), kTol));
  EXPECT_TRUE(yaw.joint.X_PJ.p.isApprox(Eigen::Vector3d(0, 0.1, -0.05) + yaw.joint.X_PJ.R * Eigen::Vector3d(0, 0, 0.02), 1e-12));
  EXPECT_NEAR(yaw.joint.lower, -30 * kDeg, 1e-12);
  EXPECT_NEAR(yaw.joint.upper, 45 * kDeg, 1e-12);
  EXPECT_EQ(yaw.joint.source_line, LineOf(path_, "name=\"l_hip_yaw\""));

  const Link& hip = L("l_hip");
  EXPECT_EQ(hip.parent, model_->FindLink("l_hip/l_hip_yaw"));
  EXPECT_EQ(hip.joint.name, "l_hip_roll");
  EXPECT_DOUBLE_EQ(hip.mass, 0.5);
  // ref = 5 deg is folded into X_PJ: X_PJ = T(pos) * Rx(-5 deg).
  EXPECT_TRUE(hip.joint.X_PJ.p.isApprox(Eigen::Vector3d(0.01, 0, 0), kTol));
  EXPECT_TRUE(hip.joint.X_PJ.R.isApprox(AxisAngleToRotation(Eigen::Vector3d::UnitX(), -5 * kDeg), 1e-12));
  EXPECT_TRUE(hip.joint.X_JL.p.isApprox(Eigen::Vector3d(-0.01, 0, 0), kTol));

  const Link& torso = L("torso");
  EXPECT_EQ(torso.joint.type, JointType::kPrismatic);
  EXPECT_TRUE(torso.joint.axis_J.isApprox(Eigen::Vector3d(0, 0.1, 1).normalized(), kTol));
  EXPECT_DOUBLE_EQ(torso.joint.lower, -0.05);
  EXPECT_DOUBLE_EQ(torso.joint.upper, 0.1);

  EXPECT_TRUE(L("l_shin").joint.axis_J.isApprox(Eigen::Vector3d(0.2, 1, 0.1).normalized(), 1e-12));
  EXPECT_TRUE(std::isnan(L("head").joint.lower));  // unlimited
  EXPECT_TRUE(std::isnan(L("head").joint.effort_limit));
}

TEST_F(MjcfSmallBiped, MassPropertiesMatchMujoco) {
  const auto m = LoadWithMujoco(path_);
  double total = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    total += m->body_mass[b];
    const Link& link = L(mj_id2name(m.get(), mjOBJ_BODY, b));
    EXPECT_DOUBLE_EQ(link.mass, m->body_mass[b]) << link.name;
  }
  EXPECT_NEAR(model_->TotalMass(), total, 1e-12);
  const Link& pelvis = L("pelvis");
  EXPECT_TRUE(pelvis.p_LLcom.isApprox(Eigen::Vector3d(0.01, 0, 0.05), kTol));
  const Eigen::Matrix3d R = Eigen::Quaterniond(0.9, 0.1, 0.2, 0.3).normalized().toRotationMatrix();
  EXPECT_TRUE(pelvis.I_Lcom_L.isApprox(R * Eigen::Vector3d(0.06, 0.05, 0.04).asDiagonal() * R.transpose(), 1e-9))
      << pelvis.I_Lcom_L;
}

TEST_F(MjcfSmallBiped, GeomsBecomeVisualShapes) {
  const Link& pelvis = L("pelvis");
  ASSERT_EQ(pelvis.visuals.size(), 2u);  // the floor belongs to the world: not drawn on a link
  EXPECT_EQ(pelvis.visuals[0].kind, VisualShape::Kind::kBox);
  EXPECT_TRUE(pelvis.visuals[0].size.isApprox(Eigen::Vector3d(0.2, 0.3, 0.1), kTol));  // full sizes
  EXPECT_TRUE(pelvis.visuals[0].rgba.isApprox(Eigen::Vector4d(0.1, 0.8, 0.2, 1), 1e-6));  // material
  EXPECT_EQ(pelvis.visuals[1].kind, VisualShape::Kind::kMesh);
  EXPECT_EQ(pelvis.visuals[1].mesh_vertices.cols(), 4);
  EXPECT_EQ(pelvis.visuals[1].mesh_triangles.cols(), 4);
  EXPECT_TRUE(pelvis.collisions.empty());

  const VisualShape& capsule = L("l_thigh").visuals.at(0);
  EXPECT_EQ(capsule.kind, VisualShape::Kind::kCapsule);
  EXPECT_DOUBLE_EQ(capsule.size.x(), 0.04);
  EXPECT_DOUBLE_EQ(capsule.size.y(), 0.24);
  EXPECT_TRUE(capsule.rgba.isApprox(Eigen::Vector4d(0.8, 0.1, 0.1, 1), 1e-6));
  const VisualShape& cylinder = L("l_shin").visuals.at(0);
  EXPECT_EQ(cylinder.kind, VisualShape::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(cylinder.size.y(), 0.26);
  EXPECT_EQ(L("r_thigh").visuals.at(0).kind, VisualShape::Kind::kSphere);
}

TEST_F(MjcfSmallBiped, SensorsOnSites) {
  ASSERT_EQ(model_->sensors.size(), 4u);
  const Sensor* left = model_->FindSensor("l_ft");
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->type, Sensor::Type::kForceTorque);
  EXPECT_EQ(left->link, model_->FindLink("l_foot"));
  EXPECT_TRUE(left->X_LS.p.isApprox(Eigen::Vector3d(0, 0, -0.02), kTol));
  ASSERT_NE(model_->FindSensor("r_ft"), nullptr);
  const Sensor* gyro = model_->FindSensor("imu_gyro");
  ASSERT_NE(gyro, nullptr);
  EXPECT_EQ(gyro->type, Sensor::Type::kGyro);
  EXPECT_EQ(gyro->link, 0);
  EXPECT_TRUE(gyro->X_LS.R.isApprox(RpyToRotation(std::numbers::pi, 0, 0), 1e-12));
  ASSERT_NE(model_->FindSensor("imu_accel"), nullptr);
  EXPECT_EQ(model_->FindSensor("imu_accel")->type, Sensor::Type::kAccelerometer);
}

TEST_F(MjcfSmallBiped, SolesFromBoxSitesNamedSole) {
  ASSERT_EQ(model_->soles.size(), 2u);
  const Sole* left = model_->FindSoleOnLink(model_->FindLink("l_foot"));
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->name, "l_sole");
  EXPECT_TRUE(left->X_LF.p.isApprox(Eigen::Vector3d(0.03, 0, -0.051), kTol));
  ASSERT_EQ(left->polygon_F.size(), 4u);
  EXPECT_TRUE(left->polygon_F[2].isApprox(Eigen::Vector2d(0.1, 0.05), kTol));
  EXPECT_TRUE(left->polygon_F[0].isApprox(Eigen::Vector2d(-0.1, -0.05), kTol));
  ASSERT_NE(model_->FindSoleOnLink(model_->FindLink("r_foot")), nullptr);
}

TEST(MjcfLoader, WeldedTopBodyIsAFixedBaseAndSceneryIsSkipped) {
  CollectingSink sink;
  const auto path = TestData("models/mjcf/fixed_arm.xml");
  const auto model = LoadMjcfModel(path, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(CheckModelInvariants(*model), "");
  EXPECT_EQ(model->links[0].name, "base");
  EXPECT_EQ(model->links[0].joint.type, JointType::kFixed);
  EXPECT_TRUE(model->links[0].joint.X_PJ.p.isApprox(Eigen::Vector3d(0, 0, 0.5), kTol));
  EXPECT_TRUE(model->links[0].joint.X_PJ.R.isApprox(RpyToRotation(0, 0, std::numbers::pi / 2), 1e-12));
  EXPECT_EQ(model->FindLink("table"), -1);
  ASSERT_EQ(sink.warning_count(), 1u) << AllDiagnostics(sink);
  EXPECT_TRUE(HasDiagnostic(sink, Severity::kWarning, "'table'"));
  EXPECT_EQ(sink.diagnostics().front().line, LineOf(path, "name=\"table\""));
  // elbow + forearm_slide on one body.
  const int lower = model->FindLink("lower");
  ASSERT_GE(lower, 0);
  EXPECT_EQ(model->links[static_cast<std::size_t>(lower)].joint.type, JointType::kPrismatic);
  EXPECT_TRUE(model->links[static_cast<std::size_t>(lower)].joint.X_JL.p.isApprox(Eigen::Vector3d(-0.1, 0, 0), kTol));
  EXPECT_EQ(model->links[static_cast<std::size_t>(lower)].parent, model->FindLink("lower/elbow"));
  EXPECT_NEAR(model->TotalMass(), 3.5, 1e-12);
  EXPECT_TRUE(model->soles.empty());
}

TEST(MjcfLoader, HingeOnTheTopBodyHangsFromAWorldLinkAndBoxesGiveSoles) {
  CollectingSink sink;
  const auto model = LoadMjcfModel(TestData("models/mjcf/hinge_top.xml"), {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(sink.warning_count(), 0u) << AllDiagnostics(sink);
  EXPECT_EQ(CheckModelInvariants(*model), "");
  EXPECT_EQ(model->links[0].name, "world");
  EXPECT_EQ(model->links[0].joint.type, JointType::kFixed);
  EXPECT_EQ(model->links[0].mass, 0.0);
  EXPECT_EQ(model->links[1].name, "swing");
  EXPECT_EQ(model->links[1].joint.type, JointType::kRevolute);
  ASSERT_EQ(model->soles.size(), 2u);
  for (const char* foot : {"left_foot", "right_foot"}) {
    const Sole* sole = model->FindSoleOnLink(model->FindLink(foot));
    ASSERT_NE(sole, nullptr) << foot;
    EXPECT_TRUE(sole->X_LF.p.isApprox(Eigen::Vector3d(0.02, 0, -0.04), kTol)) << sole->X_LF.p.transpose();
  }
}

TEST(MjcfLoader, NeverPrintsNorTouchesMujocosWarningHook) {
  static int calls = 0;
  void (*mine)(const char*) = [](const char*) { ++calls; };
  mju_user_warning = mine;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  for (const char* file : {"models/mjcf/small_biped.xml", "models/mjcf/broken/non_numeric.xml",
                           "models/mjcf/broken/missing_site.xml", "models/mjcf/broken/include_cycle.xml"}) {
    CountingSink sink;
    LoadMjcfModel(TestData(file), {}, sink);
  }
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(mju_user_warning, mine);
  EXPECT_EQ(calls, 0);
  mju_user_warning = nullptr;
}

struct TempDir {
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           (std::string("zmpkit_mjcf_test_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path Write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return path / name;
  }
  std::filesystem::path path;
};

TEST(MjcfLoader, SoleFilesGivenInTheOptionsComeFirst) {
  TempDir dir;
  ModelLoadOptions options;
  options.sole_files = {dir.Write("left.rsdf", R"(<robot name="hinge_top">
  <planar_surface name="LeftFoot" link="left_foot">
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <points><point xy="-0.1 -0.05"/><point xy="0.1 -0.05"/><point xy="0.1 0.05"/><point xy="-0.1 0.05"/></points>
  </planar_surface>
</robot>
)")};
  CollectingSink sink;
  const auto model = LoadMjcfModel(TestData("models/mjcf/hinge_top.xml"), options, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  const Sole* left = model->FindSoleOnLink(model->FindLink("left_foot"));
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->name, "LeftFoot");
  EXPECT_TRUE(left->X_LF.p.isApprox(Eigen::Vector3d(0, 0, -0.05), kTol));
  const Sole* right = model->FindSoleOnLink(model->FindLink("right_foot"));  // from its box
  ASSERT_NE(right, nullptr);
  EXPECT_TRUE(right->X_LF.p.isApprox(Eigen::Vector3d(0.02, 0, -0.04), kTol));
}

TEST(MjcfLoader, EveryPrefixOfAGoodFileFailsCleanlyOrLoads) {
  for (const char* file : {"models/mjcf/small_biped.xml", "models/mjcf/menagerie_like.xml"}) {
  std::ifstream in(TestData(file));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TempDir dir;
  for (std::size_t n = 0; n < text.size(); n += 89) {
    const auto path = dir.Write("prefix.xml", text.substr(0, n));
    CollectingSink sink;
    const auto model = LoadMjcfModel(path, {}, sink);
    EXPECT_TRUE(model.has_value() != sink.has_errors()) << n;
    for (const Diagnostic& d : sink.diagnostics()) {
      if (d.severity == Severity::kError) {
        EXPECT_GT(d.line, 0) << n << ": " << Format(d);
      }
    }
  }
  }
}

// ---- the broken-model corpus ---------------------------------------------------------------------

struct BrokenCase {
  const char* file;
  const char* line_marker;  // the expected line holds this text; "" = line 1
  const char* fragment;     // the message holds this text
};

class BrokenMjcf : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenMjcf, OneClearErrorWithFileAndLine) {
  const BrokenCase& c = GetParam();
  const auto path = TestData(std::string("models/mjcf/broken/") + c.file);
  CollectingSink sink;
  EXPECT_FALSE(LoadMjcfModel(path, {}, sink));
  ASSERT_EQ(sink.error_count(), 1u) << AllDiagnostics(sink);
  const Diagnostic& error = *std::find_if(sink.diagnostics().begin(), sink.diagnostics().end(),
                                          [](const Diagnostic& d) { return d.severity == Severity::kError; });
  EXPECT_EQ(error.path, path.string());
  const int expected_line = *c.line_marker == '\0' ? 1 : LineOf(path, c.line_marker);
  ASSERT_GT(expected_line, 0) << "marker not in the file";
  EXPECT_EQ(error.line, expected_line) << Format(error);
  EXPECT_NE(error.message.find(c.fragment), std::string::npos) << Format(error);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BrokenMjcf,
    ::testing::Values(BrokenCase{"truncated.xml", "<body name=\"a\">", "not closed"},
                      BrokenCase{"missing_mass.xml", "<inertial", "'mass'"},
                      BrokenCase{"negative_mass.xml", "-1.5", "negative"},
                      BrokenCase{"non_numeric.xml", "zero", "'pos'"},
                      BrokenCase{"missing_site.xml", "no_such_site", "site 'no_such_site', which is not defined"},
                      BrokenCase{"missing_joint.xml", "no_such_joint", "no_such_joint"},
                      BrokenCase{"not_xml.xml", "", "not XML"},
                      BrokenCase{"empty.xml", "", "empty"},
                      BrokenCase{"include_cycle.xml", "<include", "already included"},
                      BrokenCase{"unknown_body.xml", "no_such_body", "body 'no_such_body', which is not defined"},
                      BrokenCase{"mesh_inertia.xml", "type=\"mesh\"", "cannot be known"},
                      BrokenCase{"unknown_class.xml", "class=\"arm\"", "no default class 'arm'"},
                      BrokenCase{"two_orientations.xml", "euler=", "both 'quat' and 'euler'"},
                      BrokenCase{"include_missing.xml", "<include", "does not exist"},
                      BrokenCase{"repeated_name.xml", "pos=\"0 -0.1 -0.2\"", "a second body named 'leg'"},
                      BrokenCase{"two_robots.xml", "name=\"second\"", "top-level bodies have joints"},
                      BrokenCase{"not_mjcf.xml", "<robot", "URDF"}),
    [](const ::testing::TestParamInfo<BrokenCase>& param_info) {
      std::string name = param_info.param.file;
      return name.substr(0, name.find('.'));
    });

TEST(MjcfLoader, AMissingFileIsAnError) {
  CollectingSink sink;
  EXPECT_FALSE(LoadMjcfModel(TestData("models/mjcf/broken/no_such_file.xml"), {}, sink));
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_NE(sink.diagnostics().front().message.find("does not exist"), std::string::npos);
}


TEST(MjcfLoader, AnErrorInAnIncludedFileNamesThatFileAndLine) {
  CollectingSink sink;
  EXPECT_FALSE(LoadMjcfModel(TestData("models/mjcf/broken/bad_number_in_include.xml"), {}, sink));
  ASSERT_EQ(sink.error_count(), 1u) << AllDiagnostics(sink);
  const Diagnostic& error = sink.diagnostics().front();
  const auto part = TestData("models/mjcf/broken/bad_number_part.xml");
  EXPECT_EQ(std::filesystem::path(error.path).filename(), part.filename());
  EXPECT_EQ(error.line, LineOf(part, "1,5"));
  EXPECT_NE(error.message.find("'range'"), std::string::npos) << Format(error);
}

// ---- the features fixture: defaults, includes, orientations, ball and chained joints ---------------

class MjcfFeatures : public MjcfSmallBiped {
 protected:
  void SetUp() override {
    path_ = TestData("models/mjcf/features.xml");
    model_ = LoadMjcfModel(path_, {}, sink_);
    ASSERT_TRUE(model_) << AllDiagnostics(sink_);
  }
};

TEST_F(MjcfFeatures, LinksJointsAndTheBallAsThreeHinges) {
  EXPECT_EQ(CheckModelInvariants(*model_), "");
  EXPECT_EQ(sink_.warning_count(), 0u) << AllDiagnostics(sink_);
  std::vector<std::string> order;
  for (const Link& link : model_->links) order.push_back(link.name);
  EXPECT_EQ(order, (std::vector<std::string>{"base", "arm/shoulder_x", "arm/shoulder_y", "arm", "forearm/elbow",
                                             "forearm/forearm_twist", "forearm", "hand", "l_leg/l_hip_roll", "l_leg",
                                             "l_foot"}));
  EXPECT_EQ(model_->CoordinateNames(),
            (std::vector<std::string>{"shoulder_x", "shoulder_y", "shoulder_z", "elbow", "forearm_twist",
                                      "forearm_extend", "wrist", "l_hip_roll", "l_hip_pitch", "l_ankle"}));
  for (const char* axis : {"arm/shoulder_x", "arm/shoulder_y", "arm"}) {
    const Joint& j = L(axis).joint;
    EXPECT_EQ(j.type, JointType::kRevolute) << axis;
    EXPECT_TRUE(std::isnan(j.lower)) << axis << ": a ball's cone range is no hinge limit";
    EXPECT_TRUE(j.X_JL.p.isApprox(Eigen::Vector3d(0, 0, -0.02), kTol)) << axis;
  }
  EXPECT_TRUE(L("arm/shoulder_y").joint.axis_J.isApprox(Eigen::Vector3d::UnitY(), kTol));
  EXPECT_TRUE(HasDiagnostic(sink_, Severity::kNote, "three hinges"));
  // eulerseq="zXy", euler="0 45 10" (degrees): Rz(0), then X about the fixed axis, then y about
  // the moving one: R = Rx(45) * Ry(10).
  const Eigen::Matrix3d R_arm = AxisAngleToRotation(Eigen::Vector3d::UnitX(), 45 * kDeg) *
                                AxisAngleToRotation(Eigen::Vector3d::UnitY(), 10 * kDeg);
  EXPECT_TRUE(L("arm/shoulder_x").joint.X_PJ.R.isApprox(R_arm, 1e-12));
  // The leg's joints from its childclass: axis 1 0 0 and pos 0 0 0.01 (class leg), range +-60 deg
  // (class main); l_hip_pitch sets its own axis.
  const Joint& roll = L("l_leg/l_hip_roll").joint;
  EXPECT_TRUE(roll.axis_J.isApprox(Eigen::Vector3d::UnitX(), kTol));
  EXPECT_TRUE(roll.X_JL.p.isApprox(Eigen::Vector3d(0, 0, -0.01), kTol));
  EXPECT_NEAR(roll.upper, 60 * kDeg, 1e-15);
  EXPECT_TRUE(L("l_leg").joint.axis_J.isApprox(Eigen::Vector3d::UnitY(), kTol));
  // forearm_extend: a slide with ref 0.01 folded into X_PJ, range in metres (no degrees).
  const Joint& extend = L("forearm").joint;
  EXPECT_EQ(extend.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(extend.upper, 0.05);
}

TEST_F(MjcfFeatures, MassesFromClassesAndPrimitives) {
  // l_foot: a box of class foot, half sizes 0.08 0.04 0.01 at density 1200.
  EXPECT_NEAR(L("l_foot").mass, 1200 * 8 * 0.08 * 0.04 * 0.01, 1e-12);
  // forearm: a cylinder of class heavy (mass 2), r = 0.025, half length 0.12 at z = -0.12.
  const Link& forearm = L("forearm");
  EXPECT_DOUBLE_EQ(forearm.mass, 2.0);
  EXPECT_TRUE(forearm.p_LLcom.isApprox(Eigen::Vector3d(0, 0, -0.12), kTol));
  EXPECT_NEAR(forearm.I_Lcom_L(0, 0), 2.0 * (3 * 0.025 * 0.025 + 0.24 * 0.24) / 12, 1e-15);
  EXPECT_NEAR(forearm.I_Lcom_L(2, 2), 2.0 * 0.025 * 0.025 / 2, 1e-15);
  // arm: a capsule from 0 to -0.3 of radius 0.03 at density 800.
  const double volume = std::numbers::pi * 0.03 * 0.03 * (0.3 + 4.0 / 3.0 * 0.03);
  EXPECT_NEAR(L("arm").mass, 800 * volume, 1e-12);
  EXPECT_TRUE(L("arm").p_LLcom.isApprox(Eigen::Vector3d(0, 0, -0.15), kTol));
  // hand: its <inertial> wins over its box (inertiafromgeom="auto").
  EXPECT_DOUBLE_EQ(L("hand").mass, 0.4);
  for (const char* massless : {"arm/shoulder_x", "arm/shoulder_y", "forearm/elbow", "l_leg/l_hip_roll"}) {
    EXPECT_EQ(L(massless).mass, 0.0) << massless;
  }
}

TEST_F(MjcfFeatures, ShapesSensorsAndSoleFromClasses) {
  const Link& base = L("base");
  ASSERT_EQ(base.visuals.size(), 4u) << "box, sphere, cylinder, mesh; the ellipsoid is not drawn";
  EXPECT_TRUE(base.visuals[0].rgba.isApprox(Eigen::Vector4d(0.3, 0.3, 0.8, 1), 1e-12)) << "the class's rgba beats the material";
  EXPECT_EQ(base.visuals[3].kind, VisualShape::Kind::kMesh);
  EXPECT_EQ(base.visuals[3].mesh_vertices.cols(), 4);
  EXPECT_EQ(base.visuals[3].mesh_triangles.cols(), 4) << "the tetrahedron's hull";
  // The fromto cylinder: centred between its ends, its z axis along them.
  const VisualShape& bar = base.visuals[2];
  EXPECT_TRUE(bar.X_LG.p.isApprox(Eigen::Vector3d(0, 0.01, 0.065), kTol));
  EXPECT_TRUE((bar.X_LG.R * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(0.2, 0.02, 0.03).normalized(), 1e-12));
  EXPECT_NEAR(bar.size.y(), Eigen::Vector3d(0.2, 0.02, 0.03).norm(), 1e-12);
  EXPECT_TRUE(HasDiagnostic(sink_, Severity::kNote, "ellipsoid"));

  const Sensor* ft = model_->FindSensor("l_ft");
  ASSERT_NE(ft, nullptr);
  EXPECT_EQ(ft->link, model_->FindLink("l_foot"));
  const Sensor* gyro = model_->FindSensor("imu_gyro");
  ASSERT_NE(gyro, nullptr);
  EXPECT_TRUE((gyro->X_LS.R * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(0, 0.3, 1).normalized(), 1e-12));
  // The sole: a box site by its class (foot), named l_sole.
  const Sole* sole = model_->FindSoleOnLink(model_->FindLink("l_foot"));
  ASSERT_NE(sole, nullptr);
  EXPECT_EQ(sole->name, "l_sole");
  EXPECT_TRUE(sole->X_LF.p.isApprox(Eigen::Vector3d(0.03, 0, -0.031), kTol));
  EXPECT_TRUE(sole->polygon_F[2].isApprox(Eigen::Vector2d(0.08, 0.04), kTol));
}

// ---- a MuJoCo 3.x file: loads, with one note per kind of thing ignored ------------------------------

TEST(MjcfLoader, AMujoco3MenagerieStyleModelLoadsWithOneNotePerKind) {
  CollectingSink sink;
  const auto path = TestData("models/mjcf/menagerie_like.xml");
  const auto model = LoadMjcfModel(path, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(CheckModelInvariants(*model), "");
  EXPECT_EQ(sink.warning_count(), 0u) << AllDiagnostics(sink);
  EXPECT_EQ(model->nq(), 8);
  EXPECT_TRUE(model->floating_base());
  std::map<std::string, int> kinds;  // a note's kind: its text up to the first ':'
  for (const Diagnostic& d : sink.diagnostics()) {
    EXPECT_EQ(d.severity, Severity::kNote) << Format(d);
    EXPECT_GT(d.line, 0) << Format(d);
    ++kinds[d.message.substr(0, d.message.find(':'))];
  }
  for (const auto& [kind, count] : kinds) EXPECT_EQ(count, 1) << kind;
  for (const char* expected : {"ignored <actuator> sections", "ignored <tendon> sections", "ignored <contact> sections",
                               "ignored <option> sections", "ignored sensors (framequat)"}) {
    EXPECT_EQ(kinds.count(expected), 1u) << expected << "\n" << AllDiagnostics(sink);
  }
  EXPECT_TRUE(HasDiagnostic(sink, Severity::kNote, "actuatorfrcrange"));
  EXPECT_TRUE(HasDiagnostic(sink, Severity::kNote, "7 mesh geoms without their mesh file"));
  // The visual meshes stay as shapes with their (absent) files: the renderer draws stand-ins.
  const Link& pelvis = model->links[0];
  ASSERT_EQ(pelvis.visuals.size(), 2u);
  EXPECT_EQ(pelvis.visuals[0].kind, VisualShape::Kind::kMesh);
  EXPECT_EQ(std::filesystem::path(pelvis.visuals[0].mesh_path),
            (path.parent_path() / "assets" / "pelvis.stl").lexically_normal());
  EXPECT_TRUE(pelvis.visuals[0].rgba.isApprox(Eigen::Vector4d(0.7, 0.7, 0.75, 1), 1e-12)) << "the material's colour";
  const Link& shin = model->links[static_cast<std::size_t>(model->FindLink("left_shin"))];
  EXPECT_TRUE(shin.visuals.at(0).size.isApprox(Eigen::Vector3d::Constant(0.001), kTol)) << "the mesh's scale";
  // Masses from the explicit inertials only (the visual geoms have zero density).
  EXPECT_NEAR(model->TotalMass(), 8 + 2 * (3 + 2 + 0.8), 1e-12);
  // <frame pos="0 -0.1 -0.05" euler="0 0 0.1"> around <body pos="0 0 -0.02">.
  const Link& thigh = model->links[static_cast<std::size_t>(model->FindLink("right_thigh/right_hip_pitch"))];
  EXPECT_TRUE(thigh.joint.X_PJ.p.isApprox(Eigen::Vector3d(0, -0.1, -0.07), kTol));
  EXPECT_TRUE(thigh.joint.X_PJ.R.isApprox(AxisAngleToRotation(Eigen::Vector3d::UnitZ(), 0.1), 1e-12));
  // Sensors and soles as in a 2.2.2 file.
  ASSERT_NE(model->FindSensor("left_foot_ft"), nullptr);
  ASSERT_NE(model->FindSensor("imu_gyro"), nullptr);
  EXPECT_EQ(model->soles.size(), 2u);
}

}  // namespace
}  // namespace zmpkit
