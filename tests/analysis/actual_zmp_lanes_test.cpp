// The feet's CoP and the net ZMP run four samples at a time without branches (actual_zmp.cpp);
// here they are held, to the bit, to the per-sample Eigen forms they replace: ExactCop, Eq8Cop and
// CompensateMassBelowSensor for each foot, the sum over the feet for the net ZMP. The samples are
// random and include every way a sample can be undefined, and counts that are not a multiple of 4.
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "zmpkit/analysis/actual_zmp.h"
#include "zmpkit/core/frames.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Equal bits, or both NaN (a NaN's payload is not part of the result).
bool Same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

::testing::AssertionResult SameRows(const SeriesRows& got, const SeriesRows& expected) {
  if (got.rows() != expected.rows() || got.cols() != expected.cols()) return ::testing::AssertionFailure() << "shape";
  for (Eigen::Index r = 0; r < got.rows(); ++r) {
    for (Eigen::Index k = 0; k < got.cols(); ++k) {
      if (!Same(got(r, k), expected(r, k))) {
        return ::testing::AssertionFailure() << "row " << r << " sample " << k << ": " << got(r, k) << " against "
                                             << expected(r, k);
      }
    }
  }
  return ::testing::AssertionSuccess();
}

Channel WrenchChannel(Role role, const Eigen::MatrixXd& values) {
  Channel c;
  c.key = {role, "s"};
  c.frame = "s";
  c.series = Series::FromValues({"x", "y", "z"}, values);
  return c;
}

// One foot's random samples: a standing foot's wrench and a tilted, yawed sensor pose, with every
// kind of sample that leaves something undefined.
struct RandomFoot {
  Eigen::MatrixXd F_S, M_S;  // 3 x n, sample-major as a channel holds them
  FootMotion motion;
};

RandomFoot MakeRandomFoot(std::size_t n, std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  RandomFoot foot;
  const auto N = static_cast<Eigen::Index>(n);
  foot.F_S.resize(3, N);
  foot.M_S.resize(3, N);
  foot.motion.p_WS.resize(3, N);
  foot.motion.R_WS.resize(9, N);
  for (Eigen::Index k = 0; k < N; ++k) {
    foot.F_S.col(k) = Eigen::Vector3d(40 * unit(random), 40 * unit(random), 300 + 300 * unit(random));
    foot.M_S.col(k) = Eigen::Vector3d(20 * unit(random), 20 * unit(random), 2 * unit(random));
    foot.motion.p_WS.col(k) = Eigen::Vector3d(unit(random), unit(random), 0.1 + 0.05 * unit(random));
    const Eigen::Matrix3d R = RpyToRotation(0.3 * unit(random), 0.3 * unit(random), 3.0 * unit(random));
    for (int i = 0; i < 9; ++i) foot.motion.R_WS(i, k) = R(i / 3, i % 3);
  }
  // The undefined kinds, each at a few samples.
  const auto at = [&](Eigen::Index k) { return k < N; };
  if (at(3)) foot.F_S(1, 3) = kNaN;                                  // a force component missing
  if (at(8)) foot.M_S(2, 8) = kNaN;                                  // a moment component missing
  if (at(9)) foot.motion.p_WS(0, 9) = kNaN;                          // the pose unknown
  if (at(10)) foot.F_S(2, 10) = 0.0;                                 // no vertical force in the sensor
  if (at(13)) foot.F_S.col(13).setZero();                            // no force at all
  if (at(14)) foot.F_S(0, 14) = std::numeric_limits<double>::infinity();
  if (at(17)) foot.F_S.col(17) = Eigen::Vector3d(1e-300, -1e-300, 1e-310);  // a subnormal F_z
  if (at(18)) foot.M_S(0, 18) = 1e308;                               // a CoP that overflows
  if (at(21)) foot.motion.R_WS(4, 21) = kNaN;                        // the orientation unknown
  return foot;
}

