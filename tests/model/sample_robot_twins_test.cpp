// The sample robot zmpbot comes in three files: samples/robot/zmpbot.wrl (OpenHRP VRML97, the
// source of truth), zmpbot.urdf (+ the sole sidecar zmpbot.rsdf) and zmpbot.xml (MJCF). They are
// one robot: this test loads all three with zmpkit::LoadRobotModel and checks that they agree to
// 1e-9 in everything the ZMP computations use: masses, CoMs, inertias, the joint tree and q
// order, soles, sensor poses, and forward kinematics over random configurations.
//
// Links are matched by name (the three files use the VRML Joint names for links, URDF joints and
// MJCF bodies and joints); a loader that names VRML links after their Segments is still matched,
// through the joint name.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>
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

// The numbers of zmpbot, from samples/robot/README.md.
constexpr double kTotalMass = 36.6;          // [kg]
constexpr double kBaseHeight = 0.7;          // WAIST origin above the floor with q = 0 [m]
constexpr double kHipY = 0.09;               // hip joints at y = ±0.09 [m]
constexpr double kSensorHeight = 0.04;       // d: F/T sensor origin above the sole plane [m]
constexpr double kSoleLength = 0.22;         // [m], along x
constexpr double kSoleWidth = 0.12;          // [m], along y
constexpr double kSoleCentreAhead = 0.02;    // sole centre ahead of the ankle axis [m]

const std::vector<std::string> kJointOrder = {
    "LLEG_HIP_Y", "LLEG_HIP_R", "LLEG_HIP_P", "LLEG_KNEE_P", "LLEG_ANKLE_P", "LLEG_ANKLE_R",
    "RLEG_HIP_Y", "RLEG_HIP_R", "RLEG_HIP_P", "RLEG_KNEE_P", "RLEG_ANKLE_P", "RLEG_ANKLE_R"};

struct LoadedModel {
  std::string label;
  std::optional<RobotModel> model;
  std::string log;  // every diagnostic, formatted
  std::size_t problems{0};  // errors and warnings (notes are fine)
};

LoadedModel Load(const std::string& label, const std::string& file) {
  LoadedModel loaded{label, std::nullopt, {}};
  CollectingSink sink;
  loaded.model = LoadRobotModel(testing::Samples("robot/" + file), ModelLoadOptions{}, sink);
  for (const Diagnostic& d : sink.diagnostics()) loaded.log += Format(d) + "\n";
  loaded.problems = sink.error_count() + sink.warning_count();
  return loaded;
}

// The three twins, loaded once for the whole suite.
class SampleRobotTwinsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    models_ = new std::array<LoadedModel, 3>{Load("VRML", "zmpbot.wrl"), Load("URDF", "zmpbot.urdf"),
                                             Load("MJCF", "zmpbot.xml")};
  }
  static void TearDownTestSuite() {
    delete models_;
    models_ = nullptr;
  }

  // The VRML source of truth must load for any comparison; a twin that does not load fails every
  // test, which still compares the other twin.
  void SetUp() override {
    ASSERT_TRUE((*models_)[0].model.has_value()) << "VRML source of truth did not load:\n" << (*models_)[0].log;
  }

  static const RobotModel& Vrml() { return *(*models_)[0].model; }
  /// The URDF and MJCF twins that loaded, each to be compared against the VRML source of truth.
  static std::vector<const LoadedModel*> Twins() {
    std::vector<const LoadedModel*> twins;
    for (int k = 1; k < 3; ++k) {
      const LoadedModel& m = (*models_)[k];
      if (m.model) {
        twins.push_back(&m);
      } else {
        ADD_FAILURE() << m.label << " twin did not load:\n" << m.log;
      }
    }
    return twins;
  }
  static const std::array<LoadedModel, 3>& All() { return *models_; }

 private:
  static std::array<LoadedModel, 3>* models_;
};

std::array<LoadedModel, 3>* SampleRobotTwinsTest::models_ = nullptr;

