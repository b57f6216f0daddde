// The SDF loader: hand-written fixtures with closed-form poses (relative_to, <frame>, a joint
// pose in another frame, nested models, a universal joint, force/torque sensors, a world), the
// URDF loader against libsdformat's own URDF->SDF conversion (zmpbot's committed fixture, and
// JVRC-1 and iCub converted at test time), broken files, and `zmpkit model info`.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <functional>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "model/sdf/console_capture.h"
#include "support/cli_runner.h"
#include "support/diagnostics_text.h"
#include "support/test_paths.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

using ::zmpkit::testing::TestData;
using ::zmpkit::testing::AllDiagnostics;
using ::zmpkit::testing::FindDiagnostic;
using ::zmpkit::testing::LineOf;

constexpr double kTol = 1e-12;

RobotModel LoadOrFail(const std::filesystem::path& path, CollectingSink& sink) {
  std::optional<RobotModel> model = LoadSdfModel(path, {}, sink);
  EXPECT_TRUE(model.has_value()) << AllDiagnostics(sink);
  if (!model) return {};
  EXPECT_EQ(CheckModelInvariants(*model), "");
  return *model;
}

Eigen::Matrix3d Rx(double a) { return AxisAngleToRotation(Eigen::Vector3d::UnitX(), a); }
Eigen::Matrix3d Ry(double a) { return AxisAngleToRotation(Eigen::Vector3d::UnitY(), a); }
Eigen::Matrix3d Rz(double a) { return AxisAngleToRotation(Eigen::Vector3d::UnitZ(), a); }

void ExpectTransform(const RigidTransform& actual, const RigidTransform& expected, double tol, const std::string& what) {
  EXPECT_LE((actual.p - expected.p).norm(), tol) << what << ": p " << actual.p.transpose() << " expected "
                                                 << expected.p.transpose();
  EXPECT_LE((actual.R - expected.R).norm(), tol) << what << ": R\n" << actual.R << "\nexpected\n" << expected.R;
}

std::vector<double> RandomQ(const RobotModel& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  std::vector<double> q(static_cast<std::size_t>(model.nq()));
  for (double& v : q) v = angle(rng);
  return q;
}

// ---- hand-written fixtures -------------------------------------------------------------------

