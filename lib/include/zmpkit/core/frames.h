#pragma once
/// @file
/// Frames and rigid transforms.
///
/// Names of frame-bound quantities follow Drake's monogram notation:
/// `<quantity>_<measured-in frame><target>[_<expressed-in frame>]`. Frames used across zmpkit:
///
/// | letter | frame                                            |
/// |--------|--------------------------------------------------|
/// | `W`    | world: z up, the floor at z = 0 unless a trial says otherwise |
/// | `B`    | the base (root) link                              |
/// | `L`    | a link, generic; `P` its parent link             |
/// | `J`    | a joint frame (before the joint's motion)        |
/// | `Fl`/`Fr` | the left/right sole frames (origin on the sole plane, z out of the sole) |
/// | `Sl`/`Sr` | the left/right foot force/torque sensor frames |
///
/// Points: `Com` (whole-body centre of mass), `Lcom` (a link's centre of mass), `Zmp`, `Cop`.
/// Examples: `p_WFl` (position of the left sole in world), `R_WB`, `X_WFl` (pose),
/// `F_Sl` / `F_Sl_W` (force measured by the left sensor, expressed in sensor / world).
/// Quaternions are `quat_WB`: `q` always means joint positions.
/// Poses compose as `X_AC = X_AB * X_BC`.

#include <span>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace zmpkit {

/// A rigid transform X_AB: the pose of frame B in frame A. Stored as a rotation matrix and a
/// translation (not a 4x4 matrix) because composing poses is the inner loop of kinematics.
struct RigidTransform {
  Eigen::Matrix3d R{Eigen::Matrix3d::Identity()};  ///< R_AB: B's axes expressed in A.
  Eigen::Vector3d p{Eigen::Vector3d::Zero()};      ///< p_AB: B's origin measured in A.

  static RigidTransform Identity() { return {}; }
  static RigidTransform FromTranslation(const Eigen::Vector3d& p_AB) {
    return {Eigen::Matrix3d::Identity(), p_AB};
  }
  static RigidTransform FromRotation(const Eigen::Matrix3d& R_AB) {
    return {R_AB, Eigen::Vector3d::Zero()};
  }

  /// X_AC = X_AB * X_BC.
  RigidTransform operator*(const RigidTransform& X_BC) const { return {R * X_BC.R, p + R * X_BC.p}; }
  /// p_AQ = X_AB * p_BQ.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p_BQ) const { return p + R * p_BQ; }
  /// X_BA.
  RigidTransform inverse() const { return {R.transpose(), -(R.transpose() * p)}; }

  bool isApprox(const RigidTransform& other, double tolerance = 1e-12) const {
    return R.isApprox(other.R, tolerance) && (p - other.p).norm() <= tolerance;
  }
};

/// Rotation by `angle` [rad] about the unit vector `axis` (Rodrigues' formula).
Eigen::Matrix3d AxisAngleToRotation(const Eigen::Vector3d& axis, double angle);

/// R = Rz(yaw) * Ry(pitch) * Rx(roll): the roll-pitch-yaw convention of URDF, hrpsys and
/// OpenHRP (fixed axes X, then Y, then Z).
Eigen::Matrix3d RpyToRotation(double roll, double pitch, double yaw);
Eigen::Matrix3d RpyToRotation(const Eigen::Vector3d& rpy);

/// Inverse of RpyToRotation, with pitch in [-pi/2, pi/2].
Eigen::Vector3d RotationToRpy(const Eigen::Matrix3d& R);

/// Rotation from a unit quaternion given as (w, x, y, z), the order MuJoCo uses.
Eigen::Matrix3d QuaternionWxyzToRotation(double w, double x, double y, double z);

/// Adds or removes whole turns so that consecutive finite angles differ by at most π (NaN entries
/// are skipped and stay NaN). Roll, pitch and yaw logged in [-π, π] jump by 2π where they wrap; every
/// interpolation and derivative of such a series goes through this first.
void UnwrapAngles(std::span<double> angle);

/// The unit quaternion (w, x, y, z) a fraction `alpha` of the way from q0 to q1 along the shorter
/// arc (q1's sign is flipped first when q0 · q1 < 0: q and -q are one rotation). Both are normalized
/// first; NaN in, NaN out.
Eigen::Vector4d SlerpWxyz(const Eigen::Vector4d& q0, const Eigen::Vector4d& q1, double alpha);

/// Skew-symmetric matrix [v]x such that [v]x * u = v x u.
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

}  // namespace zmpkit
