#include "analysis/support.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The series whose margin to the support polygon the analysis reports.
const char* const kMarginSeries[] = {"zmp_actual", "zmp_eq4", "zmp_full", "zmp_eq5", "zmp_eq6", "planned_zmp"};

std::vector<double> MarginOf(const std::vector<Polygon2>& support, const SeriesRows& p) {
  std::vector<double> margin(support.size(), kNaN);
  for (std::size_t k = 0; k < support.size(); ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    if (support[k].empty() || !std::isfinite(p(0, K)) || !std::isfinite(p(1, K))) continue;
    margin[k] = SignedDistance(support[k], Eigen::Vector2d(p(0, K), p(1, K)));
  }
  return margin;
}

}  // namespace

void ComputeSupport(ZmpAnalysis& a) {
  const std::size_t n = a.t.size();
  a.support_W.assign(n, {});
  std::vector<Eigen::Vector2d> corners;
  for (std::size_t k = 0; k < n; ++k) {
    corners.clear();
    for (const FootAnalysis& foot : a.feet) {
      if (foot.contact.in_contact[k]) corners.insert(corners.end(), foot.sole_W[k].begin(), foot.sole_W[k].end());
    }
    if (!corners.empty()) ConvexHull(corners, a.support_W[k]);
  }
  if (a.feet.empty()) return;
  for (const char* name : kMarginSeries) {
    if (const ZmpSeries* series = a.FindZmp(name)) a.margins.emplace_back(name, MarginOf(a.support_W, series->p));
  }
  a.margins.emplace_back("com", MarginOf(a.support_W, a.reference.com.topRows(2)));
}

void FlagSpikes(ZmpAnalysis& a) {
  const SpikeOptions& spikes = a.options.spikes;
  auto append = [&](std::vector<Flag> more) {
    a.flags.insert(a.flags.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  };
  for (const FootAnalysis& foot : a.feet) {
    const std::string& s = foot.geometry.sensor;
    append(FlagNearZeroForce(s, foot.fz, foot.contact.in_contact));
    append(FlagJumps("cop_eq8_unmasked:" + s, foot.cop.eq8_unmasked.p, a.dt, spikes.max_speed_mps));
    append(FlagJumps("cop_exact:" + s, foot.cop.exact.p, a.dt, spikes.max_speed_mps));
    auto sole = [&foot](std::size_t k) -> const Polygon2& { return foot.sole_W[k]; };
    append(FlagOutside("cop_exact:" + s, FlagCause::kOutsideSole, foot.cop.exact.p, sole, spikes.max_outside_sole_m));
  }
  auto support = [&a](std::size_t k) -> const Polygon2& { return a.support_W[k]; };
  for (const char* name : {"zmp_actual", "zmp_actual_unmasked", "zmp_eq4_raw", "zmp_eq4", "zmp_full"}) {
    const ZmpSeries* series = a.FindZmp(name);
    if (series == nullptr) continue;
    append(FlagJumps(name, series->p, a.dt, spikes.max_speed_mps));
    if (a.feet.empty()) continue;
    // A series with a margin has its distance to the support polygon at every sample already.
    const auto margin =
        std::find_if(a.margins.begin(), a.margins.end(), [&](const auto& m) { return m.first == name; });
    if (margin != a.margins.end()) {
      append(FlagOutsideDistance(name, FlagCause::kOutsideSupport, margin->second, 0.0));
    } else {
      append(FlagOutside(name, FlagCause::kOutsideSupport, series->p, support, 0.0));
    }
  }
  a.sweep.clear();
  for (const FootAnalysis& foot : a.feet) {
    auto sole = [&foot](std::size_t k) -> const Polygon2& { return foot.sole_W[k]; };
    a.sweep.push_back(SweepForceThreshold(foot.fz, foot.cop.eq8_unmasked.p, sole, a.options.sweep_thresholds_N, a.dt,
                                          spikes.max_outside_sole_m));
  }
}

}  // namespace zmpkit