TEST(SdfLoader, RelativePosesFramesAndJointFrames) {
  const auto path = TestData("models/sdf/frames_and_joints.sdf");
  CollectingSink sink;
  const RobotModel model = LoadOrFail(path, sink);
  ASSERT_EQ(model.name, "frames_and_joints");
  EXPECT_TRUE(model.floating_base());
  // base, thigh, shin, the universal joint's middle link, foot.
  ASSERT_EQ(model.links.size(), 5u) << AllDiagnostics(sink);
  EXPECT_EQ(model.nq(), 4);
  EXPECT_EQ(model.CoordinateNames(), (std::vector<std::string>{"hip", "knee", "ankle_axis1", "ankle_axis2"}));

  // hip: the joint pose (0 0 0.1) is in the child, whose own pose is hip_frame (0 0.1 -0.05) then
  // (0 0 -0.1, yaw 90°): the joint sits at hip_frame, turned by the yaw.
  const Link& thigh = model.links[model.FindLink("thigh")];
  EXPECT_EQ(thigh.joint.name, "hip");
  ExpectTransform(thigh.joint.X_PJ, {Rz(std::numbers::pi / 2), Eigen::Vector3d(0, 0.1, -0.05)}, kTol, "hip X_PJ");
  ExpectTransform(thigh.joint.X_JL, RigidTransform::FromTranslation(Eigen::Vector3d(0, 0, -0.1)), kTol, "hip X_JL");
  EXPECT_LE((thigh.joint.axis_J - Eigen::Vector3d::UnitX()).norm(), kTol);
  EXPECT_EQ(thigh.joint.lower, -1.0);
  EXPECT_EQ(thigh.joint.upper, 2.0);
  EXPECT_EQ(thigh.joint.effort_limit, 50.0);
  EXPECT_EQ(thigh.joint.velocity_limit, 3.0);
  EXPECT_EQ(thigh.joint.source_line, LineOf(path, "<joint name=\"hip\""));

  // knee: its pose is given in the parent (thigh) frame, pitched 0.2; the shin sits at
  // (0.02 0 -0.3) in the thigh; the axis is the model's y, expressed in the joint frame.
  const Link& shin = model.links[model.FindLink("shin")];
  ExpectTransform(shin.joint.X_PJ, {Ry(0.2), Eigen::Vector3d(0, 0, -0.28)}, kTol, "knee X_PJ");
  ExpectTransform(shin.joint.X_JL, {Ry(-0.2), Ry(-0.2) * Eigen::Vector3d(0.02, 0, -0.02)}, kTol, "knee X_JL");
  const Eigen::Matrix3d R_MJ = Rz(std::numbers::pi / 2) * Ry(0.2);
  EXPECT_LE((shin.joint.axis_J - R_MJ.transpose() * Eigen::Vector3d::UnitY()).norm(), kTol);
  EXPECT_TRUE(std::isnan(shin.joint.lower)) << "SDF's default limits (±1e16) are no limits";
  EXPECT_TRUE(std::isnan(shin.joint.effort_limit));

  // The inertial's rotation (roll 0.3) is applied to the inertia; the CoM is its pose.
  EXPECT_LE((thigh.p_LLcom - Eigen::Vector3d(0, 0, -0.1)).norm(), kTol);
  const Eigen::Matrix3d I_expected = Rx(0.3) * Eigen::Vector3d(0.01, 0.012, 0.005).asDiagonal() * Rx(0.3).transpose();
  EXPECT_LE((thigh.I_Lcom_L - I_expected).norm(), kTol);
  EXPECT_NEAR(model.TotalMass(), 4.3, kTol);

  // Whole-body CoM at q = 0, from the link poses above (base at identity).
  KinematicsData data = MakeKinematicsData(model);
  std::vector<double> q(4, 0.0);
  CalcForwardKinematics(model, RigidTransform{}, q, data);
  const Eigen::Vector3d thigh_origin(0, 0.1, -0.15);
  const Eigen::Vector3d shin_origin = thigh_origin + Rz(std::numbers::pi / 2) * Eigen::Vector3d(0.02, 0, -0.3);
  const Eigen::Vector3d foot_origin = shin_origin + Rz(std::numbers::pi / 2) * Eigen::Vector3d(0, 0, -0.3);
  const Eigen::Vector3d com = (2.0 * Eigen::Vector3d(0.01, 0, 0.02) + 1.0 * (thigh_origin + Eigen::Vector3d(0, 0, -0.1)) +
                               0.5 * shin_origin + 0.8 * (foot_origin + Rz(std::numbers::pi / 2) * Eigen::Vector3d(0.03, 0, -0.04))) /
                              4.3;
  EXPECT_LE((data.p_WCom - com).norm(), kTol);
}

TEST(SdfLoader, JointFramesStayOnTheirAxesAtAnyConfiguration) {
  // An oracle independent of how X_PJ and X_JL were built: SDF's joint frame is the raw joint
  // pose in the child link (X_CJ); as the joint moves, its origin and axis must stay fixed in
  // the parent, at their zero-configuration place.
  const auto path = TestData("models/sdf/frames_and_joints.sdf");
  CollectingSink sink;
  const RobotModel model = LoadOrFail(path, sink);
  ASSERT_EQ(model.links.size(), 5u);
  struct Case {
    std::string joint, parent, child;
    RigidTransform X_CJ;  // the joint's pose in its child link, from the file
  };
  // hip: <pose>0 0 0.1</pose> in the thigh; knee: in the thigh frame, so X_CJ = X_shin⁻¹·X_thigh·pose.
  const RigidTransform X_thigh_knee{Ry(0.2), Eigen::Vector3d(0, 0, -0.28)};
  const RigidTransform X_thigh_shin = RigidTransform::FromTranslation(Eigen::Vector3d(0.02, 0, -0.3));
  const std::vector<Case> cases = {
      {"hip", "base", "thigh", RigidTransform::FromTranslation(Eigen::Vector3d(0, 0, 0.1))},
      {"knee", "thigh", "shin", X_thigh_shin.inverse() * X_thigh_knee},
  };
  KinematicsData data = MakeKinematicsData(model);
  std::mt19937 rng(17);
  std::vector<double> zero(static_cast<std::size_t>(model.nq()), 0.0);
  CalcForwardKinematics(model, RigidTransform{}, zero, data);
  std::vector<RigidTransform> X_PJ0;
  for (const Case& c : cases) {
    X_PJ0.push_back(data.X_WL[model.FindLink(c.parent)].inverse() * data.X_WL[model.FindLink(c.child)] * c.X_CJ);
  }
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> q = RandomQ(model, rng);
    CalcForwardKinematics(model, RigidTransform{}, q, data);
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const Case& c = cases[k];
      const Link& child = model.links[model.FindLink(c.child)];
      const RigidTransform X_PJ = data.X_WL[model.FindLink(c.parent)].inverse() * data.X_WL[model.FindLink(c.child)] * c.X_CJ;
      EXPECT_LE((X_PJ.p - X_PJ0[k].p).norm(), kTol) << c.joint << " origin moved in its parent";
      const Eigen::Vector3d axis_P = X_PJ.R * child.joint.axis_J;
      const Eigen::Vector3d axis_P0 = X_PJ0[k].R * child.joint.axis_J;
      EXPECT_LE((axis_P - axis_P0).norm(), kTol) << c.joint << " axis moved in its parent";
      // And the joint frame turned by exactly q about that axis.
      const Eigen::Matrix3d turned = X_PJ0[k].R * AxisAngleToRotation(child.joint.axis_J, q[child.joint.q_index]);
      EXPECT_LE((X_PJ.R - turned).norm(), 1e-12) << c.joint;
    }
  }
}

