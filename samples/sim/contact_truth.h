#pragma once
/// @file
/// Ground truth from MuJoCo's contact forces: the resultant floor force on each sole and the
/// true centre of pressure of each foot and of both, on the floor plane z = 0. Private to the
/// simulator (it takes MuJoCo's types).

#include <array>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace zmpkit::sim {

struct ContactTruth {
  std::array<Eigen::Vector3d, 2> force_W{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< floor on sole [N]
  /// CoP on z = 0 [m]; NaN when that foot (or both) carries less than `min_force`.
  std::array<Eigen::Vector3d, 2> cop_W;
  Eigen::Vector3d cop_both_W;
};

/// Sums the contacts between the floor geom and each sole geom (`sole_geom[0]` left, `[1]`
/// right). The CoP is where the contact forces' moment has no horizontal component:
///   c_x = Σ (p_x f_z − p_z f_x) / Σ f_z,  c_y = Σ (p_y f_z − p_z f_y) / Σ f_z.
ContactTruth MeasureContacts(const mjModel* m, const mjData* d, int floor_geom, const std::array<int, 2>& sole_geom,
                             double min_force);

}  // namespace zmpkit::sim
