// The capture point, the XCoM and the CMP against closed forms: a linear inverted pendulum about a
// fixed ZMP, whose capture point leaves the ZMP as e^{ωt}; a CoM at constant velocity (and rising at
// a constant rate), whose capture point and XCoM are c + v/ω exactly; a spinning body whose CMP is
// its CoM's projection while its ZMP is not; and the time to the polygon's boundary on squares.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "zmpkit/analysis/balance.h"

namespace zmpkit {
namespace {

constexpr double kG = 9.80665;
constexpr double kInf = std::numeric_limits<double>::infinity();

// One point mass at the CoM, with no momentum about it; p_WCom column k from `com(t)`.
template <typename F>
TrialMotion PointMassMotion(double dt, std::size_t n, F com) {
  TrialMotion motion;
  motion.dt = dt;
  motion.total_mass = 30.0;
  motion.valid.assign(n, 1);
  motion.p_WCom.resize(3, static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) motion.p_WCom.col(static_cast<Eigen::Index>(k)) = com(static_cast<double>(k) * dt);
  for (SeriesRows* momentum : {&motion.spin_W, &motion.spin_raw_W, &motion.orbital_W, &motion.orbital_raw_W}) {
    momentum->setZero(3, static_cast<Eigen::Index>(n));
  }
  return motion;
}

BalanceSeries Balance(const TrialMotion& motion, const ReferenceZmps& reference, const BalanceOptions& options,
                      double plane_z = 0.0) {
  return ComputeBalanceSeries(reference, motion.p_WCom, motion.total_mass, options, plane_z, kG,
                              0.05 * motion.total_mass * kG, {}, {});
}

// A square support polygon of half-width `a` about `centre`, counter-clockwise, at every sample.
PolygonSeries Squares(std::size_t n, const Eigen::Vector2d& centre, double a) {
  const Polygon2 square{centre + Eigen::Vector2d(-a, -a), centre + Eigen::Vector2d(a, -a),
                        centre + Eigen::Vector2d(a, a), centre + Eigen::Vector2d(-a, a)};
  PolygonSeries out;
  for (std::size_t k = 0; k < n; ++k) out.Append(square);
  return out;
}

// The LIPM about a fixed ZMP p at height h: c̈ = ω² (c − p), so
//   c(t) − p = (c0 − p) cosh ωt + (ċ0 / ω) sinh ωt  and  ξ(t) − p = (ξ0 − p) e^{ωt}, ξ0 = c0 + ċ0/ω.
struct Lipm {
  double h = 0.6, omega = std::sqrt(kG / 0.6);
  Eigen::Vector2d p{0.12, -0.03};
  Eigen::Vector2d c0{0.07, 0.01};  // c0 − p = (−0.05, 0.04)
  // ċ0 nearly cancels c0 − p's pull: the capture point starts 0.4 mm (x) and −0.3 mm (y) off p.
  Eigen::Vector2d v0{omega * 0.05 + omega * 4e-4, -omega * 0.04 - omega * 3e-4};
  Eigen::Vector2d Xi0() const { return c0 + v0 / omega; }
  Eigen::Vector3d Com(double t) const {
    const Eigen::Vector2d xy = p + (c0 - p) * std::cosh(omega * t) + v0 / omega * std::sinh(omega * t);
    return {xy.x(), xy.y(), h};
  }
  Eigen::Vector2d Xi(double t) const { return p + (Xi0() - p) * std::exp(omega * t); }
};

TEST(BalanceTest, LipmCapturePointLeavesTheZmpExponentially) {
  const Lipm lipm;
  const double dt = 0.001;
  const std::size_t n = 1500;  // 1.5 s: ξ − p grows e^6 ≈ 400 times, to 0.16 m
  const TrialMotion motion = PointMassMotion(dt, n, [&](double t) { return lipm.Com(t); });
  const Differentiator differentiator(DerivativeOptions{}, dt);  // the defaults: 25 Hz, SG cubic 0.03 s
  const ReferenceZmps reference = ComputeReferenceZmps(motion, differentiator, ReferenceZmpOptions{});
  const BalanceSeries b = Balance(motion, reference, BalanceOptions{});
  EXPECT_EQ(b.dcm_height_source, "instantaneous CoM height above the ZMP plane");
  EXPECT_EQ(b.dcm.undefined, 0u);
  EXPECT_EQ(b.dcm_raw.undefined, 0u);
  double worst = 0.0, worst_raw = 0.0, worst_rate = 0.0, worst_eq5 = 0.0;
  // The first and last 0.3 s are the filters' edges (docs/analysis.md): left out, as in
  // reference_zmp_test.
  for (std::size_t k = 300; k + 300 < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    const double t = static_cast<double>(k) * dt;
    const Eigen::Vector2d xi = lipm.Xi(t);
    worst = std::max(worst, (b.dcm.p.col(K) - xi).cwiseAbs().maxCoeff());
    worst_raw = std::max(worst_raw, (b.dcm_raw.p.col(K) - xi).cwiseAbs().maxCoeff());
    // ξ̇ = ω (ξ − p): the capture point's own dynamics.
    worst_rate = std::max(worst_rate, (b.dcm_vel.col(K) - lipm.omega * (xi - lipm.p)).cwiseAbs().maxCoeff());
    // The motion is the LIPM's: its ZMP is p.
    worst_eq5 = std::max(worst_eq5, (reference.eq5.p.col(K) - lipm.p).cwiseAbs().maxCoeff());
  }
  // ξ's error is ċ's over ω: SG's cubic over 31 samples errs on e^{ωt} by about (ωT)⁴/... ≈ 1e-6 of
  // ċ (T = 15 ms, ω = 4 /s) and the 25 Hz filter by (4/157)⁴ ≈ 4e-7; ċ reaches 0.7 m/s here.
  EXPECT_LT(worst, 2e-6);
  // Central differences: ċ error ω² dt² ċ / 6 ≈ 2e-6 · 0.7 m/s, over ω: 3e-7 m.
  EXPECT_LT(worst_raw, 1e-6);
  // ξ̇ holds c̈ / ω: Savitzky-Golay's second derivative errs more than its first.
  EXPECT_LT(worst_rate, 5e-5);
  EXPECT_LT(worst_eq5, 1e-4);
  EXPECT_GT(worst, 0.0);
  // The closed form itself: ξ − p grew from 0.5 mm to e^{ω·1.2 s} of that.
  EXPECT_NEAR((b.dcm.p.col(1200) - lipm.p).norm() / (lipm.Xi0() - lipm.p).norm(), std::exp(lipm.omega * 1.2),
              1e-2 * std::exp(lipm.omega * 1.2));
}

TEST(BalanceTest, LipmTimeToBoundaryIsTheLinearExtrapolationToTheEdge) {
  // Along x only (y at p, still): ξ moves radially away from p at ξ̇ = ω (ξ − p), so it reaches the
  // edge x = p + a after (a − d) / (ω d), d = ξ − p.
  Lipm lipm;
  lipm.c0.y() = lipm.p.y();
  lipm.v0.y() = 0.0;
  const double dt = 0.002, a = 0.03;
  const std::size_t n = 800;  // ξ − p grows from 0.4 mm past a at 1.07 s
  const TrialMotion motion = PointMassMotion(dt, n, [&](double t) { return lipm.Com(t); });
  // Central differences (no smoothing, no Savitzky-Golay): near p, ξ̇ = ω d is small and a cubic's
  // c̈ error (≈ (ω T)² of c̈, c̈ ≈ ω² (c − p)) would be a large share of it; the differences' error
  // is ω² dt² / 12 of c̈, some 1e-5.
  DerivativeOptions derivatives;
  derivatives.lowpass.enabled = false;
  derivatives.savitzky_golay.enabled = false;
  const ReferenceZmps reference = ComputeReferenceZmps(motion, Differentiator(derivatives, dt), ReferenceZmpOptions{});
  BalanceSeries b = Balance(motion, reference, BalanceOptions{});
  SummarizeBalance(b, Squares(n, lipm.p, a), {}, {}, {}, {});
  std::size_t inside = 0, outside = 0;
  for (std::size_t k = 100; k + 100 < n; ++k) {
    const double d = lipm.Xi(static_cast<double>(k) * dt).x() - lipm.p.x();
    const double ttb = b.dcm_time_to_boundary[k];
    if (d < a - 1e-4) {
      ASSERT_NEAR(ttb, (a - d) / (lipm.omega * d), 1e-3 * (a - d) / (lipm.omega * d) + 1e-6) << k;
      ++inside;
    } else if (d > a + 1e-4) {
      ASSERT_EQ(ttb, 0.0) << k;  // past the edge: already there
      ++outside;
    }
  }
  EXPECT_GT(inside, 100u);
  EXPECT_GT(outside, 10u);
}

TEST(BalanceTest, ConstantVelocityGivesTheKnownCapturePointAndXcom) {
  // c = c0 + v t while the CoM rises at a constant rate: a ramp, which the filters and
  // Savitzky-Golay pass exactly (ends included), so ξ = c + v / ω(t) with ω = √(g / (z_c − z_p)).
  const double dt = 0.01, z_p = 0.05;
  const Eigen::Vector3d c0(0.1, -0.2, 0.62), v(0.3, -0.05, 0.02);
  const std::size_t n = 300;
  const TrialMotion motion = PointMassMotion(dt, n, [&](double t) { return Eigen::Vector3d(c0 + v * t); });
  ReferenceZmpOptions reference_options;
  reference_options.plane_z = z_p;
  const ReferenceZmps reference =
      ComputeReferenceZmps(motion, Differentiator(DerivativeOptions{}, dt), reference_options);
  const BalanceSeries automatic = Balance(motion, reference, BalanceOptions{}, z_p);
  BalanceOptions constant;
  constant.dcm_height_m = 0.5;
  constant.xcom_length_m = 0.9;
  const BalanceSeries given = Balance(motion, reference, constant, z_p);
  EXPECT_EQ(given.dcm_height_source, "given");
  EXPECT_EQ(given.xcom_length_source, "given");
  // The XCoM's default l: the mean CoM height above the plane, 0.62 + 0.02 · 2.99 / 2 − 0.05.
  const double mean_height = c0.z() + v.z() * 0.5 * dt * static_cast<double>(n - 1) - z_p;
  EXPECT_NEAR(automatic.xcom_length_m, mean_height, 1e-12);
  EXPECT_EQ(automatic.xcom_length_source, "mean CoM height above the ZMP plane");
  EXPECT_NEAR(given.xcom_omega0, std::sqrt(kG / 0.9), 1e-15);
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    const Eigen::Vector3d c = c0 + v * (static_cast<double>(k) * dt);
    const double omega = std::sqrt(kG / (c.z() - z_p));
    for (const ZmpSeries* s : {&automatic.dcm, &automatic.dcm_raw}) {
      ASSERT_NEAR(s->p(0, K), c.x() + v.x() / omega, 1e-10) << k;
      ASSERT_NEAR(s->p(1, K), c.y() + v.y() / omega, 1e-10) << k;
    }
    for (const ZmpSeries* s : {&given.dcm, &given.dcm_raw}) {
      ASSERT_NEAR(s->p(0, K), c.x() + v.x() * std::sqrt(0.5 / kG), 1e-10) << k;
      ASSERT_NEAR(s->p(1, K), c.y() + v.y() * std::sqrt(0.5 / kG), 1e-10) << k;
    }
    for (const ZmpSeries* s : {&given.xcom, &given.xcom_raw}) {
      ASSERT_NEAR(s->p(0, K), c.x() + v.x() * std::sqrt(0.9 / kG), 1e-10) << k;
      ASSERT_NEAR(s->p(1, K), c.y() + v.y() * std::sqrt(0.9 / kG), 1e-10) << k;
    }
    ASSERT_NEAR(automatic.xcom.p(0, K), c.x() + v.x() * std::sqrt(mean_height / kG), 1e-10) << k;
    // ξ̇ with ω's own rate: v + v ż / (2 h ω); with a constant h, v.
    ASSERT_NEAR(automatic.dcm_vel(0, K), v.x() + v.x() * v.z() / (2.0 * (c.z() - z_p) * omega), 1e-9) << k;
    ASSERT_NEAR(given.dcm_vel(1, K), v.y(), 1e-9) << k;
  }
}

TEST(BalanceTest, UnknownMotionLeavesTheCapturePointUndefined) {
  const double dt = 0.01;
  TrialMotion motion = PointMassMotion(dt, 100, [](double t) { return Eigen::Vector3d(0.2 * t, 0.0, 0.6); });
  motion.p_WCom.col(50).setConstant(std::numeric_limits<double>::quiet_NaN());
  const ReferenceZmps reference =
      ComputeReferenceZmps(motion, Differentiator(DerivativeOptions{}, dt), ReferenceZmpOptions{});
  const BalanceSeries b = Balance(motion, reference, BalanceOptions{});
  EXPECT_TRUE(b.dcm.p.col(50).array().isNaN().all());
  EXPECT_TRUE(b.dcm_raw.p.col(50).array().isNaN().all());
  EXPECT_TRUE(b.xcom.p.col(50).array().isNaN().all());
  EXPECT_GE(b.dcm.undefined, 1u);
  EXPECT_TRUE(b.dcm.p.col(10).allFinite());
  // A CoM at or below the plane has no pendulum: ω and ξ undefined, not a made-up number.
  EXPECT_TRUE(std::isnan(PendulumFrequency(0.0, kG)));
  EXPECT_TRUE(std::isnan(PendulumFrequency(-0.1, kG)));
  EXPECT_NEAR(PendulumFrequency(0.6, kG), std::sqrt(kG / 0.6), 1e-15);
}

TEST(BalanceTest, CmpIsTheZmpWithoutMomentumRateAndShiftsByAKnownOne) {
  const Eigen::Vector2d zmp(0.03, -0.02);
  const double fz = 400.0;
  EXPECT_EQ(CmpFromZmp(zmp, Eigen::Vector2d::Zero(), fz), zmp);
  const Eigen::Vector2d shifted = CmpFromZmp(zmp, Eigen::Vector2d(6.0, -8.0), fz);
  EXPECT_NEAR(shifted.x(), 0.03 + -8.0 / fz, 1e-15);
  EXPECT_NEAR(shifted.y(), -0.02 - 6.0 / fz, 1e-15);
  EXPECT_TRUE(CmpFromZmp(zmp, Eigen::Vector2d::Zero(), 0.0).array().isNaN().all());
  // Oracle: a force F acting at the ZMP p on the plane turns the body about its CoM c at
  // L̇ = (p − c) × F; the CMP from the ZMP and L̇ is the point where the line through c along F
  // meets the plane.
  const Eigen::Vector3d c(0.01, 0.02, 0.7), F(35.0, -12.0, 380.0);
  const double z_p = 0.02;
  const Eigen::Vector3d p(0.05, -0.04, z_p);
  const Eigen::Vector3d rate = (p - c).cross(F);
  const Eigen::Vector2d from_zmp = CmpFromZmp(p.head<2>(), rate.head<2>(), F.z());
  const Eigen::Vector2d from_force = CmpFromForce(c, F, z_p);
  EXPECT_NEAR(from_zmp.x(), from_force.x(), 1e-15);
  EXPECT_NEAR(from_zmp.y(), from_force.y(), 1e-15);
  EXPECT_NEAR(from_force.x(), c.x() - (c.z() - z_p) * F.x() / F.z(), 1e-15);
  EXPECT_TRUE(CmpFromForce(c, Eigen::Vector3d(1.0, 0.0, -5.0), z_p).array().isNaN().all());
}

TEST(BalanceTest, ASpinningBodyMovesItsZmpButNotItsCmp) {
  // A still CoM whose body spins up at a constant rate L̇ = (a, b): the full ZMP moves by
  // (−b, a) / (M g), the CMP stays on the CoM's projection, in both the smoothed and raw forms.
  const double dt = 0.01, a = 1.5, b = -2.5;
  const std::size_t n = 200;
  const Eigen::Vector3d c(0.02, -0.01, 0.6);
  TrialMotion motion = PointMassMotion(dt, n, [&](double) { return c; });
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    motion.spin_W.col(static_cast<Eigen::Index>(k)) = Eigen::Vector3d(a * t, b * t, 0.0);
    motion.spin_raw_W.col(static_cast<Eigen::Index>(k)) = motion.spin_W.col(static_cast<Eigen::Index>(k));
  }
  const ReferenceZmps reference =
      ComputeReferenceZmps(motion, Differentiator(DerivativeOptions{}, dt), ReferenceZmpOptions{});
  const BalanceSeries s = Balance(motion, reference, BalanceOptions{});
  const double Mg = motion.total_mass * kG;
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    ASSERT_NEAR(reference.full.p(0, K), c.x() - b / Mg, 1e-10) << k;
    ASSERT_NEAR(reference.full.p(1, K), c.y() + a / Mg, 1e-10) << k;
    ASSERT_NEAR(reference.momentum_rate(0, K), a, 1e-9) << k;
    for (const ZmpSeries* cmp : {&s.cmp, &s.cmp_raw}) {
      ASSERT_NEAR(cmp->p(0, K), c.x(), 1e-10) << k;
      ASSERT_NEAR(cmp->p(1, K), c.y(), 1e-10) << k;
    }
  }
}