TEST(SdfLoader, UniversalJointIsTwoRevolutesAndSensorsSitOnTheirJoints) {
  const auto path = TestData("models/sdf/frames_and_joints.sdf");
  CollectingSink sink;
  const RobotModel model = LoadOrFail(path, sink);
  ASSERT_EQ(model.links.size(), 5u);
  const int middle = model.FindLink("ankle_axis1");
  const int foot = model.FindLink("foot");
  ASSERT_GE(middle, 0);
  ASSERT_GE(foot, 0);
  EXPECT_EQ(model.links[foot].parent, middle);
  EXPECT_EQ(model.links[middle].parent, model.FindLink("shin"));
  EXPECT_EQ(model.links[middle].mass, 0.0);
  const Joint& axis1 = model.links[middle].joint;
  const Joint& axis2 = model.links[foot].joint;
  EXPECT_EQ(axis1.type, JointType::kRevolute);
  EXPECT_LE((axis1.axis_J - Eigen::Vector3d::UnitY()).norm(), kTol);
  EXPECT_LE((axis2.axis_J - Eigen::Vector3d::UnitX()).norm(), kTol);
  EXPECT_EQ(axis1.lower, -0.5);
  EXPECT_EQ(axis1.upper, 0.6);
  // The joint sits 0.02 above the foot origin; the foot 0.3 below the shin.
  ExpectTransform(axis1.X_PJ, RigidTransform::FromTranslation(Eigen::Vector3d(0, 0, -0.28)), kTol, "ankle X_PJ");
  ExpectTransform(axis2.X_PJ, RigidTransform{}, kTol, "ankle_axis2 X_PJ");
  ExpectTransform(axis2.X_JL, RigidTransform::FromTranslation(Eigen::Vector3d(0, 0, -0.02)), kTol, "ankle X_JL");
  EXPECT_NE(FindDiagnostic(sink, Severity::kNote, "universal joint 'ankle'"), nullptr) << AllDiagnostics(sink);

  // Foot: R(y, a)·R(x, b) about the joint origin.
  KinematicsData data = MakeKinematicsData(model);
  std::vector<double> q = {0.0, 0.0, 0.3, -0.4};
  CalcForwardKinematics(model, RigidTransform{}, q, data);
  const RigidTransform X_W_shin = data.X_WL[model.FindLink("shin")];
  const RigidTransform expected = X_W_shin * RigidTransform::FromTranslation(Eigen::Vector3d(0, 0, -0.28)) *
                                  RigidTransform::FromRotation(Ry(0.3) * Rx(-0.4)) *
                                  RigidTransform::FromTranslation(Eigen::Vector3d(0, 0, -0.02));
  ExpectTransform(data.X_WL[foot], expected, kTol, "foot");

  // knee_ft: <frame>sensor</frame>, 0.01 below the joint frame, on the child (shin):
  // X_LS = X_JL⁻¹ · T(0 0 -0.01).
  ASSERT_EQ(model.sensors.size(), 2u);
  const Sensor* knee = model.FindSensor("knee_ft");
  ASSERT_NE(knee, nullptr);
  EXPECT_EQ(knee->type, Sensor::Type::kForceTorque);
  EXPECT_EQ(knee->link, model.FindLink("shin"));
  const RigidTransform X_JL_knee{Ry(-0.2), Ry(-0.2) * Eigen::Vector3d(0.02, 0, -0.02)};
  ExpectTransform(knee->X_LS, X_JL_knee.inverse() * RigidTransform::FromTranslation(Eigen::Vector3d(0, 0, -0.01)),
                  kTol, "knee_ft");
  // ankle_ft: SDF's defaults, <frame>child</frame>: at the joint origin, the foot's axes.
  const Sensor* ankle = model.FindSensor("ankle_ft");
  ASSERT_NE(ankle, nullptr);
  EXPECT_EQ(ankle->link, foot);
  ExpectTransform(ankle->X_LS, RigidTransform::FromTranslation(Eigen::Vector3d(0, 0, 0.02)), kTol, "ankle_ft");

  // The sole: the foot's collision box, bottom face 0.06 below the foot origin.
  ASSERT_EQ(model.soles.size(), 1u) << AllDiagnostics(sink);
  EXPECT_EQ(model.soles[0].link, foot);
  EXPECT_LE((model.soles[0].X_LF.p - Eigen::Vector3d(0.03, 0, -0.06)).norm(), kTol);
  EXPECT_EQ(model.soles[0].polygon_F.size(), 4u);
  // The visual's diffuse colour.
  ASSERT_EQ(model.links[foot].visuals.size(), 1u);
  EXPECT_LE((model.links[foot].visuals[0].rgba - Eigen::Vector4d(0.2, 0.4, 0.6, 1.0)).norm(), 1e-6);
}