/// The link of `other` that is `model.links[i]`: same link name, else same joint name; the roots
/// always match.
int MatchLink(const RobotModel& model, int i, const RobotModel& other) {
  if (i == 0) return 0;
  const Link& link = model.links[i];
  if (int j = other.FindLink(link.name); j >= 0) return j;
  return other.FindJoint(link.joint.name);
}

/// Link correspondence VRML -> twin; fails the test (returns empty) if any link has no match.
std::vector<int> LinkMap(const RobotModel& vrml, const LoadedModel& twin) {
  std::vector<int> map(vrml.links.size(), -1);
  for (int i = 0; i < static_cast<int>(vrml.links.size()); ++i) {
    map[i] = MatchLink(vrml, i, *twin.model);
    EXPECT_GE(map[i], 0) << twin.label << " has no link named " << vrml.links[i].name << " (joint "
                         << vrml.links[i].joint.name << ")";
    if (map[i] < 0) return {};
  }
  return map;
}

std::string Str(const Eigen::MatrixXd& m) {
  Eigen::IOFormat fmt(Eigen::FullPrecision, 0, " ", "; ", "", "", "[", "]");
  std::ostringstream out;
  out << m.format(fmt);
  return out.str();
}

::testing::AssertionResult Near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol = kTol) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << "shapes differ: " << Str(a) << " vs " << Str(b);
  }
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << Str(a) << " vs " << Str(b) << " (max |diff| " << err << ")";
}

::testing::AssertionResult NearPose(const RigidTransform& a, const RigidTransform& b) {
  if (auto r = Near(a.R, b.R); !r) return ::testing::AssertionFailure() << "R: " << r.message();
  if (auto r = Near(a.p, b.p); !r) return ::testing::AssertionFailure() << "p: " << r.message();
  return ::testing::AssertionSuccess();
}

/// A sole's polygon in world.
std::vector<Eigen::Vector3d> SolePolygonInWorld(const RobotModel& model, const KinematicsData& data,
                                                const Sole& sole) {
  const RigidTransform X_WF = CalcSolePose(model, data, sole);
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector2d& v : sole.polygon_F) points.push_back(X_WF * Eigen::Vector3d(v.x(), v.y(), 0.0));
  return points;
}

