#pragma once
/// @file
/// The robot model: a kinematic tree of links with mass properties, one joint from each link to
/// its parent, force and inertial sensors, soles, and optional visual shapes. Every loader (OpenHRP
/// VRML97, URDF, MJCF) builds this one structure; kinematics.h computes with it.
///
/// Conventions. Links are stored parents first (`links[i].parent < i`), so one forward pass
/// computes every pose. Link 0 is the root; its joint is kFree (floating base, the pose given
/// by the trial) or kFixed (welded to world at `joint.X_PJ`). SI units throughout.

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "zmpkit/core/frames.h"

namespace zmpkit {

enum class JointType {
  kFixed,      ///< no motion
  kRevolute,   ///< rotation about `axis_J` by q [rad]
  kPrismatic,  ///< translation along `axis_J` by q [m]
  kFree,       ///< six DOF: only the root's joint, the floating base
};

std::string_view ToString(JointType type);

inline constexpr double kNoLimit = std::numeric_limits<double>::quiet_NaN();

/// The joint that connects a link to its parent. The pose of the child link L in its parent P is
///   X_PL(q) = X_PJ * Motion(axis_J, q) * X_JL
/// where Motion rotates about or slides along axis_J. X_JL is identity for VRML and URDF (the
/// link frame is the joint frame) and carries MJCF's joint offset (`jnt_pos`) otherwise.
struct Joint {
  std::string name;
  JointType type{JointType::kFixed};
  RigidTransform X_PJ;  ///< the joint frame in the parent link frame, at q = 0
  Eigen::Vector3d axis_J{Eigen::Vector3d::UnitZ()};  ///< unit axis in the joint frame
  RigidTransform X_JL;  ///< the child link frame in the moved joint frame
  double lower{kNoLimit};           ///< position limit [rad or m]; NaN = none
  double upper{kNoLimit};
  double velocity_limit{kNoLimit};  ///< [rad/s or m/s]; NaN = none
  double effort_limit{kNoLimit};    ///< [N·m or N]; NaN = none
  /// Index of this joint's coordinate in the joint-position vector q, or -1 for fixed and free
  /// joints. q follows the file's joint order (VRML jointId, URDF/MJCF document order).
  int q_index{-1};
  int source_line{0};  ///< where the joint was defined, for diagnostics
};

/// A visual shape attached to a link, for 3D rendering.
struct VisualShape {
  enum class Kind { kBox, kSphere, kCylinder, kCapsule, kMesh };
  Kind kind{Kind::kBox};
  RigidTransform X_LG;  ///< the shape frame in the link frame
  /// kBox: full sizes x, y, z. kSphere: radius. kCylinder/kCapsule: radius, length along the
  /// shape's z axis (VRML cylinders are along y; their loader turns them to z). kMesh: scale x, y, z.
  Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  std::string mesh_path;  ///< kMesh with an external file (resolved to an absolute path)
  Eigen::Matrix3Xd mesh_vertices;  ///< kMesh with inline geometry (VRML IndexedFaceSet, MJCF)
  Eigen::Matrix3Xi mesh_triangles;
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
};

struct Link {
  std::string name;
  int parent{-1};  ///< index into RobotModel::links; -1 for the root
  Joint joint;     ///< the joint to the parent (the base joint for the root)
  double mass{0.0};                                     ///< [kg]
  Eigen::Vector3d p_LLcom{Eigen::Vector3d::Zero()};     ///< the link's CoM in the link frame [m]
  Eigen::Matrix3d I_Lcom_L{Eigen::Matrix3d::Zero()};    ///< rotational inertia about the CoM, in L [kg·m²]
  std::vector<VisualShape> visuals;
  std::vector<VisualShape> collisions;  ///< collision shapes where the file gives them apart
};

struct Sensor {
  enum class Type { kForceTorque, kGyro, kAccelerometer };
  std::string name;
  Type type{Type::kForceTorque};
  int id{-1};    ///< the file's sensor id (VRML sensorId), -1 if none
  int link{-1};  ///< the link the sensor is mounted on
  RigidTransform X_LS;  ///< the sensor frame in the link frame
  std::string side;         ///< "left" or "right" when a manifest says so (`side:`), else empty
  std::string side_origin;  ///< where `side` was given: "manifest trial.yaml:12"
  /// kForceTorque: which way the readings point. +1 (zmpkit's and OpenHRP's convention): the
  /// wrench the side of the sensor away from the root (the foot, and the floor through it)
  /// applies on the side towards the root, in S about S's origin (iDynTree's and Gazebo's
  /// `child_to_parent`). -1: the opposite (`parent_to_child`); the analysis negates the readings.
  double wrench_sign{1.0};
};

std::string_view ToString(Sensor::Type type);

/// A sole: the flat contact surface of a foot. Its frame F has its origin on the sole plane and z
/// pointing out of the foot (towards the floor's normal when the foot is flat on the floor).
struct Sole {
  std::string name;
  int link{-1};
  RigidTransform X_LF;  ///< the sole frame in the link frame
  /// The contact polygon in the sole frame's xy plane, counter-clockwise seen from +z.
  std::vector<Eigen::Vector2d> polygon_F;
  std::string origin;  ///< how it was found: "box WAIST_LINK6 at line 1260", "rsdf LeftFoot", ...
  std::string side;         ///< "left" or "right" when a manifest says so (`side:`), else empty
  std::string side_origin;  ///< where `side` was given
};

struct RobotModel {
  std::string name;
  std::string source_path;  ///< the file it was loaded from
  std::vector<Link> links;  ///< parents first; links[0] is the root
  std::vector<Sensor> sensors;
  std::vector<Sole> soles;

  /// Number of joint coordinates (the length of q): revolute and prismatic joints.
  int nq() const;
  /// Link index of the joint whose q_index is `q_index`, or -1.
  int LinkOfCoordinate(int q_index) const;
  /// Joint names in q order.
  std::vector<std::string> CoordinateNames() const;
  double TotalMass() const;
  bool floating_base() const { return !links.empty() && links[0].joint.type == JointType::kFree; }

  /// Index of the link with this name, or -1.
  int FindLink(std::string_view link_name) const;
  /// Index of the link whose joint has this name, or -1.
  int FindJoint(std::string_view joint_name) const;
  /// The sensor with this name, or nullptr.
  const Sensor* FindSensor(std::string_view sensor_name) const;
  /// The sole on this link, or nullptr.
  const Sole* FindSoleOnLink(int link) const;
};

/// Checks the structural invariants every loader must establish (parents first, a single root,
/// q indices 0..nq-1 each used once, unit axes, finite non-negative masses, symmetric inertias).
/// Returns an empty string when they hold, else the first one broken, for the loaders' tests.
std::string CheckModelInvariants(const RobotModel& model);

}  // namespace zmpkit
