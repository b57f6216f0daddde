#pragma once
// Robot models for kinematics tests: a link from its joint's few numbers, and random trees whose
// joints are fixed, prismatic or revolute about axis-aligned and general axes, with rotated joint
// frames, joint-to-link offsets and full inertia tensors (every path of the forward pass).

#include <random>
#include <string>

#include "zmpkit/core/frames.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::testing {

/// A link whose joint frame is translated by p_PJ (not rotated), its CoM at `com` in the link frame.
inline Link MakeLink(std::string name, int parent, JointType type, const Eigen::Vector3d& p_PJ,
                     const Eigen::Vector3d& axis, int q_index, double mass, const Eigen::Vector3d& com) {
  Link link;
  link.name = std::move(name);
  link.parent = parent;
  link.joint.name = link.name + "_joint";
  link.joint.type = type;
  link.joint.X_PJ = RigidTransform::FromTranslation(p_PJ);
  link.joint.axis_J = axis.normalized();
  link.joint.q_index = q_index;
  link.mass = mass;
  link.p_LLcom = com;
  return link;
}

/// A tree of `links` links under a free root (5 kg), each link's parent drawn among the earlier ones.
inline RobotModel RandomTree(std::mt19937& rng, int links) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 9);
  const std::vector<Eigen::Vector3d> axes{Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                          -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitZ()};
  RobotModel model;
  model.links.push_back(MakeLink("root", -1, JointType::kFree, {0, 0, 0}, {0, 0, 1}, -1, 5.0, {u(rng), u(rng), u(rng)}));
  int nq = 0;
  for (int i = 1; i < links; ++i) {
    std::uniform_int_distribution<int> parent(0, i - 1);
    const int k = kind(rng);
    const JointType type = k == 0 ? JointType::kFixed : k == 1 ? JointType::kPrismatic : JointType::kRevolute;
    const Eigen::Vector3d axis = k < 6 ? axes[static_cast<std::size_t>(k)] : Eigen::Vector3d(u(rng), u(rng), u(rng));
    Link link = MakeLink("l" + std::to_string(i), parent(rng), type, {u(rng), u(rng), u(rng)}, axis,
                         type == JointType::kFixed ? -1 : nq++, 0.1 + std::abs(u(rng)), {u(rng), u(rng), u(rng)});
    if (k % 2 == 0) link.joint.X_PJ.R = RpyToRotation(u(rng), u(rng), u(rng));
    if (k % 3 == 0) link.joint.X_JL = {RpyToRotation(u(rng), u(rng), u(rng)), {u(rng), u(rng), u(rng)}};
    const Eigen::Matrix3d A = Eigen::Matrix3d::Random();
    link.I_Lcom_L = A * A.transpose();
    model.links.push_back(std::move(link));
  }
  return model;
}

}  // namespace zmpkit::testing
