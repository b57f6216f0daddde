// The four-sample kinematics of the analysis (lib/analysis/kinematics_lanes.h) against the scalar
// forward pass, velocities and momentum of zmpkit/model/kinematics.h, one sample at a time, on random trees
// (every kind of joint, rotated joint frames, joint-to-link offsets, full inertias), with a free
// root and with a fixed one.

#include "analysis/kinematics_lanes.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "support/random_tree.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/model/kinematics.h"

namespace zmpkit {
namespace {

constexpr std::size_t kLanes = KinematicsLanes::kLanes;
constexpr double kTol = 1e-12;

// Four samples' inputs, laid out as KinematicsLanes reads them (one quantity per row, a lane per sample).
struct LaneInputs {
  std::size_t nq;
  std::vector<double> q, cos_q, sin_q, rates, base;
  explicit LaneInputs(std::size_t coordinates)
      : nq(coordinates), q(nq * kLanes), cos_q(nq * kLanes), sin_q(nq * kLanes), rates(2 * nq * kLanes),
        base(KinematicsLanes::kBaseRows * kLanes) {}
  LaneRows Rows(const std::vector<double>& v) const { return {v.data(), kLanes}; }
};

// The scalar kinematics of one sample: the poses, and for each of two sets of base velocities and
// joint rates the links' angular momentum about the whole-body CoM (CalcMomentum), split into the
// spin Σ R I Rᵀ ω summed here and the orbital rest.
struct ScalarSample {
  KinematicsData data;
  Eigen::Vector3d spin[2];
  Eigen::Vector3d orbital[2];
};

ScalarSample Scalar(const RobotModel& model, const RigidTransform& X_WB, const std::vector<double>& q,
                    const Eigen::Vector3d w_WB[2], const Eigen::Vector3d v_WB[2], const std::vector<double> rates[2]) {
  ScalarSample sample{MakeKinematicsData(model), {}, {}};
  CalcForwardKinematics(model, X_WB, q, sample.data);
  for (int set = 0; set < 2; ++set) {
    CalcLinkVelocities(model, {v_WB[set], w_WB[set], rates[set]}, sample.data);
    sample.spin[set].setZero();
    for (std::size_t i = 0; i < model.links.size(); ++i) {
      const Eigen::Matrix3d& R = sample.data.X_WL[i].R;
      sample.spin[set] += R * model.links[i].I_Lcom_L * R.transpose() * sample.data.w_WL_W[i];
    }
    sample.orbital[set] = CalcMomentum(model, sample.data, sample.data.p_WCom).angular_W - sample.spin[set];
  }
  return sample;
}

// `links` random links, some massless, a sensor on each of the last two links.
RobotModel RandomModel(std::mt19937& rng, int links, bool free_root) {
  RobotModel model = testing::RandomTree(rng, links);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  if (!free_root) {
    model.links[0].joint.type = JointType::kFixed;
    model.links[0].joint.X_PJ = {RpyToRotation(u(rng), u(rng), u(rng)), {u(rng), u(rng), u(rng)}};
  }
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    if (i % 4 != 3) continue;
    model.links[i].mass = 0.0;  // massless, and so without inertia
    model.links[i].I_Lcom_L.setZero();
  }
  for (int f = 0; f < 2; ++f) {
    const int link = static_cast<int>(model.links.size()) - 1 - f;
    model.sensors.push_back({"s" + std::to_string(f), Sensor::Type::kForceTorque, -1, link,
                             {RpyToRotation(u(rng), u(rng), u(rng)), {u(rng), u(rng), u(rng)}}, "", ""});
  }
  return model;
}

void ExpectLanes(const double* lanes, std::size_t lane, const double* expected, int rows, const std::string& what) {
  for (int r = 0; r < rows; ++r) {
    EXPECT_NEAR(lanes[static_cast<std::size_t>(r) * kLanes + lane], expected[r], kTol) << what << " row " << r << " lane " << lane;
  }
}

void ExpectMatrix(const double* lanes, std::size_t lane, const Eigen::Matrix3d& R, const std::string& what) {
  double rows[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows[3 * r + c] = R(r, c);
  ExpectLanes(lanes, lane, rows, 9, what);
}

constexpr double kDt = 0.002;

// Σ m r(k − 1) × r(k) / dt, r the links' CoMs from the whole body's: the raw orbital momentum
// between two samples; and Σ m |r(k − 1)| |r(k)| / dt, the size of its terms, which sets its
// rounding error (the random samples are far apart: large terms that cancel).
struct OrbitalBetweenSamples {
  Eigen::Vector3d sum{Eigen::Vector3d::Zero()};
  double term_scale{0.0};
};
OrbitalBetweenSamples OrbitalBetween(const RobotModel& model, const KinematicsData& before, const KinematicsData& at) {
  OrbitalBetweenSamples o;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Eigen::Vector3d r_before = before.p_WLcom[i] - before.p_WCom, r = at.p_WLcom[i] - at.p_WCom;
    o.sum += model.links[i].mass * r_before.cross(r) / kDt;
    o.term_scale += model.links[i].mass * r_before.norm() * r.norm() / kDt;
  }
  return o;
}

// Four random samples' inputs, and each sample's scalar kinematics.
std::vector<ScalarSample> RandomSamples(const RobotModel& model, bool free_root, std::mt19937& rng, LaneInputs& in) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const auto nq = static_cast<std::size_t>(model.nq());
  std::vector<ScalarSample> expected;
  for (std::size_t l = 0; l < kLanes; ++l) {
    std::vector<double> q(nq), rates[2] = {std::vector<double>(nq), std::vector<double>(nq)};
    for (std::size_t i = 0; i < nq; ++i) {
      q[i] = u(rng);
      in.q[i * kLanes + l] = q[i];
      in.cos_q[i * kLanes + l] = std::cos(q[i]);
      in.sin_q[i * kLanes + l] = std::sin(q[i]);
      for (int set = 0; set < 2; ++set) {
        rates[set][i] = u(rng);
        in.rates[(set * nq + i) * kLanes + l] = rates[set][i];
      }
    }
    const RigidTransform X_WB{RpyToRotation(u(rng), u(rng) / 2, u(rng)), {u(rng), u(rng), u(rng)}};
    // A fixed root ignores the base's velocities: the lanes get them anyway, the scalar pass zero.
    // The raw set has no linear velocity (KinematicsLanes::kBaseRows).
    Eigen::Vector3d w_WB[2], v_WB[2];
    for (int set = 0; set < 2; ++set) {
      w_WB[set] = Eigen::Vector3d(u(rng), u(rng), u(rng));
      v_WB[set] = set == 0 ? Eigen::Vector3d(u(rng), u(rng), u(rng)) : Eigen::Vector3d::Zero();
    }
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) in.base[static_cast<std::size_t>(3 * r + c) * kLanes + l] = X_WB.R(r, c);
      in.base[static_cast<std::size_t>(9 + r) * kLanes + l] = X_WB.p(r);
      in.base[static_cast<std::size_t>(12 + r) * kLanes + l] = w_WB[0](r);
      in.base[static_cast<std::size_t>(15 + r) * kLanes + l] = v_WB[0](r);
      in.base[static_cast<std::size_t>(18 + r) * kLanes + l] = w_WB[1](r);
    }
    if (!free_root) {
      for (int set = 0; set < 2; ++set) w_WB[set].setZero(), v_WB[set].setZero();
    }
    expected.push_back(Scalar(model, X_WB, q, w_WB, v_WB, rates));
  }
  return expected;
}

