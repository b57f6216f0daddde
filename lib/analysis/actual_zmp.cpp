#include "zmpkit/analysis/actual_zmp.h"

#include <cmath>
#include <limits>

#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Matrix3d RotationAt(const SeriesRows& R, Eigen::Index k) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = R(3 * r + c, k);
  return out;
}

ZmpSeries NaNSeries(std::size_t n) {
  ZmpSeries s;
  s.p.setConstant(2, static_cast<Eigen::Index>(n), kNaN);
  s.undefined = n;
  return s;
}

void SetPoint(ZmpSeries& s, Eigen::Index k, const Eigen::Vector2d& p) {
  if (p.allFinite()) {
    s.p.col(k) = p;
    --s.undefined;
  }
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
  FootCop cop;
  cop.F_W.setConstant(3, static_cast<Eigen::Index>(n), kNaN);
  cop.M_W.setConstant(3, static_cast<Eigen::Index>(n), kNaN);
  cop.eq8_unmasked = NaNSeries(n);
  cop.exact_unmasked = NaNSeries(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    Eigen::Vector3d F_S = force.series.values().col(K);  // not sample(k), which allocates
    Eigen::Vector3d M_S = moment.series.values().col(K);
    const Eigen::Vector3d p_WS = foot_motion.p_WS.col(K);
    if (!F_S.allFinite() || !M_S.allFinite() || !p_WS.allFinite()) continue;
    const Eigen::Matrix3d R_WS = RotationAt(foot_motion.R_WS, K);
    if (options.compensate_mass_below_sensor && foot.mass_below_sensor_kg > 0.0) {
      CompensateMassBelowSensor(R_WS, foot.mass_below_sensor_kg, foot.p_ScomBelow_S, options.gravity, F_S, M_S);
    }
    const Eigen::Vector3d F_W = R_WS * F_S;
    const Eigen::Vector3d M_W = R_WS * M_S;
    cop.F_W.col(K) = F_W;
    cop.M_W.col(K) = M_W;
    if (F_W.z() == 0.0) continue;
    SetPoint(cop.exact_unmasked, K, ExactCop(p_WS, F_W, M_W, options.plane_z));
    // Eq.8 works in the sensor frame; the paper then places the point by the sensor's position.
    const Eigen::Vector2d local = Eq8Cop(F_S, M_S);
    const Eigen::Vector3d p_WEq8 = p_WS + R_WS * Eigen::Vector3d(local.x(), local.y(), 0.0);
    SetPoint(cop.eq8_unmasked, K, p_WEq8.head<2>());
  }
  cop.eq8 = cop.eq8_unmasked;
  cop.exact = cop.exact_unmasked;
  return cop;
}

void MaskFootCop(FootCop& cop, std::span<const std::uint8_t> in_contact) {
  const auto n = static_cast<std::size_t>(cop.F_W.cols());
  ZMPKIT_DEMAND_MSG(in_contact.size() == n, "one contact flag per sample");
  cop.eq8 = cop.eq8_unmasked;
  cop.exact = cop.exact_unmasked;
  for (std::size_t k = 0; k < n; ++k) {
    if (in_contact[k]) continue;
    const auto K = static_cast<Eigen::Index>(k);
    for (ZmpSeries* s : {&cop.eq8, &cop.exact}) {
      if (std::isfinite(s->p(0, K))) ++s->undefined;
      s->p.col(K).setConstant(kNaN);
    }
  }
}

NetZmp ComputeNetZmp(std::span<const FootCop> cops, std::span<const FootMotion> motion,
                     std::span<const std::vector<std::uint8_t>> in_contact, double plane_z) {
  ZMPKIT_DEMAND_MSG(cops.size() == motion.size() && cops.size() == in_contact.size(), "one contact mask per foot");
  const std::size_t n = cops.empty() ? 0 : static_cast<std::size_t>(cops[0].F_W.cols());
  NetZmp net;
  net.exact = NaNSeries(n);
  net.eq8 = NaNSeries(n);
  net.exact_unmasked = NaNSeries(n);
  net.fz_total.assign(n, kNaN);
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    // Per-foot numerators F_z·CoP, so the sum weights each foot by its load.
    Eigen::Vector2d exact = Eigen::Vector2d::Zero(), eq8 = Eigen::Vector2d::Zero(), all = Eigen::Vector2d::Zero();
    double fz = 0.0, fz_all = 0.0;
    int feet_in_contact = 0;
    bool all_known = true, contact_known = true;
    for (std::size_t f = 0; f < cops.size(); ++f) {
      const Eigen::Vector3d F_W = cops[f].F_W.col(K);
      const Eigen::Vector3d M_W = cops[f].M_W.col(K);
      const Eigen::Vector3d p_WS = motion[f].p_WS.col(K);
      if (!F_W.allFinite() || !M_W.allFinite() || !p_WS.allFinite()) {
        all_known = false;
        contact_known = contact_known && !in_contact[f][k];
        continue;
      }
      const double d = p_WS.z() - plane_z;
      const Eigen::Vector2d numerator(F_W.z() * p_WS.x() - d * F_W.x() - M_W.y(),
                                      F_W.z() * p_WS.y() - d * F_W.y() + M_W.x());
      all += numerator;
      fz_all += F_W.z();
      if (!in_contact[f][k]) continue;
      ++feet_in_contact;
      exact += numerator;
      fz += F_W.z();
      eq8 += F_W.z() * cops[f].eq8_unmasked.p.col(K);
    }
    if (all_known && fz_all > 0.0) SetPoint(net.exact_unmasked, K, all / fz_all);
    if (!contact_known || feet_in_contact == 0 || !(fz > 0.0)) continue;
    net.fz_total[k] = fz;
    SetPoint(net.exact, K, exact / fz);
    SetPoint(net.eq8, K, eq8 / fz);
  }
  return net;
}

}  // namespace zmpkit