/// Same vertex sets (in any order, from any starting vertex) to `tol`.
::testing::AssertionResult SamePolygon(const std::vector<Eigen::Vector3d>& a,
                                       const std::vector<Eigen::Vector3d>& b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << a.size() << " vertices vs " << b.size();
  }
  for (const Eigen::Vector3d& p : a) {
    double best = INFINITY;
    for (const Eigen::Vector3d& q : b) best = std::min(best, (p - q).norm());
    if (best > kTol) {
      return ::testing::AssertionFailure()
             << "vertex " << Str(p.transpose()) << " has no counterpart (nearest at " << best << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

const Sole* SoleOnLinkNamed(const RobotModel& model, int link) {
  return link >= 0 ? model.FindSoleOnLink(link) : nullptr;
}

RigidTransform BaseAt(double height) { return RigidTransform::FromTranslation({0.0, 0.0, height}); }

// --- the files load and are well formed --------------------------------------------------------

TEST_F(SampleRobotTwinsTest, EachTwinLoadsCleanlyAndIsWellFormed) {
  const std::array<ModelFormat, 3> formats = {ModelFormat::kVrml, ModelFormat::kUrdf, ModelFormat::kMjcf};
  const std::array<std::string, 3> files = {"zmpbot.wrl", "zmpbot.urdf", "zmpbot.xml"};
  for (int k = 0; k < 3; ++k) {
    const LoadedModel& m = All()[k];
    SCOPED_TRACE(m.label);
    if (!m.model) {
      ADD_FAILURE() << m.label << " twin did not load:\n" << m.log;
      continue;
    }
    EXPECT_EQ(m.problems, 0u) << "the sample robot should load without errors or warnings:\n" << m.log;
    EXPECT_EQ(CheckModelInvariants(*m.model), "");
    EXPECT_TRUE(m.model->floating_base());
    CountingSink sink;
    EXPECT_EQ(DetectModelFormat(testing::Samples("robot/" + files[k]), sink), formats[k]);
  }
}

// --- the source of truth has the documented numbers --------------------------------------------

TEST_F(SampleRobotTwinsTest, VrmlHasTheDocumentedNumbers) {
  const RobotModel& model = Vrml();
  EXPECT_EQ(model.links.size(), 13u);
  EXPECT_EQ(model.nq(), 12);
  EXPECT_NEAR(model.TotalMass(), kTotalMass, kTol);
  EXPECT_EQ(model.CoordinateNames(), kJointOrder);
  EXPECT_TRUE(NearPose(DefaultBasePose(model), BaseAt(kBaseHeight)));

  const Sensor* lf = model.FindSensor("lfsensor");
  const Sensor* rf = model.FindSensor("rfsensor");
  ASSERT_NE(lf, nullptr);
  ASSERT_NE(rf, nullptr);
  EXPECT_EQ(lf->type, Sensor::Type::kForceTorque);
  EXPECT_EQ(rf->type, Sensor::Type::kForceTorque);
  EXPECT_EQ(lf->id, 0);
  EXPECT_EQ(rf->id, 1);
  EXPECT_EQ(lf->link, model.FindJoint("LLEG_ANKLE_R"));
  EXPECT_EQ(rf->link, model.FindJoint("RLEG_ANKLE_R"));
  ASSERT_EQ(model.soles.size(), 2u);

  // At the zero configuration with the base at its default height: soles on the floor, the
  // sensors d above them, every frame's axes along the world's.
  KinematicsData data = MakeKinematicsData(model);
  const std::vector<double> q(12, 0.0);
  CalcForwardKinematics(model, BaseAt(kBaseHeight), q, data);
  for (const auto& [sensor, side] : {std::pair{lf, 1.0}, std::pair{rf, -1.0}}) {
    SCOPED_TRACE(sensor->name);
    const RigidTransform X_WS = CalcSensorPose(model, data, *sensor);
    EXPECT_TRUE(NearPose(X_WS, RigidTransform::FromTranslation({0.0, side * kHipY, kSensorHeight})));
    const Sole* sole = model.FindSoleOnLink(sensor->link);
    ASSERT_NE(sole, nullptr);
    const RigidTransform X_WF = CalcSolePose(model, data, *sole);
    EXPECT_TRUE(Near(X_WF.R.col(2), Eigen::Vector3d::UnitZ())) << "sole normal";
    const std::vector<Eigen::Vector3d> expected = {
        {kSoleCentreAhead - kSoleLength / 2, side * kHipY - kSoleWidth / 2, 0.0},
        {kSoleCentreAhead + kSoleLength / 2, side * kHipY - kSoleWidth / 2, 0.0},
        {kSoleCentreAhead + kSoleLength / 2, side * kHipY + kSoleWidth / 2, 0.0},
        {kSoleCentreAhead - kSoleLength / 2, side * kHipY + kSoleWidth / 2, 0.0}};
    EXPECT_TRUE(SamePolygon(SolePolygonInWorld(model, data, *sole), expected));
  }
}

// --- the twins agree with the source of truth --------------------------------------------------

TEST_F(SampleRobotTwinsTest, TotalMassAndCoordinatesAgree) {
  for (const LoadedModel* twin : Twins()) {
    SCOPED_TRACE(twin->label);
    EXPECT_NEAR(twin->model->TotalMass(), Vrml().TotalMass(), kTol);
    EXPECT_EQ(twin->model->links.size(), Vrml().links.size());
    EXPECT_EQ(twin->model->nq(), Vrml().nq());
    EXPECT_EQ(twin->model->CoordinateNames(), Vrml().CoordinateNames());
  }
}

TEST_F(SampleRobotTwinsTest, EveryLinkHasTheSameMassPropertiesAndJoint) {
  const RobotModel& vrml = Vrml();
  for (const LoadedModel* twin : Twins()) {
    SCOPED_TRACE(twin->label);
    const RobotModel& other = *twin->model;
    const std::vector<int> map = LinkMap(vrml, *twin);
    ASSERT_FALSE(map.empty());
    for (int i = 0; i < static_cast<int>(vrml.links.size()); ++i) {
      const Link& a = vrml.links[i];
      const Link& b = other.links[map[i]];
      SCOPED_TRACE(a.name);
      EXPECT_NEAR(b.mass, a.mass, kTol);
      EXPECT_TRUE(Near(b.p_LLcom, a.p_LLcom)) << "CoM in the link frame";
      EXPECT_TRUE(Near(b.I_Lcom_L, a.I_Lcom_L)) << "inertia about the CoM";
      EXPECT_EQ(b.joint.type, a.joint.type);
      if (i == 0) continue;
      EXPECT_EQ(b.parent, map[a.parent]) << "parent";
      EXPECT_EQ(b.joint.q_index, a.joint.q_index);
      // The link frame in its parent at q = 0, and the joint axis in the parent frame: the same
      // whichever way a format splits them between X_PJ and X_JL.
      const RigidTransform X_PL_a = a.joint.X_PJ * a.joint.X_JL;
      const RigidTransform X_PL_b = b.joint.X_PJ * b.joint.X_JL;
      EXPECT_TRUE(NearPose(X_PL_b, X_PL_a)) << "link frame in parent at q = 0";
      EXPECT_TRUE(Near(b.joint.X_PJ.R * b.joint.axis_J, a.joint.X_PJ.R * a.joint.axis_J)) << "axis";
      EXPECT_NEAR(b.joint.lower, a.joint.lower, kTol);
      EXPECT_NEAR(b.joint.upper, a.joint.upper, kTol);
    }
  }
}

TEST_F(SampleRobotTwinsTest, SolesAndSensorsAgreeInWorldAtTheZeroConfiguration) {
  const RobotModel& vrml = Vrml();
  const std::vector<double> q(vrml.nq(), 0.0);
  KinematicsData data_a = MakeKinematicsData(vrml);
  CalcForwardKinematics(vrml, BaseAt(kBaseHeight), q, data_a);
  for (const LoadedModel* twin : Twins()) {
    SCOPED_TRACE(twin->label);
    const RobotModel& other = *twin->model;
    const std::vector<int> map = LinkMap(vrml, *twin);
    ASSERT_FALSE(map.empty());
    KinematicsData data_b = MakeKinematicsData(other);
    CalcForwardKinematics(other, BaseAt(kBaseHeight), q, data_b);

    EXPECT_EQ(other.soles.size(), vrml.soles.size());
    for (const Sole& sole_a : vrml.soles) {
      SCOPED_TRACE("sole on " + vrml.links[sole_a.link].name);
      const Sole* sole_b = SoleOnLinkNamed(other, map[sole_a.link]);
      ASSERT_NE(sole_b, nullptr) << twin->label << " has no sole on that link";
      EXPECT_TRUE(SamePolygon(SolePolygonInWorld(other, data_b, *sole_b),
                              SolePolygonInWorld(vrml, data_a, sole_a)))
          << "(" << twin->label << " sole from " << sole_b->origin << ", VRML from " << sole_a.origin << ")";
      EXPECT_TRUE(Near(CalcSolePose(other, data_b, *sole_b).R.col(2), CalcSolePose(vrml, data_a, sole_a).R.col(2)))
          << "sole normal";
    }

    for (const Sensor& sensor_a : vrml.sensors) {
      SCOPED_TRACE(sensor_a.name);
      const Sensor* sensor_b = other.FindSensor(sensor_a.name);
      ASSERT_NE(sensor_b, nullptr) << twin->label << " has no sensor " << sensor_a.name;
      EXPECT_EQ(sensor_b->type, sensor_a.type);
      EXPECT_EQ(sensor_b->link, map[sensor_a.link]);
      EXPECT_TRUE(NearPose(CalcSensorPose(other, data_b, *sensor_b), CalcSensorPose(vrml, data_a, sensor_a)));
    }
  }
  // Where the format carries it, the default base pose is the documented one (URDF has none).
  if (All()[2].model) {
    EXPECT_TRUE(NearPose(DefaultBasePose(*All()[2].model), BaseAt(kBaseHeight))) << "MJCF";
  }
}

TEST_F(SampleRobotTwinsTest, ForwardKinematicsAgreesOverRandomConfigurations) {
  const RobotModel& vrml = Vrml();
  const int nq = vrml.nq();
  std::mt19937 rng(20240613);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);

  struct Twin {
    const LoadedModel* loaded;
    std::vector<int> map;
    KinematicsData data;
  };
  std::vector<Twin> twins;
  for (const LoadedModel* twin : Twins()) {
    std::vector<int> map = LinkMap(vrml, *twin);
    ASSERT_FALSE(map.empty()) << twin->label;
    twins.push_back({twin, std::move(map), MakeKinematicsData(*twin->model)});
  }
  KinematicsData data_a = MakeKinematicsData(vrml);

  for (int trial = 0; trial < 100; ++trial) {
    // A random base pose and joint positions within the limits (within ±1 rad where unlimited).
    const Eigen::Quaterniond quat_WB =
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    const RigidTransform X_WB{quat_WB.toRotationMatrix(),
                              Eigen::Vector3d(unit(rng), unit(rng), kBaseHeight + 0.2 * unit(rng))};
    std::vector<double> q(nq);
    for (int k = 0; k < nq; ++k) {
      const Joint& joint = vrml.links[vrml.LinkOfCoordinate(k)].joint;
      const double lo = std::isnan(joint.lower) ? -1.0 : joint.lower;
      const double hi = std::isnan(joint.upper) ? 1.0 : joint.upper;
      q[k] = lo + (hi - lo) * 0.5 * (unit(rng) + 1.0);
    }
    CalcForwardKinematics(vrml, X_WB, q, data_a);

    for (Twin& twin : twins) {
      const RobotModel& other = *twin.loaded->model;
      SCOPED_TRACE(twin.loaded->label + ", configuration " + std::to_string(trial));
      CalcForwardKinematics(other, X_WB, q, twin.data);
      ASSERT_TRUE(Near(twin.data.p_WCom, data_a.p_WCom)) << "whole-body CoM";
      EXPECT_NEAR(twin.data.total_mass, data_a.total_mass, kTol);
      for (std::size_t i = 0; i < vrml.links.size(); ++i) {
        const int j = twin.map[i];
        ASSERT_TRUE(NearPose(twin.data.X_WL[j], data_a.X_WL[i])) << vrml.links[i].name << " frame";
        ASSERT_TRUE(Near(twin.data.p_WLcom[j], data_a.p_WLcom[i])) << vrml.links[i].name << " CoM";
      }
      for (const Sensor& sensor_a : vrml.sensors) {
        const Sensor* sensor_b = other.FindSensor(sensor_a.name);
        ASSERT_NE(sensor_b, nullptr) << sensor_a.name;
        ASSERT_TRUE(NearPose(CalcSensorPose(other, twin.data, *sensor_b), CalcSensorPose(vrml, data_a, sensor_a)))
            << sensor_a.name;
      }
      for (const Sole& sole_a : vrml.soles) {
        const Sole* sole_b = SoleOnLinkNamed(other, twin.map[sole_a.link]);
        ASSERT_NE(sole_b, nullptr);
        ASSERT_TRUE(SamePolygon(SolePolygonInWorld(other, twin.data, *sole_b),
                                SolePolygonInWorld(vrml, data_a, sole_a)))
            << "sole on " << vrml.links[sole_a.link].name;
      }
    }
  }
}

}  // namespace
}  // namespace zmpkit
