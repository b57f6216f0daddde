// The reference ZMP's formulas against closed forms: static masses, a single mass (Eq.3), the
// cart-table model driven by a known trajectory, a spinning body, and two masses moving apart whose
// Eq.4 (summed over their accelerations) the momentum form must reproduce.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "zmpkit/analysis/reference_zmp.h"

namespace zmpkit {
namespace {

constexpr double kG = 9.80665;

TEST(ReferenceZmpTest, StaticMassesPutEveryZmpAtTheCoMProjection) {
  const std::vector<double> m{18.0, 3.5, 2.5, 0.1};
  const std::vector<Eigen::Vector3d> p{{0.01, 0.0, 0.8}, {0.02, 0.09, 0.45}, {-0.01, -0.09, 0.2}, {0.05, 0.1, 0.01}};
  const std::vector<Eigen::Vector3d> a(4, Eigen::Vector3d::Zero());
  Eigen::Vector2d com = Eigen::Vector2d::Zero();
  double M = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) { com += m[i] * p[i].head<2>(); M += m[i]; }
  com /= M;
  const Eigen::Vector2d zmp = MultiBodyZmp(m, p, a, Eigen::Vector3d::Zero(), 0.0, kG);
  EXPECT_NEAR(zmp.x(), com.x(), 1e-15);
  EXPECT_NEAR(zmp.y(), com.y(), 1e-15);
}

TEST(ReferenceZmpTest, OneMassIsEq3) {
  // Eq.3: x_zmp = x − z ẍ / (z̈ + g), with heights from the plane.
  const std::vector<double> m{30.0};
  const std::vector<Eigen::Vector3d> p{{0.1, -0.2, 0.85}};
  const std::vector<Eigen::Vector3d> a{{1.5, -0.7, 2.0}};
  const double z_plane = 0.05, h = 0.85 - z_plane;
  const Eigen::Vector2d zmp = MultiBodyZmp(m, p, a, Eigen::Vector3d::Zero(), z_plane, kG);
  EXPECT_NEAR(zmp.x(), 0.1 - h * 1.5 / (2.0 + kG), 1e-15);
  EXPECT_NEAR(zmp.y(), -0.2 - h * -0.7 / (2.0 + kG), 1e-15);
  // Free fall: nothing presses on the floor, the ZMP is undefined.
  const std::vector<Eigen::Vector3d> falling{{0.0, 0.0, -kG}};
  EXPECT_TRUE(MultiBodyZmp(m, p, falling, Eigen::Vector3d::Zero(), 0.0, kG).array().isNaN().all());
}

TEST(ReferenceZmpTest, SpinRateShiftsTheFullZmp) {
  // A body at rest spun up about +y needs a floor moment τ_y = L̇_y, which the floor gives by moving
  // the CoP back: x = −L̇_y / (M g); about +x, y = +L̇_x / (M g).
  const std::vector<double> m{10.0};
  const std::vector<Eigen::Vector3d> p{{0.0, 0.0, 0.5}}, a{Eigen::Vector3d::Zero()};
  const Eigen::Vector2d zmp = MultiBodyZmp(m, p, a, Eigen::Vector3d(2.0, 3.0, 7.0), 0.0, kG);
  EXPECT_NEAR(zmp.x(), -3.0 / (10.0 * kG), 1e-15);
  EXPECT_NEAR(zmp.y(), 2.0 / (10.0 * kG), 1e-15);
}

// A motion with one point mass (the cart-table model) on a known trajectory.
TrialMotion CartTableMotion(double dt, std::size_t n, double amplitude, double omega, double height) {
  TrialMotion motion;
  motion.dt = dt;
  motion.total_mass = 25.0;
  motion.valid.assign(n, 1);
  motion.p_WCom.resize(3, static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    motion.p_WCom.col(static_cast<Eigen::Index>(k)) =
        Eigen::Vector3d(amplitude * std::sin(omega * t), 0.5 * amplitude * std::cos(omega * t), height);
  }
  // One mass: no momentum about its own position.
  for (SeriesRows* momentum : {&motion.spin_W, &motion.spin_raw_W, &motion.orbital_W, &motion.orbital_raw_W}) {
    momentum->setZero(3, static_cast<Eigen::Index>(n));
  }
  return motion;
}

TEST(ReferenceZmpTest, CartTableDrivenBySinusHasTheClosedFormZmp) {
  // x = A sin ωt at constant height h: ẍ = −ω² x, so every form gives x (1 + h ω² / g).
  const double dt = 0.001, A = 0.04, omega = 2 * std::numbers::pi * 0.8, h = 0.62;
  const std::size_t n = 4000;
  const TrialMotion motion = CartTableMotion(dt, n, A, omega, h);
  DerivativeOptions derivatives;  // defaults: Butterworth 8 Hz and Savitzky-Golay
  const Differentiator differentiator(derivatives, dt);
  ReferenceZmpOptions options;
  options.h_ref_m = h;
  const ReferenceZmps zmps = ComputeReferenceZmps(motion, differentiator, options);
  const double gain = 1.0 + h * omega * omega / kG;
  double worst_smoothed = 0.0, worst_raw = 0.0;
  // Away from the ends: a zero-phase filter's edge handling (a line fitted to the first samples)
  // cannot know a sinus's curvature there, so the first and last 0.3 s are left out.
  for (std::size_t k = 300; k + 300 < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double expected_x = A * std::sin(omega * t) * gain;
    const double expected_y = 0.5 * A * std::cos(omega * t) * gain;
    for (const ZmpSeries* s : {&zmps.eq4, &zmps.eq5, &zmps.eq6, &zmps.full}) {
      worst_smoothed = std::max({worst_smoothed, std::abs(s->p(0, k) - expected_x), std::abs(s->p(1, k) - expected_y)});
    }
    for (const ZmpSeries* s : {&zmps.eq4_raw, &zmps.eq6_raw}) {
      worst_raw = std::max({worst_raw, std::abs(s->p(0, k) - expected_x), std::abs(s->p(1, k) - expected_y)});
    }
  }
  // The 0.8 Hz sinus passes the 25 Hz zero-phase filter with |H|² − 1 ≈ −1e-6; Savitzky-Golay's
  // cubic over 31 samples attenuates the second derivative by about (ω T)²/14 ≈ 4e-4 (T = 15 ms),
  // 0.04 m · 1.6 · 4e-4 ≈ 3e-5 m in the ZMP; finite differences err by h ω⁴ A dt² / 12 g ≈ 1e-7 m.
  EXPECT_LT(worst_smoothed, 5e-5);  // [m], against an amplitude of 0.10 m
  EXPECT_LT(worst_raw, 1e-6);
  EXPECT_GT(worst_smoothed, 0.0);
  EXPECT_EQ(zmps.eq4.undefined, 0u);
  EXPECT_NEAR(zmps.h_ref_m, h, 0.0);
}

TEST(ReferenceZmpTest, ConstantAccelerationIsExactWithSavitzkyGolay) {
  // x = x0 + v t + a t²/2 is a polynomial Savitzky-Golay's cubic holds exactly, ends included:
  // ZMP = x − h a / g at every sample.
  const double dt = 0.005, h = 0.55, accel_x = 0.8, accel_y = -0.3;
  const std::size_t n = 400;
  TrialMotion motion = CartTableMotion(dt, n, 0.0, 0.0, h);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    motion.p_WCom.col(static_cast<Eigen::Index>(k)) = Eigen::Vector3d(0.1 + 0.2 * t + 0.5 * accel_x * t * t,
                                                                       -0.05 + 0.5 * accel_y * t * t, h);
  }
  DerivativeOptions derivatives;
  derivatives.lowpass.enabled = false;
  const ReferenceZmps zmps = ComputeReferenceZmps(motion, Differentiator(derivatives, dt), ReferenceZmpOptions{});
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    for (const ZmpSeries* s : {&zmps.eq4, &zmps.eq5, &zmps.eq6, &zmps.full, &zmps.eq4_raw}) {
      ASSERT_NEAR(s->p(0, K), motion.p_WCom(0, K) - h * accel_x / kG, 1e-9) << k;
      ASSERT_NEAR(s->p(1, K), motion.p_WCom(1, K) - h * accel_y / kG, 1e-9) << k;
    }
  }
}

