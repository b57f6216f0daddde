// Tests of the OpenHRP VRML97 loader (lib/model/vrml_loader.cpp and lib/model/vrml/): the real
// SampleRobot, small hand-written models with answers worked out by hand, and a corpus of broken
// files that must each give exactly one error at the right place, and never a crash.

#include <cmath>
#include <ctime>
#include <iostream>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/temp_dir.h"
#include "support/test_paths.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/model/loader.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {
namespace {

using testing::TestData;

constexpr double kTol = 1e-12;
constexpr double kHalfPi = std::numbers::pi / 2;

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::string Dump(const CollectingSink& sink) {
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += Format(d) + "\n";
  return text;
}

std::filesystem::path Vrml(const std::string& name) { return TestData("models/vrml/" + name); }

struct Loaded {
  std::optional<RobotModel> model;
  CollectingSink sink;
};

Loaded Load(const std::filesystem::path& path, const ModelLoadOptions& options = {}) {
  Loaded loaded;
  loaded.model = LoadVrmlModel(path, options, loaded.sink);
  return loaded;
}

// Loads a file that must load without errors, and checks the model's invariants.
RobotModel LoadOk(const std::filesystem::path& path, const ModelLoadOptions& options = {}) {
  Loaded loaded = Load(path, options);
  EXPECT_TRUE(loaded.model.has_value()) << Dump(loaded.sink);
  EXPECT_EQ(loaded.sink.error_count(), 0u) << Dump(loaded.sink);
  if (!loaded.model) return {};
  EXPECT_EQ(CheckModelInvariants(*loaded.model), "");
  return std::move(*loaded.model);
}

const Link& LinkNamed(const RobotModel& model, std::string_view name) {
  const int i = model.FindLink(name);
  EXPECT_GE(i, 0) << "no link " << name;
  static const Link kNone;
  return i >= 0 ? model.links[static_cast<std::size_t>(i)] : kNone;
}

// Link poses in world at q = 0 (links are parents first; X_JL is identity for VRML).
std::vector<RigidTransform> ZeroPoses(const RobotModel& model) {
  std::vector<RigidTransform> X_WL(model.links.size());
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Link& link = model.links[i];
    const RigidTransform X_PL = link.joint.X_PJ * link.joint.X_JL;
    X_WL[i] = link.parent < 0 ? X_PL : X_WL[static_cast<std::size_t>(link.parent)] * X_PL;
  }
  return X_WL;
}

Eigen::Matrix3d Rz(double angle) { return AxisAngleToRotation(Eigen::Vector3d::UnitZ(), angle); }
Eigen::Matrix3d Ry(double angle) { return AxisAngleToRotation(Eigen::Vector3d::UnitY(), angle); }
Eigen::Matrix3d Rx(double angle) { return AxisAngleToRotation(Eigen::Vector3d::UnitX(), angle); }

// ---- the real SampleRobot -----------------------------------------------------------------------

constexpr const char* kSample = "openhrp3-samplerobot/sample1.wrl";

TEST(VrmlSampleRobot, JointsInJointIdOrder) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, kSample);
  const RobotModel model = LoadOk(path);
  ASSERT_EQ(model.nq(), 29);
  const std::vector<std::string> expected = {
      "RLEG_HIP_R", "RLEG_HIP_P", "RLEG_HIP_Y", "RLEG_KNEE", "RLEG_ANKLE_P", "RLEG_ANKLE_R",
      "RARM_SHOULDER_P", "RARM_SHOULDER_R", "RARM_SHOULDER_Y", "RARM_ELBOW", "RARM_WRIST_Y",
      "RARM_WRIST_P", "RARM_WRIST_R",
      "LLEG_HIP_R", "LLEG_HIP_P", "LLEG_HIP_Y", "LLEG_KNEE", "LLEG_ANKLE_P", "LLEG_ANKLE_R",
      "LARM_SHOULDER_P", "LARM_SHOULDER_R", "LARM_SHOULDER_Y", "LARM_ELBOW", "LARM_WRIST_Y",
      "LARM_WRIST_P", "LARM_WRIST_R",
      "WAIST_P", "WAIST_R", "CHEST"};
  EXPECT_EQ(model.CoordinateNames(), expected);
  EXPECT_EQ(model.name, "SampleRobot");
  EXPECT_EQ(model.links.size(), 30u);  // 29 moving joints and the free WAIST
  ASSERT_FALSE(model.links.empty());
  EXPECT_EQ(model.links[0].name, "WAIST");
  EXPECT_EQ(model.links[0].joint.type, JointType::kFree);
  EXPECT_TRUE(model.floating_base());
  EXPECT_TRUE(model.links[0].joint.X_PJ.isApprox(RigidTransform::FromTranslation({0, 0, 0.7235})));
  EXPECT_EQ(model.links[0].joint.source_line, 310);  // DEF WAIST Joint {

  // Hip-roll joints at y = +-0.09; the knee axis is y; limits and SampleRobot's lvlimit -40
  // uvlimit 40 convention.
  EXPECT_TRUE(LinkNamed(model, "LLEG_HIP_R").joint.X_PJ.p.isApprox(Eigen::Vector3d(0, 0.09, 0)));
  EXPECT_TRUE(LinkNamed(model, "RLEG_HIP_R").joint.X_PJ.p.isApprox(Eigen::Vector3d(0, -0.09, 0)));
  EXPECT_TRUE(LinkNamed(model, "RLEG_KNEE").joint.axis_J.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_DOUBLE_EQ(LinkNamed(model, "RLEG_KNEE").joint.velocity_limit, 40.0);
  EXPECT_TRUE(std::isnan(LinkNamed(model, "RLEG_HIP_Y").joint.velocity_limit));  // none given
  EXPECT_DOUBLE_EQ(LinkNamed(model, "LARM_SHOULDER_P").joint.lower, -3.14159);
  EXPECT_DOUBLE_EQ(LinkNamed(model, "LARM_SHOULDER_P").joint.upper, 1.5708);
}