void CheckRandomTrees(bool free_root) {
  std::mt19937 rng(free_root ? 7 : 8);
  for (int trial = 0; trial < 30; ++trial) {
    const RobotModel model = RandomModel(rng, 14, free_root);
    const auto nq = static_cast<std::size_t>(model.nq());
    KinematicsLanes lanes(model, {0, 1}, kDt);
    // Two calls: the second's first lane pairs with the first's last for the raw orbital momentum.
    const ScalarSample* last_of_call_before = nullptr;
    std::vector<ScalarSample> expected_before;
    for (int call = 0; call < 2; ++call) {
      LaneInputs in(nq);
      std::vector<ScalarSample> expected = RandomSamples(model, free_root, rng, in);
      std::vector<double> out(lanes.output_rows() * kLanes);
      lanes.Compute(in.Rows(in.q), in.Rows(in.cos_q), in.Rows(in.sin_q), in.Rows(in.rates), in.Rows(in.base), {out.data(), kLanes});
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " call " << call << (free_root ? " (free root)" : " (fixed root)"));
      for (std::size_t l = 0; l < kLanes; ++l) {
        const KinematicsData& data = expected[l].data;
        ExpectLanes(out.data() + lanes.com_row() * kLanes, l, data.p_WCom.data(), 3, "whole-body CoM");
        for (int set = 0; set < 2; ++set) {
          ExpectLanes(out.data() + lanes.spin_row(set) * kLanes, l, expected[l].spin[set].data(), 3, "spin " + std::to_string(set));
        }
        ExpectLanes(out.data() + lanes.orbital_row(0) * kLanes, l, expected[l].orbital[0].data(), 3, "orbital momentum");
        const ScalarSample* before = l > 0 ? &expected[l - 1] : last_of_call_before;
        const double* between = out.data() + lanes.orbital_row(1) * kLanes;
        if (before == nullptr) {
          for (int r = 0; r < 3; ++r) EXPECT_TRUE(std::isnan(between[r * kLanes + l])) << "no sample before the first";
        } else {
          const OrbitalBetweenSamples orbital = OrbitalBetween(model, before->data, data);
          for (int r = 0; r < 3; ++r) {
            EXPECT_NEAR(between[r * kLanes + l], orbital.sum(r), 1e-14 * orbital.term_scale) << "raw orbital, row " << r;
          }
        }
        for (std::size_t f = 0; f < 2; ++f) {
          const double* foot = out.data() + lanes.foot_row(f) * kLanes;
          const RigidTransform X_WS = CalcSensorPose(model, data, model.sensors[f]);
          ExpectLanes(foot, l, X_WS.p.data(), 3, "sensor position");
          ExpectMatrix(foot + 3 * kLanes, l, X_WS.R, "sensor rotation");
        }
      }
      expected_before = std::move(expected);
      last_of_call_before = &expected_before.back();
    }
  }
}