TEST(ReferenceZmpTest, HRefDefaultsToTheMeanCoMHeightAboveThePlane) {
  TrialMotion motion = CartTableMotion(0.01, 200, 0.02, 3.0, 0.7);
  const Differentiator differentiator(DerivativeOptions{}, 0.01);
  ReferenceZmpOptions options;
  options.plane_z = 0.1;
  const ReferenceZmps zmps = ComputeReferenceZmps(motion, differentiator, options);
  EXPECT_NEAR(zmps.h_ref_m, 0.6, 1e-12);
  EXPECT_EQ(zmps.h_ref_source, "mean CoM height above the ZMP plane");
}

TEST(ReferenceZmpTest, UnknownMotionIsNaNAndCounted) {
  TrialMotion motion = CartTableMotion(0.01, 100, 0.02, 3.0, 0.7);
  for (Eigen::Index k = 40; k < 45; ++k) {
    for (SeriesRows* rows : {&motion.p_WCom, &motion.spin_W, &motion.spin_raw_W, &motion.orbital_W,
                             &motion.orbital_raw_W}) {
      rows->col(k).setConstant(std::nan(""));
    }
  }
  DerivativeOptions raw_only;
  raw_only.lowpass.enabled = false;
  raw_only.savitzky_golay.enabled = false;
  const Differentiator differentiator(raw_only, 0.01);
  const ReferenceZmps zmps = ComputeReferenceZmps(motion, differentiator, ReferenceZmpOptions{});
  for (Eigen::Index k = 40; k < 45; ++k) EXPECT_TRUE(std::isnan(zmps.eq4.p(0, k)));
  EXPECT_GE(zmps.eq4.undefined, 5u);
  EXPECT_LE(zmps.eq4.undefined, 7u);  // the finite differences lose at most a neighbour on each side
  EXPECT_TRUE(std::isfinite(zmps.eq4.p(0, 30)));
}

