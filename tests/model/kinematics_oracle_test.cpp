// MuJoCo as the oracle for zmpkit's kinematics: for URDF and MJCF models, every link frame
// (position and orientation, matched to MuJoCo's bodies by name) and the whole-body CoM from
// CalcForwardKinematics equal mj_kinematics / mj_comPos (xpos, xmat, subtree_com[0]) within
// 1e-9 over 1000 random seeded configurations; masses are compared link by link.
//
// URDF models go to MuJoCo through its own URDF import, on a temporary copy: visual and collision
// elements stripped (their meshes may be absent), and <compiler fusestatic="false"> so that the
// root link stays a body with its mass (by default MuJoCo fuses it into the world, and JVRC-1
// compiles to 52.4 kg instead of 62.4), and balanceinertia so that MuJoCo accepts inertias that
// break the triangle inequality (masses and CoMs are unchanged). MuJoCo welds the URDF root at
// the world origin, so its poses are base-relative: for a floating-base model they are mapped
// to world by the same random base pose X_WB that zmpkit is given. MJCF models with a free joint
// get the base pose through qpos directly.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "support/test_paths.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

using ::zmpkit::testing::TestData;

constexpr double kTol = 1e-9;  // [m] and rotation-matrix entries
constexpr int kSamples = 1000;

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;