TEST(VrmlSampleRobot, TotalMassIsTheSumOfTheSegmentMasses) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, kSample);
  // Independently of the loader: every `Segment {` body's `mass` before any nested brace.
  const std::string text = ReadText(path);
  const std::regex segment_mass(R"(Segment\s*\{[^{}]*?\bmass\s+([-+0-9.eE]+))");
  double sum = 0.0;
  int segments = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), segment_mass);
       it != std::sregex_iterator(); ++it) {
    sum += std::stod((*it)[1].str());
    ++segments;
  }
  EXPECT_EQ(segments, 30);
  EXPECT_NEAR(sum, 130.8, 1e-9);  // formats.md 2.2

  const RobotModel model = LoadOk(path);
  EXPECT_NEAR(model.TotalMass(), sum, 1e-9);
  const Link& foot = LinkNamed(model, "LLEG_ANKLE_R");
  EXPECT_DOUBLE_EQ(foot.mass, 1.9);
  EXPECT_TRUE(foot.p_LLcom.isApprox(Eigen::Vector3d(0.08, 0, -0.03)));
  EXPECT_DOUBLE_EQ(foot.I_Lcom_L(1, 1), 0.012084);
}

TEST(VrmlSampleRobot, FootSensorsOnTheAnkleRollLinks) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, kSample);
  const RobotModel model = LoadOk(path);
  for (const auto& [name, link, id] : {std::tuple{"lfsensor", "LLEG_ANKLE_R", 0},
                                       std::tuple{"rfsensor", "RLEG_ANKLE_R", 1}}) {
    const Sensor* sensor = model.FindSensor(name);
    ASSERT_NE(sensor, nullptr) << name;
    EXPECT_EQ(sensor->type, Sensor::Type::kForceTorque);
    EXPECT_EQ(sensor->id, id);
    EXPECT_EQ(sensor->link, model.FindLink(link));
    EXPECT_TRUE(sensor->X_LS.isApprox(RigidTransform::FromTranslation({0, 0, -0.07}))) << name;
  }
  const Sensor* hand = model.FindSensor("lhsensor");
  ASSERT_NE(hand, nullptr);
  EXPECT_EQ(hand->id, 2);
  const Sensor* gyro = model.FindSensor("gyrometer");
  const Sensor* accel = model.FindSensor("gsensor");
  ASSERT_NE(gyro, nullptr);
  ASSERT_NE(accel, nullptr);
  EXPECT_EQ(gyro->type, Sensor::Type::kGyro);
  EXPECT_EQ(accel->type, Sensor::Type::kAccelerometer);
  EXPECT_EQ(gyro->link, model.FindLink("CHEST"));
  const Eigen::Vector3d axis = Eigen::Vector3d(0, 0.707107, 0.707107).normalized();
  EXPECT_TRUE(gyro->X_LS.R.isApprox(AxisAngleToRotation(axis, 3.14159)));
  EXPECT_EQ(model.sensors.size(), 6u);  // 4 force, gyro, accelerometer (cameras are not kept)
}

