#include "zmpkit/model/kinematics.h"

#include <cmath>
#include <utility>

#include "zmpkit/core/assert.h"

namespace zmpkit {

namespace {

// Joint axes along a link-frame axis are the rule in humanoid models (every SampleRobot joint,
// most URDFs), and R * Rx(θ) then costs two column blends instead of a 3x3 product. The kind is
// +1/-1 for ±x, +2/-2 for ±y, +3/-3 for ±z, 0 for a general axis.
signed char AxisKind(const Eigen::Vector3d& axis) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(std::abs(axis[k]) - 1.0) < 1e-15 && std::abs(axis[(k + 1) % 3]) < 1e-15 &&
        std::abs(axis[(k + 2) % 3]) < 1e-15) {
      return static_cast<signed char>(axis[k] > 0 ? k + 1 : -(k + 1));
    }
  }
  return 0;
}

enum LinkFlags : unsigned char { kHasRotationPJ = 1, kHasXJL = 2 };

// Mixes columns A and B of R: R · Rot(θ) for the rotation about the third axis.
template <int A, int B>
inline void BlendColumns(Eigen::Matrix3d& R, double c, double s) {
  const Eigen::Vector3d col_a = R.col(A);
  R.col(A) = c * col_a + s * R.col(B);
  R.col(B) = c * R.col(B) - s * col_a;
}

// R ← R · Rot(axis_kind, θ), in place, for an axis-aligned kind, given cos θ and sin θ.
inline void RotateAboutLinkAxis(Eigen::Matrix3d& R, signed char kind, double c, double sin_angle) {
  const double s = kind > 0 ? sin_angle : -sin_angle;
  switch (kind > 0 ? kind : -kind) {
    case 1: BlendColumns<1, 2>(R, c, s); break;  // about x: y and z turn
    case 2: BlendColumns<2, 0>(R, c, s); break;  // about y: z and x turn
    default: BlendColumns<0, 1>(R, c, s); break;  // about z: x and y turn
  }
}

}  // namespace

KinematicsData MakeKinematicsData(const RobotModel& model) {
  KinematicsData data;
  const std::size_t n = model.links.size();
  data.X_WL.resize(n);
  data.p_WLcom.resize(n, Eigen::Vector3d::Zero());
  data.w_WL_W.resize(n, Eigen::Vector3d::Zero());
  data.v_WLcom_W.resize(n, Eigen::Vector3d::Zero());
  data.steps.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Link& link = model.links[i];
    const Joint& joint = link.joint;
    unsigned char flags = 0;
    if (!joint.X_PJ.R.isIdentity(0.0)) flags |= kHasRotationPJ;
    if (!joint.X_JL.R.isIdentity(0.0) || !joint.X_JL.p.isZero(0.0)) flags |= kHasXJL;
    data.steps.push_back({joint.X_PJ.R, joint.X_PJ.p, joint.axis_J, link.p_LLcom, link.mass, link.parent,
                          joint.q_index, joint.type, AxisKind(joint.axis_J), flags});
  }
  data.total_mass = model.TotalMass();
  data.nq = model.nq();
  return data;
}

