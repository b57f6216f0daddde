#include "zmpkit/analysis/actual_zmp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "analysis/vector_clones.h"
#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Lanes set in `mask` among the first `count`.
ZMPKIT_LANES_INLINE std::size_t CountLanes(const Mask4& mask, std::size_t count) {
  if (count == 4) return static_cast<std::size_t>(-(mask[0] + mask[1] + mask[2] + mask[3]));  // each lane 0 or -1
  std::size_t set = 0;
  for (std::size_t l = 0; l < count; ++l) set += mask[l] != 0 ? 1 : 0;
  return set;
}

// Stores a point (x, y) of four samples where `defined` is set and both coordinates are finite, NaN
// elsewhere; returns how many of the first `count` lanes it stored.
ZMPKIT_LANES_INLINE std::size_t StorePoint(const Mask4& where, const Double4& x, const Double4& y, double* row_x,
                                           double* row_y, std::size_t count) {
  const Double4 nan = {kNaN, kNaN, kNaN, kNaN};
  Mask4 defined = where;
  AndFinite(defined, x);
  AndFinite(defined, y);
  StoreLanes(defined ? x : nan, row_x, count);
  StoreLanes(defined ? y : nan, row_y, count);
  return CountLanes(defined, count);
}

// The rows one foot's CoP reads and writes: each a series over the trial (sample k at [k]), but
// the logged wrench, which is sample-major (component i of sample k at [3k + i]).
struct FootCopRows {
  const double* F_S{nullptr};
  const double* M_S{nullptr};
  const double* p_WS[3]{};
  const double* R_WS[9]{};  // R_WS(r, c) in row 3r + c
  double* F_W[3]{};
  double* M_W[3]{};
  double* exact[2]{};
  double* eq8[2]{};
};

// The per-sample arithmetic of ComputeFootCop on four samples at a time, without a branch: an
// unknown wrench or pose is NaN and stays NaN, and the lanes that end undefined are set to NaN at
// the end. Every lane makes the operations, in the order, of the Eigen expressions in
// CompensateMassBelowSensor, ExactCop and Eq8Cop, so the results are theirs to the bit (Eigen 3.4
// sums the product of a 3x3 matrix and a vector as (a0 + a1) + a2 in its first two rows, in
// packets, and as a0 + (a1 + a2) in the third; tests/analysis/actual_zmp_test.cpp holds the lanes
// to the Eigen forms). Returns the samples the exact CoP and Eq.8 are defined at.
ZMPKIT_VECTOR_CLONES std::array<std::size_t, 2> FootCopLanes(const FootCopRows& rows, std::size_t n, bool compensate,
                                                             double mass_below, double gravity,
                                                             const Eigen::Vector3d& p_ScomBelow_S, double plane_z) {
  const Double4 zero = {0.0, 0.0, 0.0, 0.0};
  const Double4 nan = {kNaN, kNaN, kNaN, kNaN};
  const double weight = -mass_below * gravity;
  const Double4 down = {weight, weight, weight, weight};
  const Double4 c[3] = {{p_ScomBelow_S.x(), p_ScomBelow_S.x(), p_ScomBelow_S.x(), p_ScomBelow_S.x()},
                        {p_ScomBelow_S.y(), p_ScomBelow_S.y(), p_ScomBelow_S.y(), p_ScomBelow_S.y()},
                        {p_ScomBelow_S.z(), p_ScomBelow_S.z(), p_ScomBelow_S.z(), p_ScomBelow_S.z()}};
  const Double4 plane = {plane_z, plane_z, plane_z, plane_z};
  std::array<std::size_t, 2> defined{0, 0};
  for (std::size_t k = 0; k < n; k += 4) {
    const std::size_t count = std::min<std::size_t>(4, n - k);
    Double4 F[3], M[3], p[3], R[9];
    Mask4 valid = {-1, -1, -1, -1};
    for (std::size_t i = 0; i < 3; ++i) PrefetchAhead(rows.p_WS[i] + k);
    for (std::size_t i = 0; i < 9; ++i) PrefetchAhead(rows.R_WS[i] + k);
    for (std::size_t i = 0; i < 3; ++i) PrefetchAhead(rows.F_W[i] + k), PrefetchAhead(rows.M_W[i] + k);
    for (std::size_t i = 0; i < 2; ++i) PrefetchAhead(rows.exact[i] + k), PrefetchAhead(rows.eq8[i] + k);
    for (std::size_t i = 0; i < 3; ++i) {
      LoadStridedLanes(F[i], rows.F_S + 3 * k + i, 3, count);
      LoadStridedLanes(M[i], rows.M_S + 3 * k + i, 3, count);
      LoadLanes(p[i], rows.p_WS[i] + k, count);
      AndFinite(valid, F[i]);
      AndFinite(valid, M[i]);
      AndFinite(valid, p[i]);
    }
    for (std::size_t i = 0; i < 9; ++i) LoadLanes(R[i], rows.R_WS[i] + k, count);
    if (compensate) {
      // weight_S = R_WSᵀ (0, 0, −m g); F_S −= weight_S, M_S −= p_ScomBelow_S × weight_S.
      Double4 w[3];
      for (std::size_t i = 0; i < 3; ++i) w[i] = (R[i] * zero + R[3 + i] * zero) + R[6 + i] * down;
      for (std::size_t i = 0; i < 3; ++i) F[i] -= w[i];
      M[0] -= c[1] * w[2] - c[2] * w[1];
      M[1] -= c[2] * w[0] - c[0] * w[2];
      M[2] -= c[0] * w[1] - c[1] * w[0];
    }
    Double4 F_W[3], M_W[3];
    for (std::size_t i = 0; i < 2; ++i) {
      F_W[i] = (R[3 * i] * F[0] + R[3 * i + 1] * F[1]) + R[3 * i + 2] * F[2];
      M_W[i] = (R[3 * i] * M[0] + R[3 * i + 1] * M[1]) + R[3 * i + 2] * M[2];
    }
    F_W[2] = R[6] * F[0] + (R[7] * F[1] + R[8] * F[2]);
    M_W[2] = R[6] * M[0] + (R[7] * M[1] + R[8] * M[2]);
    for (std::size_t i = 0; i < 3; ++i) {
      StoreLanes(valid ? F_W[i] : nan, rows.F_W[i] + k, count);
      StoreLanes(valid ? M_W[i] : nan, rows.M_W[i] + k, count);
    }
    const Mask4 pressed = valid & (F_W[2] != zero);
    // The exact CoP (ExactCop).
    const Double4 d = p[2] - plane;
    const Double4 x = p[0] + (-M_W[1] - d * F_W[0]) / F_W[2];
    const Double4 y = p[1] + (M_W[0] - d * F_W[1]) / F_W[2];
    defined[0] += StorePoint(pressed, x, y, rows.exact[0] + k, rows.exact[1] + k, count);
    // Eq.8 in the sensor frame (Eq8Cop), placed in world by the sensor's pose: p_WS + R_WS (x, y, 0).
    const Double4 local_x = -M[1] / F[2];
    const Double4 local_y = M[0] / F[2];
    const Double4 eq8_x = p[0] + ((R[0] * local_x + R[1] * local_y) + R[2] * zero);
    const Double4 eq8_y = p[1] + ((R[3] * local_x + R[4] * local_y) + R[5] * zero);
    defined[1] += StorePoint(pressed, eq8_x, eq8_y, rows.eq8[0] + k, rows.eq8[1] + k, count);
  }
  return defined;
}

