#include "zmpkit/core/frames.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace zmpkit {

Eigen::Matrix3d AxisAngleToRotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

Eigen::Matrix3d RpyToRotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d RpyToRotation(const Eigen::Vector3d& rpy) { return RpyToRotation(rpy.x(), rpy.y(), rpy.z()); }

Eigen::Vector3d RotationToRpy(const Eigen::Matrix3d& R) {
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin p, R(2,1) = cos p sin r, R(2,2) = cos p cos r,
  // R(1,0) = sin y cos p, R(0,0) = cos y cos p.
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

Eigen::Matrix3d QuaternionWxyzToRotation(double w, double x, double y, double z) {
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

void UnwrapAngles(std::span<double> angle) {
  constexpr double kTurn = 2 * std::numbers::pi;
  double offset = 0.0;
  double previous = std::numeric_limits<double>::quiet_NaN();
  for (double& a : angle) {
    if (!std::isfinite(a)) continue;
    double value = a + offset;
    if (std::isfinite(previous)) {
      // Whole turns at once: a step of many turns (a counter logged as an angle) costs one division.
      const double turns = std::round((value - previous) / kTurn);
      value -= turns * kTurn;
      offset -= turns * kTurn;
    }
    a = value;
    previous = value;
  }
}

Eigen::Vector4d SlerpWxyz(const Eigen::Vector4d& q0, const Eigen::Vector4d& q1, double alpha) {
  const Eigen::Vector4d a = q0.normalized();
  Eigen::Vector4d b = q1.normalized();
  double cos_theta = a.dot(b);
  if (cos_theta < 0.0) {
    b = -b;
    cos_theta = -cos_theta;
  }
  if (!std::isfinite(cos_theta)) return Eigen::Vector4d::Constant(std::numeric_limits<double>::quiet_NaN());
  // Near-equal rotations: sin θ → 0, and the linear blend (renormalized) is the slerp to rounding.
  if (cos_theta > 1.0 - 1e-12) return (a + alpha * (b - a)).normalized();
  const double theta = std::acos(std::min(cos_theta, 1.0));
  const double s = std::sin(theta);
  return (std::sin((1.0 - alpha) * theta) / s) * a + (std::sin(alpha * theta) / s) * b;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace zmpkit
