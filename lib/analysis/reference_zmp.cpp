#include "zmpkit/analysis/reference_zmp.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "analysis/vector_clones.h"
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

// Σ m(z̈ + g) and the two numerators of Eq.4, summed link by link over whole series.
struct ZmpSums {
  std::vector<double> vertical, x, y;
  explicit ZmpSums(std::size_t n) : vertical(n, 0.0), x(n, 0.0), y(n, 0.0) {}

  void AddPointMass(double m, const double* px, const double* py, const double* pz, const double* ax,
                    const double* ay, const double* az, double z_plane, double g) {
    AddPointMassTo(vertical.size(), vertical.data(), x.data(), y.data(), m, px, py, pz, ax, ay, az, z_plane, g);
  }
  void AddSpinRate(const double* rate_x, const double* rate_y) {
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

// Bodies' coordinates (three rows each), smoothed, with their accelerations (smoothed) and raw
// accelerations. Several bodies at once: their rows go through the batched smoothing together,
// four lanes at a time (one body alone would leave a lane of four empty).
struct PointTracks {
  std::vector<std::vector<double>> p, a, a_raw;  // row 3 b + i: coordinate i of body b
  PointTracks(std::size_t bodies, std::size_t n)
      : p(3 * bodies, std::vector<double>(n)), a(p), a_raw(p) {}

  // Rows [first_row, first_row + 3 bodies) of `rows`; `bodies` at most the count made for.
  void Fill(const SeriesRows& rows, Eigen::Index first_row, std::size_t bodies, const Differentiator& d) {
    const std::size_t count = 3 * bodies;
    const std::vector<std::span<const double>> raw = RowsToRead(rows, first_row, static_cast<Eigen::Index>(count));
    const std::vector<std::span<double>> smoothed(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(count));
    d.SmoothRows(raw, smoothed);
    for (std::size_t r = 0; r < count; ++r) {
      d.DifferentiateSmoothed(p[r], 2, a[r]);
      d.RawDerivative(raw[r], 2, a_raw[r]);
    }
  }
};

// How many links ComputeReferenceZmps smooths together: 12 rows, three full batches of four.
constexpr std::size_t kBodiesAtOnce = 4;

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

  // Eq.4 and the full form, link by link (in the links' order, whatever the grouping).
  ZmpSums sums(n), sums_raw(n);
  PointTracks track(std::min(kBodiesAtOnce, motion.links.size()), n);
  for (std::size_t first = 0; first < motion.links.size(); first += kBodiesAtOnce) {
    const std::size_t bodies = std::min(kBodiesAtOnce, motion.links.size() - first);
    track.Fill(motion.p_WLcom, static_cast<Eigen::Index>(3 * first), bodies, differentiator);
    for (std::size_t j = 0; j < bodies; ++j) {
      const std::size_t b = first + j;
      const auto row = static_cast<Eigen::Index>(3 * b);
      const double m = motion.link_mass[b];
      sums.AddPointMass(m, track.p[3 * j].data(), track.p[3 * j + 1].data(), track.p[3 * j + 2].data(),
                        track.a[3 * j].data(), track.a[3 * j + 1].data(), track.a[3 * j + 2].data(), zp, g);
      sums_raw.AddPointMass(m, motion.p_WLcom.row(row).data(), motion.p_WLcom.row(row + 1).data(),
                            motion.p_WLcom.row(row + 2).data(), track.a_raw[3 * j].data(),
                            track.a_raw[3 * j + 1].data(), track.a_raw[3 * j + 2].data(), zp, g);
    }
  }
  out.eq4 = sums.Divide(min_vertical);
  out.eq4_raw = sums_raw.Divide(min_vertical);

  // The spin rate: the links' angular momentum about their CoMs, differentiated once more.
  std::vector<double> rate[2], rate_raw[2];
  for (int i = 0; i < 2; ++i) {
    rate[i].resize(n);
    rate_raw[i].resize(n);
    differentiator.DifferentiateSmoothed({motion.spin_W.row(i).data(), n}, 1, rate[i]);
    differentiator.RawDerivative({motion.spin_raw_W.row(i).data(), n}, 1, rate_raw[i]);
  }
  sums.AddSpinRate(rate[0].data(), rate[1].data());
  sums_raw.AddSpinRate(rate_raw[0].data(), rate_raw[1].data());
  out.full = sums.Divide(min_vertical);
  out.full_raw = sums_raw.Divide(min_vertical);

  // The whole-body CoM: Eq.5 with the total mass, and Eq.6 with a constant height.
  PointTracks com(1, n);
  com.Fill(motion.p_WCom, 0, 1, differentiator);
  ZmpSums com_sums(n), com_sums_raw(n);
  const double M = motion.total_mass;
  com_sums.AddPointMass(M, com.p[0].data(), com.p[1].data(), com.p[2].data(), com.a[0].data(), com.a[1].data(),
                        com.a[2].data(), zp, g);
  com_sums_raw.AddPointMass(M, motion.p_WCom.row(0).data(), motion.p_WCom.row(1).data(), motion.p_WCom.row(2).data(),
                            com.a_raw[0].data(), com.a_raw[1].data(), com.a_raw[2].data(), zp, g);
  out.eq5 = com_sums.Divide(min_vertical);
  out.eq5_raw = com_sums_raw.Divide(min_vertical);

  out.com.resize(3, static_cast<Eigen::Index>(n));
  out.com_acc.resize(3, static_cast<Eigen::Index>(n));
  for (int i = 0; i < 3; ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      out.com(i, static_cast<Eigen::Index>(k)) = com.p[i][k];
      out.com_acc(i, static_cast<Eigen::Index>(k)) = com.a[i][k];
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