TEST(KinematicsLanes, FreeRootMatchesTheScalarKinematicsSampleBySample) { CheckRandomTrees(true); }

TEST(KinematicsLanes, FixedRootMatchesTheScalarKinematicsSampleBySample) { CheckRandomTrees(false); }

// A NaN joint angle in one sample reaches that sample's poses below the joint and nothing of the
// other lanes.
TEST(KinematicsLanes, AnUnknownAngleStaysInItsLane) {
  std::mt19937 rng(3);
  const RobotModel model = RandomModel(rng, 8, true);
  const auto nq = static_cast<std::size_t>(model.nq());
  ASSERT_GT(nq, 0u);
  KinematicsLanes lanes(model, {0}, kDt);
  LaneInputs in(nq);
  for (std::size_t l = 0; l < kLanes; ++l) {
    for (int r = 0; r < 3; ++r) in.base[static_cast<std::size_t>(4 * r) * kLanes + l] = 1.0;  // R_WB = I
  }
  for (std::size_t i = 0; i < nq * kLanes; ++i) in.cos_q[i] = 1.0;  // q = 0
  const double nan = std::nan("");
  for (std::size_t i = 0; i < nq; ++i) in.q[i * kLanes + 2] = in.cos_q[i * kLanes + 2] = in.sin_q[i * kLanes + 2] = nan;
  std::vector<double> out(lanes.output_rows() * kLanes);
  lanes.Compute(in.Rows(in.q), in.Rows(in.cos_q), in.Rows(in.sin_q), in.Rows(in.rates), in.Rows(in.base), {out.data(), kLanes});
  const double* com = out.data() + lanes.com_row() * kLanes;
  for (std::size_t l = 0; l < kLanes; ++l) {
    EXPECT_EQ(std::isnan(com[l]), l == 2) << "lane " << l;
  }
}

}  // namespace
}  // namespace zmpkit