std::string AllDiagnostics(const CollectingSink& sink) {
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += Format(d) + "\n";
  return text;
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Removes every <tag ...>...</tag> element (and self-closing <tag .../>) from an XML text.
std::string StripElements(std::string text, const std::string& tag) {
  for (std::size_t at = text.find("<" + tag); at != std::string::npos; at = text.find("<" + tag, at)) {
    const char next = text[at + tag.size() + 1];
    if (next != ' ' && next != '>' && next != '/' && next != '\n' && next != '\t') {
      at += tag.size() + 1;
      continue;
    }
    const std::size_t open_end = text.find('>', at);
    std::size_t end;
    if (text[open_end - 1] == '/') {
      end = open_end + 1;
    } else {
      end = text.find("</" + tag + ">", open_end) + tag.size() + 3;
    }
    text.erase(at, end - at);
  }
  return text;
}

// The URDF as MuJoCo should see it (see the file comment), written to the temp directory.
std::filesystem::path OracleUrdfCopy(const std::filesystem::path& urdf) {
  std::string text = StripElements(StripElements(ReadText(urdf), "visual"), "collision");
  const std::size_t robot = text.find("<robot");
  const std::size_t robot_end = text.find('>', robot);
  text.insert(robot_end + 1,
              "\n  <mujoco><compiler fusestatic=\"false\" balanceinertia=\"true\" discardvisual=\"true\"/></mujoco>\n");
  const auto path = std::filesystem::temp_directory_path() /
                    ("zmpkit_oracle_" + std::to_string(::getpid()) + "_" + urdf.filename().string());
  std::ofstream(path) << text;
  return path;
}

MjModelPtr LoadWithMujoco(const std::filesystem::path& path) {
  char error[1000] = "";
  MjModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  EXPECT_TRUE(m) << path << ": " << error;
  return m;
}

struct OracleErrors {
  double position{0.0};  // max |p_zmpkit - p_mujoco| over links and samples [m]
  double rotation{0.0};  // max |R_zmpkit - R_mujoco| entry
  double com{0.0};       // max |CoM_zmpkit - CoM_mujoco| [m]
  int links_compared{0};
};

// `base_relative`: MuJoCo's root is welded at the world origin (URDF import) while zmpkit's
// floats: MuJoCo's poses are mapped to world by X_WB.
OracleErrors RunOracle(const std::string& label, const RobotModel& model, const mjModel* m, bool base_relative) {
  OracleErrors errors;
  std::vector<std::pair<int, int>> link_body;  // zmpkit link, MuJoCo body
  for (int i = 0; i < static_cast<int>(model.links.size()); ++i) {
    const std::string& name = model.links[static_cast<std::size_t>(i)].name;
    const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (b <= 0) {
      // MJCF chains' intermediate links and a "world" placeholder have no body; they are massless.
      EXPECT_EQ(model.links[static_cast<std::size_t>(i)].mass, 0.0) << label << ": " << name << " has no MuJoCo body";
      continue;
    }
    link_body.emplace_back(i, b);
    EXPECT_NEAR(model.links[static_cast<std::size_t>(i)].mass, m->body_mass[b], 1e-12) << label << ": " << name;
  }
  errors.links_compared = static_cast<int>(link_body.size());
  if (link_body.empty()) {
    ADD_FAILURE() << label << ": no link matches a MuJoCo body";
    return errors;
  }
  // The robot is the subtree of one top-level body (MJCF scenery bodies beside it are not).
  const int top = m->body_rootid[link_body.front().second];
  for (const auto& [i, b] : link_body) EXPECT_EQ(m->body_rootid[b], top) << label;
  EXPECT_NEAR(model.TotalMass(), m->body_subtreemass[top], 1e-12) << label;
  std::vector<int> q_to_qpos(static_cast<std::size_t>(model.nq()), -1);
  for (const Link& link : model.links) {
    if (link.joint.q_index < 0) continue;
    const int j = mj_name2id(m, mjOBJ_JOINT, link.joint.name.c_str());
    EXPECT_GE(j, 0) << label << ": joint " << link.joint.name;
    if (j < 0) return errors;
    q_to_qpos[static_cast<std::size_t>(link.joint.q_index)] = m->jnt_qposadr[j];
  }
  int free_qpos = -1;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) free_qpos = m->jnt_qposadr[j];
  }
  EXPECT_EQ(free_qpos >= 0, model.floating_base() && !base_relative) << label;

  std::unique_ptr<mjData, MjDataDeleter> d(mj_makeData(m));
  KinematicsData data = MakeKinematicsData(model);
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> gauss;
  std::vector<double> q(static_cast<std::size_t>(model.nq()));
  for (int s = 0; s < kSamples; ++s) {
    for (const Link& link : model.links) {
      if (link.joint.q_index < 0) continue;
      const double lo = std::isfinite(link.joint.lower) ? link.joint.lower : -std::numbers::pi;
      const double hi = std::isfinite(link.joint.upper) ? link.joint.upper : std::numbers::pi;
      q[static_cast<std::size_t>(link.joint.q_index)] = lo + (hi - lo) * (unit(rng) + 1.0) / 2.0;
    }
    RigidTransform X_WB = DefaultBasePose(model);
    if (model.floating_base()) {
      const Eigen::Quaterniond quat_WB =
          Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
      X_WB = {quat_WB.toRotationMatrix(), Eigen::Vector3d(unit(rng), unit(rng), unit(rng))};
    }
    mju_copy(d->qpos, m->qpos0, m->nq);
    for (std::size_t k = 0; k < q.size(); ++k) d->qpos[q_to_qpos[k]] = q[k];
    if (free_qpos >= 0) {
      const Eigen::Quaterniond quat_WB(X_WB.R);
      mjtNum* free = d->qpos + free_qpos;
      free[0] = X_WB.p.x();
      free[1] = X_WB.p.y();
      free[2] = X_WB.p.z();
      free[3] = quat_WB.w();
      free[4] = quat_WB.x();
      free[5] = quat_WB.y();
      free[6] = quat_WB.z();
    }
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    CalcForwardKinematics(model, X_WB, q, data);

    const RigidTransform X_map = base_relative && model.floating_base() ? X_WB : RigidTransform::Identity();
    for (const auto& [i, b] : link_body) {
      const Eigen::Vector3d p_mj = X_map * Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
      const Eigen::Matrix3d R_mj =
          X_map.R * Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
      const RigidTransform& X_WL = data.X_WL[static_cast<std::size_t>(i)];
      errors.position = std::max(errors.position, (X_WL.p - p_mj).norm());
      errors.rotation = std::max(errors.rotation, (X_WL.R - R_mj).cwiseAbs().maxCoeff());
    }
    const mjtNum* c = d->subtree_com + 3 * top;  // subtree_com[0] (whole model) when there is no scenery
    const Eigen::Vector3d com_mj = X_map * Eigen::Vector3d(c[0], c[1], c[2]);
    errors.com = std::max(errors.com, (data.p_WCom - com_mj).norm());
  }
  std::printf("[oracle] %-28s %3d links x %d samples: max |dp| = %.3g m, max |dR| = %.3g, max |dCoM| = %.3g m\n",
              label.c_str(), errors.links_compared, kSamples, errors.position, errors.rotation, errors.com);
  ::testing::Test::RecordProperty(label + "_max_position_error", std::to_string(errors.position));
  ::testing::Test::RecordProperty(label + "_max_com_error", std::to_string(errors.com));
  EXPECT_LT(errors.position, kTol) << label;
  EXPECT_LT(errors.rotation, kTol) << label;
  EXPECT_LT(errors.com, kTol) << label;
  EXPECT_GT(errors.links_compared, 0) << label;
  return errors;
}

