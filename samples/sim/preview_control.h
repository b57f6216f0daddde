#pragma once
/// @file
/// ZMP preview control on the cart-table model (Kajita et al., "Biped walking pattern generation
/// by using preview control of zero-moment point", ICRA 2003). The CoM on one horizontal axis is
/// a cart with state x = (c, ċ, c̈) driven by its jerk u; the table's ZMP is the paper's pseudo
/// ZMP (its Eq.6), p = c − (h/g) c̈. The controller minimises Σ Qe e² + R Δu² over the future,
/// e = p − p_ref, in the integral (incremental) form, and previews p_ref over a horizon.

#include <span>
#include <vector>

#include <Eigen/Core>

namespace zmpkit::sim {

struct PreviewParams {
  double dt{0.001};          ///< sample time [s]
  double com_height{0.54};   ///< h: the table height, the CoM's constant height above the floor [m]
  double gravity{9.80665};   ///< [m/s²]
  double horizon{1.6};       ///< preview time [s]
  double q_error{1.0};       ///< Qe, the ZMP tracking weight
  double r_input{1e-6};      ///< R, the jerk-increment weight
};

/// The discrete-time cart-table model and its LQ preview gains, from the Riccati solution.
class PreviewController {
 public:
  explicit PreviewController(const PreviewParams& params);

  const PreviewParams& params() const { return params_; }
  const Eigen::Matrix3d& A() const { return A_; }
  const Eigen::Vector3d& B() const { return B_; }
  const Eigen::RowVector3d& C() const { return C_; }
  /// The stabilising solution of the discrete algebraic Riccati equation of the augmented
  /// (error, Δx) system, and its residual ‖P − DARE(P)‖ / ‖P‖ (tests check it).
  const Eigen::Matrix4d& riccati() const { return P_; }
  double riccati_residual() const { return residual_; }
  double gain_integral() const { return g_i_; }
  const Eigen::RowVector3d& gain_state() const { return g_x_; }
  /// Gp(j), j = 1..N: the weight of the reference's increment j samples ahead.
  const std::vector<double>& gain_preview() const { return g_p_; }
  int preview_samples() const { return static_cast<int>(g_p_.size()); }

 private:
  PreviewParams params_;
  Eigen::Matrix3d A_;
  Eigen::Vector3d B_;
  Eigen::RowVector3d C_;
  Eigen::Matrix4d P_;
  double residual_{0.0};
  double g_i_{0.0};
  Eigen::RowVector3d g_x_;
  std::vector<double> g_p_;
};

/// One axis of a CoM trajectory: per sample c, ċ, c̈ and the cart-table ZMP p = C x.
struct AxisTrajectory {
  std::vector<double> c, cd, cdd, p;
};

/// Runs the controller along a ZMP reference sampled at the controller's dt, starting at rest
/// over p_ref[0]; the reference is held at its last value beyond its end.
AxisTrajectory TrackZmp(const PreviewController& controller, std::span<const double> p_ref);

}  // namespace zmpkit::sim
