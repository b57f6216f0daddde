// URDF as it is written in the wild (issue #17): zero axes on fixed joints, iDynTree's
// force/torque sensors on joints and links with every <frame> and <measure_direction>, materials
// defined nowhere, <gazebo> blocks, soles from named frames and from an STL footprint; and the
// real iCub model, which carries all of them.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/diagnostics_text.h"
#include "support/temp_dir.h"
#include "support/test_paths.h"
#include "zmpkit/analysis/actual_zmp.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"
#include "zmpkit/model/mesh_file.h"
#include "zmpkit/model/sole_sources.h"

namespace zmpkit {
namespace {

using ::zmpkit::testing::TestData;
using ::zmpkit::testing::AllDiagnostics;
using ::zmpkit::testing::FindDiagnostic;
using ::zmpkit::testing::LineOf;
using ::zmpkit::testing::ReadText;

std::size_t Count(const CollectingSink& sink, Severity severity, const std::string& fragment) {
  std::size_t n = 0;
  for (const Diagnostic& d : sink.diagnostics()) n += d.severity == severity && d.message.find(fragment) != std::string::npos;
  return n;
}

void ExpectRectangle(const Sole& sole, double x0, double x1, double y0, double y1, double tol) {
  ASSERT_EQ(sole.polygon_F.size(), 4u) << sole.name;
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  for (const Eigen::Vector2d& v : sole.polygon_F) {
    lo_x = std::min(lo_x, v.x()), hi_x = std::max(hi_x, v.x());
    lo_y = std::min(lo_y, v.y()), hi_y = std::max(hi_y, v.y());
  }
  EXPECT_NEAR(lo_x, x0, tol) << sole.name;
  EXPECT_NEAR(hi_x, x1, tol) << sole.name;
  EXPECT_NEAR(lo_y, y0, tol) << sole.name;
  EXPECT_NEAR(hi_y, y1, tol) << sole.name;
}

using ::zmpkit::testing::TempDir;

// ---- the hand-made biped ---------------------------------------------------------------------------

class WildBiped : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = TestData("models/urdf/in_the_wild/wild_biped.urdf");
    model_ = LoadUrdfModel(path_, {}, sink_);
    ASSERT_TRUE(model_) << AllDiagnostics(sink_);
  }
  std::filesystem::path path_;
  CollectingSink sink_;
  std::optional<RobotModel> model_;
};

TEST_F(WildBiped, LoadsWithNotesAndNoWarnings) {
  EXPECT_EQ(sink_.error_count(), 0u);
  EXPECT_EQ(sink_.warning_count(), 0u) << AllDiagnostics(sink_);
  EXPECT_EQ(CheckModelInvariants(*model_), "");
  EXPECT_NEAR(model_->TotalMass(), 18.0, 1e-12);
  EXPECT_EQ(model_->nq(), 2);
}

TEST_F(WildBiped, AnAxisOnAFixedJointIsIgnoredWithANoteAtItsLine) {
  EXPECT_EQ(Count(sink_, Severity::kNote, "its <axis xyz=\"0 0 0\"> is ignored"), 3u) << AllDiagnostics(sink_);
  const Diagnostic* note = FindDiagnostic(sink_, Severity::kNote, "joint 'l_sole_fixed_joint' is fixed");
  ASSERT_NE(note, nullptr) << AllDiagnostics(sink_);
  EXPECT_EQ(note->line, LineOf(path_, "<axis xyz=\"0 0 0\"/>", 2));
  EXPECT_EQ(note->path, path_.string());
}