TEST(VrmlSampleRobot, SolesAreTheFootBoxBottoms) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, kSample);
  const RobotModel model = LoadOk(path);
  ASSERT_EQ(model.soles.size(), 2u);
  const std::vector<RigidTransform> X_WL = ZeroPoses(model);
  for (const auto& [side, link_name] : {std::pair{"left", "LLEG_ANKLE_R"}, std::pair{"right", "RLEG_ANKLE_R"}}) {
    const int link = model.FindLink(link_name);
    const Sole* sole = model.FindSoleOnLink(link);
    ASSERT_NE(sole, nullptr) << link_name;
    EXPECT_EQ(sole->name, side);
    // Box { size 0.25 0.14 0.02 } at 0.055 0 -0.06: x in [-0.07, 0.18], y in [-0.07, 0.07], z = -0.07.
    EXPECT_TRUE(sole->X_LF.isApprox(RigidTransform::FromTranslation({0.055, 0, -0.07}), 1e-12));
    ASSERT_EQ(sole->polygon_F.size(), 4u);
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (const Eigen::Vector2d& v : sole->polygon_F) {
      min_x = std::min(min_x, v.x() + sole->X_LF.p.x());
      max_x = std::max(max_x, v.x() + sole->X_LF.p.x());
      min_y = std::min(min_y, v.y() + sole->X_LF.p.y());
      max_y = std::max(max_y, v.y() + sole->X_LF.p.y());
    }
    EXPECT_NEAR(min_x, -0.07, kTol);
    EXPECT_NEAR(max_x, 0.18, kTol);
    EXPECT_NEAR(min_y, -0.07, kTol);
    EXPECT_NEAR(max_y, 0.07, kTol);
    EXPECT_NE(sole->origin.find("sample1.wrl:1135"), std::string::npos) << sole->origin;
    // With straight legs the soles are on the floor: 0.7235 - 0.3535 - 0.3 - 0.07 = 0.
    const RigidTransform X_WF = X_WL[static_cast<std::size_t>(link)] * sole->X_LF;
    EXPECT_NEAR(X_WF.p.z(), 0.0, 1e-12);
  }
}

TEST(VrmlSampleRobot, LoadsWithoutWarningsAndQuickly) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, kSample);
  Loaded loaded = Load(path);
  ASSERT_TRUE(loaded.model);
  EXPECT_EQ(loaded.sink.error_count(), 0u);
  EXPECT_EQ(loaded.sink.warning_count(), 0u) << Dump(loaded.sink);
  // Visual shapes: the cylinders are turned so that their axis is our z.
  const Link& waist_p = LinkNamed(*loaded.model, "WAIST_P");
  ASSERT_EQ(waist_p.visuals.size(), 1u);
  EXPECT_EQ(waist_p.visuals[0].kind, VisualShape::Kind::kCylinder);
  EXPECT_TRUE(waist_p.visuals[0].rgba.isApprox(Eigen::Vector4d(0.6, 1.0, 0.6, 1.0)));

  // Processor time, not wall time, so that a busy CI machine does not fail the test.
  constexpr int kRuns = 20;
  const std::clock_t start = std::clock();
  for (int i = 0; i < kRuns; ++i) {
    CountingSink sink;
    ASSERT_TRUE(LoadVrmlModel(path, {}, sink));
  }
  const double ms = 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / kRuns;
  RecordProperty("load_ms", std::to_string(ms));
  std::cout << "sample1.wrl (55.8 KB) loads in " << ms << " ms of CPU time\n";
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  // The goal is well under 10 ms (0.7 ms when written); unoptimized builds only report.
  EXPECT_LT(ms, 10.0);
#endif
}

// ---- small models with known answers ----------------------------------------------------------

