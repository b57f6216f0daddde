#include "zmpkit/analysis/reference_zmp.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "analysis/vector_clones.h"
#include "zmpkit/analysis/filters.h"
#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The sums are never the inputs (__restrict): the compiler then vectorises the loop without
// checking nine pointers against each other at run time, which it gives up on.
ZMPKIT_VECTOR_CLONES void AddPointMassTo(std::size_t n, double* __restrict vertical, double* __restrict x,
                                         double* __restrict y, double m, const double* __restrict px,
                                         const double* __restrict py, const double* __restrict pz,
                                         const double* __restrict ax, const double* __restrict ay,
                                         const double* __restrict az, double z_plane, double g) {
  for (std::size_t k = 0; k < n; ++k) {
    const double w = m * (az[k] + g);
    const double height = pz[k] - z_plane;
    vertical[k] += w;
    x[k] += w * px[k] - m * ax[k] * height;
    y[k] += w * py[k] - m * ay[k] * height;
  }
}

// Σ m(z̈ + g) and the two numerators of Eq.4, over whole series.
struct ZmpSums {
  std::vector<double> vertical, x, y;
  explicit ZmpSums(std::size_t n) : vertical(n, 0.0), x(n, 0.0), y(n, 0.0) {}

  void AddPointMass(double m, const double* px, const double* py, const double* pz, const double* ax,
                    const double* ay, const double* az, double z_plane, double g) {
    AddPointMassTo(vertical.size(), vertical.data(), x.data(), y.data(), m, px, py, pz, ax, ay, az, z_plane, g);
  }
  // An angular momentum's rate about the CoM, [kg·m²/s²].
  void AddMomentumRate(const double* rate_x, const double* rate_y) {
    for (std::size_t k = 0; k < vertical.size(); ++k) {
      x[k] -= rate_y[k];
      y[k] += rate_x[k];
    }
  }
  ZmpSeries Divide(double min_vertical) const {
    const std::size_t n = vertical.size();
    ZmpSeries out;
    out.p.resize(2, static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
      const auto K = static_cast<Eigen::Index>(k);
      if (std::isfinite(vertical[k]) && vertical[k] >= min_vertical && std::isfinite(x[k]) && std::isfinite(y[k])) {
        out.p(0, K) = x[k] / vertical[k];
        out.p(1, K) = y[k] / vertical[k];
      } else {
        out.p(0, K) = out.p(1, K) = kNaN;
        ++out.undefined;
      }
    }
    return out;
  }
};

// A body's coordinates (three rows), smoothed, with their accelerations (smoothed) and raw
// accelerations.
struct PointTrack {
  std::vector<std::vector<double>> p, v, a, v_raw, a_raw;  // row i: coordinate i
  explicit PointTrack(std::size_t n) : p(3, std::vector<double>(n)), v(p), a(p), v_raw(p), a_raw(p) {}

  void Fill(const SeriesRows& rows, const Differentiator& d) {
    const std::vector<std::span<const double>> raw = RowsToRead(rows, 0, 3);
    const std::vector<std::span<double>> smoothed(p.begin(), p.end());
    d.SmoothRows(raw, smoothed);
    for (std::size_t r = 0; r < 3; ++r) {
      d.DifferentiateSmoothed(p[r], 1, v[r]);
      d.DifferentiateSmoothed(p[r], 2, a[r]);
      d.RawDerivative(raw[r], 1, v_raw[r]);
      d.RawDerivative(raw[r], 2, a_raw[r]);
    }
  }
  // The same, with the velocity from logged rates (--derivatives): smoothed as the positions are,
  // and differentiated once for the acceleration instead of the position twice. The raw series
  // stay the positions' finite differences.
  void FillWithVelocity(const SeriesRows& rows, const SeriesRows& velocity, const Differentiator& d) {
    Fill(rows, d);
    const std::vector<std::span<const double>> logged = RowsToRead(velocity, 0, 3);
    const std::vector<std::span<double>> smoothed(v.begin(), v.end());
    d.SmoothRows(logged, smoothed);
    for (std::size_t r = 0; r < 3; ++r) d.DifferentiateSmoothed(v[r], 1, a[r]);
  }
};

// The x and y rates of an angular momentum given at the samples, differentiated as a smoothed
// series (it came from smoothed rates).
struct MomentumRate {
  std::vector<double> x, y;
  MomentumRate(const SeriesRows& momentum, const Differentiator& d) {
    const auto n = static_cast<std::size_t>(momentum.cols());
    x.resize(n);
    y.resize(n);
    d.DifferentiateSmoothed({momentum.row(0).data(), n}, 1, x);
    d.DifferentiateSmoothed({momentum.row(1).data(), n}, 1, y);
  }
};