TEST_F(WildBiped, AnUndefinedMaterialIsGreyWithANoteAndNoUrdfdomWarning) {
  const Diagnostic* note = FindDiagnostic(sink_, Severity::kNote, "material 'choreonoid_undefined_colour' is defined nowhere");
  ASSERT_NE(note, nullptr) << AllDiagnostics(sink_);
  EXPECT_EQ(note->line, LineOf(path_, "choreonoid_undefined_colour"));
  const Link& foot = model_->links[static_cast<std::size_t>(model_->FindLink("l_foot"))];
  ASSERT_EQ(foot.visuals.size(), 1u);
  EXPECT_TRUE(foot.visuals[0].rgba.isApprox(Eigen::Vector4d(0.7, 0.7, 0.7, 1.0)));
  EXPECT_EQ(FindDiagnostic(sink_, Severity::kWarning, "urdfdom"), nullptr);
}

TEST_F(WildBiped, GazeboAndTransmissionBlocksAreCountedInOneNote) {
  const Diagnostic* note = FindDiagnostic(sink_, Severity::kNote, "extension elements ignored");
  ASSERT_NE(note, nullptr) << AllDiagnostics(sink_);
  EXPECT_NE(note->message.find("2 <gazebo> (first at line " + std::to_string(LineOf(path_, "<gazebo reference")) + ")"),
            std::string::npos)
      << note->message;
  EXPECT_NE(note->message.find("1 <transmission>"), std::string::npos) << note->message;
  EXPECT_EQ(note->line, LineOf(path_, "<gazebo reference"));
}

TEST_F(WildBiped, SensorsOnAJointAndOnALink) {
  ASSERT_EQ(model_->sensors.size(), 3u);
  const Sensor* left = model_->FindSensor("l_foot_ft_sensor");
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->type, Sensor::Type::kForceTorque);
  EXPECT_EQ(left->link, model_->FindLink("l_foot"));  // the joint's child
  EXPECT_TRUE(left->X_LS.isApprox(RigidTransform::Identity()));
  EXPECT_EQ(left->wrench_sign, 1.0);
  const Sensor* right = model_->FindSensor("r_foot_ft_sensor");
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(right->link, model_->FindLink("r_foot"));
  EXPECT_TRUE(right->X_LS.p.isApprox(Eigen::Vector3d(0, 0, 0.01)));
  EXPECT_EQ(right->wrench_sign, 1.0);
  ASSERT_NE(model_->FindSensor("imu_acc"), nullptr);
  EXPECT_EQ(model_->FindSensor("imu_acc")->type, Sensor::Type::kAccelerometer);
}

// foot_sole.stl's bottom spans x -0.08..0.12, y -0.055..0.045 at z = -0.03 in the foot link.
TEST_F(WildBiped, SolesFromANamedFrameAndFromAnStlFootprint) {
  ASSERT_EQ(model_->soles.size(), 2u) << AllDiagnostics(sink_);
  const Sole* left = model_->FindSoleOnLink(model_->FindLink("l_foot"));
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->name, "l_sole");
  EXPECT_TRUE(left->X_LF.p.isApprox(Eigen::Vector3d(0.02, -0.005, -0.03)));
  ExpectRectangle(*left, -0.1, 0.1, -0.05, 0.05, 1e-6);
  EXPECT_NE(left->origin.find("frame l_sole at line " + std::to_string(LineOf(path_, "<joint name=\"l_sole_fixed_joint\""))),
            std::string::npos)
      << left->origin;
  EXPECT_NE(left->origin.find("footprint of link l_foot's collision meshes"), std::string::npos) << left->origin;

  const Sole* right = model_->FindSoleOnLink(model_->FindLink("r_foot"));
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(right->name, "r_foot");
  EXPECT_TRUE(right->X_LF.p.isApprox(Eigen::Vector3d(0.02, -0.005, -0.03), 1e-6)) << right->X_LF.p.transpose();
  EXPECT_TRUE(right->X_LF.R.isIdentity());
  ExpectRectangle(*right, -0.1, 0.1, -0.05, 0.05, 1e-6);
  EXPECT_NE(right->origin.find("footprint of link r_foot's visual meshes"), std::string::npos) << right->origin;
}