TEST(SdfLoader, NestedModelsAreFlattenedWithScopedNames) {
  CollectingSink sink;
  const RobotModel model = LoadOrFail(TestData("models/sdf/nested.sdf"), sink);
  ASSERT_EQ(model.links.size(), 3u) << AllDiagnostics(sink);
  EXPECT_EQ(model.links[0].name, "torso");
  EXPECT_GE(model.FindLink("arm::upper"), 0);
  EXPECT_GE(model.FindLink("arm::lower"), 0);
  // The outer model's joints first, then the nested model's.
  EXPECT_EQ(model.CoordinateNames(), (std::vector<std::string>{"shoulder", "arm::elbow"}));
  const Joint& shoulder = model.links[model.FindLink("arm::upper")].joint;
  EXPECT_TRUE(std::isnan(shoulder.lower)) << "continuous: no limits";
  KinematicsData data = MakeKinematicsData(model);
  const double a = 0.7;
  const double b = -0.4;
  CalcForwardKinematics(model, RigidTransform{}, std::vector<double>{a, b}, data);
  // upper at (0 0.2 0.2) (the arm model's pose, then the link's), turning about x at its origin;
  // lower 0.2 below it, turning about y at its own origin (the elbow's pose: identity in lower).
  const Eigen::Vector3d p_upper(0, 0.2, 0.2);
  ExpectTransform(data.X_WL[model.FindLink("arm::upper")], {Rx(a), p_upper}, kTol, "arm::upper");
  ExpectTransform(data.X_WL[model.FindLink("arm::lower")], {Rx(a) * Ry(b), p_upper + Rx(a) * Eigen::Vector3d(0, 0, -0.2)},
                  kTol, "arm::lower");
  EXPECT_NEAR(model.TotalMass(), 4.5, kTol);
}

TEST(SdfLoader, WorldFileGivesItsFirstModelHingedToTheWorld) {
  const auto path = TestData("models/sdf/pendulum.world");
  CollectingSink sink;
  const RobotModel model = LoadOrFail(path, sink);
  EXPECT_EQ(model.name, "pendulum");
  const Diagnostic* note = FindDiagnostic(sink, Severity::kNote, "the other models (table)");
  ASSERT_NE(note, nullptr) << AllDiagnostics(sink);
  EXPECT_EQ(note->line, LineOf(path, "<model name=\"pendulum\""));
  // A movable joint from the world: a massless "world" root welded at the model's pose.
  ASSERT_EQ(model.links.size(), 2u);
  EXPECT_FALSE(model.floating_base());
  EXPECT_EQ(model.links[0].name, "world");
  EXPECT_EQ(model.links[0].mass, 0.0);
  EXPECT_EQ(model.links[1].joint.name, "hinge");
  KinematicsData data = MakeKinematicsData(model);
  const double q = 0.5;
  CalcForwardKinematics(model, RigidTransform{}, std::vector<double>{q}, data);
  const Eigen::Vector3d hinge(1, 2, 0.5);
  EXPECT_LE((data.p_WCom - (hinge + Ry(q) * Eigen::Vector3d(0, 0, -0.4))).norm(), kTol);
  EXPECT_EQ(DetectModelFormat(path, sink), ModelFormat::kSdf);
}

std::filesystem::path WriteSdf(const std::string& name, const std::string& body) {
  const std::filesystem::path path = std::filesystem::path(::zmpkit::testing::FreshTempDir("sdf_loader_" + name)) / (name + ".sdf");
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<sdf version=\"1.8\">\n" << body << "\n</sdf>\n";
  return path;
}