// What the net ZMP reads of one foot: rows over the trial.
struct NetFootRows {
  const double* F_W[3]{};
  const double* M_W[3]{};
  const double* p_WS[3]{};
  const double* eq8[2]{};  // the foot's unmasked Eq.8 CoP
  const std::uint8_t* in_contact{nullptr};
};

struct NetRows {
  double* exact[2]{};
  double* eq8[2]{};
  double* exact_unmasked[2]{};
  double* fz_total{nullptr};
};

// ComputeNetZmp's per-sample sums on four samples at a time, without a branch: a foot adds its
// terms to a sum where it takes part and 0 elsewhere, which leaves the sums the per-sample loop
// over the feet would form, bit for bit. Returns the samples the exact, Eq.8 and unmasked net
// ZMPs are defined at.
ZMPKIT_VECTOR_CLONES std::array<std::size_t, 3> NetZmpLanes(std::span<const NetFootRows> feet, const NetRows& out,
                                                            std::size_t n, double plane_z) {
  const Double4 zero = {0.0, 0.0, 0.0, 0.0}, one = {1.0, 1.0, 1.0, 1.0};
  const Double4 nan = {kNaN, kNaN, kNaN, kNaN};
  const Double4 plane = {plane_z, plane_z, plane_z, plane_z};
  std::array<std::size_t, 3> defined{0, 0, 0};
  for (std::size_t k = 0; k < n; k += 4) {
    const std::size_t count = std::min<std::size_t>(4, n - k);
    Double4 exact_x = zero, exact_y = zero, eq8_x = zero, eq8_y = zero, all_x = zero, all_y = zero;
    Double4 fz = zero, fz_all = zero, feet_in_contact = zero;
    Mask4 all_known = {-1, -1, -1, -1}, contact_known = {-1, -1, -1, -1};
    for (const NetFootRows& foot : feet) {
      Double4 F[3], M[3], p[3], e[2];
      Mask4 known = {-1, -1, -1, -1};
      for (std::size_t i = 0; i < 3; ++i) {
        PrefetchAhead(foot.F_W[i] + k);
        PrefetchAhead(foot.M_W[i] + k);
        PrefetchAhead(foot.p_WS[i] + k);
      }
      for (std::size_t i = 0; i < 2; ++i) PrefetchAhead(foot.eq8[i] + k);
      for (std::size_t i = 0; i < 3; ++i) {
        LoadLanes(F[i], foot.F_W[i] + k, count);
        LoadLanes(M[i], foot.M_W[i] + k, count);
        LoadLanes(p[i], foot.p_WS[i] + k, count);
        AndFinite(known, F[i]);
        AndFinite(known, M[i]);
        AndFinite(known, p[i]);
      }
      for (std::size_t i = 0; i < 2; ++i) LoadLanes(e[i], foot.eq8[i] + k, count);
      Mask4 in = {0, 0, 0, 0};
      for (std::size_t l = 0; l < count; ++l) in[l] = foot.in_contact[k + l] ? -1 : 0;
      all_known &= known;
      contact_known &= known | ~in;
      const Double4 d = p[2] - plane;
      const Double4 numerator_x = F[2] * p[0] - d * F[0] - M[1];
      const Double4 numerator_y = F[2] * p[1] - d * F[1] + M[0];
      all_x += known ? numerator_x : zero;
      all_y += known ? numerator_y : zero;
      fz_all += known ? F[2] : zero;
      const Mask4 pressing = known & in;
      exact_x += pressing ? numerator_x : zero;
      exact_y += pressing ? numerator_y : zero;
      fz += pressing ? F[2] : zero;
      eq8_x += pressing ? F[2] * e[0] : zero;
      eq8_y += pressing ? F[2] * e[1] : zero;
      feet_in_contact += pressing ? one : zero;
    }
    for (std::size_t i = 0; i < 2; ++i) {
      PrefetchAhead(out.exact[i] + k);
      PrefetchAhead(out.eq8[i] + k);
      PrefetchAhead(out.exact_unmasked[i] + k);
    }
    PrefetchAhead(out.fz_total + k);
    // Every foot known and the feet together pressing: the unmasked net ZMP.
    const Double4 unmasked_x = all_x / fz_all, unmasked_y = all_y / fz_all;
    const Mask4 pressing_together = all_known & (fz_all > zero);
    defined[2] += StorePoint(pressing_together, unmasked_x, unmasked_y, out.exact_unmasked[0] + k,
                             out.exact_unmasked[1] + k, count);
    // The feet in contact, each known, pressing together: the net ZMP (NaN in flight).
    const Mask4 standing = contact_known & (feet_in_contact > zero) & (fz > zero);
    StoreLanes(standing ? fz : nan, out.fz_total + k, count);
    const Double4 x = exact_x / fz, y = exact_y / fz;
    defined[0] += StorePoint(standing, x, y, out.exact[0] + k, out.exact[1] + k, count);
    const Double4 e_x = eq8_x / fz, e_y = eq8_y / fz;
    defined[1] += StorePoint(standing, e_x, e_y, out.eq8[0] + k, out.eq8[1] + k, count);
  }
  return defined;
}

}  // namespace