TEST(UrdfInTheWild, TheStlReaderGivesTheScriptsCorners) {
  std::string why;
  const auto corners = ReadMeshFileCorners(TestData("models/urdf/in_the_wild/foot_sole.stl"), why);
  ASSERT_TRUE(corners) << why;
  EXPECT_EQ(corners->size(), 14u * 3u);  // 6 faces of the block and the strip, two triangles each
  double z_min = INFINITY;
  for (const Eigen::Vector3d& p : *corners) z_min = std::min(z_min, p.z());
  EXPECT_EQ(z_min, -30.0);
}

// ---- the sensor conventions: one wrench, every way of writing the sensor ----------------------------

// A two-link leg: shank on a fixed free base, foot below it on a fixed joint with a rotated origin,
// and one force/torque sensor written as `sensor`.
std::string ConventionUrdf(const std::string& sensor) {
  return R"(<robot name="conventions">
  <link name="shank"><inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="foot"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.1 0.02"/></geometry></collision></link>
  <joint name="ankle_ft" type="fixed">
    <origin xyz="0.01 0.02 -0.4" rpy="3.14159265358979 0 0.3"/>
    <parent link="shank"/><child link="foot"/>
  </joint>
  )" + sensor + R"(
</robot>)";
}

struct Convention {
  std::string name;
  std::string sensor;  // the <sensor> element
  std::string frame;   // child, parent or sensor: where the reading is expressed (the test's own rule)
  double sign;         // +1: the wrench the child (foot) applies on the parent; -1: the opposite
};

TEST(UrdfInTheWild, EveryFrameAndDirectionGivesTheSameCop) {
  const std::string origin = R"(<origin xyz="0.03 -0.01 0.05" rpy="0.1 -0.2 0.4"/>)";
  const auto joint_sensor = [&](const std::string& frame, const std::string& direction, bool with_origin) {
    return "<sensor name=\"ft\" type=\"force_torque\"><parent joint=\"ankle_ft\"/>" + (with_origin ? origin : "") +
           "<force_torque><frame>" + frame + "</frame><measure_direction>" + direction +
           "</measure_direction></force_torque></sensor>";
  };
  const std::vector<Convention> conventions = {
      {"joint child c2p", joint_sensor("child", "child_to_parent", false), "child", 1.0},
      {"joint child p2c", joint_sensor("child", "parent_to_child", false), "child", -1.0},
      {"joint parent c2p", joint_sensor("parent", "child_to_parent", false), "parent", 1.0},
      {"joint parent p2c", joint_sensor("parent", "parent_to_child", false), "parent", -1.0},
      {"joint sensor c2p", joint_sensor("sensor", "child_to_parent", true), "sensor", 1.0},
      {"joint sensor p2c", joint_sensor("sensor", "parent_to_child", true), "sensor", -1.0},
      {"link origin", "<sensor name=\"ft\" type=\"force_torque\"><parent link=\"foot\"/>" + origin + "</sensor>", "sensor",
       1.0},
      {"link origin p2c",
       "<sensor name=\"ft\" type=\"force_torque\"><parent link=\"foot\"/>" + origin +
           "<force_torque><measure_direction>parent_to_child</measure_direction></force_torque></sensor>",
       "sensor", -1.0},
  };
  // The floor pushes the (massless) foot at c_W with F_W and a free moment about z: the wrench the
  // foot then passes on to the shank is the floor's; the shank's on the foot is its opposite.
  const Eigen::Vector3d c_W(0.05, 0.12, 0.0);
  const Eigen::Vector3d F_W(12.0, -7.0, 310.0);
  const Eigen::Vector3d tau_W(0.0, 0.0, 1.5);
  TempDir dir;
  for (const Convention& c : conventions) {
    SCOPED_TRACE(c.name);
    CollectingSink sink;
    const auto model = LoadUrdfModel(dir.Write("conventions.urdf", ConventionUrdf(c.sensor)), {}, sink);
    ASSERT_TRUE(model) << AllDiagnostics(sink);
    EXPECT_EQ(sink.warning_count(), 0u) << AllDiagnostics(sink);
    const Sensor* sensor = model->FindSensor("ft");
    ASSERT_NE(sensor, nullptr);
    KinematicsData data = MakeKinematicsData(*model);
    const RigidTransform X_WB = RigidTransform::FromTranslation({0.0, 0.0, 0.45});
    CalcForwardKinematics(*model, X_WB, std::vector<double>(static_cast<std::size_t>(model->nq()), 0.0), data);
    // The frame the reading is in, by the test's own reading of iDynTree: the child or parent link's
    // frame, or the <origin> in the child link.
    const RigidTransform& X_WC = data.X_WL[static_cast<std::size_t>(model->FindLink("foot"))];
    const RigidTransform& X_WP = data.X_WL[static_cast<std::size_t>(model->FindLink("shank"))];
    const RigidTransform X_CO(RpyToRotation(0.1, -0.2, 0.4), Eigen::Vector3d(0.03, -0.01, 0.05));
    const RigidTransform X_WR = c.frame == "child" ? X_WC : c.frame == "parent" ? X_WP : X_WC * X_CO;
    const Eigen::Vector3d M_W_about_R = tau_W + (c_W - X_WR.p).cross(F_W);
    const Eigen::Vector3d reading_F = c.sign * (X_WR.R.transpose() * F_W);
    const Eigen::Vector3d reading_M = c.sign * (X_WR.R.transpose() * M_W_about_R);
    // What zmpkit makes of the reading: the sensor's pose and sign from the loader.
    const RigidTransform X_WS = data.X_WL[static_cast<std::size_t>(sensor->link)] * sensor->X_LS;
    const Eigen::Vector2d cop = ExactCop(X_WS.p, X_WS.R * (sensor->wrench_sign * reading_F),
                                         X_WS.R * (sensor->wrench_sign * reading_M), 0.0);
    EXPECT_NEAR(cop.x(), c_W.x(), 1e-12);
    EXPECT_NEAR(cop.y(), c_W.y(), 1e-12);
    EXPECT_EQ(sensor->link, model->FindLink("foot"));
  }
}

