#include "zmpkit/analysis/balance.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// ω per sample from the CoM's height above the plane (row 2 of `com`), or the constant height.
std::vector<double> OmegaOf(const SeriesRows& com, double constant_height, double plane_z, double gravity) {
  const auto n = static_cast<std::size_t>(com.cols());
  std::vector<double> omega(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double h = std::isnan(constant_height) ? com(2, static_cast<Eigen::Index>(k)) - plane_z : constant_height;
    omega[k] = PendulumFrequency(h, gravity);
  }
  return omega;
}

// The CMP from a ZMP series and the momentum's rate, over Σ M (z̈_c + g) of the CoM acceleration.
ZmpSeries CmpSeries(const ZmpSeries& zmp, const SeriesRows& momentum_rate, const SeriesRows& com_acc, double total_mass,
                    double gravity, double min_vertical) {
  const Eigen::Index n = zmp.p.cols();
  ZmpSeries out;
  out.p.resize(2, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double vertical = total_mass * (com_acc(2, k) + gravity);
    Eigen::Vector2d cmp = Eigen::Vector2d::Constant(kNaN);
    if (vertical >= min_vertical) {
      cmp = CmpFromZmp(zmp.p.col(k), momentum_rate.col(k), vertical);
    }
    out.p.col(k) = cmp;
    if (!cmp.allFinite()) {
      out.p.col(k).setConstant(kNaN);
      ++out.undefined;
    }
  }
  return out;
}

// The CMP of the feet's summed ground force in contact and the smoothed CoM.
ZmpSeries ActualCmp(const SeriesRows& com, std::span<const FootCop> cops,
                    std::span<const std::vector<std::uint8_t>> in_contact, double plane_z) {
  const Eigen::Index n = com.cols();
  ZmpSeries out;
  out.p.resize(2, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    bool any = false;
    for (std::size_t f = 0; f < cops.size(); ++f) {
      if (!in_contact[f][static_cast<std::size_t>(k)]) continue;
      force += cops[f].F_W.col(k);
      any = true;
    }
    const Eigen::Vector2d cmp = any ? CmpFromForce(com.col(k), force, plane_z) : Eigen::Vector2d::Constant(kNaN);
    out.p.col(k) = cmp;
    if (!cmp.allFinite()) {
      out.p.col(k).setConstant(kNaN);
      ++out.undefined;
    }
  }
  return out;
}