TEST(SdfLoader, ParentFrameSensorsBallJointsAndDefaultInertialsAreReported) {
  const auto path = WriteSdf("ball", R"(<model name="m">
  <pose>0 0 1 0 0 0</pose>
  <link name="a"><inertial><mass>1</mass></inertial></link>
  <link name="b"><pose>0 0 -0.5 0 0 0.4</pose></link>
  <joint name="hip" type="ball">
    <parent>a</parent><child>b</child>
    <sensor name="ft" type="force_torque">
      <force_torque><frame>parent</frame><measure_direction>parent_to_child</measure_direction></force_torque>
    </sensor>
  </joint>
</model>)");
  CollectingSink sink;
  const RobotModel model = LoadOrFail(path, sink);
  EXPECT_EQ(model.CoordinateNames(), (std::vector<std::string>{"hip_x", "hip_y", "hip_z"}));
  ASSERT_EQ(model.links.size(), 4u);
  EXPECT_NE(FindDiagnostic(sink, Severity::kNote, "ball joint 'hip' is loaded as three revolute joints"), nullptr);
  // b has no <inertial>: SDF's default 1 kg, named in a warning.
  EXPECT_NEAR(model.TotalMass(), 2.0, kTol);
  EXPECT_NE(FindDiagnostic(sink, Severity::kWarning, "without <inertial> get SDF's default of 1 kg with unit inertia: b"),
            nullptr)
      << AllDiagnostics(sink);
  // The floating model's <pose> is not used: a note.
  EXPECT_NE(FindDiagnostic(sink, Severity::kNote, "the pose is not used"), nullptr);
  // <frame>parent</frame> on a moving joint: the parent's axes at q = 0 (b is yawed 0.4 from a),
  // with a warning; parent_to_child: a warning that the logs must be negated.
  const Sensor* ft = model.FindSensor("ft");
  ASSERT_NE(ft, nullptr);
  EXPECT_EQ(ft->link, model.FindLink("b"));
  ExpectTransform(ft->X_LS, RigidTransform::FromRotation(Rz(-0.4)), kTol, "ft");
  EXPECT_NE(FindDiagnostic(sink, Severity::kWarning, "in the parent link's axes"), nullptr);
  EXPECT_NE(FindDiagnostic(sink, Severity::kWarning, "must be negated"), nullptr);
  // The three revolutes turn b by Rx·Ry·Rz about the joint origin (b's origin).
  KinematicsData data = MakeKinematicsData(model);
  CalcForwardKinematics(model, RigidTransform{}, std::vector<double>{0.1, 0.2, 0.3}, data);
  ExpectTransform(data.X_WL[model.FindLink("b")], {Rz(0.4) * Rx(0.1) * Ry(0.2) * Rz(0.3), Eigen::Vector3d(0, 0, -0.5)},
                  kTol, "b");
}

TEST(SdfLoader, FixedJointToWorldAndStaticModelsWeldTheBase) {
  const auto fixed = WriteSdf("fixed", R"(<model name="m">
  <pose>1 0 0 0 0 1.0</pose>
  <link name="a"><pose>0 0 0.5 0 0 0</pose><inertial><mass>1</mass></inertial></link>
  <joint name="weld" type="fixed"><parent>world</parent><child>a</child></joint>
</model>)");
  CollectingSink sink;
  const RobotModel welded = LoadOrFail(fixed, sink);
  ASSERT_EQ(welded.links.size(), 1u);
  EXPECT_EQ(welded.links[0].joint.type, JointType::kFixed);
  EXPECT_EQ(welded.links[0].joint.name, "weld");
  ExpectTransform(welded.links[0].joint.X_PJ, {Rz(1.0), Eigen::Vector3d(1, 0, 0.5)}, kTol, "weld");
  const auto still = WriteSdf("static", R"(<model name="m">
  <static>true</static>
  <pose>0 2 0 0 0 0</pose>
  <link name="a"><pose>0 0 0.5 0 0 0</pose><inertial><mass>1</mass></inertial></link>
</model>)");
  CollectingSink static_sink;
  const RobotModel fixed_model = LoadOrFail(still, static_sink);
  ASSERT_EQ(fixed_model.links.size(), 1u);
  EXPECT_FALSE(fixed_model.floating_base());
  ExpectTransform(fixed_model.links[0].joint.X_PJ, RigidTransform::FromTranslation(Eigen::Vector3d(0, 2, 0.5)), kTol,
                  "static");
  EXPECT_NE(FindDiagnostic(static_sink, Severity::kNote, "is <static>"), nullptr);
}