// Two point masses on known trajectories, each coordinate A sin(ω t + φ) about a centre. Eq.4 is
// MultiBodyZmp of their exact positions and accelerations; the analysis gets only what TrialMotion
// holds (their CoM and their orbital angular momentum about it, from the exact velocities) and
// must arrive at the same point through the momentum form.
struct TwoMasses {
  double m[2] = {20.0, 6.0};
  Eigen::Vector3d centre[2] = {{0.02, -0.01, 0.80}, {0.10, 0.08, 0.35}};
  Eigen::Vector3d amplitude[2] = {{0.05, 0.02, 0.03}, {0.30, 0.12, 0.10}};
  Eigen::Vector3d phase[2] = {{0.0, 1.0, 0.5}, {1.2, -0.4, 2.0}};
  Eigen::Vector3d frequency[2] = {{1.0, 1.0, 2.0}, {1.0, 1.5, 1.0}};  // multiples of ω
  double omega = 2 * std::numbers::pi * 0.7;

  // Derivative d (0, 1, 2) of mass i's position at t.
  Eigen::Vector3d At(int i, int d, double t) const {
    Eigen::Vector3d out = d == 0 ? centre[i] : Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c) {
      const double w = frequency[i](c) * omega, angle = w * t + phase[i](c);
      const double value = d == 0 ? std::sin(angle) : d == 1 ? w * std::cos(angle) : -w * w * std::sin(angle);
      out(c) += amplitude[i](c) * value;
    }
    return out;
  }
};

