#pragma once
// The base's angular velocity and acceleration from z-y-x Euler angle rates. Eurobench's base
// columns rz, ry, rx are the angles of R_WB = Rz(rz)·Ry(ry)·Rx(rx) (RBDL's three rotation axes
// in that order), and vel.csv / acc.csv hold their first and second time derivatives, which are
// not an angular velocity: ω_W = ż e_z + ẏ Rz e_y + ẋ Rz Ry e_x (each rate about its axis as
// moved by the rotations before it), and α_W = dω_W/dt.

#include <Eigen/Core>

namespace zmpkit::io::eurobench {

/// ω_WB in world from the angles (rz, ry, rx) and their rates.
Eigen::Vector3d AngularVelocityFromZyxRates(const Eigen::Vector3d& zyx, const Eigen::Vector3d& zyx_rate);

/// α_WB in world from the angles, their rates and their second derivatives.
Eigen::Vector3d AngularAccelerationFromZyxRates(const Eigen::Vector3d& zyx, const Eigen::Vector3d& zyx_rate,
                                                const Eigen::Vector3d& zyx_acc);

}  // namespace zmpkit::io::eurobench