// The rate at each sample k of a momentum given between samples (entry k: between k − 1 and k),
// (between[k + 1] − between[k]) / dt. At the ends of each run of known values, which have one
// side only, the rate is extrapolated from the next two inside, as SecondDerivative's end stencil
// does (one inside: copied; none: NaN).
void RateOfMomentumBetweenSamples(std::span<const double> between, double dt, std::span<double> rate) {
  std::fill(rate.begin(), rate.end(), std::numeric_limits<double>::quiet_NaN());
  for (const SampleInterval& run : FiniteRuns(between)) {
    // Samples begin - 1 .. run.end - 1 are known; rates inside at begin .. run.end - 2. Entry 0 has
    // no sample before it to be between (TrialMotion makes it NaN).
    const std::size_t begin = std::max<std::size_t>(run.begin, 1);
    if (run.end < begin + 2) continue;
    const std::size_t first = begin - 1, last = run.end - 1;
    for (std::size_t k = begin; k < last; ++k) rate[k] = (between[k + 1] - between[k]) / dt;
    if (run.end == begin + 2) {
      rate[first] = rate[last] = rate[begin];
    } else {
      rate[first] = 2.0 * rate[first + 1] - rate[first + 2];
      rate[last] = 2.0 * rate[last - 1] - rate[last - 2];
    }
  }
}

struct MomentumRateBetweenSamples {
  std::vector<double> x, y;
  MomentumRateBetweenSamples(const SeriesRows& between, double dt) {
    const auto n = static_cast<std::size_t>(between.cols());
    x.resize(n);
    y.resize(n);
    RateOfMomentumBetweenSamples({between.row(0).data(), n}, dt, x);
    RateOfMomentumBetweenSamples({between.row(1).data(), n}, dt, y);
  }
};

}  // namespace

Eigen::Vector2d MultiBodyZmp(std::span<const double> masses, std::span<const Eigen::Vector3d> p_WI,
                             std::span<const Eigen::Vector3d> a_WI, const Eigen::Vector3d& spin_rate_W,
                             double z_plane, double gravity) {
  ZMPKIT_DEMAND_MSG(masses.size() == p_WI.size() && masses.size() == a_WI.size(), "one position and acceleration per mass");
  double vertical = 0.0, x = 0.0, y = 0.0;
  for (std::size_t i = 0; i < masses.size(); ++i) {
    const double w = masses[i] * (a_WI[i].z() + gravity);
    vertical += w;
    x += w * p_WI[i].x() - masses[i] * a_WI[i].x() * (p_WI[i].z() - z_plane);
    y += w * p_WI[i].y() - masses[i] * a_WI[i].y() * (p_WI[i].z() - z_plane);
  }
  x -= spin_rate_W.y();
  y += spin_rate_W.x();
  if (!(vertical > 0.0)) return Eigen::Vector2d::Constant(kNaN);
  return {x / vertical, y / vertical};
}

Eigen::Vector2d CartTableZmp(const Eigen::Vector3d& p_WCom, const Eigen::Vector3d& a_WCom, double h_ref, double gravity) {
  return {p_WCom.x() - h_ref * a_WCom.x() / gravity, p_WCom.y() - h_ref * a_WCom.y() / gravity};
}