TEST(BalanceTest, TimeToBoundaryOnASquare) {
  const Polygon2 square{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  EXPECT_NEAR(TimeToBoundary(square, {0.0, 0.0}, {0.5, 0.0}), 2.0, 1e-15);
  EXPECT_NEAR(TimeToBoundary(square, {0.5, 0.0}, {-1.0, 0.0}), 1.5, 1e-15);
  // Diagonally towards the corner (1, 1) from (0, 0.5): the top edge first, at t = 0.5 / 0.4.
  EXPECT_NEAR(TimeToBoundary(square, {0.0, 0.5}, {0.4, 0.4}), 1.25, 1e-15);
  // Either orientation.
  const Polygon2 clockwise(square.rbegin(), square.rend());
  EXPECT_NEAR(TimeToBoundary(clockwise, {0.0, 0.5}, {0.4, 0.4}), 1.25, 1e-15);
  EXPECT_EQ(TimeToBoundary(square, {0.2, 0.3}, {0.0, 0.0}), kInf);  // still: never
  EXPECT_EQ(TimeToBoundary(square, {1.0, 0.3}, {-1.0, 0.0}), 0.0);  // on the edge
  EXPECT_EQ(TimeToBoundary(square, {1.5, 0.3}, {-1.0, 0.0}), 0.0);  // outside
  const Polygon2 segment{{-1, 0}, {1, 0}};
  EXPECT_EQ(TimeToBoundary(segment, {0.0, 0.0}, {0.0, 1.0}), 0.0);  // no inside
  EXPECT_TRUE(std::isnan(TimeToBoundary(Polygon2{}, {0.0, 0.0}, {1.0, 0.0})));
  EXPECT_TRUE(std::isnan(TimeToBoundary(square, {std::nan(""), 0.0}, {1.0, 0.0})));
}

TEST(BalanceTest, OptionsAreChecked) {
  EXPECT_TRUE(CheckBalanceOptions(BalanceOptions{}).empty());
  BalanceOptions o;
  o.dcm_height_m = -0.2;
  EXPECT_NE(CheckBalanceOptions(o).find("-0.2"), std::string::npos);
  o = BalanceOptions{};
  o.xcom_length_m = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(CheckBalanceOptions(o).empty());
}

TEST(BalanceTest, SummariesTakeTheLeastMarginPerPhaseAndStep) {
  // Margins by hand over 6 samples: left support, double, right support; one step of the right foot
  // swinging over samples [0, 2) and touching down at 2.
  const std::vector<double> dcm{0.04, 0.01, 0.03, 0.05, -0.02, std::nan("")};
  const std::vector<double> xcom{0.02, 0.03, 0.01, 0.04, 0.05, 0.06};
  const std::vector<std::pair<std::string, std::vector<double>>> margins{{"zmp_full", dcm}, {"dcm", dcm}, {"xcom", xcom}};
  const std::vector<Phase> phase{Phase::kSingleLeft, Phase::kSingleLeft, Phase::kDouble,
                                 Phase::kDouble,     Phase::kSingleRight, Phase::kSingleRight};
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
  Step step{};
  step.foot = 1;
  step.swing = {0, 2};
  step.liftoff_s = 0.0;
  step.touchdown_s = 0.2;
  BalanceSeries b;
  b.dcm.p.setZero(2, 6);
  b.dcm_vel.setZero(2, 6);
  SummarizeBalance(b, PolygonSeries{}, margins, phase, std::vector<Step>{step}, t);
  ASSERT_EQ(b.margin_summaries.size(), 8u);  // dcm and xcom, each all + 3 phases
  EXPECT_EQ(b.margin_summaries[0].series, "dcm");
  EXPECT_EQ(b.margin_summaries[0].scope, "all");
  EXPECT_EQ(b.margin_summaries[0].samples, 5u);
  EXPECT_DOUBLE_EQ(b.margin_summaries[0].min_margin_m, -0.02);
  EXPECT_DOUBLE_EQ(b.margin_summaries[0].min_margin_time_s, 0.4);
  EXPECT_EQ(b.margin_summaries[1].scope, "single_left");
  EXPECT_DOUBLE_EQ(b.margin_summaries[1].min_margin_m, 0.01);
  EXPECT_DOUBLE_EQ(b.margin_summaries[3].mean_margin_m, 0.04);  // double: (0.03 + 0.05) / 2
  ASSERT_EQ(b.steps.size(), 1u);
  EXPECT_DOUBLE_EQ(b.steps[0].min_dcm_margin_m, 0.01);
  EXPECT_DOUBLE_EQ(b.steps[0].min_xcom_margin_m, 0.02);
  EXPECT_DOUBLE_EQ(b.steps[0].dcm_margin_at_touchdown_m, 0.03);
  EXPECT_DOUBLE_EQ(b.steps[0].xcom_margin_at_touchdown_m, 0.01);
  // No polygon: no time to a boundary.
  EXPECT_TRUE(std::isnan(b.dcm_time_to_boundary[3]));
}

}  // namespace
}  // namespace zmpkit