Eigen::Vector2d ExactCop(const Eigen::Vector3d& p_WS, const Eigen::Vector3d& F_W, const Eigen::Vector3d& M_W,
                         double z_plane) {
  const double d = p_WS.z() - z_plane;
  return {p_WS.x() + (-M_W.y() - d * F_W.x()) / F_W.z(), p_WS.y() + (M_W.x() - d * F_W.y()) / F_W.z()};
}

Eigen::Vector2d Eq8Cop(const Eigen::Vector3d& F_S, const Eigen::Vector3d& M_S) {
  return {-M_S.y() / F_S.z(), M_S.x() / F_S.z()};
}

void CompensateMassBelowSensor(const Eigen::Matrix3d& R_WS, double mass, const Eigen::Vector3d& p_ScomBelow_S,
                               double gravity, Eigen::Vector3d& F_S, Eigen::Vector3d& M_S) {
  const Eigen::Vector3d weight_S = R_WS.transpose() * Eigen::Vector3d(0.0, 0.0, -mass * gravity);
  F_S -= weight_S;
  M_S -= p_ScomBelow_S.cross(weight_S);
}

FootCop ComputeFootCop(const Channel& force, const Channel& moment, const FootGeometry& foot,
                       const FootMotion& foot_motion, const ActualZmpOptions& options) {
  const std::size_t n = force.series.size();
  ZMPKIT_DEMAND_MSG(moment.series.size() == n && static_cast<std::size_t>(foot_motion.p_WS.cols()) == n,
                "force, moment and poses on one time base");
  ZMPKIT_DEMAND_MSG(force.series.components() == 3 && moment.series.components() == 3, "3-component wrench channels");
  const auto N = static_cast<Eigen::Index>(n);
  FootCop cop;
  cop.F_W.resize(3, N);
  cop.M_W.resize(3, N);
  cop.eq8_unmasked.p.resize(2, N);
  cop.exact_unmasked.p.resize(2, N);
  FootCopRows rows;
  rows.F_S = force.series.values().data();
  rows.M_S = moment.series.values().data();
  for (Eigen::Index i = 0; i < 3; ++i) {
    rows.p_WS[i] = foot_motion.p_WS.row(i).data();
    rows.F_W[i] = cop.F_W.row(i).data();
    rows.M_W[i] = cop.M_W.row(i).data();
  }
  for (Eigen::Index i = 0; i < 9; ++i) rows.R_WS[i] = foot_motion.R_WS.row(i).data();
  for (Eigen::Index i = 0; i < 2; ++i) {
    rows.exact[i] = cop.exact_unmasked.p.row(i).data();
    rows.eq8[i] = cop.eq8_unmasked.p.row(i).data();
  }
  const bool compensate = options.compensate_mass_below_sensor && foot.mass_below_sensor_kg > 0.0;
  const std::array<std::size_t, 2> defined =
      FootCopLanes(rows, n, compensate, foot.mass_below_sensor_kg, options.gravity, foot.p_ScomBelow_S, options.plane_z);
  cop.exact_unmasked.undefined = n - defined[0];
  cop.eq8_unmasked.undefined = n - defined[1];
  cop.eq8 = cop.eq8_unmasked;
  cop.exact = cop.exact_unmasked;
  return cop;
}

