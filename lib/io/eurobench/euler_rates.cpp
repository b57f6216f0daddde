#include "io/eurobench/euler_rates.h"

#include <cmath>

namespace zmpkit::io::eurobench {

// With a = rz, b = ry, c = rx: ω = ȧ e_z + ḃ u + ċ w, u = Rz(a) e_y = (−sin a, cos a, 0),
// w = Rz(a) Ry(b) e_x = (cos a cos b, sin a cos b, −sin b).
Eigen::Vector3d AngularVelocityFromZyxRates(const Eigen::Vector3d& zyx, const Eigen::Vector3d& rate) {
  const double sa = std::sin(zyx[0]), ca = std::cos(zyx[0]), sb = std::sin(zyx[1]), cb = std::cos(zyx[1]);
  const Eigen::Vector3d u(-sa, ca, 0.0);
  const Eigen::Vector3d w(ca * cb, sa * cb, -sb);
  return rate[0] * Eigen::Vector3d::UnitZ() + rate[1] * u + rate[2] * w;
}

// α = ä e_z + b̈ u + c̈ w + ḃ u̇ + ċ ẇ, with u̇ = ȧ (−cos a, −sin a, 0) and
// ẇ = ȧ (−sin a cos b, cos a cos b, 0) + ḃ (−cos a sin b, −sin a sin b, −cos b).
Eigen::Vector3d AngularAccelerationFromZyxRates(const Eigen::Vector3d& zyx, const Eigen::Vector3d& rate,
                                                const Eigen::Vector3d& acc) {
  const double sa = std::sin(zyx[0]), ca = std::cos(zyx[0]), sb = std::sin(zyx[1]), cb = std::cos(zyx[1]);
  const Eigen::Vector3d u(-sa, ca, 0.0);
  const Eigen::Vector3d w(ca * cb, sa * cb, -sb);
  const Eigen::Vector3d u_dot = rate[0] * Eigen::Vector3d(-ca, -sa, 0.0);
  const Eigen::Vector3d w_dot =
      rate[0] * Eigen::Vector3d(-sa * cb, ca * cb, 0.0) + rate[1] * Eigen::Vector3d(-ca * sb, -sa * sb, -cb);
  return acc[0] * Eigen::Vector3d::UnitZ() + acc[1] * u + acc[2] * w + rate[1] * u_dot + rate[2] * w_dot;
}

}  // namespace zmpkit::io::eurobench