// The mean CoM height above the plane over the known samples (Eq.6's default h_ref too).
double MeanHeight(const SeriesRows& com, double plane_z) {
  double sum = 0.0;
  std::size_t count = 0;
  for (Eigen::Index k = 0; k < com.cols(); ++k) {
    if (std::isfinite(com(2, k))) {
      sum += com(2, k) - plane_z;
      ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : kNaN;
}

const std::vector<double>* MarginNamed(std::span<const std::pair<std::string, std::vector<double>>> margins,
                                       std::string_view name) {
  for (const auto& [series, margin] : margins) {
    if (series == name) return &margin;
  }
  return nullptr;
}

// The least of `margin` over the samples [begin, end) (NaN when none is known).
double LeastOver(const std::vector<double>& margin, std::size_t begin, std::size_t end) {
  double least = kInf;
  for (std::size_t k = begin; k < std::min(end, margin.size()); ++k) {
    if (std::isfinite(margin[k])) least = std::min(least, margin[k]);
  }
  return std::isfinite(least) ? least : kNaN;
}

double At(const std::vector<double>* margin, std::size_t k) {
  return margin != nullptr && k < margin->size() ? (*margin)[k] : kNaN;
}

// The balance series whose margins are summarised, in the order the summaries list them.
constexpr const char* kBalanceMarginSeries[] = {"dcm", "xcom", "cmp", "cmp_actual"};

}  // namespace

std::string CheckBalanceOptions(const BalanceOptions& options) {
  if (!std::isnan(options.dcm_height_m) && !(options.dcm_height_m > 0.0 && std::isfinite(options.dcm_height_m))) {
    return fmt::format("a capture-point height of {} m is not a positive height (or 'auto')", options.dcm_height_m);
  }
  if (!std::isnan(options.xcom_length_m) && !(options.xcom_length_m > 0.0 && std::isfinite(options.xcom_length_m))) {
    return fmt::format("an XCoM pendulum length of {} m is not a positive length", options.xcom_length_m);
  }
  return {};
}

double PendulumFrequency(double height_m, double gravity) {
  if (!(height_m > 0.0 && std::isfinite(height_m) && gravity > 0.0)) return kNaN;
  return std::sqrt(gravity / height_m);
}

ZmpSeries ExtrapolatedCom(const SeriesRows& com, const SeriesRows& com_vel, std::span<const double> omega) {
  ZMPKIT_DEMAND_MSG(com.cols() == com_vel.cols() && static_cast<std::size_t>(com.cols()) == omega.size(),
                    "one CoM, velocity and ω per sample");
  const Eigen::Index n = com.cols();
  ZmpSeries out;
  out.p.resize(2, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double w = omega[static_cast<std::size_t>(k)];
    const double x = com(0, k) + com_vel(0, k) / w;
    const double y = com(1, k) + com_vel(1, k) / w;
    if (std::isfinite(x) && std::isfinite(y) && w > 0.0) {
      out.p(0, k) = x;
      out.p(1, k) = y;
    } else {
      out.p(0, k) = out.p(1, k) = kNaN;
      ++out.undefined;
    }
  }
  return out;
}

Eigen::Vector2d CmpFromZmp(const Eigen::Vector2d& zmp, const Eigen::Vector2d& momentum_rate, double vertical_force) {
  if (!(vertical_force > 0.0) || !zmp.allFinite() || !momentum_rate.allFinite()) return Eigen::Vector2d::Constant(kNaN);
  return {zmp.x() + momentum_rate.y() / vertical_force, zmp.y() - momentum_rate.x() / vertical_force};
}

Eigen::Vector2d CmpFromForce(const Eigen::Vector3d& p_WCom, const Eigen::Vector3d& F_W, double z_plane) {
  if (!(F_W.z() > 0.0) || !p_WCom.allFinite() || !F_W.allFinite()) return Eigen::Vector2d::Constant(kNaN);
  const double height = p_WCom.z() - z_plane;
  return {p_WCom.x() - height * F_W.x() / F_W.z(), p_WCom.y() - height * F_W.y() / F_W.z()};
}

double TimeToBoundary(PolygonView polygon, const Eigen::Vector2d& p, const Eigen::Vector2d& v) {
  if (polygon.empty() || !p.allFinite() || !v.allFinite()) return kNaN;
  for (const Eigen::Vector2d& vertex : polygon) {
    if (!vertex.allFinite()) return kNaN;
  }
  if (polygon.size() < 3) return 0.0;  // a point or a segment has no inside
  // Inside a convex polygon the ray p + v t leaves through the edge whose half-plane it leaves
  // first: over the edges it moves out of, the least t at which it crosses the edge's line. On or
  // outside some edge's line (no SignedDistance needed: the same half-plane values say it), 0.
  const double orientation = Area(polygon) >= 0.0 ? 1.0 : -1.0;
  double least = kInf;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d edge = polygon[(i + 1) % polygon.size()] - a;
    const double inside = orientation * Cross(edge, p - a);  // > 0: p strictly on the inner side
    if (!(inside > 0.0)) return 0.0;
    const double rate = orientation * Cross(edge, v);  // < 0: moving out
    if (rate < 0.0) least = std::min(least, inside / -rate);
  }
  return least;
}