void MaskFootCop(FootCop& cop, std::span<const std::uint8_t> in_contact) {
  const auto n = static_cast<std::size_t>(cop.F_W.cols());
  ZMPKIT_DEMAND_MSG(in_contact.size() == n, "one contact flag per sample");
  cop.eq8 = cop.eq8_unmasked;
  cop.exact = cop.exact_unmasked;
  for (ZmpSeries* s : {&cop.eq8, &cop.exact}) {
    double* const x = s->p.row(0).data();
    double* const y = s->p.row(1).data();
    std::size_t masked = 0;
    for (std::size_t k = 0; k < n; ++k) masked += !in_contact[k] && std::isfinite(x[k]) ? 1 : 0;
    s->undefined += masked;
    for (std::size_t k = 0; k < n; ++k) {
      x[k] = in_contact[k] ? x[k] : kNaN;
      y[k] = in_contact[k] ? y[k] : kNaN;
    }
  }
}

NetZmp ComputeNetZmp(std::span<const FootCop> cops, std::span<const FootMotion> motion,
                     std::span<const std::vector<std::uint8_t>> in_contact, double plane_z) {
  ZMPKIT_DEMAND_MSG(cops.size() == motion.size() && cops.size() == in_contact.size(), "one contact mask per foot");
  const std::size_t n = cops.empty() ? 0 : static_cast<std::size_t>(cops[0].F_W.cols());
  const auto N = static_cast<Eigen::Index>(n);
  NetZmp net;
  net.exact.p.resize(2, N);
  net.eq8.p.resize(2, N);
  net.exact_unmasked.p.resize(2, N);
  net.fz_total.resize(n);
  std::vector<NetFootRows> feet(cops.size());
  for (std::size_t f = 0; f < cops.size(); ++f) {
    ZMPKIT_DEMAND_MSG(in_contact[f].size() == n && motion[f].p_WS.cols() == N && cops[f].F_W.cols() == N,
                      "every foot on one time base");
    for (Eigen::Index i = 0; i < 3; ++i) {
      feet[f].F_W[i] = cops[f].F_W.row(i).data();
      feet[f].M_W[i] = cops[f].M_W.row(i).data();
      feet[f].p_WS[i] = motion[f].p_WS.row(i).data();
    }
    for (Eigen::Index i = 0; i < 2; ++i) feet[f].eq8[i] = cops[f].eq8_unmasked.p.row(i).data();
    feet[f].in_contact = in_contact[f].data();
  }
  NetRows out;
  for (Eigen::Index i = 0; i < 2; ++i) {
    out.exact[i] = net.exact.p.row(i).data();
    out.eq8[i] = net.eq8.p.row(i).data();
    out.exact_unmasked[i] = net.exact_unmasked.p.row(i).data();
  }
  out.fz_total = net.fz_total.data();
  const std::array<std::size_t, 3> defined = NetZmpLanes(feet, out, n, plane_z);
  net.exact.undefined = n - defined[0];
  net.eq8.undefined = n - defined[1];
  net.exact_unmasked.undefined = n - defined[2];
  return net;
}

}  // namespace zmpkit
