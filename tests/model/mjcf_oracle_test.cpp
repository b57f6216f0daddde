// MuJoCo 2.2.2 as the oracle of zmpkit's own MJCF reader, on every MJCF file it compiles: the
// sample robot, the committed fixtures, and the 2.2.2 twins of the MuJoCo 3.x fixtures (the
// same model with the 3.x-only attributes taken out and the absent meshes replaced by massless
// boxes). Per body: mass, centre of mass and inertia tensor equal MuJoCo's (body_mass,
// body_ipos, the principal moments body_inertia) within 1e-9 relative, the inertia tensors
// within 1e-7 (MuJoCo's principal axes are converged to about 1e-8); the whole-body CoM at
// qpos0 within 1e-9 relative; every link frame equals mj_kinematics' xpos/xmat within 1e-12 m
// (and 1e-12 per rotation entry) over 1000 random seeded configurations. A ball joint's three
// hinges (x, y, z) go to MuJoCo as the quaternion of Rx * Ry * Rz.

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "support/test_paths.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

using ::zmpkit::testing::Samples;
using ::zmpkit::testing::TestData;

constexpr double kFrameTol = 1e-12;     // [m], rotation-matrix entries
constexpr double kRelativeTol = 1e-9;   // masses, CoMs, principal moments of inertia
constexpr double kAxesTol = 1e-7;       // inertia tensors (see the principal axes below)
constexpr int kSamples = 1000;

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::string AllDiagnostics(const CollectingSink& sink) {
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += Format(d) + "\n";
  return text;
}

double Relative(double a, double b) { return std::abs(a - b) / std::max(1.0, std::max(std::abs(a), std::abs(b))); }

// Where a zmpkit coordinate goes in MuJoCo's qpos: a hinge or slide's address, or a ball's
// quaternion address and which of its three hinges (0 = x, 1 = y, 2 = z).
struct QposTarget {
  int adr{-1};
  int ball_axis{-1};
};

struct OracleCase {
  const char* label;
  std::filesystem::path ours;    // the file zmpkit reads
  std::filesystem::path oracle;  // the file MuJoCo 2.2.2 reads (the same, or its twin)
  int bodies;                    // MuJoCo bodies that must match a link
};

