#include "sim/leg_ik.h"

#include <algorithm>
#include <cmath>

namespace zmpkit::sim {

namespace {

Eigen::Matrix3d Rx(double a) { return AxisAngleToRotation(Eigen::Vector3d::UnitX(), a); }
Eigen::Matrix3d Ry(double a) { return AxisAngleToRotation(Eigen::Vector3d::UnitY(), a); }
Eigen::Matrix3d Rz(double a) { return AxisAngleToRotation(Eigen::Vector3d::UnitZ(), a); }

}  // namespace

Eigen::Vector3d LegGeometry::HipPoint_B(Side side) const {
  return {0.0, side == Side::kLeft ? hip_y : -hip_y, hip_point_z};
}

RigidTransform LegForward(const LegGeometry& leg, Side side, const RigidTransform& X_WB, const LegAngles& q) {
  const double y = side == Side::kLeft ? leg.hip_y : -leg.hip_y;
  RigidTransform X = X_WB * RigidTransform::FromTranslation({0.0, y, leg.hip_yaw_z});
  X = X * RigidTransform::FromRotation(Rz(q[0]));
  X = X * RigidTransform::FromTranslation({0.0, 0.0, leg.hip_point_z - leg.hip_yaw_z});
  X = X * RigidTransform::FromRotation(Rx(q[1]) * Ry(q[2]));
  X = X * RigidTransform::FromTranslation({0.0, 0.0, -leg.thigh});
  X = X * RigidTransform::FromRotation(Ry(q[3]));
  X = X * RigidTransform::FromTranslation({0.0, 0.0, -leg.shank});
  return X * RigidTransform::FromRotation(Ry(q[4]) * Rx(q[5]));
}

// Derivation (the chain above, hip point h, ankle point a, R_A the ankle frame):
//   r := R_Aᵀ (p_h − p_a) = Rx(−q5) Ry(−q4) w,  w = Ry(−q3) (0, 0, L1) + (0, 0, L2)
// so |r| fixes the knee, r's direction in the ankle frame fixes ankle roll then pitch, and the
// remaining rotation R_Bᵀ R_A Rx(−q5) Ry(−q3−q4) = Rz(q0) Rx(q1) Ry(q2) gives the hip.
LegIkResult SolveLegIk(const LegGeometry& leg, Side side, const RigidTransform& X_WB, const RigidTransform& X_WA) {
  LegIkResult result;
  const double L1 = leg.thigh, L2 = leg.shank;
  const Eigen::Vector3d p_WH = X_WB * leg.HipPoint_B(side);
  Eigen::Vector3d r = X_WA.R.transpose() * (p_WH - X_WA.p);
  double d = r.norm();
  const double d_max = L1 + L2, d_min = std::abs(L1 - L2) + 1e-9;
  if (d > d_max || d < d_min) {
    result.reached = false;
    d = std::clamp(d, d_min, d_max);
    r = r.normalized() * d;
  }
  const double c3 = std::clamp((d * d - L1 * L1 - L2 * L2) / (2 * L1 * L2), -1.0, 1.0);
  const double q3 = std::acos(c3);
  // Ankle roll: r = (v_x, v_z sin q5, v_z cos q5) with v_z > 0 for a leg below its hip.
  // Of the two solutions (q5 and q5 + π) take the one within ±π/2, the ankle's range.
  const double q5 = r.z() >= 0.0 ? std::atan2(r.y(), r.z()) : std::atan2(-r.y(), -r.z());
  const double v_z = std::copysign(std::hypot(r.y(), r.z()), r.z());
  // Ankle pitch: v = Ry(−q4) w turns w's angle atan2(x, z) back by q4.
  const double w_x = -L1 * std::sin(q3), w_z = L1 * std::cos(q3) + L2;
  const double q4 = std::atan2(w_x, w_z) - std::atan2(r.x(), v_z);
  // Hip: M = Rz(a) Rx(b) Ry(c) = [.. −sa cb ..; .. ca cb ..; −cb sc, sb, cb cc].
  const Eigen::Matrix3d M = X_WB.R.transpose() * X_WA.R * Rx(-q5) * Ry(-q3 - q4);
  const double q0 = std::atan2(-M(0, 1), M(1, 1));
  const double q1 = std::atan2(M(2, 1), -M(0, 1) * std::sin(q0) + M(1, 1) * std::cos(q0));
  const double q2 = std::atan2(-M(2, 0), M(2, 2));
  result.q = {q0, q1, q2, q3, q4, q5};
  return result;
}

}  // namespace zmpkit::sim