// ComputeFootCop as it was written per sample with Eigen before the lanes.
FootCop FootCopPerSample(const RandomFoot& foot, const FootGeometry& geometry, const ActualZmpOptions& options) {
  const auto N = foot.F_S.cols();
  FootCop cop;
  cop.F_W.setConstant(3, N, kNaN);
  cop.M_W.setConstant(3, N, kNaN);
  cop.exact_unmasked.p.setConstant(2, N, kNaN);
  cop.eq8_unmasked.p.setConstant(2, N, kNaN);
  cop.exact_unmasked.undefined = cop.eq8_unmasked.undefined = static_cast<std::size_t>(N);
  for (Eigen::Index k = 0; k < N; ++k) {
    Eigen::Vector3d F_S = foot.F_S.col(k), M_S = foot.M_S.col(k);
    const Eigen::Vector3d p_WS = foot.motion.p_WS.col(k);
    if (!F_S.allFinite() || !M_S.allFinite() || !p_WS.allFinite()) continue;
    Eigen::Matrix3d R_WS;
    for (int i = 0; i < 9; ++i) R_WS(i / 3, i % 3) = foot.motion.R_WS(i, k);
    if (options.compensate_mass_below_sensor && geometry.mass_below_sensor_kg > 0.0) {
      CompensateMassBelowSensor(R_WS, geometry.mass_below_sensor_kg, geometry.p_ScomBelow_S, options.gravity, F_S, M_S);
    }
    const Eigen::Vector3d F_W = R_WS * F_S, M_W = R_WS * M_S;
    cop.F_W.col(k) = F_W;
    cop.M_W.col(k) = M_W;
    if (F_W.z() == 0.0) continue;
    const Eigen::Vector2d exact = ExactCop(p_WS, F_W, M_W, options.plane_z);
    if (exact.allFinite()) {
      cop.exact_unmasked.p.col(k) = exact;
      --cop.exact_unmasked.undefined;
    }
    const Eigen::Vector2d local = Eq8Cop(F_S, M_S);
    const Eigen::Vector3d p_WEq8 = p_WS + R_WS * Eigen::Vector3d(local.x(), local.y(), 0.0);
    if (p_WEq8.head<2>().allFinite()) {
      cop.eq8_unmasked.p.col(k) = p_WEq8.head<2>();
      --cop.eq8_unmasked.undefined;
    }
  }
  return cop;
}

TEST(ActualZmpLanesTest, FootCopIsThePerSampleEigenFormToTheBit) {
  std::mt19937_64 random(20261220);
  for (const std::size_t n : {1u, 3u, 4u, 23u, 64u, 1001u}) {
    for (const bool compensate : {false, true}) {
      SCOPED_TRACE(::testing::Message() << n << " samples, compensate " << compensate);
      const RandomFoot foot = MakeRandomFoot(n, random);
      FootGeometry geometry;
      geometry.mass_below_sensor_kg = 1.3;
      geometry.p_ScomBelow_S = Eigen::Vector3d(0.02, -0.01, -0.05);
      const ActualZmpOptions options{9.80665, 0.02, compensate};
      const FootCop cop = ComputeFootCop(WrenchChannel(Role::kFootForce, foot.F_S),
                                         WrenchChannel(Role::kFootMoment, foot.M_S), geometry, foot.motion, options);
      const FootCop expected = FootCopPerSample(foot, geometry, options);
      EXPECT_TRUE(SameRows(cop.F_W, expected.F_W));
      EXPECT_TRUE(SameRows(cop.M_W, expected.M_W));
      EXPECT_TRUE(SameRows(cop.exact_unmasked.p, expected.exact_unmasked.p));
      EXPECT_TRUE(SameRows(cop.eq8_unmasked.p, expected.eq8_unmasked.p));
      EXPECT_EQ(cop.exact_unmasked.undefined, expected.exact_unmasked.undefined);
      EXPECT_EQ(cop.eq8_unmasked.undefined, expected.eq8_unmasked.undefined);
      EXPECT_TRUE(SameRows(cop.exact.p, cop.exact_unmasked.p));
      if (n >= 23) {
        // The undefined kinds are there: an unknown force, moment, position or orientation, an
        // infinite force (and, uncompensated, no force at all).
        EXPECT_GE(expected.exact_unmasked.undefined, 5u);
        EXPECT_GE(expected.eq8_unmasked.undefined, 5u);
      }
    }
  }
}