namespace {

// The forward pass; trig(i, angle) gives (cos, sin) of coordinate i at angle q[i].
template <typename Trig>
void ForwardPass(const RobotModel& model, const RigidTransform& X_WB, std::span<const double> q, Trig trig,
                 KinematicsData& data) {
  const std::size_t n = model.links.size();
  ZMPKIT_DEMAND_MSG(data.steps.size() == n, "KinematicsData was made for another model");
  ZMPKIT_DEMAND(q.size() == static_cast<std::size_t>(data.nq));
  Eigen::Vector3d mass_moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const KinematicsData::LinkStep& step = data.steps[i];
    RigidTransform& X_WL = data.X_WL[i];
    if (i == 0) {
      X_WL = step.type == JointType::kFree ? X_WB : model.links[0].joint.X_PJ;
    } else {
      const RigidTransform& X_WP = data.X_WL[static_cast<std::size_t>(step.parent)];
      // X_WJ = X_WP * X_PJ, skipping the 3x3 product when the joint frame is not rotated.
      X_WL.p.noalias() = X_WP.p + X_WP.R * step.p_PJ;
      if (step.flags & kHasRotationPJ) {
        X_WL.R.noalias() = X_WP.R * step.R_PJ;
      } else {
        X_WL.R = X_WP.R;
      }
      if (step.type == JointType::kRevolute) {
        const auto index = static_cast<std::size_t>(step.q_index);
        const double angle = q[index];
        if (step.axis_kind != 0) {
          const auto [c, s] = trig(index, angle);
          RotateAboutLinkAxis(X_WL.R, step.axis_kind, c, s);
        } else {
          X_WL.R = X_WL.R * AxisAngleToRotation(step.axis_J, angle);
        }
      } else if (step.type == JointType::kPrismatic) {
        X_WL.p += X_WL.R * (step.axis_J * q[static_cast<std::size_t>(step.q_index)]);
      }
    }
    if (step.flags & kHasXJL) X_WL = X_WL * model.links[i].joint.X_JL;
    Eigen::Vector3d& p_WLcom = data.p_WLcom[i];
    p_WLcom.noalias() = X_WL.p + X_WL.R * step.p_LLcom;
    mass_moment += step.mass * p_WLcom;
  }
  data.p_WCom = data.total_mass > 0 ? Eigen::Vector3d(mass_moment / data.total_mass)
                                    : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace

void CalcForwardKinematics(const RobotModel& model, const RigidTransform& X_WB, std::span<const double> q,
                           KinematicsData& data) {
  // sin and cos of the same argument: the compiler fuses them into one sincos call.
  ForwardPass(model, X_WB, q, [](std::size_t, double angle) { return std::pair{std::cos(angle), std::sin(angle)}; },
              data);
}

void CalcForwardKinematics(const RobotModel& model, const RigidTransform& X_WB, std::span<const double> q,
                           std::span<const double> cos_q, std::span<const double> sin_q, KinematicsData& data) {
  ZMPKIT_DEMAND(cos_q.size() == q.size() && sin_q.size() == q.size());
  ForwardPass(model, X_WB, q, [&](std::size_t i, double) { return std::pair{cos_q[i], sin_q[i]}; }, data);
}

void CalcLinkVelocities(const RobotModel& model, const GeneralizedVelocity& velocity,
                        KinematicsData& data) {
  const std::size_t n = model.links.size();
  ZMPKIT_DEMAND(data.steps.size() == n);
  ZMPKIT_DEMAND(velocity.qdot.size() == static_cast<std::size_t>(model.nq()));
  // Velocity of each link frame's origin; the CoM velocity follows from it.
  std::vector<Eigen::Vector3d> v_WL(n, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Link& link = model.links[i];
    const Joint& joint = link.joint;
    const Eigen::Vector3d& p_WL = data.X_WL[i].p;
    if (i == 0) {
      const bool free = joint.type == JointType::kFree;
      data.w_WL_W[0] = free ? velocity.w_WB_W : Eigen::Vector3d::Zero();
      v_WL[0] = free ? velocity.v_WB_W : Eigen::Vector3d::Zero();
    } else {
      const std::size_t p = static_cast<std::size_t>(link.parent);
      const RigidTransform& X_WP = data.X_WL[p];
      const Eigen::Vector3d& w_WP = data.w_WL_W[p];
      data.w_WL_W[i] = w_WP;
      v_WL[i] = v_WL[p] + w_WP.cross(p_WL - X_WP.p);
      if (joint.q_index >= 0) {
        const double qdot = velocity.qdot[static_cast<std::size_t>(joint.q_index)];
        // The axis in world: the joint frame before its motion (a rotation about the axis
        // leaves the axis where it is).
        const Eigen::Vector3d axis_W = X_WP.R * (joint.X_PJ.R * joint.axis_J);
        if (joint.type == JointType::kRevolute) {
          const Eigen::Vector3d p_WJ = X_WP * joint.X_PJ.p;
          data.w_WL_W[i] += axis_W * qdot;
          v_WL[i] += (axis_W * qdot).cross(p_WL - p_WJ);
        } else {
          v_WL[i] += axis_W * qdot;
        }
      }
    }
    data.v_WLcom_W[i] = v_WL[i] + data.w_WL_W[i].cross(data.p_WLcom[i] - p_WL);
  }
}

Momentum CalcMomentum(const RobotModel& model, const KinematicsData& data, const Eigen::Vector3d& p_WQ) {
  Momentum momentum;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Link& link = model.links[i];
    const Eigen::Matrix3d& R_WL = data.X_WL[i].R;
    const Eigen::Vector3d linear = link.mass * data.v_WLcom_W[i];
    momentum.linear_W += linear;
    momentum.angular_W += R_WL * (link.I_Lcom_L * (R_WL.transpose() * data.w_WL_W[i])) +
                          (data.p_WLcom[i] - p_WQ).cross(linear);
  }
  return momentum;
}

RigidTransform CalcSensorPose(const RobotModel& model, const KinematicsData& data, const Sensor& sensor) {
  ZMPKIT_DEMAND(sensor.link >= 0 && static_cast<std::size_t>(sensor.link) < model.links.size());
  return data.X_WL[static_cast<std::size_t>(sensor.link)] * sensor.X_LS;
}

RigidTransform CalcSolePose(const RobotModel& model, const KinematicsData& data, const Sole& sole) {
  ZMPKIT_DEMAND(sole.link >= 0 && static_cast<std::size_t>(sole.link) < model.links.size());
  return data.X_WL[static_cast<std::size_t>(sole.link)] * sole.X_LF;
}

RigidTransform DefaultBasePose(const RobotModel& model) {
  return model.links.empty() ? RigidTransform{} : model.links[0].joint.X_PJ;
}

}  // namespace zmpkit
