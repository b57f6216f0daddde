// The URDF loader: the shared JVRC-1 model with its rsdf soles, small committed models for every
// joint type and geometry, the base conventions, rsdf discovery, and a corpus of broken files
// that must each give one clear error with file and line.

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <console_bridge/console.h>
#include <gtest/gtest.h>

#include "support/diagnostics_text.h"
#include "support/test_paths.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

using ::zmpkit::testing::TestData;
using ::zmpkit::testing::AllDiagnostics;
using ::zmpkit::testing::HasDiagnostic;
using ::zmpkit::testing::LineOf;
using ::zmpkit::testing::ReadText;

constexpr double kTol = 1e-12;

// Values of every `attribute="..."` after each `<element` in a URDF text.
std::vector<std::string> AttributeValues(const std::string& text, const std::string& element,
                                         const std::string& attribute) {
  std::vector<std::string> values;
  for (std::size_t at = text.find("<" + element); at != std::string::npos; at = text.find("<" + element, at + 1)) {
    const std::size_t end = text.find('>', at);
    const std::size_t a = text.find(attribute + "=\"", at);
    if (a == std::string::npos || a > end) {
      values.emplace_back();
      continue;
    }
    const std::size_t start = a + attribute.size() + 2;
    values.push_back(text.substr(start, text.find('"', start) - start));
  }
  return values;
}

double SignedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area / 2.0;
}

void ExpectRectangle(const Sole& sole, double x_min, double x_max, double y_min, double y_max) {
  ASSERT_EQ(sole.polygon_F.size(), 4u) << sole.name;
  double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
  for (const Eigen::Vector2d& v : sole.polygon_F) {
    lo_x = std::min(lo_x, v.x());
    hi_x = std::max(hi_x, v.x());
    lo_y = std::min(lo_y, v.y());
    hi_y = std::max(hi_y, v.y());
  }
  EXPECT_NEAR(lo_x, x_min, kTol) << sole.name;
  EXPECT_NEAR(hi_x, x_max, kTol) << sole.name;
  EXPECT_NEAR(lo_y, y_min, kTol) << sole.name;
  EXPECT_NEAR(hi_y, y_max, kTol) << sole.name;
  EXPECT_NEAR(SignedArea(sole.polygon_F), (x_max - x_min) * (y_max - y_min), 1e-12)
      << sole.name << ": counter-clockwise, seen from +z";
}

// ---- the shared JVRC-1 model (must-show) --------------------------------------------------------