TEST(VrmlLoader, RotatedJointExpressesAxisAndComAfterItsRotation) {
  const RobotModel model = LoadOk(Vrml("kinematics.wrl"));
  ASSERT_EQ(model.links.size(), 3u);
  EXPECT_EQ(model.name, "ARM");
  const Link& base = model.links[0];
  EXPECT_EQ(base.joint.type, JointType::kFixed);
  EXPECT_FALSE(model.floating_base());
  EXPECT_TRUE(base.joint.X_PJ.isApprox(RigidTransform::FromTranslation({0, 0, 1})));

  const Link& j1 = LinkNamed(model, "J1");
  EXPECT_EQ(j1.parent, 0);
  EXPECT_EQ(j1.joint.type, JointType::kRevolute);
  EXPECT_EQ(j1.joint.q_index, 0);
  EXPECT_TRUE(j1.joint.X_PJ.isApprox({Rz(kHalfPi), {0.1, 0, 0}}, 1e-12));
  EXPECT_TRUE(j1.joint.axis_J.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(j1.joint.X_JL.isApprox(RigidTransform::Identity()));
  EXPECT_TRUE(j1.p_LLcom.isApprox(Eigen::Vector3d(0.2, 0, 0)));
  EXPECT_TRUE(j1.I_Lcom_L.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3).asDiagonal().toDenseMatrix()));
  EXPECT_DOUBLE_EQ(j1.joint.lower, -1.0);
  EXPECT_DOUBLE_EQ(j1.joint.upper, 2.0);
  EXPECT_DOUBLE_EQ(j1.joint.velocity_limit, 3.0);  // min(|lvlimit|, |uvlimit|)
  // In the base frame the rotation turns the x axis onto y and the CoM offset with it.
  const std::vector<RigidTransform> X_WL = ZeroPoses(model);
  const RigidTransform& X_WJ1 = X_WL[static_cast<std::size_t>(model.FindLink("J1"))];
  EXPECT_TRUE((X_WJ1.R * j1.joint.axis_J).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((X_WJ1 * j1.p_LLcom).isApprox(Eigen::Vector3d(0.1, 0.2, 1.0), 1e-12));
  const Eigen::Matrix3d I_W = X_WJ1.R * j1.I_Lcom_L * X_WJ1.R.transpose();
  EXPECT_NEAR(I_W(0, 0), 0.2, 1e-12);
  EXPECT_NEAR(I_W(1, 1), 0.1, 1e-12);

  // J2 is inside a Transform (0 0 -0.5, 90 deg about y) inside J1: X_PJ = X_transform * (0 0 0.25).
  const Link& j2 = LinkNamed(model, "J2");
  EXPECT_EQ(j2.parent, model.FindLink("J1"));
  EXPECT_EQ(j2.joint.type, JointType::kPrismatic);
  EXPECT_EQ(j2.joint.q_index, 1);
  EXPECT_TRUE(j2.joint.X_PJ.isApprox({Ry(kHalfPi), {0.25, 0, -0.5}}, 1e-12));
  EXPECT_TRUE(j2.joint.axis_J.isApprox(Eigen::Vector3d::UnitZ()));  // 0 0 2 normalized
  EXPECT_TRUE(std::isnan(j2.joint.lower));
  EXPECT_DOUBLE_EQ(j2.mass, 0.5);
  EXPECT_TRUE(j2.I_Lcom_L.isZero());  // the PROTO's default momentsOfInertia
  EXPECT_DOUBLE_EQ(model.TotalMass(), 3.5);
}

TEST(VrmlLoader, MultipleSegmentsCombineWithTheParallelAxisTheorem) {
  const RobotModel model = LoadOk(Vrml("multi_segment.wrl"));
  ASSERT_EQ(model.links.size(), 1u);
  const Link& link = model.links[0];
  EXPECT_DOUBLE_EQ(link.mass, 4.0);
  // c = (1 * 0.1 + 3 * -0.1) / 4 = -0.05.
  EXPECT_TRUE(link.p_LLcom.isApprox(Eigen::Vector3d(0, 0, -0.05)));
  // A: diag(0.01, 0.02, 0.03) + 1 * 0.15^2 on x and y. B, turned 90 deg about z: diag(0.2, 0.1,
  // 0.3) + 3 * 0.05^2 on x and y.
  const double a = 1 * 0.15 * 0.15;
  const double b = 3 * 0.05 * 0.05;
  Eigen::Matrix3d expected = Eigen::Vector3d(0.01 + a + 0.2 + b, 0.02 + a + 0.1 + b, 0.03 + 0.3)
                                 .asDiagonal();
  EXPECT_TRUE(link.I_Lcom_L.isApprox(expected, 1e-12)) << link.I_Lcom_L;
}