void CheckUrdf(const std::string& label, const std::filesystem::path& urdf, int expected_links) {
  CollectingSink sink;
  const auto model = LoadUrdfModel(urdf, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  const auto copy = OracleUrdfCopy(urdf);
  const MjModelPtr m = LoadWithMujoco(copy);
  std::filesystem::remove(copy);
  ASSERT_TRUE(m);
  const OracleErrors errors = RunOracle(label, *model, m.get(), /*base_relative=*/true);
  EXPECT_EQ(errors.links_compared, expected_links) << label << ": every link has its MuJoCo body";
}

void CheckMjcf(const std::string& label, const std::filesystem::path& mjcf, int expected_links) {
  CollectingSink sink;
  const auto model = LoadMjcfModel(mjcf, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  const MjModelPtr m = LoadWithMujoco(mjcf);
  ASSERT_TRUE(m);
  const OracleErrors errors = RunOracle(label, *model, m.get(), /*base_relative=*/false);
  EXPECT_EQ(errors.links_compared, expected_links) << label;
}

TEST(KinematicsOracle, Jvrc1Urdf) {
  ZMPKIT_SHARED_DATA_OR_SKIP(urdf, "jvrc1/jvrc1.urdf");
  CheckUrdf("jvrc1.urdf", urdf, 60);
}

TEST(KinematicsOracle, SmallBipedUrdf) {
  CheckUrdf("small_biped.urdf", TestData("models/urdf/zmpkit_test_description/urdf/small_biped.urdf"), 10);
}

TEST(KinematicsOracle, TriangleInertiaUrdf) {
  CheckUrdf("triangle_inertia.urdf", TestData("models/urdf/triangle_inertia.urdf"), 2);
}

// The MuJoCo quirk zmpkit's URDF loader does not share: MuJoCo refuses an inertia that breaks the
// triangle inequality unless told to balance it.
TEST(KinematicsOracle, MujocoRefusesTheTriangleInertiaThatZmpkitReads) {
  const auto urdf = TestData("models/urdf/triangle_inertia.urdf");
  char error[1000] = "";
  MjModelPtr m(mj_loadXML(urdf.c_str(), nullptr, error, sizeof error));
  EXPECT_FALSE(m);
  EXPECT_NE(std::string(error).find("A + B >= C"), std::string::npos) << error;
  CollectingSink sink;
  EXPECT_TRUE(LoadUrdfModel(urdf, {}, sink)) << AllDiagnostics(sink);
}

TEST(KinematicsOracle, FixedBaseUrdf) {
  CheckUrdf("world_fixed.urdf", TestData("models/urdf/world_fixed.urdf"), 2);
}

TEST(KinematicsOracle, SmallBipedMjcf) {
  CheckMjcf("small_biped.xml", TestData("models/mjcf/small_biped.xml"), 10);
}

TEST(KinematicsOracle, FixedArmMjcf) {
  CheckMjcf("fixed_arm.xml", TestData("models/mjcf/fixed_arm.xml"), 3);
}

TEST(KinematicsOracle, HingeTopMjcf) {
  CheckMjcf("hinge_top.xml", TestData("models/mjcf/hinge_top.xml"), 3);
}

}  // namespace
}  // namespace zmpkit