TEST(UrdfInTheWild, ASensorOnAJointWithFrameSensorIsTheSameAsOnItsChildLink) {
  TempDir dir;
  const std::string origin = R"(<origin xyz="0.03 -0.01 0.05" rpy="0.1 -0.2 0.4"/>)";
  CollectingSink sink;
  const auto on_joint = LoadUrdfModel(
      dir.Write("a.urdf", ConventionUrdf("<sensor name=\"ft\" type=\"force_torque\"><parent joint=\"ankle_ft\"/>" + origin +
                                         "<force_torque><frame>sensor</frame><measure_direction>child_to_parent"
                                         "</measure_direction></force_torque></sensor>")),
      {}, sink);
  const auto on_link = LoadUrdfModel(
      dir.Write("b.urdf", ConventionUrdf("<sensor name=\"ft\" type=\"force_torque\"><parent link=\"foot\"/>" + origin +
                                         "</sensor>")),
      {}, sink);
  ASSERT_TRUE(on_joint && on_link) << AllDiagnostics(sink);
  const Sensor& a = *on_joint->FindSensor("ft");
  const Sensor& b = *on_link->FindSensor("ft");
  EXPECT_EQ(a.link, b.link);
  EXPECT_TRUE(a.X_LS.isApprox(b.X_LS, 1e-15));
  EXPECT_EQ(a.wrench_sign, b.wrench_sign);
}

