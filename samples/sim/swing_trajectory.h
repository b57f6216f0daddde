#pragma once
/// @file
/// The swing foot's path: a cycloid, so the foot leaves and lands with zero velocity and zero
/// horizontal acceleration (no impact from the plan itself), peaking at the step height mid-swing.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "zmpkit/core/units.h"

namespace zmpkit::sim {

/// The swing displacement at phase s ∈ [0, 1] from `from` to `to` (floor points), lifted by up
/// to `height`: x, y along the cycloid τ − sin(2πτ)/2π, z = height (1 − cos 2πτ) / 2.
inline Eigen::Vector3d SwingPoint(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double height, double s) {
  const double tau = std::clamp(s, 0.0, 1.0);
  const double a = 2.0 * kPi * tau;
  const double along = tau - std::sin(a) / (2.0 * kPi);
  const Eigen::Vector2d xy = from + (to - from) * along;
  return {xy.x(), xy.y(), height * 0.5 * (1.0 - std::cos(a))};
}

}  // namespace zmpkit::sim