TEST(SdfLoader, JointsWithEqualLimitsAreFixedWhereTheLimitsHoldThem) {
  const auto path = WriteSdf("locked", R"(<model name="m">
  <link name="a"><inertial><mass>1</mass></inertial></link>
  <link name="b"><pose>0 0 -1 0 0 0</pose><inertial><mass>1</mass></inertial></link>
  <joint name="locked" type="revolute">
    <pose>0 0 1 0 0 0</pose>
    <parent>a</parent><child>b</child>
    <axis><xyz>0 1 0</xyz><limit><lower>0.3</lower><upper>0.3</upper></limit></axis>
  </joint>
</model>)");
  CollectingSink sink;
  const RobotModel model = LoadOrFail(path, sink);
  EXPECT_EQ(model.nq(), 0);
  EXPECT_NE(FindDiagnostic(sink, Severity::kNote, "loaded as fixed at that position: locked (line 6)"), nullptr)
      << AllDiagnostics(sink);
  KinematicsData data = MakeKinematicsData(model);
  CalcForwardKinematics(model, RigidTransform{}, std::vector<double>{}, data);
  ExpectTransform(data.X_WL[1], {Ry(0.3), Ry(0.3) * Eigen::Vector3d(0, 0, -1)}, kTol, "b");
}

// ---- broken input ----------------------------------------------------------------------------

struct BrokenCase {
  std::string file;
  std::string fragment;  // in the error message
  std::string marker;    // text on the line the error must name
};

class SdfBroken : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(SdfBroken, GivesAnErrorAtItsLine) {
  const BrokenCase& c = GetParam();
  const auto path = TestData("models/sdf/broken/" + c.file);
  CollectingSink sink;
  EXPECT_FALSE(LoadRobotModel(path, {}, sink).has_value());
  const Diagnostic* error = FindDiagnostic(sink, Severity::kError, c.fragment);
  ASSERT_NE(error, nullptr) << AllDiagnostics(sink);
  EXPECT_EQ(error->path, path.string());
  EXPECT_EQ(error->line, LineOf(path, c.marker)) << Format(*error);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, SdfBroken,
    ::testing::Values(
        // libsdformat refuses it; its error names the joint, whose line we find.
        BrokenCase{"missing_child.sdf", "libsdformat: Child frame with name[nowhere]", "<joint name=\"j\""},
        // tinyxml2 says where the XML breaks (the end of the file).
        BrokenCase{"truncated.sdf", "", "<mass>1"},
        BrokenCase{"two_bodies.sdf", "join each of them to the others by a joint", "<link name=\"b\""},
        BrokenCase{"loop.sdf", "link 'c' is the child of two joints, 'bc'", "<joint name=\"ac\""},
        BrokenCase{"screw.sdf", "screw joint", "<joint name=\"lead\""}),
    [](const ::testing::TestParamInfo<BrokenCase>& param) {
      std::string name = param.param.file.substr(0, param.param.file.find('.'));
      return name;
    });

TEST(SdfLoader, UrdfThatSdfRefusesGivesLibsdformatsErrors) {
  // zmpbot names each link after its joint: URDF allows it, SDF (one frame namespace) does not.
  CollectingSink sink;
  EXPECT_FALSE(LoadSdfModel(::zmpkit::testing::Samples("robot/zmpbot.urdf"), {}, sink).has_value());
  EXPECT_NE(FindDiagnostic(sink, Severity::kError, "libsdformat: Joint with non-unique name [LLEG_HIP_Y]"), nullptr)
      << AllDiagnostics(sink);
}

TEST(SdfConsoleCapture, SplitsLibsdformatsMessages) {
  const std::string text =
      "\033[1;33mWarning [Model.cc:174]\033[0m Non-unique name[a] detected.\n"
      "\033[1;31mError [parser.cc:719]\033[0m Error parsing XML\nLine number=7\n";
  const auto messages = model_internal::SplitSdfConsoleText(text);
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_FALSE(messages[0].error);
  EXPECT_EQ(messages[0].text, "Non-unique name[a] detected.");
  EXPECT_TRUE(messages[1].error);
  EXPECT_EQ(messages[1].text, "Error parsing XML\nLine number=7");
  EXPECT_TRUE(model_internal::SplitSdfConsoleText("").empty());
}

// ---- the URDF loader against libsdformat's conversion ----------------------------------------

