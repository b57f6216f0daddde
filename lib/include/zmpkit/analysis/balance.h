#pragma once
/// @file
/// Balance beyond the ZMP, from the same CoM the reference ZMP uses: the instantaneous capture point
/// (the divergent component of motion, DCM), Hof's extrapolated CoM (XCoM), and the centroidal
/// moment pivot (CMP), each a point on the ZMP plane like the ZMPs; the capture point's time to the
/// support polygon's boundary; and the least margins per phase and per step. Formulas and choices:
/// docs/analysis.md, "Balance".

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zmpkit/analysis/actual_zmp.h"
#include "zmpkit/analysis/phases.h"
#include "zmpkit/analysis/polygon.h"
#include "zmpkit/analysis/reference_zmp.h"

namespace zmpkit {

struct BalanceOptions {
  /// The capture point's pendulum height h in ω = √(g / h) [m]. NaN ("auto", the default): the
  /// instantaneous CoM height above the ZMP plane, z_c(t) − z_p, sample by sample; a number: a
  /// constant h_ref (`--dcm-height`).
  double dcm_height_m{std::numeric_limits<double>::quiet_NaN()};
  /// Hof's pendulum length l in ω0 = √(g / l) [m] for the XCoM. NaN (the default): the trial's mean
  /// CoM height above the ZMP plane, a robot's counterpart of the gait labs' leg length
  /// (`--xcom-length`).
  double xcom_length_m{std::numeric_limits<double>::quiet_NaN()};
};

/// "" or what is wrong with the options (a height or length that is not positive and finite).
std::string CheckBalanceOptions(const BalanceOptions& options);

/// ω = √(g / h) [1/s]; NaN unless h > 0 and finite.
double PendulumFrequency(double height_m, double gravity);

/// ξ = c + ċ / ω in the plane, sample by sample (x and y of `com` and `com_vel`, 3 x n or 2 x n):
/// the capture point with ω(t), the XCoM with a constant ω0. NaN (and counted) where c, ċ or ω is
/// not finite.
ZmpSeries ExtrapolatedCom(const SeriesRows& com, const SeriesRows& com_vel, std::span<const double> omega);

/// The CMP of a ZMP `zmp` and the rate `momentum_rate` (x, y) of the angular momentum about the
/// CoM, with the vertical ground force `vertical_force` (Σ m_i (z̈_i + g), or a measured ΣF_z):
///   x_cmp = x_zmp + L̇_y / F_z,  y_cmp = y_zmp − L̇_x / F_z.
/// NaN when F_z ≤ 0 or an input is not finite.
Eigen::Vector2d CmpFromZmp(const Eigen::Vector2d& zmp, const Eigen::Vector2d& momentum_rate, double vertical_force);

/// The CMP of a ground reaction force F_W and the CoM: where the line through the CoM along F meets
/// the plane z = z_plane, x = x_c − (z_c − z_plane) F_x / F_z (y likewise). NaN when F_z ≤ 0.
Eigen::Vector2d CmpFromForce(const Eigen::Vector3d& p_WCom, const Eigen::Vector3d& F_W, double z_plane);

/// The time [s] a point at `p` moving at the constant velocity `v` takes to reach the boundary of a
/// convex polygon (a support polygon, a ConvexHull; either orientation): the least t ≥ 0 with p + v t
/// on the boundary. 0 when p is on the boundary or outside
/// (already there); +inf when p is inside and v = 0 (never). NaN for an empty polygon or a
/// non-finite input. A degenerate polygon (a point, a segment) has no inside: 0.
double TimeToBoundary(PolygonView polygon, const Eigen::Vector2d& p, const Eigen::Vector2d& v);

/// The least margin of one series over one scope (a phase kind, or every sample).
struct BalanceMarginSummary {
  std::string series;  ///< "dcm", "xcom", ...
  std::string scope;   ///< "all", "single_left", "single_right", "double"
  std::size_t samples{0};
  double min_margin_m{std::numeric_limits<double>::quiet_NaN()};
  double min_margin_time_s{std::numeric_limits<double>::quiet_NaN()};
  double mean_margin_m{std::numeric_limits<double>::quiet_NaN()};
};

/// One step's (a swing of one foot, phases.h) balance: the least margin of the capture point and
/// of the XCoM (Hof's margin of stability) over the swing, and both at the touchdown that ends it
/// (the gait labs' MoS at heel strike).
struct BalanceStepSummary {
  std::size_t step{0};  ///< into ZmpAnalysis::steps
  std::size_t foot{0};  ///< the swinging foot
  double liftoff_s{0.0}, touchdown_s{0.0};
  double min_dcm_margin_m{std::numeric_limits<double>::quiet_NaN()};
  double min_xcom_margin_m{std::numeric_limits<double>::quiet_NaN()};
  double dcm_margin_at_touchdown_m{std::numeric_limits<double>::quiet_NaN()};
  double xcom_margin_at_touchdown_m{std::numeric_limits<double>::quiet_NaN()};
};

struct BalanceSeries {
  /// The capture point's ω per sample [1/s] (smoothed and raw CoM height, or the constant h_ref).
  std::vector<double> dcm_omega, dcm_omega_raw;
  double dcm_height_m{std::numeric_limits<double>::quiet_NaN()};  ///< the constant h_ref; NaN: auto
  std::string dcm_height_source;  ///< "instantaneous CoM height above the ZMP plane" or "given"
  ZmpSeries dcm, dcm_raw;         ///< ξ = c + ċ / ω
  /// ξ̇ = ċ + c̈ / ω + ċ ż_c / (2 h ω) (the last term is ω's own rate; 0 for a constant h), 2 x n,
  /// from the smoothed CoM only.
  SeriesRows dcm_vel;
  /// The capture point's time to the support polygon's boundary along ξ̇ (TimeToBoundary) [s];
  /// NaN where ξ, ξ̇ or the polygon is unknown (flight).
  std::vector<double> dcm_time_to_boundary;
  double xcom_length_m{std::numeric_limits<double>::quiet_NaN()};  ///< Hof's l
  std::string xcom_length_source;  ///< "given" or "mean CoM height above the ZMP plane"
  double xcom_omega0{std::numeric_limits<double>::quiet_NaN()};    ///< √(g / l)
  ZmpSeries xcom, xcom_raw;        ///< c + ċ / ω0
  /// The CMP from the motion: zmp_full shifted by the whole angular momentum's rate about the CoM
  /// over Σ m_i (z̈_i + g) (which is Eq.5's point: docs/analysis.md); smoothed and raw.
  ZmpSeries cmp, cmp_raw;
  /// The CMP of the measured forces: the line through the smoothed CoM along the feet's summed
  /// ground force ΣF_W (feet in contact) meets the plane; NaN in flight. Empty without feet.
  ZmpSeries cmp_actual;
  std::vector<BalanceMarginSummary> margin_summaries;
  std::vector<BalanceStepSummary> steps;
};

/// The capture point, XCoM and CMP series from the reference ZMPs' CoM and momenta (the raw forms
/// from `com_raw`, the unsmoothed CoM, TrialMotion::p_WCom), and the feet's measured forces for
/// cmp_actual when `cops` is not empty. `min_vertical` [N] as the reference ZMP's rule: below it
/// the CMP is undefined.
/// @pre options pass CheckBalanceOptions
BalanceSeries ComputeBalanceSeries(const ReferenceZmps& reference, const SeriesRows& com_raw, double total_mass,
                                   const BalanceOptions& options,
                                   double plane_z, double gravity, double min_vertical,
                                   std::span<const FootCop> cops, std::span<const std::vector<std::uint8_t>> in_contact);

/// Fills dcm_time_to_boundary against `support` (the support polygon per sample; empty: all NaN),
/// and the margin summaries per phase of the series named in `margins` (the analysis' margins) that
/// are balance series, and the per-step summaries.
void SummarizeBalance(BalanceSeries& balance, const PolygonSeries& support,
                      std::span<const std::pair<std::string, std::vector<double>>> margins,
                      std::span<const Phase> phase, std::span<const Step> steps, std::span<const double> t);

}  // namespace zmpkit