TEST(UrdfLoader, Jvrc1MassJointsAndRsdfSoles) {
  ZMPKIT_SHARED_DATA_OR_SKIP(urdf_path, "jvrc1/jvrc1.urdf");
  const std::string text = ReadText(urdf_path);
  double file_mass = 0.0;
  for (const std::string& value : AttributeValues(text, "mass", "value")) file_mass += std::stod(value);

  CollectingSink sink;
  const auto model = LoadUrdfModel(urdf_path, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(sink.error_count(), 0u);
  EXPECT_EQ(sink.warning_count(), 0u) << AllDiagnostics(sink);
  EXPECT_EQ(CheckModelInvariants(*model), "");

  EXPECT_EQ(model->name, "jvrc1");
  EXPECT_NEAR(model->TotalMass(), file_mass, 1e-9);
  EXPECT_NEAR(model->TotalMass(), 62.4, 1e-9);
  EXPECT_EQ(model->links.size(), AttributeValues(text, "link", "name").size());
  ASSERT_EQ(model->links[0].name, "base_link");
  EXPECT_EQ(model->links[0].joint.type, JointType::kFree);

  // q: the movable joints in document order.
  const auto names = AttributeValues(text, "joint", "name");
  const auto types = AttributeValues(text, "joint", "type");
  std::vector<std::string> movable;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (types[i] == "revolute" || types[i] == "continuous" || types[i] == "prismatic") movable.push_back(names[i]);
  }
  EXPECT_EQ(model->nq(), 44);
  EXPECT_EQ(model->CoordinateNames(), movable);
  const int knee = model->FindJoint("R_KNEE");
  ASSERT_GE(knee, 0);
  const Joint& joint = model->links[static_cast<std::size_t>(knee)].joint;
  EXPECT_EQ(joint.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(joint.lower, 0.0);
  EXPECT_DOUBLE_EQ(joint.upper, 2.61799387799);
  EXPECT_DOUBLE_EQ(joint.velocity_limit, 14.66075);
  EXPECT_DOUBLE_EQ(joint.effort_limit, 100.0);
  EXPECT_TRUE(joint.X_PJ.p.isApprox(Eigen::Vector3d(-0.02, 2.77555756156e-17, -0.389), kTol));
  EXPECT_EQ(joint.source_line, LineOf(urdf_path, "<joint name=\"R_KNEE\""));

  // Soles: 0.2 x 0.08 rectangles at the rsdf origin in the ankle-pitch links.
  ASSERT_EQ(model->soles.size(), 2u) << AllDiagnostics(sink);
  const Eigen::Vector3d p_LF(0.030310330912470818, -0.001216750591993332, -0.10773589462041855);
  for (const auto& [link_name, sole_name] : {std::pair{"L_ANKLE_P_S", "LeftFoot"}, std::pair{"R_ANKLE_P_S", "RightFoot"}}) {
    const Sole* sole = model->FindSoleOnLink(model->FindLink(link_name));
    ASSERT_NE(sole, nullptr) << link_name;
    EXPECT_EQ(sole->name, sole_name);
    EXPECT_TRUE(sole->X_LF.p.isApprox(p_LF, kTol));
    EXPECT_TRUE(sole->X_LF.R.isIdentity(kTol));
    ExpectRectangle(*sole, -0.1, 0.1, -0.04, 0.04);
    EXPECT_NE(sole->origin.find("rsdf"), std::string::npos) << sole->origin;
  }
  // Sensors: JVRC-1's typeless <sensor> elements, by name; the cameras and the ranger skipped.
  EXPECT_EQ(model->sensors.size(), 6u);
  for (const auto& [sensor_name, link_name] : {std::pair{"lfsensor", "L_ANKLE_P_S"}, std::pair{"rfsensor", "R_ANKLE_P_S"},
                                               std::pair{"lhsensor", "L_WRIST_Y_S"}, std::pair{"rhsensor", "R_WRIST_Y_S"}}) {
    const Sensor* sensor = model->FindSensor(sensor_name);
    ASSERT_NE(sensor, nullptr) << sensor_name;
    EXPECT_EQ(sensor->type, Sensor::Type::kForceTorque);
    EXPECT_EQ(sensor->link, model->FindLink(link_name));
    EXPECT_TRUE(sensor->X_LS.isApprox(RigidTransform::Identity()));
  }
  ASSERT_NE(model->FindSensor("gyrometer"), nullptr);
  EXPECT_EQ(model->FindSensor("gyrometer")->type, Sensor::Type::kGyro);
  ASSERT_NE(model->FindSensor("gsensor"), nullptr);
  EXPECT_EQ(model->FindSensor("gsensor")->type, Sensor::Type::kAccelerometer);
  EXPECT_TRUE(HasDiagnostic(sink, Severity::kNote, "rcamera_SENSOR"));
  // The meshes' package is not beside the shared data: paths kept as written, with a note.
  EXPECT_TRUE(HasDiagnostic(sink, Severity::kNote, "jvrc_description"));
  const Link& hip = model->links[static_cast<std::size_t>(model->FindLink("R_HIP_R_S"))];
  ASSERT_FALSE(hip.visuals.empty());
  EXPECT_EQ(hip.visuals[0].mesh_path, "package://jvrc_description/meshes/R_HIP_R_S.dae");
}

// ---- a small committed biped ---------------------------------------------------------------------

class UrdfSmallBiped : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = TestData("models/urdf/zmpkit_test_description/urdf/small_biped.urdf");
    model_ = LoadUrdfModel(path_, {}, sink_);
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

TEST_F(UrdfSmallBiped, StructureAndJointOrder) {
  EXPECT_EQ(CheckModelInvariants(*model_), "");
  EXPECT_EQ(model_->name, "small_biped");
  EXPECT_EQ(model_->links.size(), 10u);
  EXPECT_EQ(model_->links[0].name, "pelvis");
  EXPECT_EQ(model_->links[0].joint.type, JointType::kFree);
  EXPECT_EQ(model_->CoordinateNames(),
            (std::vector<std::string>{"l_hip", "l_knee", "l_ankle", "r_hip", "r_knee", "r_ankle", "waist_lift", "neck"}));
  // Depth first, children in joint document order.
  std::vector<std::string> order;
  for (const Link& link : model_->links) order.push_back(link.name);
  EXPECT_EQ(order, (std::vector<std::string>{"pelvis", "l_thigh", "l_shin", "l_foot", "r_thigh", "r_shin", "r_foot",
                                             "torso_slider", "head", "imu_frame"}));
  // No warning: imu_frame, without inertial, hangs on a fixed joint (a note).
  EXPECT_EQ(sink_.error_count(), 0u);
  EXPECT_EQ(sink_.warning_count(), 0u) << AllDiagnostics(sink_);
  EXPECT_TRUE(HasDiagnostic(sink_, Severity::kNote, "massless frames: imu_frame"));
  EXPECT_EQ(L("imu_frame").mass, 0.0);
}

TEST_F(UrdfSmallBiped, JointsFramesAxesAndLimits) {
  const Joint& hip = L("l_thigh").joint;
  EXPECT_EQ(hip.name, "l_hip");
  EXPECT_EQ(hip.type, JointType::kRevolute);
  EXPECT_TRUE(hip.X_PJ.R.isApprox(RpyToRotation(0.1, 0.2, 0.3), kTol));
  EXPECT_TRUE(hip.X_PJ.p.isApprox(Eigen::Vector3d(0, 0.1, -0.05), kTol));
  EXPECT_TRUE(hip.X_JL.isApprox(RigidTransform::Identity()));
  EXPECT_DOUBLE_EQ(hip.lower, -1.5);
  EXPECT_DOUBLE_EQ(hip.upper, 1.0);
  EXPECT_DOUBLE_EQ(hip.effort_limit, 50.0);
  EXPECT_DOUBLE_EQ(hip.velocity_limit, 6.0);
  EXPECT_EQ(hip.source_line, LineOf(path_, "<joint name=\"l_hip\""));

  EXPECT_TRUE(L("l_shin").joint.axis_J.isApprox(Eigen::Vector3d(1, 2, 0.5).normalized(), kTol));
  EXPECT_TRUE(L("r_thigh").joint.axis_J.isApprox(Eigen::Vector3d(-1, 0, 0), kTol));

  const Joint& lift = L("torso_slider").joint;
  EXPECT_EQ(lift.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(lift.lower, -0.05);
  EXPECT_DOUBLE_EQ(lift.upper, 0.1);

  const Joint& neck = L("head").joint;  // continuous: no position limits
  EXPECT_EQ(neck.type, JointType::kRevolute);
  EXPECT_TRUE(std::isnan(neck.lower));
  EXPECT_TRUE(std::isnan(neck.upper));
  EXPECT_DOUBLE_EQ(neck.velocity_limit, 3.0);
  EXPECT_DOUBLE_EQ(neck.effort_limit, 5.0);

  const Joint& imu = L("imu_frame").joint;
  EXPECT_EQ(imu.type, JointType::kFixed);
  EXPECT_EQ(imu.q_index, -1);
  EXPECT_TRUE(imu.X_PJ.R.isApprox(RpyToRotation(3.14159, 0, 0), kTol));
}

TEST_F(UrdfSmallBiped, InertiaIsRotatedIntoTheLinkFrame) {
  const Link& pelvis = L("pelvis");
  EXPECT_DOUBLE_EQ(pelvis.mass, 5.0);
  EXPECT_TRUE(pelvis.p_LLcom.isApprox(Eigen::Vector3d(0.01, -0.02, 0.05), kTol));
  Eigen::Matrix3d I_I;
  I_I << 0.05, 0.001, -0.002, 0.001, 0.04, 0.003, -0.002, 0.003, 0.03;
  const Eigen::Matrix3d R = RpyToRotation(0.1, -0.2, 0.3);
  EXPECT_TRUE(pelvis.I_Lcom_L.isApprox(R * I_I * R.transpose(), 1e-12));
  EXPECT_NEAR(model_->TotalMass(), 5.0 + 2 * (1.2 + 0.9 + 0.6) + 2.0 + 0.7, 1e-12);
}

TEST_F(UrdfSmallBiped, GeometryMaterialsAndPackagePaths) {
  const Link& pelvis = L("pelvis");
  ASSERT_EQ(pelvis.visuals.size(), 1u);
  EXPECT_EQ(pelvis.visuals[0].kind, VisualShape::Kind::kBox);
  EXPECT_TRUE(pelvis.visuals[0].size.isApprox(Eigen::Vector3d(0.2, 0.3, 0.1), kTol));
  EXPECT_TRUE(pelvis.visuals[0].rgba.isApprox(Eigen::Vector4d(0.1, 0.2, 0.9, 1), kTol));  // named material
  EXPECT_TRUE(pelvis.visuals[0].X_LG.p.isApprox(Eigen::Vector3d(0, 0, 0.05), kTol));
  ASSERT_EQ(pelvis.collisions.size(), 1u);

  const VisualShape& thigh = L("l_thigh").visuals.at(0);
  EXPECT_EQ(thigh.kind, VisualShape::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(thigh.size.x(), 0.04);
  EXPECT_DOUBLE_EQ(thigh.size.y(), 0.3);
  EXPECT_TRUE(thigh.rgba.isApprox(Eigen::Vector4d(0.8, 0.1, 0.1, 1), kTol));  // inline colour

  const VisualShape& shin = L("l_shin").visuals.at(0);
  EXPECT_EQ(shin.kind, VisualShape::Kind::kSphere);
  EXPECT_DOUBLE_EQ(shin.size.x(), 0.05);
  EXPECT_TRUE(shin.rgba.isApprox(Eigen::Vector4d(0.7, 0.7, 0.7, 1), kTol));

  const VisualShape& foot = L("l_foot").visuals.at(0);
  EXPECT_EQ(foot.kind, VisualShape::Kind::kMesh);
  EXPECT_TRUE(foot.size.isApprox(Eigen::Vector3d::Constant(0.001), kTol));
  const auto expected_mesh = TestData("models/urdf/zmpkit_test_description/meshes/foot.stl").lexically_normal();
  EXPECT_EQ(std::filesystem::path(foot.mesh_path), expected_mesh);
  EXPECT_TRUE(std::filesystem::exists(foot.mesh_path));
  EXPECT_EQ(L("l_foot").collisions.size(), 2u);
}

TEST_F(UrdfSmallBiped, SolesFromTheLowestCollisionBoxes) {
  ASSERT_EQ(model_->soles.size(), 2u);
  for (const char* name : {"l_foot", "r_foot"}) {
    const Sole* sole = model_->FindSoleOnLink(model_->FindLink(name));
    ASSERT_NE(sole, nullptr) << name;
    EXPECT_TRUE(sole->X_LF.p.isApprox(Eigen::Vector3d(0.03, 0, -0.06), kTol)) << sole->X_LF.p.transpose();
    ExpectRectangle(*sole, -0.1, 0.1, -0.05, 0.05);
  }
}

// ---- the base conventions and odd inertias -------------------------------------------------------------

TEST(UrdfLoader, WorldRootWithFixedJointMakesAFixedBase) {
  CollectingSink sink;
  const auto model = LoadUrdfModel(TestData("models/urdf/world_fixed.urdf"), {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(sink.warning_count(), 0u) << AllDiagnostics(sink);
  ASSERT_EQ(model->links.size(), 2u);
  EXPECT_EQ(model->links[0].name, "base");
  EXPECT_EQ(model->links[0].joint.type, JointType::kFixed);
  EXPECT_EQ(model->links[0].joint.name, "weld");
  EXPECT_TRUE(model->links[0].joint.X_PJ.p.isApprox(Eigen::Vector3d(0.5, 0, 1.0), kTol));
  EXPECT_TRUE(model->links[0].joint.X_PJ.R.isApprox(RpyToRotation(0, 0, std::numbers::pi / 2), kTol));
  EXPECT_FALSE(model->floating_base());
  EXPECT_EQ(model->FindLink("world"), -1);
}

TEST(UrdfLoader, MasslessRootWithFloatingJointIsTheFreeBase) {
  CollectingSink sink;
  const auto model = LoadUrdfModel(TestData("models/urdf/world_floating.urdf"), {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(sink.warning_count(), 0u) << AllDiagnostics(sink);
  ASSERT_EQ(model->links.size(), 2u);
  EXPECT_EQ(model->links[0].name, "torso");
  EXPECT_EQ(model->links[0].joint.type, JointType::kFree);
  EXPECT_EQ(model->links[0].joint.name, "base_free");
  EXPECT_TRUE(model->links[0].joint.X_PJ.p.isApprox(Eigen::Vector3d(0, 0, 0.8), kTol));
  EXPECT_TRUE(model->floating_base());
}

TEST(UrdfLoader, InertiaBreakingTheTriangleInequalityLoadsWithAWarning) {
  CollectingSink sink;
  const auto model = LoadUrdfModel(TestData("models/urdf/triangle_inertia.urdf"), {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(sink.error_count(), 0u);
  EXPECT_TRUE(HasDiagnostic(sink, Severity::kWarning, "triangle inequality")) << AllDiagnostics(sink);
  const Link& arm = model->links[static_cast<std::size_t>(model->FindLink("arm"))];
  const Eigen::Matrix3d R = RpyToRotation(0, 0.4, 0);
  EXPECT_TRUE(arm.I_Lcom_L.isApprox(R * Eigen::Vector3d(0.1, 0.1, 0.5).asDiagonal() * R.transpose(), 1e-12));
}

// ---- rsdf soles ------------------------------------------------------------------------------------

TEST(UrdfLoader, RsdfFilesAreFoundInRsdfRobotNameBesideTheUrdfDirectory) {
  CollectingSink sink;
  const auto model = LoadUrdfModel(TestData("models/urdf/rsdf_layout/urdf/stepper.urdf"), {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(sink.warning_count(), 0u) << AllDiagnostics(sink);
  ASSERT_EQ(model->soles.size(), 2u);
  // left_ankle has LeftFootCenter first and LeftFoot second: LeftFoot is taken.
  const Sole* left = model->FindSoleOnLink(model->FindLink("left_ankle"));
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->name, "LeftFoot");
  EXPECT_TRUE(left->X_LF.p.isApprox(Eigen::Vector3d(0.02, 0.001, -0.12), kTol));
  EXPECT_TRUE(left->X_LF.R.isApprox(RpyToRotation(0, 0, 0.1), kTol));
  ExpectRectangle(*left, -0.08, 0.12, -0.05, 0.05);  // written out of order in the file
  // No LeftFoot/RightFoot on the right: the first surface.
  const Sole* right = model->FindSoleOnLink(model->FindLink("right_ankle"));
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(right->name, "RightSole");
  // The hand's planar surface is not a sole.
  EXPECT_EQ(model->FindSoleOnLink(model->FindLink("l_hand")), nullptr);
}

struct TempDir {
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           ("zmpkit_urdf_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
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

TEST(UrdfLoader, ExplicitSoleFilesReplaceTheSearchAndBoxesFillTheRest) {
  TempDir dir;
  ModelLoadOptions options;
  options.sole_files = {TestData("models/urdf/rsdf_layout/rsdf/stepper/right.rsdf"),
                        dir.Write("stray.rsdf", R"(<robot name="stepper">
  <planar_surface name="Ghost" link="no_such_foot">
    <points><point xy="0 0"/><point xy="1 0"/><point xy="0 1"/></points>
  </planar_surface>
</robot>
)")};
  CollectingSink sink;
  const auto model = LoadUrdfModel(TestData("models/urdf/rsdf_layout/urdf/stepper.urdf"), options, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  ASSERT_EQ(model->soles.size(), 2u);
  EXPECT_EQ(model->FindSoleOnLink(model->FindLink("right_ankle"))->name, "RightSole");
  const Sole* left = model->FindSoleOnLink(model->FindLink("left_ankle"));
  ASSERT_NE(left, nullptr);
  EXPECT_TRUE(left->X_LF.p.isApprox(Eigen::Vector3d(0, 0, -0.11), kTol));  // the collision box
  ExpectRectangle(*left, -0.15, 0.15, -0.15, 0.15);
  ASSERT_EQ(sink.warning_count(), 1u) << AllDiagnostics(sink);
  const Diagnostic& warning = sink.diagnostics().front();
  EXPECT_EQ(warning.path, (dir.path / "stray.rsdf").string());
  EXPECT_EQ(warning.line, 2);
  EXPECT_NE(warning.message.find("no_such_foot"), std::string::npos);
}

TEST(UrdfLoader, ABrokenExplicitSoleFileIsAnError) {
  TempDir dir;
  ModelLoadOptions options;
  options.sole_files = {dir.Write("broken.rsdf", "<robot>\n  <planar_surface name=\"L\" link=\"left_ankle\">\n"
                                                 "    <points><point xy=\"0 zero\"/></points>\n"
                                                 "  </planar_surface>\n</robot>\n")};
  CollectingSink sink;
  EXPECT_FALSE(LoadUrdfModel(TestData("models/urdf/rsdf_layout/urdf/stepper.urdf"), options, sink));
  ASSERT_TRUE(sink.has_errors());
  const Diagnostic& error = sink.diagnostics().front();
  EXPECT_EQ(error.severity, Severity::kError);
  EXPECT_EQ(error.line, 3);
  EXPECT_NE(error.message.find("0 zero"), std::string::npos) << error.message;
}

TEST(UrdfLoader, AMasslessMovingLinkIsWarnedAbout) {
  TempDir dir;
  const auto path = dir.Write("massless.urdf", R"(<robot name="massless">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="arm"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
)");
  CollectingSink sink;
  const auto model = LoadUrdfModel(path, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  ASSERT_EQ(sink.warning_count(), 1u) << AllDiagnostics(sink);
  EXPECT_TRUE(HasDiagnostic(sink, Severity::kWarning, "'arm' has no <inertial> but moves on joint 'shoulder'"));
  const Joint& shoulder = model->links[1].joint;
  EXPECT_TRUE(shoulder.axis_J.isApprox(Eigen::Vector3d::UnitX()));  // URDF's default axis
  EXPECT_TRUE(std::isnan(shoulder.velocity_limit));
}

// ---- urdfdom's console output is captured and the handler restored ----------------------------------

class RecordingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel, const char*, int) override { lines.push_back(text); }
  std::vector<std::string> lines;
};

TEST(UrdfLoader, NeverPrintsAndRestoresTheConsoleBridgeHandler) {
  RecordingHandler mine;
  console_bridge::useOutputHandler(&mine);
  const console_bridge::LogLevel level = console_bridge::getLogLevel();
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  for (const char* file : {"models/urdf/zmpkit_test_description/urdf/small_biped.urdf", "models/urdf/broken/non_numeric.urdf",
                           "models/urdf/broken/joint_cycle.urdf", "models/urdf/triangle_inertia.urdf"}) {
    CountingSink sink;
    LoadUrdfModel(TestData(file), {}, sink);
  }
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(console_bridge::getOutputHandler(), &mine);
  EXPECT_EQ(console_bridge::getLogLevel(), level);
  EXPECT_TRUE(mine.lines.empty());
  console_bridge::restorePreviousOutputHandler();  // must not reach a destroyed capture
  console_bridge::useOutputHandler(nullptr);
}

// ---- the broken-model corpus ------------------------------------------------------------------------

struct BrokenCase {
  const char* file;
  const char* line_marker;  // the expected line holds this text; "" = line 1
  const char* fragment;     // the message holds this text
};

class BrokenUrdf : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenUrdf, OneClearErrorWithFileAndLine) {
  const BrokenCase& c = GetParam();
  const auto path = TestData(std::string("models/urdf/broken/") + c.file);
  CollectingSink sink;
  EXPECT_FALSE(LoadUrdfModel(path, {}, sink));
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
    Corpus, BrokenUrdf,
    ::testing::Values(BrokenCase{"truncated.urdf", "<inertial>", "not closed"},
                      BrokenCase{"missing_mass.urdf", "<inertial>", "has no <mass>"},
                      BrokenCase{"joint_cycle.urdf", "<joint name=\"cd\"", "joint cycle: c -> d -> c"},
                      BrokenCase{"negative_mass.urdf", "-2.5", "mass -2.5 is negative"},
                      BrokenCase{"non_numeric.urdf", "abc", "\"0 0.1 abc\""},
                      BrokenCase{"missing_link.urdf", "no_such_link", "child link 'no_such_link' is not defined"},
                      BrokenCase{"not_xml.urdf", "", "not XML"},
                      BrokenCase{"empty.urdf", "", "empty"},
                      BrokenCase{"two_parents.urdf", "<joint name=\"bc\"", "child of two joints"},
                      BrokenCase{"planar_joint.urdf", "type=\"planar\"", "planar"},
                      BrokenCase{"floating_not_root.urdf", "type=\"floating\"", "floating"},
                      BrokenCase{"two_roots.urdf", "<link name=\"b\"/>", "no parent joint"},
                      BrokenCase{"revolute_without_limit.urdf", "<joint name=\"j\"", "has no <limit>"},
                      BrokenCase{"not_urdf.urdf", "<mujoco", "<mujoco>"},
                      BrokenCase{"sensor_on_missing_link.urdf", "no_such_link", "parent link 'no_such_link'"},
                      // Carriage returns in a name (found by fuzz_model_urdf: a null joint, a crash).
                      BrokenCase{"control_chars_in_name.urdf", "<joint name=\"ab", "urdfdom reads no joint named 'ab\\n\\nfixed'"}),
    [](const ::testing::TestParamInfo<BrokenCase>& param_info) {
      std::string name = param_info.param.file;
      return name.substr(0, name.find('.'));
    });

TEST(UrdfLoader, AMissingFileIsAnError) {
  CollectingSink sink;
  EXPECT_FALSE(LoadUrdfModel(TestData("models/urdf/broken/no_such_file.urdf"), {}, sink));
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_NE(sink.diagnostics().front().message.find("does not exist"), std::string::npos);
}

TEST(UrdfLoader, EveryPrefixOfAGoodFileFailsCleanlyOrLoads) {
  // Truncation at every 97th byte: never a crash (the tests run under ASan and UBSan).
  const std::string text = ReadText(TestData("models/urdf/zmpkit_test_description/urdf/small_biped.urdf"));
  TempDir dir;
  for (std::size_t n = 0; n < text.size(); n += 97) {
    const auto path = dir.Write("prefix.urdf", text.substr(0, n));
    CollectingSink sink;
    const auto model = LoadUrdfModel(path, {}, sink);
    EXPECT_TRUE(model.has_value() != sink.has_errors()) << n;
    if (!model) {
      for (const Diagnostic& d : sink.diagnostics()) {
        if (d.severity == Severity::kError) {
          EXPECT_GT(d.line, 0) << n << ": " << Format(d);
        }
      }
    }
  }
}

}  // namespace
}  // namespace zmpkit