ReferenceZmps ComputeReferenceZmps(const TrialMotion& motion, const Differentiator& differentiator,
                                   const ReferenceZmpOptions& options) {
  const auto n = static_cast<std::size_t>(motion.p_WCom.cols());
  const double g = options.gravity;
  const double zp = options.plane_z;
  const double min_vertical = options.min_vertical_force_ratio * motion.total_mass * g;
  ReferenceZmps out;

  // Eq.5, the whole body as one mass at its CoM; then Eq.4, which adds the rate of the links'
  // orbital angular momentum about the CoM, and the full form, which adds their spin as well.
  // Eq.4's sum over the links is Eq.5's terms plus that rate, exactly: with L the orbital momentum,
  //   Σ m_i ((z̈_i + g) x_i − ẍ_i (z_i − z_p)) = M ((z̈_c + g) x_c − ẍ_c (z_c − z_p)) − L̇_y,
  // and with +L̇_x for y (docs/analysis.md). So no link's acceleration is needed, only the CoM's
  // and the momenta's rates.
  PointTrack com(n);
  if (motion.com_velocity_logged) {
    com.FillWithVelocity(motion.p_WCom, motion.v_WCom, differentiator);
  } else {
    com.Fill(motion.p_WCom, differentiator);
  }
  ZmpSums sums(n), sums_raw(n);
  const double M = motion.total_mass;
  sums.AddPointMass(M, com.p[0].data(), com.p[1].data(), com.p[2].data(), com.a[0].data(), com.a[1].data(),
                    com.a[2].data(), zp, g);
  sums_raw.AddPointMass(M, motion.p_WCom.row(0).data(), motion.p_WCom.row(1).data(), motion.p_WCom.row(2).data(),
                        com.a_raw[0].data(), com.a_raw[1].data(), com.a_raw[2].data(), zp, g);
  out.eq5 = sums.Divide(min_vertical);
  out.eq5_raw = sums_raw.Divide(min_vertical);

  const MomentumRate orbital(motion.orbital_W, differentiator);
  const MomentumRateBetweenSamples orbital_raw(motion.orbital_raw_W, motion.dt);
  sums.AddMomentumRate(orbital.x.data(), orbital.y.data());
  sums_raw.AddMomentumRate(orbital_raw.x.data(), orbital_raw.y.data());
  out.eq4 = sums.Divide(min_vertical);
  out.eq4_raw = sums_raw.Divide(min_vertical);

  const MomentumRate spin(motion.spin_W, differentiator);
  std::vector<double> spin_raw[2] = {std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < 2; ++i) differentiator.RawDerivative({motion.spin_raw_W.row(i).data(), n}, 1, spin_raw[i]);
  sums.AddMomentumRate(spin.x.data(), spin.y.data());
  sums_raw.AddMomentumRate(spin_raw[0].data(), spin_raw[1].data());
  out.full = sums.Divide(min_vertical);
  out.full_raw = sums_raw.Divide(min_vertical);
  out.momentum_rate.resize(2, static_cast<Eigen::Index>(n));
  out.momentum_rate_raw.resize(2, static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    out.momentum_rate(0, K) = orbital.x[k] + spin.x[k];
    out.momentum_rate(1, K) = orbital.y[k] + spin.y[k];
    out.momentum_rate_raw(0, K) = orbital_raw.x[k] + spin_raw[0][k];
    out.momentum_rate_raw(1, K) = orbital_raw.y[k] + spin_raw[1][k];
  }

  out.com.resize(3, static_cast<Eigen::Index>(n));
  out.com_acc.resize(3, static_cast<Eigen::Index>(n));
  out.com_vel.resize(3, static_cast<Eigen::Index>(n));
  out.com_vel_raw.resize(3, static_cast<Eigen::Index>(n));
  out.com_acc_raw.resize(3, static_cast<Eigen::Index>(n));
  for (int i = 0; i < 3; ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      const auto K = static_cast<Eigen::Index>(k);
      out.com(i, K) = com.p[i][k];
      out.com_acc(i, K) = com.a[i][k];
      out.com_vel(i, K) = com.v[i][k];
      out.com_vel_raw(i, K) = com.v_raw[i][k];
      out.com_acc_raw(i, K) = com.a_raw[i][k];
    }
  }

  if (std::isfinite(options.h_ref_m)) {
    out.h_ref_m = options.h_ref_m;
    out.h_ref_source = "given";
  } else {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double z = motion.p_WCom(2, static_cast<Eigen::Index>(k));
      if (std::isfinite(z)) { sum += z - zp; ++count; }
    }
    out.h_ref_m = count > 0 ? sum / static_cast<double>(count) : kNaN;
    out.h_ref_source = "mean CoM height above the ZMP plane";
  }
  auto cart_table = [&](const std::vector<std::vector<double>>& p, const std::vector<std::vector<double>>& a, bool raw) {
    ZmpSeries s;
    s.p.resize(2, static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
      const auto K = static_cast<Eigen::Index>(k);
      const double x = raw ? motion.p_WCom(0, K) : p[0][k];
      const double y = raw ? motion.p_WCom(1, K) : p[1][k];
      s.p(0, K) = x - out.h_ref_m * a[0][k] / g;
      s.p(1, K) = y - out.h_ref_m * a[1][k] / g;
      if (!std::isfinite(s.p(0, K)) || !std::isfinite(s.p(1, K))) {
        s.p(0, K) = s.p(1, K) = kNaN;
        ++s.undefined;
      }
    }
    return s;
  };
  out.eq6 = cart_table(com.p, com.a, false);
  out.eq6_raw = cart_table(com.p, com.a_raw, true);
  return out;
}

}  // namespace zmpkit
