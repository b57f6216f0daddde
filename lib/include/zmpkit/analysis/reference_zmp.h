#pragma once
/// @file
/// The reference ZMP: the ZMP the motion implies (the paper's Eq.3-6), plus the full multi-body
/// form with the links' rate of change of angular momentum. Every series comes twice: smoothed
/// (Butterworth, then Savitzky-Golay derivatives) and raw (finite differences of the logged motion).
/// Eq.4 is evaluated in its momentum form, Eq.5's terms plus the rate of the links' orbital angular
/// momentum about the CoM (TrialMotion::orbital_W), which equals its sum over the links' accelerations
/// (MultiBodyZmp) exactly; tests/analysis/reference_zmp_test.cpp checks the two against each other.

#include <limits>
#include <span>
#include <string>

#include <Eigen/Core>

#include "zmpkit/analysis/motion.h"

namespace zmpkit {

/// Eq.4 at one instant (Eq.3 for one mass): the point on the plane z = z_plane where the gravity and
/// inertial forces of point masses m_i at p_i with accelerations a_i have no horizontal moment,
///   x = Σ m_i {x_i (z̈_i + g) − (z_i − z_plane) ẍ_i} / Σ m_i (z̈_i + g), and y likewise.
/// Adding the bodies' spin rate dL/dt (Σ of each body's angular momentum about its own CoM) gives
/// the full multi-body ZMP: x −= L̇_y / Σ m_i (z̈_i + g), y += L̇_x / Σ m_i (z̈_i + g).
/// NaN when Σ m_i (z̈_i + g) ≤ 0 (nothing presses on the floor).
Eigen::Vector2d MultiBodyZmp(std::span<const double> masses, std::span<const Eigen::Vector3d> p_WI,
                             std::span<const Eigen::Vector3d> a_WI, const Eigen::Vector3d& spin_rate_W,
                             double z_plane, double gravity);

/// Eq.6, the cart-table pseudo ZMP: x − h_ref ẍ / g (the CoM height taken constant).
Eigen::Vector2d CartTableZmp(const Eigen::Vector3d& p_WCom, const Eigen::Vector3d& a_WCom, double h_ref, double gravity);

struct ReferenceZmpOptions {
  double gravity{9.80665};  ///< [m/s²]
  double plane_z{0.0};      ///< the ZMP plane's height in world [m]
  double h_ref_m{std::numeric_limits<double>::quiet_NaN()};  ///< Eq.6's height; NaN: the mean CoM height above the plane
  /// The reference ZMP is undefined where the vertical force the motion needs, Σ m_i (z̈_i + g),
  /// is below this fraction of m·g (a jump, a fall): NaN there, and counted.
  double min_vertical_force_ratio{0.05};
};

/// One ZMP series: 2 x n (x, y on the plane), NaN where undefined.
struct ZmpSeries {
  SeriesRows p;
  std::size_t undefined{0};  ///< samples NaN (motion unknown, or too little vertical force)
};

struct ReferenceZmps {
  ZmpSeries eq4, eq4_raw;    ///< multi-body point masses (Eq.4)
  ZmpSeries full, full_raw;  ///< Eq.4 plus the links' spin rate
  ZmpSeries eq5, eq5_raw;    ///< whole-body CoM (Eq.5)
  ZmpSeries eq6, eq6_raw;    ///< cart-table pseudo ZMP (Eq.6)
  SeriesRows com;            ///< 3 x n CoM, smoothed [m]
  SeriesRows com_acc;        ///< 3 x n CoM acceleration, smoothed [m/s²]
  /// The CoM's velocity [m/s], 3 x n: the smoothed CoM differentiated once (the same smoothing and
  /// Savitzky-Golay as com_acc), and the raw one by central differences of the logged CoM (the
  /// capture point and the XCoM, balance.h).
  SeriesRows com_vel, com_vel_raw;
  SeriesRows com_acc_raw;    ///< 3 x n, central second differences of the unsmoothed CoM
  /// The rate of the whole angular momentum about the CoM (orbital + spin, what zmp_full adds to
  /// Eq.5's terms) [kg·m²/s²], rows x and y: smoothed and raw as zmp_full and zmp_full_raw use them
  /// (the CMP, balance.h).
  SeriesRows momentum_rate, momentum_rate_raw;
  double h_ref_m{0.0};       ///< the h_ref Eq.6 used
  std::string h_ref_source;  ///< "given" or "mean CoM height above the ZMP plane"
};

/// Every series over the trial from `motion`'s CoM (smoothed and differentiated twice by
/// `differentiator`, raw by central differences) and its momenta (differentiated once).
ReferenceZmps ComputeReferenceZmps(const TrialMotion& motion, const Differentiator& differentiator,
                                   const ReferenceZmpOptions& options);

}  // namespace zmpkit