TEST(VrmlLoader, DefUseAndInline) {
  const RobotModel model = LoadOk(Vrml("def_use_inline.wrl"));
  ASSERT_EQ(model.links.size(), 3u);
  EXPECT_EQ(model.nq(), 2);
  const Link& root = LinkNamed(model, "ROOT");
  ASSERT_EQ(root.visuals.size(), 2u);
  EXPECT_EQ(root.visuals[0].kind, VisualShape::Kind::kBox);
  EXPECT_TRUE(root.visuals[0].size.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(root.visuals[0].rgba.isApprox(Eigen::Vector4d(1, 0, 0, 1)));
  // The Inline's box: 0.5 from the Transform around the Inline, 0.1 inside the inlined file.
  EXPECT_TRUE(root.visuals[1].size.isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(root.visuals[1].X_LG.isApprox(RigidTransform::FromTranslation({0, 0, 0.6}), 1e-12));
  EXPECT_TRUE(root.visuals[1].rgba.isApprox(Eigen::Vector4d(0, 1, 0, 0.75)));
  // USE J1_LINK puts the same Segment (2 kg, a red sphere) on J2 too.
  for (const char* name : {"J1", "J2"}) {
    const Link& link = LinkNamed(model, name);
    EXPECT_DOUBLE_EQ(link.mass, 2.0) << name;
    ASSERT_EQ(link.visuals.size(), 1u) << name;
    EXPECT_EQ(link.visuals[0].kind, VisualShape::Kind::kSphere);
    EXPECT_DOUBLE_EQ(link.visuals[0].size.x(), 0.05);
    EXPECT_TRUE(link.visuals[0].rgba.isApprox(Eigen::Vector4d(1, 0, 0, 1)));
  }
  EXPECT_DOUBLE_EQ(model.TotalMass(), 5.0);
}

TEST(VrmlLoader, ShapesMapToVisuals) {
  Loaded loaded = Load(Vrml("shapes.wrl"));
  ASSERT_TRUE(loaded.model) << Dump(loaded.sink);
  EXPECT_EQ(loaded.sink.error_count(), 0u);
  // The face "0 1 -1" has two vertices (a warning), Text is not drawn (a note).
  EXPECT_EQ(loaded.sink.warning_count(), 1u) << Dump(loaded.sink);
  const std::vector<VisualShape>& visuals = loaded.model->links[0].visuals;
  ASSERT_EQ(visuals.size(), 4u);
  // VRML's cylinder stands on its y axis; ours on z: X_LG turns z onto y.
  EXPECT_EQ(visuals[0].kind, VisualShape::Kind::kCylinder);
  EXPECT_TRUE(visuals[0].size.isApprox(Eigen::Vector3d(0.1, 0.4, 0)));
  EXPECT_TRUE(visuals[0].X_LG.p.isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(visuals[0].X_LG.R.isApprox(Rx(-kHalfPi)));
  EXPECT_TRUE((visuals[0].X_LG.R * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_EQ(visuals[1].kind, VisualShape::Kind::kSphere);
  EXPECT_DOUBLE_EQ(visuals[1].size.x(), 0.3);
  // The cone becomes a mesh along the VRML y axis, apex at +height/2.
  EXPECT_EQ(visuals[2].kind, VisualShape::Kind::kMesh);
  EXPECT_DOUBLE_EQ(visuals[2].mesh_vertices.row(1).maxCoeff(), 0.25);
  EXPECT_DOUBLE_EQ(visuals[2].mesh_vertices.row(1).minCoeff(), -0.25);
  // The faces: a quad (2 triangles), a triangle, the 2-vertex face skipped, and the last
  // triangle without a closing -1.
  const VisualShape& mesh = visuals[3];
  EXPECT_EQ(mesh.kind, VisualShape::Kind::kMesh);
  EXPECT_EQ(mesh.mesh_vertices.cols(), 5);
  ASSERT_EQ(mesh.mesh_triangles.cols(), 4);
  EXPECT_EQ(mesh.mesh_triangles.col(0), Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(mesh.mesh_triangles.col(1), Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(mesh.mesh_triangles.col(3), Eigen::Vector3i(1, 2, 4));
  EXPECT_TRUE(mesh.mesh_vertices.col(4).isApprox(Eigen::Vector3d(0.5, 0.5, 1)));
}

TEST(VrmlLoader, JointAxisLetters) {
  const RobotModel model = LoadOk(Vrml("openhrp2_axis.wrl"));
  EXPECT_TRUE(LinkNamed(model, "JX").joint.axis_J.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(LinkNamed(model, "JY").joint.axis_J.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(LinkNamed(model, "JZ").joint.axis_J.isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(VrmlLoader, BipedJointOrderFollowsJointIdThenFileOrder) {
  Loaded loaded = Load(Vrml("biped.wrl"));
  ASSERT_TRUE(loaded.model) << Dump(loaded.sink);
  const RobotModel& model = *loaded.model;
  EXPECT_EQ(CheckModelInvariants(model), "");
  EXPECT_EQ(model.CoordinateNames(),
            (std::vector<std::string>{"RLEG_HIP", "LLEG_HIP", "RLEG_ANKLE", "LLEG_ANKLE", "HEAD"}));
  EXPECT_EQ(LinkNamed(model, "TOOL").joint.type, JointType::kFixed);  // crawler
  // Two warnings: HEAD has no jointId, TOOL is a crawler.
  ASSERT_EQ(loaded.sink.warning_count(), 2u) << Dump(loaded.sink);
  const std::string all = Dump(loaded.sink);
  EXPECT_NE(all.find("HEAD"), std::string::npos);
  EXPECT_NE(all.find("crawler"), std::string::npos);
}

TEST(VrmlLoader, BipedSolesFromForceSensorLinks) {
  const RobotModel model = LoadOk(Vrml("biped.wrl"));
  ASSERT_EQ(model.soles.size(), 2u);
  for (const auto& [side, link] : {std::pair{"left", "LLEG_ANKLE"}, std::pair{"right", "RLEG_ANKLE"}}) {
    const Sole* sole = model.FindSoleOnLink(model.FindLink(link));
    ASSERT_NE(sole, nullptr) << link;
    EXPECT_EQ(sole->name, side);
    // The lower box (0.2 x 0.1 x 0.02 at 0.02 0 -0.04), not the higher one.
    EXPECT_TRUE(sole->X_LF.p.isApprox(Eigen::Vector3d(0.02, 0, -0.05), 1e-12));
    ASSERT_EQ(sole->polygon_F.size(), 4u);
    for (const Eigen::Vector2d& v : sole->polygon_F) {
      EXPECT_NEAR(std::abs(v.x()), 0.1, kTol);
      EXPECT_NEAR(std::abs(v.y()), 0.05, kTol);
    }
  }
}

TEST(VrmlLoader, FootLinksOptionOverridesTheGuess) {
  ModelLoadOptions options;
  options.foot_links = {"LLEG_ANKLE"};
  const RobotModel model = LoadOk(Vrml("biped.wrl"), options);
  ASSERT_EQ(model.soles.size(), 1u);
  EXPECT_EQ(model.soles[0].name, "left");

  options.foot_links = {"NO_SUCH_FOOT"};
  Loaded loaded = Load(Vrml("biped.wrl"), options);
  EXPECT_FALSE(loaded.model);
  ASSERT_EQ(loaded.sink.error_count(), 1u);
  EXPECT_NE(loaded.sink.diagnostics().back().message.find("NO_SUCH_FOOT"), std::string::npos);
}

TEST(VrmlLoader, MissingFileIsOneError) {
  Loaded loaded = Load(Vrml("no_such_model.wrl"));
  EXPECT_FALSE(loaded.model);
  ASSERT_EQ(loaded.sink.error_count(), 1u);
  EXPECT_EQ(loaded.sink.diagnostics()[0].path, Vrml("no_such_model.wrl").string());
}

// ---- the broken corpus ------------------------------------------------------------------------

// The error is on the line of the file that holds "ERROR-HERE".
constexpr int kAtMarker = -1;

struct BrokenCase {
  const char* file;
  const char* message_part;  ///< a piece of the one error's message
  int line{kAtMarker};       ///< the error's line; 0 for the whole file
};

void PrintTo(const BrokenCase& c, std::ostream* out) { *out << c.file; }

class VrmlBrokenCorpus : public ::testing::TestWithParam<BrokenCase> {};

int MarkerLine(const std::filesystem::path& path) {
  std::istringstream in(ReadText(path));
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find("ERROR-HERE") != std::string::npos) return n;
  }
  return -1;
}

TEST_P(VrmlBrokenCorpus, GivesExactlyOneClearErrorAtTheRightLine) {
  const BrokenCase& c = GetParam();
  const std::filesystem::path path = Vrml(std::string("broken/") + c.file);
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  Loaded loaded = Load(path);
  EXPECT_FALSE(loaded.model);
  ASSERT_EQ(loaded.sink.error_count(), 1u) << Dump(loaded.sink);
  const Diagnostic* error = nullptr;
  for (const Diagnostic& d : loaded.sink.diagnostics()) {
    if (d.severity == Severity::kError) error = &d;
  }
  ASSERT_NE(error, nullptr);
  EXPECT_EQ(error->path, path.string());
  const int line = c.line == kAtMarker ? MarkerLine(path) : c.line;
  EXPECT_EQ(error->line, line) << Format(*error);
  EXPECT_NE(error->message.find(c.message_part), std::string::npos) << Format(*error);
}

INSTANTIATE_TEST_SUITE_P(
    Files, VrmlBrokenCorpus,
    ::testing::Values(
        BrokenCase{"truncated.wrl", "end of file inside Joint 'J1'"},
        BrokenCase{"unknown_field.wrl", "unknown field 'jointAxs' on Joint"},
        BrokenCase{"missing_mass.wrl", "has no 'mass' field"},
        BrokenCase{"joint_cycle.wrl", "would make the scene graph a cycle"},
        BrokenCase{"negative_mass.wrl", "mass -2.5 of Segment 'J1_LINK' is negative"},
        BrokenCase{"non_numeric.wrl", "expects SFVec3f (3 numbers), saw 'zero'"},
        BrokenCase{"missing_inline.wrl", "Inline file not found: \"no_such_part.wrl\""},
        BrokenCase{"duplicate_joint_id.wrl", "jointId 3 of joint 'J2' is already the id of joint 'J1'"},
        BrokenCase{"unknown_joint_type.wrl", "jointType \"hinge\""},
        BrokenCase{"unbalanced_brackets.wrl", "'}' where ']' should close the list of field 'children'"},
        BrokenCase{"extra_close.wrl", "unbalanced '}'"},
        BrokenCase{"unknown_node_type.wrl", "unknown node type 'Shap'"},
        BrokenCase{"use_undefined.wrl", "USE 'NO_SUCH_SEGMENT' names no node"},
        BrokenCase{"unterminated_string.wrl", "unterminated string"},
        BrokenCase{"bad_inertia.wrl", "holds 8 numbers; expected 9"},
        BrokenCase{"number_out_of_range.wrl", "out of the range of a double"},
        BrokenCase{"zero_axis.wrl", "jointAxis of joint 'J1' is zero"},
        BrokenCase{"integer_expected.wrl", "not an integer"},
        BrokenCase{"free_not_root.wrl", "\"free\" but not the root"},
        BrokenCase{"rotating_root.wrl", "the root joint 'ROOT' is a"},
        BrokenCase{"two_roots.wrl", "second root Joint 'ROOT2'"},
        BrokenCase{"segment_outside_joint.wrl", "outside any Joint"},
        BrokenCase{"inline_cycle.wrl", "already being read"},
        BrokenCase{"deep_nesting.wrl", "deeper than 256 levels"},
        BrokenCase{"mf_count.wrl", "holds 8 numbers; expected a multiple of 3"},
        BrokenCase{"bad_coord_index.wrl", "coordIndex 7"},
        BrokenCase{"no_header.wrl", "not a VRML97 file", 1},
        BrokenCase{"vrml1.wrl", "VRML 1.0", 1},
        BrokenCase{"empty.wrl", "empty file", 1},
        BrokenCase{"no_robot.wrl", "no Humanoid node and no Joint", 0},  // the whole file
        // The random bytes start on line 3 with 0xC6 0x7E, which is not UTF-8.
        BrokenCase{"binary_garbage.wrl", "byte 0xC6 is not valid UTF-8", 3}));

TEST(VrmlLoader, ErrorInAnInlinedFileNamesThatFile) {
  const std::filesystem::path path = Vrml("broken/inline_with_error.wrl");
  Loaded loaded = Load(path);
  EXPECT_FALSE(loaded.model);
  ASSERT_EQ(loaded.sink.error_count(), 1u) << Dump(loaded.sink);
  const Diagnostic& error = loaded.sink.diagnostics().back();
  EXPECT_EQ(std::filesystem::path(error.path).filename(), "bad_part.wrl");
  EXPECT_EQ(error.line, MarkerLine(Vrml("broken/parts/bad_part.wrl")));
  EXPECT_NE(error.message.find("unknown field 'radus' on a Sphere node"), std::string::npos) << Format(error);
}

// ---- robustness: no input may crash the loader (CI runs this under ASan and UBSan) ----------

using ::zmpkit::testing::TempDir;

// A failed load reports at least one error and a successful one none; both with the file named.
void ExpectConsistent(const Loaded& loaded, const std::string& what) {
  if (loaded.model) {
    EXPECT_EQ(loaded.sink.error_count(), 0u) << what << "\n" << Dump(loaded.sink);
    EXPECT_EQ(CheckModelInvariants(*loaded.model), "") << what;
  } else {
    EXPECT_GE(loaded.sink.error_count(), 1u) << what;
  }
  for (const Diagnostic& d : loaded.sink.diagnostics()) EXPECT_FALSE(d.path.empty()) << what;
}

std::vector<std::filesystem::path> FuzzSeeds() {
  std::vector<std::filesystem::path> seeds = {Vrml("biped.wrl"), Vrml("kinematics.wrl"),
                                              Vrml("shapes.wrl"), Vrml("multi_segment.wrl")};
  if (const auto sample = testing::SharedData(kSample); !sample.empty()) seeds.push_back(sample);
  return seeds;
}

TEST(VrmlRobustness, EveryTruncationFailsCleanly) {
  TempDir dir;
  for (const std::filesystem::path& seed : FuzzSeeds()) {
    const std::string text = ReadText(seed);
    const std::size_t step = std::max<std::size_t>(1, text.size() / 60);
    for (std::size_t n = 0; n < text.size(); n += step) {
      const std::filesystem::path file = dir.Write("cut.wrl", text.substr(0, n));
      Loaded loaded = Load(file);
      ExpectConsistent(loaded, seed.filename().string() + " cut at " + std::to_string(n));
    }
  }
}

TEST(VrmlRobustness, RandomByteChangesNeverCrash) {
  TempDir dir;
  std::uint32_t state = 12345;  // a local, seeded generator: the same mutations every run
  auto next = [&state] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  constexpr std::string_view kAlphabet = "{}[]\"#-.0e,\n DEF USE Joint Segment 1e309 \xff\x00";
  for (const std::filesystem::path& seed : FuzzSeeds()) {
    const std::string text = ReadText(seed);
    for (int trial = 0; trial < 60; ++trial) {
      std::string mutated = text;
      const int edits = 1 + static_cast<int>(next() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = next() % mutated.size();
        mutated[at] = kAlphabet[next() % kAlphabet.size()];
      }
      const std::filesystem::path file = dir.Write("mutated.wrl", mutated);
      Loaded loaded = Load(file);
      ExpectConsistent(loaded, seed.filename().string() + " trial " + std::to_string(trial));
    }
  }
}

TEST(VrmlRobustness, GapsInJointIdsAreClosedWithAWarning) {
  TempDir dir;
  const std::string prelude = ReadText(Vrml("prelude.wrl"));
  const std::filesystem::path file = dir.Write("gaps.wrl", prelude + R"(
DEF GAPS Humanoid { humanoidBody [
  DEF ROOT Joint { jointType "fixed" children [
    DEF A Joint { jointType "rotate" jointId 7 }
    DEF B Joint { jointType "rotate" jointId 2 }
    DEF F Joint { jointType "fixed" jointId 0 }
  ] }
] }
)");
  Loaded loaded = Load(file);
  ASSERT_TRUE(loaded.model) << Dump(loaded.sink);
  EXPECT_EQ(loaded.model->CoordinateNames(), (std::vector<std::string>{"B", "A"}));
  EXPECT_EQ(loaded.sink.warning_count(), 2u) << Dump(loaded.sink);  // F's jointId, the gaps
  EXPECT_EQ(CheckModelInvariants(*loaded.model), "");
}

TEST(VrmlRobustness, FeetFoundByNameWithoutForceSensors) {
  TempDir dir;
  const std::string prelude = ReadText(Vrml("prelude.wrl"));
  const std::filesystem::path file = dir.Write("feet.wrl", prelude + R"(
DEF FEET Humanoid { humanoidBody [
  DEF ROOT Joint { jointType "free" children [
    DEF HIP_A Joint { jointType "rotate" jointId 0 translation 0 0.1 -0.5 children [
      DEF FOOT_A Joint { jointType "rotate" jointId 1 children [
        Shape { geometry Box { size 0.2 0.1 0.02 } } ] } ] }
    DEF HIP_B Joint { jointType "rotate" jointId 2 translation 0 -0.1 -0.5 children [
      DEF FOOT_B Joint { jointType "rotate" jointId 3 children [
        Shape { geometry Box { size 0.2 0.1 0.02 } } ] } ] }
  ] }
] }
)");
  Loaded loaded = Load(file);
  ASSERT_TRUE(loaded.model) << Dump(loaded.sink);
  ASSERT_EQ(loaded.model->soles.size(), 2u);
  // No L/R in the names: the sides come from the feet's y at the zero configuration.
  EXPECT_EQ(loaded.model->FindSoleOnLink(loaded.model->FindLink("FOOT_A"))->name, "left");
  EXPECT_EQ(loaded.model->FindSoleOnLink(loaded.model->FindLink("FOOT_B"))->name, "right");
}

}  // namespace
}  // namespace zmpkit