// ComputeNetZmp as it was written per sample before the lanes.
NetZmp NetZmpPerSample(std::span<const FootCop> cops, std::span<const FootMotion> motion,
                       std::span<const std::vector<std::uint8_t>> in_contact, double plane_z) {
  const Eigen::Index N = cops[0].F_W.cols();
  NetZmp net;
  for (ZmpSeries* s : {&net.exact, &net.eq8, &net.exact_unmasked}) {
    s->p.setConstant(2, N, kNaN);
    s->undefined = static_cast<std::size_t>(N);
  }
  net.fz_total.assign(static_cast<std::size_t>(N), kNaN);
  const auto set = [](ZmpSeries& s, Eigen::Index k, const Eigen::Vector2d& p) {
    if (!p.allFinite()) return;
    s.p.col(k) = p;
    --s.undefined;
  };
  for (Eigen::Index k = 0; k < N; ++k) {
    Eigen::Vector2d exact = Eigen::Vector2d::Zero(), eq8 = Eigen::Vector2d::Zero(), all = Eigen::Vector2d::Zero();
    double fz = 0.0, fz_all = 0.0;
    int feet_in_contact = 0;
    bool all_known = true, contact_known = true;
    for (std::size_t f = 0; f < cops.size(); ++f) {
      const Eigen::Vector3d F_W = cops[f].F_W.col(k), M_W = cops[f].M_W.col(k), p_WS = motion[f].p_WS.col(k);
      const bool in = in_contact[f][static_cast<std::size_t>(k)] != 0;
      if (!F_W.allFinite() || !M_W.allFinite() || !p_WS.allFinite()) {
        all_known = false;
        contact_known = contact_known && !in;
        continue;
      }
      const double d = p_WS.z() - plane_z;
      const Eigen::Vector2d numerator(F_W.z() * p_WS.x() - d * F_W.x() - M_W.y(),
                                      F_W.z() * p_WS.y() - d * F_W.y() + M_W.x());
      all += numerator;
      fz_all += F_W.z();
      if (!in) continue;
      ++feet_in_contact;
      exact += numerator;
      fz += F_W.z();
      eq8 += F_W.z() * cops[f].eq8_unmasked.p.col(k);
    }
    if (all_known && fz_all > 0.0) set(net.exact_unmasked, k, all / fz_all);
    if (!contact_known || feet_in_contact == 0 || !(fz > 0.0)) continue;
    net.fz_total[static_cast<std::size_t>(k)] = fz;
    set(net.exact, k, exact / fz);
    set(net.eq8, k, eq8 / fz);
  }
  return net;
}

TEST(ActualZmpLanesTest, NetZmpIsThePerSampleSumOverTheFeetToTheBit) {
  std::mt19937_64 random(7);
  std::bernoulli_distribution touching(0.7);
  for (const std::size_t n : {2u, 5u, 64u, 999u}) {
    for (const std::size_t feet : {1u, 2u, 3u}) {
      SCOPED_TRACE(::testing::Message() << n << " samples, " << feet << " feet");
      std::vector<FootCop> cops;
      std::vector<FootMotion> motion;
      std::vector<std::vector<std::uint8_t>> contact(feet);
      for (std::size_t f = 0; f < feet; ++f) {
        const RandomFoot foot = MakeRandomFoot(n, random);
        cops.push_back(ComputeFootCop(WrenchChannel(Role::kFootForce, foot.F_S),
                                      WrenchChannel(Role::kFootMoment, foot.M_S), FootGeometry{}, foot.motion, {}));
        motion.push_back(foot.motion);
        for (std::size_t k = 0; k < n; ++k) contact[f].push_back(touching(random) ? 1 : 0);
      }
      if (n > 1) {
        cops[0].F_W(2, 1) = -50.0;  // a foot pulling: the feet together may not press
        contact[0][1] = 1;
      }
      const NetZmp net = ComputeNetZmp(cops, motion, contact, 0.01);
      const NetZmp expected = NetZmpPerSample(cops, motion, contact, 0.01);
      EXPECT_TRUE(SameRows(net.exact.p, expected.exact.p));
      EXPECT_TRUE(SameRows(net.eq8.p, expected.eq8.p));
      EXPECT_TRUE(SameRows(net.exact_unmasked.p, expected.exact_unmasked.p));
      EXPECT_EQ(net.exact.undefined, expected.exact.undefined);
      EXPECT_EQ(net.eq8.undefined, expected.eq8.undefined);
      EXPECT_EQ(net.exact_unmasked.undefined, expected.exact_unmasked.undefined);
      ASSERT_EQ(net.fz_total.size(), n);
      for (std::size_t k = 0; k < n; ++k) EXPECT_TRUE(Same(net.fz_total[k], expected.fz_total[k])) << k;
    }
  }
}

}  // namespace
}  // namespace zmpkit