TEST(ReferenceZmpTest, MomentumFormOfEq4MatchesTheSumOverTheMassesAccelerations) {
  const TwoMasses masses;
  const double dt = 0.001, M = masses.m[0] + masses.m[1], z_plane = 0.02;
  const std::size_t n = 4000;
  TrialMotion motion;
  motion.dt = dt;
  motion.total_mass = M;
  motion.valid.assign(n, 1);
  const auto N = static_cast<Eigen::Index>(n);
  motion.p_WCom.resize(3, N);
  motion.orbital_W.resize(3, N);
  motion.orbital_raw_W.resize(3, N);
  motion.spin_W.setZero(3, N);
  motion.spin_raw_W.setZero(3, N);
  std::vector<std::vector<Eigen::Vector3d>> p(n);
  std::vector<Eigen::Vector2d> expected(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    p[k] = {masses.At(0, 0, t), masses.At(1, 0, t)};
    const Eigen::Vector3d v[2] = {masses.At(0, 1, t), masses.At(1, 1, t)};
    const std::vector<Eigen::Vector3d> accelerations{masses.At(0, 2, t), masses.At(1, 2, t)};
    const Eigen::Vector3d p_c = (masses.m[0] * p[k][0] + masses.m[1] * p[k][1]) / M;
    const Eigen::Vector3d v_c = (masses.m[0] * v[0] + masses.m[1] * v[1]) / M;
    const auto K = static_cast<Eigen::Index>(k);
    motion.p_WCom.col(K) = p_c;
    motion.orbital_W.col(K) =
        masses.m[0] * (p[k][0] - p_c).cross(v[0] - v_c) + masses.m[1] * (p[k][1] - p_c).cross(v[1] - v_c);
    // Raw: between this sample and the one before, from the positions (TrialMotion::orbital_raw_W).
    motion.orbital_raw_W.col(K).setConstant(std::nan(""));
    if (k > 0) {
      const Eigen::Vector3d p_c_before = motion.p_WCom.col(K - 1);
      motion.orbital_raw_W.col(K).setZero();
      for (int i = 0; i < 2; ++i) {
        motion.orbital_raw_W.col(K) += masses.m[i] * (p[k - 1][i] - p_c_before).cross(p[k][i] - p_c) / dt;
      }
    }
    expected[k] = MultiBodyZmp(masses.m, p[k], accelerations, Eigen::Vector3d::Zero(), z_plane, kG);
  }
  ReferenceZmpOptions options;
  options.plane_z = z_plane;
  const ReferenceZmps zmps = ComputeReferenceZmps(motion, Differentiator(DerivativeOptions{}, dt), options);
  double worst = 0.0, worst_raw = 0.0, largest_orbital_shift = 0.0;
  for (std::size_t k = 300; k + 300 < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    for (int c = 0; c < 2; ++c) {
      worst = std::max(worst, std::abs(zmps.eq4.p(c, K) - expected[k](c)));
      largest_orbital_shift = std::max(largest_orbital_shift, std::abs(zmps.eq4.p(c, K) - zmps.eq5.p(c, K)));
      EXPECT_EQ(zmps.full.p(c, K), zmps.eq4.p(c, K));  // no spin
    }
  }
  // Raw: Eq.4 summed over each mass's central second differences, which the momentum form
  // reproduces exactly (to rounding) at every sample with both neighbours.
  for (std::size_t k = 1; k + 1 < n; ++k) {
    std::vector<Eigen::Vector3d> second_differences(2);
    for (int i = 0; i < 2; ++i) second_differences[i] = (p[k + 1][i] - 2.0 * p[k][i] + p[k - 1][i]) / (dt * dt);
    const Eigen::Vector2d raw = MultiBodyZmp(masses.m, p[k], second_differences, Eigen::Vector3d::Zero(), z_plane, kG);
    for (int c = 0; c < 2; ++c) worst_raw = std::max(worst_raw, std::abs(zmps.eq4_raw.p(c, static_cast<Eigen::Index>(k)) - raw(c)));
  }
  EXPECT_EQ(zmps.eq4_raw.undefined, 0u);  // the ends extrapolated
  // The masses' relative motion moves Eq.4 by centimetres from Eq.5. Smoothing errs by about a
  // tenth of a millimetre (0.097 mm measured): Savitzky-Golay's cubic over 31 samples takes about
  // (ω T)²/14 ≈ 0.5 % off a 2.8 Hz acceleration (T = 15 ms), the fastest of these motions.
  EXPECT_GT(largest_orbital_shift, 0.01);
  EXPECT_LT(worst, 2e-4);
  EXPECT_LT(worst_raw, 1e-10);
  RecordProperty("orbital_shift_mm", std::to_string(largest_orbital_shift * 1e3));
  RecordProperty("worst_smoothed_mm", std::to_string(worst * 1e3));
  RecordProperty("worst_raw_mm", std::to_string(worst_raw * 1e3));
}

}  // namespace
}  // namespace zmpkit