TEST(UrdfInTheWild, AJointSensorWithoutFrameOrDirectionTakesSdfDefaultsWithNotes) {
  TempDir dir;
  CollectingSink sink;
  const auto path = dir.Write("c.urdf", ConventionUrdf("<sensor name=\"ft\" type=\"force_torque\">\n<parent joint=\"ankle_ft\"/></sensor>"));
  const auto model = LoadUrdfModel(path, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  const Sensor& s = *model->FindSensor("ft");
  EXPECT_TRUE(s.X_LS.isApprox(RigidTransform::Identity()));
  EXPECT_EQ(s.wrench_sign, 1.0);
  const Diagnostic* frame = FindDiagnostic(sink, Severity::kNote, "names no <force_torque><frame>");
  ASSERT_NE(frame, nullptr) << AllDiagnostics(sink);
  EXPECT_EQ(frame->line, LineOf(path, "<sensor name=\"ft\""));
  EXPECT_NE(FindDiagnostic(sink, Severity::kNote, "taken as child_to_parent"), nullptr) << AllDiagnostics(sink);
}

TEST(UrdfInTheWild, BadSensorElementsAreErrorsAtTheirLines) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"<sensor name=\"ft\" type=\"force_torque\"><parent joint=\"no_such_joint\"/></sensor>", "parent joint 'no_such_joint'"},
      {"<sensor name=\"ft\" type=\"force_torque\"><parent joint=\"ankle_ft\"/><force_torque>\n<frame>world</frame>"
       "</force_torque></sensor>",
       "<frame>world</frame>; expected child, parent or sensor"},
      {"<sensor name=\"ft\" type=\"force_torque\"><parent joint=\"ankle_ft\"/><force_torque>\n<measure_direction>up"
       "</measure_direction></force_torque></sensor>",
       "expected child_to_parent or parent_to_child"},
      {"<sensor name=\"ft\" type=\"force_torque\"></sensor>", "has no <parent link"},
  };
  for (const auto& [sensor, fragment] : cases) {
    SCOPED_TRACE(sensor);
    CollectingSink sink;
    const auto path = dir.Write("bad.urdf", ConventionUrdf(sensor));
    EXPECT_FALSE(LoadUrdfModel(path, {}, sink));
    ASSERT_EQ(sink.error_count(), 1u) << AllDiagnostics(sink);
    const Diagnostic* error = FindDiagnostic(sink, Severity::kError, fragment);
    ASSERT_NE(error, nullptr) << AllDiagnostics(sink);
    EXPECT_GT(error->line, 0);
  }
}

// ---- soles the caller supplies ------------------------------------------------------------------------

TEST(UrdfInTheWild, AFootWithoutSoleIsWarnedAboutUnlessTheCallerSuppliesOne) {
  TempDir dir;
  const std::string text = R"(<robot name="bare">
  <link name="pelvis"><inertial><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="l_foot"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="l_ankle" type="revolute"><parent link="pelvis"/><child link="l_foot"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="r_foot"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="r_ankle" type="revolute"><origin xyz="0 -0.1 -0.5"/><parent link="pelvis"/><child link="r_foot"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="r_sole"/>
  <joint name="r_sole_joint" type="fixed"><origin xyz="0.01 0 -0.05"/><parent link="r_foot"/><child link="r_sole"/></joint>
</robot>)";
  const auto path = dir.Write("bare.urdf", text);
  {
    CollectingSink sink;
    const auto model = LoadUrdfModel(path, {}, sink);
    ASSERT_TRUE(model) << AllDiagnostics(sink);
    EXPECT_NE(FindDiagnostic(sink, Severity::kWarning, "no sole for foot link 'l_foot'"), nullptr) << AllDiagnostics(sink);
    const Diagnostic* frame = FindDiagnostic(sink, Severity::kWarning, "sole frame 'r_sole' on link 'r_foot' has no polygon");
    ASSERT_NE(frame, nullptr) << AllDiagnostics(sink);
    EXPECT_EQ(frame->line, LineOf(path, "<joint name=\"r_sole_joint\""));
    ASSERT_EQ(model->soles.size(), 1u);
    EXPECT_TRUE(model->soles[0].polygon_F.empty());
    EXPECT_EQ(model->soles[0].link, model->FindLink("r_foot"));
    EXPECT_TRUE(model->soles[0].X_LF.p.isApprox(Eigen::Vector3d(0.01, 0, -0.05)));
  }
  {
    ModelLoadOptions options;
    options.supplied_soles = {{"left", "l_foot", true}, {"r_sole", "r_foot", true}};
    CollectingSink sink;
    const auto model = LoadUrdfModel(path, options, sink);
    ASSERT_TRUE(model) << AllDiagnostics(sink);
    EXPECT_EQ(sink.warning_count(), 0u) << AllDiagnostics(sink);
  }
}