// The sum of every <mass value="..."> in a URDF's text: an oracle of the total mass that
// neither loader computes.
double SumOfUrdfMasses(const std::filesystem::path& path) {
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  double sum = 0.0;
  for (std::size_t at = text.find("<mass"); at != std::string::npos; at = text.find("<mass", at + 1)) {
    const std::size_t value = text.find("value=", at);
    sum += std::stod(text.substr(value + 7));
  }
  return sum;
}

// `sdf` is libsdformat's conversion of `urdf`, with fixed joints lumped: the links it kept must
// sit where the URDF loader puts them, the axes agree, and the lumped masses add up, at q = 0 and
// at random joint positions. `sdf_link` maps a URDF link name to the SDF one.
void ExpectSameKinematics(const RobotModel& urdf, const RobotModel& sdf,
                          const std::function<std::string(const std::string&)>& sdf_link, int min_links) {
  EXPECT_NEAR(sdf.TotalMass(), urdf.TotalMass(), 1e-9);
  EXPECT_EQ(sdf.nq(), urdf.nq());
  EXPECT_EQ(sdf.floating_base(), urdf.floating_base());
  // q by name: the conversion keeps the movable joints, but orders them by the tree (depth first).
  std::vector<std::string> names_u = urdf.CoordinateNames();
  std::vector<std::string> names_s = sdf.CoordinateNames();
  std::vector<int> to_sdf;
  for (const std::string& name : names_u) {
    const auto it = std::find(names_s.begin(), names_s.end(), name);
    ASSERT_NE(it, names_s.end()) << name;
    to_sdf.push_back(static_cast<int>(it - names_s.begin()));
  }
  KinematicsData du = MakeKinematicsData(urdf);
  KinematicsData ds = MakeKinematicsData(sdf);
  std::mt19937 rng(5);
  const RigidTransform X_WB{RpyToRotation(0.1, -0.2, 0.3), Eigen::Vector3d(0.5, -0.25, 0.8)};
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<double> q = trial == 0 ? std::vector<double>(urdf.nq(), 0.0) : RandomQ(urdf, rng);
    CalcForwardKinematics(urdf, X_WB, q, du);
    std::vector<double> q_sdf(q.size());
    for (std::size_t k = 0; k < q.size(); ++k) q_sdf[static_cast<std::size_t>(to_sdf[k])] = q[k];
    CalcForwardKinematics(sdf, X_WB, q_sdf, ds);
    EXPECT_LE((ds.p_WCom - du.p_WCom).norm(), 1e-9) << "CoM, trial " << trial;
    int compared = 0;
    for (std::size_t i = 0; i < urdf.links.size(); ++i) {
      const int j = sdf.FindLink(sdf_link(urdf.links[i].name));
      if (j < 0) continue;  // lumped into its parent
      ++compared;
      EXPECT_LE((ds.X_WL[j].p - du.X_WL[i].p).norm(), 1e-12) << urdf.links[i].name;
      EXPECT_LE((ds.X_WL[j].R - du.X_WL[i].R).norm(), 1e-12) << urdf.links[i].name;
      if (urdf.links[i].joint.q_index >= 0) {
        const Eigen::Vector3d axis_u = du.X_WL[i].R * urdf.links[i].joint.X_JL.R.transpose() * urdf.links[i].joint.axis_J;
        const Eigen::Vector3d axis_s = ds.X_WL[j].R * sdf.links[j].joint.X_JL.R.transpose() * sdf.links[j].joint.axis_J;
        EXPECT_LE((axis_s - axis_u).norm(), 1e-12) << urdf.links[i].joint.name;
      }
    }
    EXPECT_GE(compared, min_links);
  }
}

TEST(SdfLoader, ZmpbotConvertedByLibsdformatMatchesTheUrdfLoader) {
  // tests/data/models/sdf/zmpbot.sdf is libsdformat's own conversion (make_fixtures.sh) of
  // samples/robot/zmpbot.urdf with the links renamed <name>_link.
  CollectingSink sink;
  const RobotModel sdf = LoadOrFail(TestData("models/sdf/zmpbot.sdf"), sink);
  CollectingSink urdf_sink;
  const std::optional<RobotModel> urdf = LoadUrdfModel(::zmpkit::testing::Samples("robot/zmpbot.urdf"), {}, urdf_sink);
  ASSERT_TRUE(urdf.has_value()) << AllDiagnostics(urdf_sink);
  ASSERT_EQ(sdf.links.size(), urdf->links.size());
  ExpectSameKinematics(*urdf, sdf, [](const std::string& name) { return name + "_link"; },
                       static_cast<int>(urdf->links.size()));
  // Per link: mass, CoM and inertia (nothing was lumped).
  for (const Link& link : urdf->links) {
    const Link& other = sdf.links[sdf.FindLink(link.name + "_link")];
    EXPECT_NEAR(other.mass, link.mass, 1e-12) << link.name;
    EXPECT_LE((other.p_LLcom - link.p_LLcom).norm(), 1e-12) << link.name;
    EXPECT_LE((other.I_Lcom_L - link.I_Lcom_L).norm(), 1e-12) << link.name;
    EXPECT_EQ(other.collisions.size(), link.collisions.size()) << link.name;
  }
  // Both find the same soles from the same boxes.
  ASSERT_EQ(sdf.soles.size(), 2u) << AllDiagnostics(sink);
}