void RunOracle(const OracleCase& c) {
  CollectingSink sink;
  const auto model = LoadMjcfModel(c.ours, {}, sink);
  ASSERT_TRUE(model) << AllDiagnostics(sink);
  EXPECT_EQ(CheckModelInvariants(*model), "");
  char error[1000] = "";
  std::unique_ptr<mjModel, MjModelDeleter> m(mj_loadXML(c.oracle.c_str(), nullptr, error, sizeof error));
  ASSERT_TRUE(m) << c.oracle << ": " << error;

  // Mass properties, body by body.
  std::vector<std::pair<int, int>> link_body;
  for (int i = 0; i < static_cast<int>(model->links.size()); ++i) {
    const Link& link = model->links[static_cast<std::size_t>(i)];
    const int b = mj_name2id(m.get(), mjOBJ_BODY, link.name.c_str());
    if (b <= 0) {
      EXPECT_EQ(link.mass, 0.0) << c.label << ": " << link.name << " has no MuJoCo body and a mass";
      continue;
    }
    link_body.emplace_back(i, b);
    EXPECT_LT(Relative(link.mass, m->body_mass[b]), kRelativeTol) << c.label << ": " << link.name;
    const Eigen::Vector3d ipos(m->body_ipos[3 * b], m->body_ipos[3 * b + 1], m->body_ipos[3 * b + 2]);
    EXPECT_LT((link.p_LLcom - ipos).norm() / std::max(1.0, ipos.norm()), kRelativeTol)
        << c.label << ": " << link.name << " CoM " << link.p_LLcom.transpose() << " vs " << ipos.transpose();
    const mjtNum* q = m->body_iquat + 4 * b;
    const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    const Eigen::Matrix3d I_mj =
        R * Eigen::Vector3d(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]).asDiagonal() *
        R.transpose();
    // The principal moments to 1e-9; the tensor to 1e-7 only: MuJoCo's principal axes
    // (body_iquat, from its iterative mju_eig3) are converged to about 1e-8.
    Eigen::Vector3d moments_mj(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]);
    std::sort(moments_mj.data(), moments_mj.data() + 3);
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(link.I_Lcom_L).eigenvalues();
    EXPECT_LT((moments - moments_mj).norm() / std::max(1e-300, moments_mj.norm()), kRelativeTol)
        << c.label << ": " << link.name << " " << moments.transpose() << " vs " << moments_mj.transpose();
    EXPECT_LT((link.I_Lcom_L - I_mj).norm() / std::max(1e-300, I_mj.norm()), kAxesTol)
        << c.label << ": " << link.name << "\n" << link.I_Lcom_L << "\nvs\n" << I_mj;
  }
  EXPECT_EQ(static_cast<int>(link_body.size()), c.bodies) << c.label;
  ASSERT_FALSE(link_body.empty());
  const int top = m->body_rootid[link_body.front().second];
  EXPECT_LT(Relative(model->TotalMass(), m->body_subtreemass[top]), kRelativeTol) << c.label;

  // zmpkit's coordinates in qpos.
  std::vector<QposTarget> target(static_cast<std::size_t>(model->nq()));
  for (const Link& link : model->links) {
    if (link.joint.q_index < 0) continue;
    QposTarget& t = target[static_cast<std::size_t>(link.joint.q_index)];
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, link.joint.name.c_str());
    if (j >= 0) {
      t.adr = m->jnt_qposadr[j];
      continue;
    }
    const std::string& name = link.joint.name;
    const std::string ball = name.substr(0, name.size() - 2);
    const int jb = name.size() > 2 ? mj_name2id(m.get(), mjOBJ_JOINT, ball.c_str()) : -1;
    ASSERT_GE(jb, 0) << c.label << ": joint " << name << " is not in MuJoCo's model";
    ASSERT_EQ(m->jnt_type[jb], mjJNT_BALL) << name;
    t.adr = m->jnt_qposadr[jb];
    t.ball_axis = std::string_view("xyz").find(name.back());
  }
  int free_qpos = -1;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) free_qpos = m->jnt_qposadr[j];
  }
  EXPECT_EQ(free_qpos >= 0, model->floating_base()) << c.label;

  std::unique_ptr<mjData, MjDataDeleter> d(mj_makeData(m.get()));
  KinematicsData data = MakeKinematicsData(*model);
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> gauss;
  std::vector<double> q(target.size());
  double max_dp = 0.0;
  double max_dR = 0.0;
  for (int s = 0; s <= kSamples; ++s) {
    // Sample 0 is qpos0 (each hinge and slide at its ref, balls at identity, the base as in the file).
    RigidTransform X_WB = DefaultBasePose(*model);
    for (const Link& link : model->links) {
      if (link.joint.q_index < 0) continue;
      const QposTarget& t = target[static_cast<std::size_t>(link.joint.q_index)];
      double value = t.ball_axis >= 0 ? 0.0 : m->qpos0[t.adr];
      if (s > 0) {
        const double lo = std::isfinite(link.joint.lower) ? link.joint.lower : -std::numbers::pi;
        const double hi = std::isfinite(link.joint.upper) ? link.joint.upper : std::numbers::pi;
        value = lo + (hi - lo) * (unit(rng) + 1.0) / 2.0;
      }
      q[static_cast<std::size_t>(link.joint.q_index)] = value;
    }
    if (model->floating_base() && s > 0) {
      X_WB = {Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized().toRotationMatrix(),
              Eigen::Vector3d(unit(rng), unit(rng), unit(rng))};
    }
    mju_copy(d->qpos, m->qpos0, m->nq);
    std::map<int, Eigen::Quaterniond> balls;
    for (std::size_t k = 0; k < q.size(); ++k) {
      const QposTarget& t = target[k];
      if (t.ball_axis < 0) {
        d->qpos[t.adr] = q[k];
        continue;
      }
      auto [it, inserted] = balls.try_emplace(t.adr, Eigen::Quaterniond::Identity());
      it->second = it->second * Eigen::Quaterniond(Eigen::AngleAxisd(q[k], Eigen::Vector3d::Unit(t.ball_axis)));
    }
    for (const auto& [adr, quat] : balls) {
      d->qpos[adr] = quat.w();
      d->qpos[adr + 1] = quat.x();
      d->qpos[adr + 2] = quat.y();
      d->qpos[adr + 3] = quat.z();
    }
    if (free_qpos >= 0) {
      const Eigen::Quaterniond quat(X_WB.R);
      mjtNum* free = d->qpos + free_qpos;
      free[0] = X_WB.p.x();
      free[1] = X_WB.p.y();
      free[2] = X_WB.p.z();
      free[3] = quat.w();
      free[4] = quat.x();
      free[5] = quat.y();
      free[6] = quat.z();
    }
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    CalcForwardKinematics(*model, X_WB, q, data);
    for (const auto& [i, b] : link_body) {
      const Eigen::Vector3d p_mj(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
      const Eigen::Matrix3d R_mj = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
      const RigidTransform& X_WL = data.X_WL[static_cast<std::size_t>(i)];
      max_dp = std::max(max_dp, (X_WL.p - p_mj).norm());
      max_dR = std::max(max_dR, (X_WL.R - R_mj).cwiseAbs().maxCoeff());
    }
    if (s == 0) {
      const mjtNum* com = d->subtree_com + 3 * top;
      const Eigen::Vector3d com_mj(com[0], com[1], com[2]);
      EXPECT_LT((data.p_WCom - com_mj).norm() / std::max(1.0, com_mj.norm()), kRelativeTol)
          << c.label << ": CoM at qpos0 " << data.p_WCom.transpose() << " vs " << com_mj.transpose();
    }
  }
  std::printf("[mjcf oracle] %-26s %3zu bodies x %d configurations: max |dp| = %.3g m, max |dR| = %.3g\n", c.label,
              link_body.size(), kSamples, max_dp, max_dR);
  EXPECT_LT(max_dp, kFrameTol) << c.label;
  EXPECT_LT(max_dR, kFrameTol) << c.label;
}

class MjcfOracle : public ::testing::TestWithParam<OracleCase> {};

TEST_P(MjcfOracle, MassesComsAndFramesEqualMujocos) { RunOracle(GetParam()); }

OracleCase Same(const char* label, const std::filesystem::path& path, int bodies) { return {label, path, path, bodies}; }

INSTANTIATE_TEST_SUITE_P(
    Files, MjcfOracle,
    ::testing::Values(Same("zmpbot", Samples("robot/zmpbot.xml"), 13),
                      Same("small_biped", TestData("models/mjcf/small_biped.xml"), 10),
                      Same("fixed_arm", TestData("models/mjcf/fixed_arm.xml"), 3),
                      Same("hinge_top", TestData("models/mjcf/hinge_top.xml"), 3),
                      Same("features", TestData("models/mjcf/features.xml"), 6),
                      Same("compiler_options", TestData("models/mjcf/compiler_options.xml"), 3),
                      OracleCase{"menagerie_like", TestData("models/mjcf/menagerie_like.xml"),
                                 TestData("models/mjcf/menagerie_like_twin.xml"), 7}),
    [](const ::testing::TestParamInfo<OracleCase>& param_info) { return std::string(param_info.param.label); });

}  // namespace
}  // namespace zmpkit