// ---- the real iCub ---------------------------------------------------------------------------------

TEST(UrdfInTheWild, ICubLoadsWithItsMassSensorsAndSoleFrames) {
  ZMPKIT_SHARED_DATA_OR_SKIP(urdf_path, "icub-diligent/model.urdf");
  const std::string text = ReadText(urdf_path);
  double file_mass = 0.0;
  for (std::size_t at = text.find("<mass value=\""); at != std::string::npos; at = text.find("<mass value=\"", at + 1)) {
    file_mass += std::stod(text.substr(at + 13));
  }
  CollectingSink sink;
  const auto model = LoadUrdfModel(urdf_path, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(sink.error_count(), 0u);
  EXPECT_EQ(CheckModelInvariants(*model), "");
  EXPECT_NEAR(model->TotalMass(), file_mass, 1e-9);
  EXPECT_EQ(Count(sink, Severity::kNote, "its <axis xyz=\"0 0 0\"> is ignored"), 3u);
  EXPECT_NE(FindDiagnostic(sink, Severity::kNote, "<gazebo>"), nullptr);

  // The six force/torque sensors on their joints' child links, in the child frame, child_to_parent.
  for (const auto& [sensor_name, child] : {std::pair{"l_foot_ft_sensor", "l_foot"}, std::pair{"r_foot_ft_sensor", "r_foot"},
                                           std::pair{"l_leg_ft_sensor", "l_hip_3"}, std::pair{"r_leg_ft_sensor", "r_hip_3"},
                                           std::pair{"l_arm_ft_sensor", "l_upper_arm"},
                                           std::pair{"r_arm_ft_sensor", "r_upper_arm"}}) {
    const Sensor* sensor = model->FindSensor(sensor_name);
    ASSERT_NE(sensor, nullptr) << sensor_name;
    EXPECT_EQ(sensor->type, Sensor::Type::kForceTorque);
    EXPECT_EQ(model->links[static_cast<std::size_t>(sensor->link)].joint.name, sensor_name);
    EXPECT_EQ(model->links[static_cast<std::size_t>(sensor->link)].name, child) << sensor_name;
    EXPECT_TRUE(sensor->X_LS.isApprox(RigidTransform::Identity()));
    EXPECT_EQ(sensor->wrench_sign, 1.0);
  }
  // Its soles: the l_sole / r_sole frames on the feet; the meshes are not beside the shared copy,
  // so they have no polygon and a warning says what to add.
  for (const auto& [sole_name, foot] : {std::pair{"l_sole", "l_foot"}, std::pair{"r_sole", "r_foot"}}) {
    const Sole* sole = model->FindSoleOnLink(model->FindLink(foot));
    ASSERT_NE(sole, nullptr) << foot << "\n" << AllDiagnostics(sink);
    EXPECT_EQ(sole->name, sole_name);
    EXPECT_TRUE(sole->X_LF.p.isApprox(Eigen::Vector3d(0.0035, 0.0, 0.0145), 1e-9)) << sole->X_LF.p.transpose();
    EXPECT_NE(FindDiagnostic(sink, Severity::kWarning, std::string("sole frame '") + sole_name + "'"), nullptr);
  }
  EXPECT_EQ(model->soles.size(), 2u);
}

}  // namespace
}  // namespace zmpkit