TEST(SdfLoader, Jvrc1ThroughLibsdformatMatchesTheUrdfLoader) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "jvrc1/jvrc1.urdf");
  CollectingSink urdf_sink;
  const std::optional<RobotModel> urdf = LoadUrdfModel(path, {}, urdf_sink);
  ASSERT_TRUE(urdf.has_value()) << AllDiagnostics(urdf_sink);
  CollectingSink sink;
  const RobotModel sdf = LoadOrFail(path, sink);  // libsdformat converts the URDF itself
  // JVRC-1's 14 massless fixed-joint frames and its fixed PELVIS_S are lumped.
  EXPECT_EQ(sdf.links.size(), 45u);
  ExpectSameKinematics(*urdf, sdf, [](const std::string& name) { return name; }, 44);
  EXPECT_NEAR(sdf.TotalMass(), SumOfUrdfMasses(path), 1e-9);
}

TEST(SdfLoader, ICubThroughLibsdformatMatchesTheUrdfLoader) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "icub-diligent/model.urdf");
  CollectingSink urdf_sink;
  const std::optional<RobotModel> urdf = LoadUrdfModel(path, {}, urdf_sink);
  if (!urdf) GTEST_SKIP() << "the URDF loader does not load iCub's model yet:\n" << AllDiagnostics(urdf_sink);
  CollectingSink sink;
  const RobotModel sdf = LoadOrFail(path, sink);
  ExpectSameKinematics(*urdf, sdf, [](const std::string& name) { return name; }, 30);
}

TEST(SdfLoader, ICubLoadsThroughLibsdformatWithItsWholeMass) {
  // Whatever the URDF loader makes of it, libsdformat accepts iCub's URDF, so this loader must.
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "icub-diligent/model.urdf");
  CollectingSink sink;
  const RobotModel sdf = LoadOrFail(path, sink);
  EXPECT_NEAR(sdf.TotalMass(), SumOfUrdfMasses(path), 1e-9);
  // The 32 revolute joints; the six F/T joints that <disableFixedJointLumping> keeps come out of
  // libsdformat as revolute joints with limits 0 0, and are fixed again.
  EXPECT_EQ(sdf.nq(), 32) << AllDiagnostics(sink);
  EXPECT_NE(FindDiagnostic(sink, Severity::kNote, "6 joints whose lower and upper limits are equal"), nullptr);
  // Its six <gazebo> force_torque sensors (frame child, child_to_parent) on the kept joints: each
  // on the joint's child link, at the joint frame, which a URDF puts at the child link's origin.
  ASSERT_EQ(sdf.sensors.size(), 6u);
  const Sensor* foot = sdf.FindSensor("l_foot_ft_sensor");
  ASSERT_NE(foot, nullptr);
  EXPECT_EQ(foot->link, sdf.FindLink("l_foot"));
  ExpectTransform(foot->X_LS, RigidTransform{}, 1e-12, "l_foot_ft_sensor");
  EXPECT_EQ(FindDiagnostic(sink, Severity::kWarning, "must be negated"), nullptr);
}

// ---- the command line -----------------------------------------------------------------------

TEST(SdfLoader, ModelInfoReadsSdf) {
  const auto run = ::zmpkit::testing::RunCli("model info " + TestData("models/sdf/frames_and_joints.sdf").string() + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("\"format\": \"sdf\""), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"knee_ft\""), std::string::npos) << run.out;
  const auto broken = ::zmpkit::testing::RunCli("model info " + TestData("models/sdf/broken/screw.sdf").string());
  EXPECT_EQ(broken.exit_code, 3);
  EXPECT_NE(broken.err.find("screw.sdf:"), std::string::npos) << broken.err;
}

}  // namespace
}  // namespace zmpkit
