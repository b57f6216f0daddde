#pragma once
/// @file
/// Forward kinematics, centres of mass and momentum of a RobotModel for a base pose and joint
/// positions (and, for momentum, velocities). Free functions over a const model writing into a
/// caller-owned KinematicsData, as Pinocchio separates Model and Data: the loop that evaluates a
/// million configurations allocates nothing.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "zmpkit/core/frames.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {

/// Results of kinematics for one configuration; sized for one model by MakeKinematicsData.
struct KinematicsData {
  std::vector<RigidTransform> X_WL;      ///< every link frame in world
  std::vector<Eigen::Vector3d> p_WLcom;  ///< every link's CoM in world [m]
  Eigen::Vector3d p_WCom{Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())};
  double total_mass{0.0};                ///< [kg]

  // Filled by CalcLinkVelocities.
  std::vector<Eigen::Vector3d> w_WL_W;     ///< angular velocity of each link, in world [rad/s]
  std::vector<Eigen::Vector3d> v_WLcom_W;  ///< velocity of each link's CoM, in world [m/s]

  /// What the forward pass needs of each link, packed contiguously so the pass over a model does
  /// not stride through the links' names and shapes (see kinematics.cpp).
  struct LinkStep {
    Eigen::Matrix3d R_PJ;
    Eigen::Vector3d p_PJ;
    Eigen::Vector3d axis_J;
    Eigen::Vector3d p_LLcom;
    double mass;
    int parent;
    int q_index;
    JointType type;
    signed char axis_kind;  ///< ±1, ±2, ±3 for a joint along ±x, ±y, ±z; 0 for a general axis
    unsigned char flags;    ///< which of X_PJ's rotation and X_JL are not identity
  };
  std::vector<LinkStep> steps;
  int nq{0};  ///< the model's, kept so the forward pass checks q without counting the joints again
};

KinematicsData MakeKinematicsData(const RobotModel& model);

/// Link poses, link CoMs and the whole-body CoM for the base pose X_WB and joint positions q
/// (q.size() == model.nq()). For a fixed-base model X_WB is ignored: the root sits at its
/// joint's X_PJ.
/// @pre data was made for this model.
void CalcForwardKinematics(const RobotModel& model, const RigidTransform& X_WB,
                           std::span<const double> q, KinematicsData& data);

/// The same with the joints' cosines and sines given (cos_q[i] = cos(q[i]), sin_q[i] = sin(q[i])),
/// for a caller that computes them for many samples at once (lib/analysis: a block of samples in
/// one vectorised pass). Joints about a general axis (not ±x, ±y, ±z) use q itself.
/// @pre as above; cos_q and sin_q are as long as q.
void CalcForwardKinematics(const RobotModel& model, const RigidTransform& X_WB, std::span<const double> q,
                           std::span<const double> cos_q, std::span<const double> sin_q, KinematicsData& data);

/// Base and joint velocities: the base's origin velocity and angular velocity in world, and qdot
/// in q order.
struct GeneralizedVelocity {
  Eigen::Vector3d v_WB_W{Eigen::Vector3d::Zero()};  ///< [m/s]
  Eigen::Vector3d w_WB_W{Eigen::Vector3d::Zero()};  ///< [rad/s]
  std::span<const double> qdot;
};

/// Angular velocity of every link and velocity of every link's CoM.
/// @pre CalcForwardKinematics was called with the same configuration.
void CalcLinkVelocities(const RobotModel& model, const GeneralizedVelocity& velocity,
                        KinematicsData& data);

struct Momentum {
  Eigen::Vector3d linear_W{Eigen::Vector3d::Zero()};   ///< Σ m_i v_i [kg·m/s]
  Eigen::Vector3d angular_W{Eigen::Vector3d::Zero()};  ///< about the point asked for [kg·m²/s]
};

/// Linear momentum, and angular momentum about the point p_WQ, both expressed in world:
///   H_Q = Σ_i ( R_i I_i R_iᵀ w_i + m_i (c_i − p_WQ) × v_i ).
/// @pre CalcLinkVelocities was called.
Momentum CalcMomentum(const RobotModel& model, const KinematicsData& data,
                      const Eigen::Vector3d& p_WQ);

/// The pose in world of a sensor or a sole, after CalcForwardKinematics.
RigidTransform CalcSensorPose(const RobotModel& model, const KinematicsData& data, const Sensor& sensor);
RigidTransform CalcSolePose(const RobotModel& model, const KinematicsData& data, const Sole& sole);

/// The configuration a model is drawn in when nothing moves it: zero joint positions and the
/// root's own pose in the file (`links[0].joint.X_PJ`).
RigidTransform DefaultBasePose(const RobotModel& model);

}  // namespace zmpkit
