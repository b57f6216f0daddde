#include "sim/preview_control.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "zmpkit/core/assert.h"

namespace zmpkit::sim {

namespace {

/// Solves P = Q + AᵀPA − AᵀPB (R + BᵀPB)⁻¹ BᵀPA by the structure-preserving doubling algorithm
/// (quadratic convergence: at dt = 1 ms plain Riccati iteration needs tens of thousands of steps).
/// Iterates A_k, G_k, H_k with G_0 = B R⁻¹ Bᵀ, H_0 = Q; H_k converges to P.
Eigen::Matrix4d SolveDare(const Eigen::Matrix4d& A, const Eigen::Vector4d& B, const Eigen::Matrix4d& Q, double R) {
  Eigen::Matrix4d Ak = A;
  Eigen::Matrix4d Gk = B * B.transpose() / R;
  Eigen::Matrix4d Hk = Q;
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  for (int k = 0; k < 200; ++k) {
    const Eigen::Matrix4d W = (I + Gk * Hk).inverse();
    const Eigen::Matrix4d A_next = Ak * W * Ak;
    const Eigen::Matrix4d G_next = Gk + Ak * W * Gk * Ak.transpose();
    const Eigen::Matrix4d H_next = Hk + Ak.transpose() * Hk * W * Ak;
    const double change = (H_next - Hk).norm() / std::max(1.0, H_next.norm());
    Ak = A_next;
    Gk = 0.5 * (G_next + G_next.transpose());
    Hk = 0.5 * (H_next + H_next.transpose());
    if (change < 1e-15) break;
  }
  return Hk;
}

}  // namespace

PreviewController::PreviewController(const PreviewParams& params) : params_(params) {
  ZMPKIT_DEMAND(params.dt > 0 && params.com_height > 0 && params.gravity > 0 && params.horizon > 0);
  const double dt = params.dt;
  A_ << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  B_ << dt * dt * dt / 6, dt * dt / 2, dt;
  C_ << 1, 0, -params.com_height / params.gravity;

  // Augmented state z = (e, Δx): e(k+1) = e(k) + CA Δx(k) + CB Δu(k) − Δp_ref(k+1).
  Eigen::Matrix4d At = Eigen::Matrix4d::Zero();
  At(0, 0) = 1;
  At.block<1, 3>(0, 1) = C_ * A_;
  At.block<3, 3>(1, 1) = A_;
  Eigen::Vector4d Bt;
  Bt(0) = C_ * B_;
  Bt.tail<3>() = B_;
  Eigen::Matrix4d Qt = Eigen::Matrix4d::Zero();
  Qt(0, 0) = params.q_error;
  const double R = params.r_input;

  P_ = SolveDare(At, Bt, Qt, R);
  const double S = R + Bt.dot(P_ * Bt);
  const Eigen::RowVector4d K = (Bt.transpose() * P_ * At) / S;
  const Eigen::Matrix4d dare =
      Qt + At.transpose() * P_ * At - (At.transpose() * P_ * Bt) * (Bt.transpose() * P_ * At) / S;
  residual_ = (dare - P_).norm() / P_.norm();
  g_i_ = K(0);
  g_x_ = K.tail<3>();

  // With the future reference increments as a known disturbance w = −I Δp_ref, the optimal
  // increment adds Σ_j Gp(j) Δp_ref(k+j), Gp(j) = S⁻¹ Bᵀ (A_cᵀ)^(j−1) P I, A_c = A − B K.
  const Eigen::Matrix4d Ac = At - Bt * K;
  const int n = static_cast<int>(std::lround(params.horizon / dt));
  g_p_.resize(static_cast<std::size_t>(n));
  Eigen::Vector4d X = P_.col(0);  // P I, I = (1, 0, 0, 0)
  for (int j = 0; j < n; ++j) {
    g_p_[static_cast<std::size_t>(j)] = Bt.dot(X) / S;
    X = Ac.transpose() * X;
  }
}

AxisTrajectory TrackZmp(const PreviewController& controller, std::span<const double> p_ref) {
  const std::size_t n = p_ref.size();
  AxisTrajectory out;
  out.c.resize(n);
  out.cd.resize(n);
  out.cdd.resize(n);
  out.p.resize(n);
  if (n == 0) return out;
  const auto ref = [&](std::size_t k) { return p_ref[std::min(k, n - 1)]; };
  const std::vector<double>& gp = controller.gain_preview();
  Eigen::Vector3d x(p_ref[0], 0, 0), x_prev = x;
  double u = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    out.c[k] = x(0);
    out.cd[k] = x(1);
    out.cdd[k] = x(2);
    out.p[k] = controller.C() * x;
    const double e = out.p[k] - p_ref[k];
    double du = -controller.gain_integral() * e - controller.gain_state() * (x - x_prev);
    for (std::size_t j = 1; j <= gp.size(); ++j) {
      const double dref = ref(k + j) - ref(k + j - 1);
      if (dref != 0.0) du += gp[j - 1] * dref;
    }
    u += du;
    x_prev = x;
    x = controller.A() * x + controller.B() * u;
  }
  return out;
}

}  // namespace zmpkit::sim
