#include "sim/contact_truth.h"

#include <limits>

namespace zmpkit::sim {

ContactTruth MeasureContacts(const mjModel* m, const mjData* d, int floor_geom, const std::array<int, 2>& sole_geom,
                             double min_force) {
  ContactTruth truth;
  std::array<Eigen::Vector2d, 2> numerator = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    if (con.exclude != 0 || con.efc_address < 0) continue;
    int foot = -1;
    double sign = 1.0;  // the contact force acts on geom2 along the normal geom1 -> geom2
    for (int s = 0; s < 2; ++s) {
      if (con.geom2 == sole_geom[static_cast<std::size_t>(s)] && con.geom1 == floor_geom) foot = s;
      if (con.geom1 == sole_geom[static_cast<std::size_t>(s)] && con.geom2 == floor_geom) {
        foot = s;
        sign = -1.0;
      }
    }
    if (foot < 0) continue;
    mjtNum f_C[6];
    mj_contactForce(m, d, i, f_C);  // normal, tangent 1, tangent 2 (then torques, 0 for condim 3)
    Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      f_W += f_C[axis] * Eigen::Vector3d(con.frame[3 * axis], con.frame[3 * axis + 1], con.frame[3 * axis + 2]);
    }
    f_W *= sign;
    const Eigen::Vector3d p(con.pos[0], con.pos[1], con.pos[2]);
    truth.force_W[static_cast<std::size_t>(foot)] += f_W;
    numerator[static_cast<std::size_t>(foot)] += Eigen::Vector2d(p.x() * f_W.z() - p.z() * f_W.x(),
                                                                  p.y() * f_W.z() - p.z() * f_W.y());
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t s = 0; s < 2; ++s) {
    const double fz = truth.force_W[s].z();
    truth.cop_W[s] = fz >= min_force ? Eigen::Vector3d(numerator[s].x() / fz, numerator[s].y() / fz, 0.0)
                                     : Eigen::Vector3d::Constant(nan);
  }
  const double fz = truth.force_W[0].z() + truth.force_W[1].z();
  const Eigen::Vector2d sum = numerator[0] + numerator[1];
  truth.cop_both_W = fz >= min_force ? Eigen::Vector3d(sum.x() / fz, sum.y() / fz, 0.0) : Eigen::Vector3d::Constant(nan);
  return truth;
}

}  // namespace zmpkit::sim