BalanceSeries ComputeBalanceSeries(const ReferenceZmps& reference, const SeriesRows& com_raw, double total_mass,
                                   const BalanceOptions& options,
                                   double plane_z, double gravity, double min_vertical,
                                   std::span<const FootCop> cops, std::span<const std::vector<std::uint8_t>> in_contact) {
  ZMPKIT_DEMAND_MSG(CheckBalanceOptions(options).empty(), "balance options checked by Analyze");
  ZMPKIT_DEMAND_MSG(cops.size() == in_contact.size(), "one contact flag series per foot");
  const auto n = static_cast<std::size_t>(reference.com.cols());
  BalanceSeries out;

  // The capture point: ω from the smoothed (raw) CoM's own height, or the constant h_ref.
  out.dcm_height_m = options.dcm_height_m;
  out.dcm_height_source = std::isnan(options.dcm_height_m) ? "instantaneous CoM height above the ZMP plane" : "given";
  out.dcm_omega = OmegaOf(reference.com, options.dcm_height_m, plane_z, gravity);
  out.dcm_omega_raw = OmegaOf(com_raw, options.dcm_height_m, plane_z, gravity);
  out.dcm = ExtrapolatedCom(reference.com, reference.com_vel, out.dcm_omega);
  out.dcm_raw = ExtrapolatedCom(com_raw, reference.com_vel_raw, out.dcm_omega_raw);

  out.dcm_vel.resize(2, static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    const double w = out.dcm_omega[k];
    // d(1/ω)/dt = ż / (2 h ω) for ω = √(g / h), h = z_c − z_p; zero for a constant h.
    const double inverse_rate = std::isnan(options.dcm_height_m)
                                    ? reference.com_vel(2, K) / (2.0 * (reference.com(2, K) - plane_z) * w)
                                    : 0.0;
    for (int i = 0; i < 2; ++i) {
      out.dcm_vel(i, K) = reference.com_vel(i, K) + reference.com_acc(i, K) / w + reference.com_vel(i, K) * inverse_rate;
    }
  }

  // Hof's XCoM: a constant ω0 = √(g / l).
  out.xcom_length_m = std::isnan(options.xcom_length_m) ? MeanHeight(reference.com, plane_z) : options.xcom_length_m;
  out.xcom_length_source = std::isnan(options.xcom_length_m) ? "mean CoM height above the ZMP plane" : "given";
  out.xcom_omega0 = PendulumFrequency(out.xcom_length_m, gravity);
  const std::vector<double> omega0(n, out.xcom_omega0);
  out.xcom = ExtrapolatedCom(reference.com, reference.com_vel, omega0);
  out.xcom_raw = ExtrapolatedCom(com_raw, reference.com_vel_raw, omega0);

  out.cmp = CmpSeries(reference.full, reference.momentum_rate, reference.com_acc, total_mass, gravity, min_vertical);
  out.cmp_raw =
      CmpSeries(reference.full_raw, reference.momentum_rate_raw, reference.com_acc_raw, total_mass, gravity, min_vertical);
  if (!cops.empty()) out.cmp_actual = ActualCmp(reference.com, cops, in_contact, plane_z);
  return out;
}

void SummarizeBalance(BalanceSeries& balance, const PolygonSeries& support,
                      std::span<const std::pair<std::string, std::vector<double>>> margins,
                      std::span<const Phase> phase, std::span<const Step> steps, std::span<const double> t) {
  const auto n = static_cast<std::size_t>(balance.dcm.p.cols());
  balance.dcm_time_to_boundary.assign(n, kNaN);
  if (support.size() == n) {
    for (std::size_t k = 0; k < n; ++k) {
      const auto K = static_cast<Eigen::Index>(k);
      balance.dcm_time_to_boundary[k] = TimeToBoundary(support[k], balance.dcm.p.col(K), balance.dcm_vel.col(K));
    }
  }

  balance.margin_summaries.clear();
  const Phase phases[] = {Phase::kSingleLeft, Phase::kSingleRight, Phase::kDouble};
  for (const char* name : kBalanceMarginSeries) {
    const std::vector<double>* margin = MarginNamed(margins, name);
    if (margin == nullptr) continue;
    for (int scope = -1; scope < 3; ++scope) {
      BalanceMarginSummary s;
      s.series = name;
      s.scope = scope < 0 ? "all" : std::string(ToString(phases[scope]));
      double least = kInf, sum = 0.0;
      for (std::size_t k = 0; k < margin->size(); ++k) {
        const double m = (*margin)[k];
        if (!std::isfinite(m) || (scope >= 0 && (k >= phase.size() || phase[k] != phases[scope]))) continue;
        ++s.samples;
        sum += m;
        if (m < least) {
          least = m;
          s.min_margin_time_s = k < t.size() ? t[k] : kNaN;
        }
      }
      if (s.samples > 0) {
        s.min_margin_m = least;
        s.mean_margin_m = sum / static_cast<double>(s.samples);
      }
      balance.margin_summaries.push_back(s);
    }
  }

  balance.steps.clear();
  const std::vector<double>* dcm = MarginNamed(margins, "dcm");
  const std::vector<double>* xcom = MarginNamed(margins, "xcom");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Step& step = steps[i];
    BalanceStepSummary s;
    s.step = i;
    s.foot = step.foot;
    s.liftoff_s = step.liftoff_s;
    s.touchdown_s = step.touchdown_s;
    if (dcm != nullptr) s.min_dcm_margin_m = LeastOver(*dcm, step.swing.begin, step.swing.end);
    if (xcom != nullptr) s.min_xcom_margin_m = LeastOver(*xcom, step.swing.begin, step.swing.end);
    // The touchdown sample is the first with the foot down again (swing is half-open).
    s.dcm_margin_at_touchdown_m = At(dcm, step.swing.end);
    s.xcom_margin_at_touchdown_m = At(xcom, step.swing.end);
    balance.steps.push_back(s);
  }
}

}  // namespace zmpkit
