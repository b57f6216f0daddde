#include "analysis/comparisons.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

std::span<const double> Row(const SeriesRows& rows, Eigen::Index r) {
  return {rows.row(r).data(), static_cast<std::size_t>(rows.cols())};
}

// The lag of a behind b: cross-correlation is O(n·L), too slow at 1 kHz over ±0.3 s (600 lags),
// so search block means at about 100 Hz first, then refine at the full rate around the coarse peak.
LagEstimate EstimateLagCoarseToFine(std::span<const double> a, std::span<const double> b, double dt, double max_lag_s) {
  const auto block = static_cast<std::size_t>(std::max(1.0, std::floor(0.01 / dt)));
  if (block == 1) return EstimateLag(a, b, dt, max_lag_s);
  auto decimate = [block](std::span<const double> x) {
    std::vector<double> out(x.size() / block);
    for (std::size_t i = 0; i < out.size(); ++i) {
      double sum = 0.0;
      for (std::size_t j = 0; j < block; ++j) sum += x[i * block + j];  // NaN anywhere makes the block NaN
      out[i] = sum / static_cast<double>(block);
    }
    return out;
  };
  const std::vector<double> a_coarse = decimate(a), b_coarse = decimate(b);
  const LagEstimate coarse = EstimateLag(a_coarse, b_coarse, dt * static_cast<double>(block), max_lag_s);
  if (!std::isfinite(coarse.lag_s)) return coarse;
  // a(t) ≈ b(t − lag): search again at full rate around the coarse lag, reading b where it lies.
  // The coarse peak is interpolated to a tenth of a block or better: ±3 samples cover the rest.
  const auto shift = static_cast<std::ptrdiff_t>(std::lround(coarse.lag_s / dt));
  return EstimateLagAround(a, b, shift, dt, 3.5 * dt);
}

// The phases each comparison is also made in, in the order they are reported after "all".
constexpr Phase kComparedPhases[] = {Phase::kSingleLeft, Phase::kSingleRight, Phase::kDouble};

// Each sample's index into kComparedPhases (flight: none, past the end).
std::vector<std::uint8_t> ComparedPhaseOf(std::span<const Phase> phase) {
  std::vector<std::uint8_t> group(phase.size(), static_cast<std::uint8_t>(std::size(kComparedPhases)));
  for (std::size_t k = 0; k < phase.size(); ++k) {
    for (std::size_t g = 0; g < std::size(kComparedPhases); ++g) {
      if (phase[k] == kComparedPhases[g]) group[k] = static_cast<std::uint8_t>(g);
    }
  }
  return group;
}

// Overall (with the lags) and, when the feet are known, per phase: `phase_group` from
// ComparedPhaseOf.
void Compare(ZmpAnalysis& a, std::span<const std::uint8_t> phase_group, const std::string& name_a,
             const ZmpSeries& series_a, const std::string& name_b, const ZmpSeries& series_b) {
  const std::vector<PlanarErrorStats> stats =
      ComparePlanarByGroup(Row(series_a.p, 0), Row(series_a.p, 1), Row(series_b.p, 0), Row(series_b.p, 1), a.t,
                           phase_group, a.feet.empty() ? 0 : std::size(kComparedPhases));
  auto add = [&](const std::string& scope, const PlanarErrorStats& scope_stats) {
    Comparison c;
    c.a = name_a;
    c.b = name_b;
    c.scope = scope;
    c.x = scope_stats.x;
    c.y = scope_stats.y;
    c.planar = scope_stats.planar;
    if (scope == "all") {
      c.lag_x = EstimateLagCoarseToFine(Row(series_a.p, 0), Row(series_b.p, 0), a.dt, a.options.max_lag_s);
      c.lag_y = EstimateLagCoarseToFine(Row(series_a.p, 1), Row(series_b.p, 1), a.dt, a.options.max_lag_s);
    }
    a.comparisons.push_back(std::move(c));
  };
  add("all", stats[0]);
  for (std::size_t g = 1; g < stats.size(); ++g) add(std::string(ToString(kComparedPhases[g - 1])), stats[g]);
}

void CheckSensors(ZmpAnalysis& a) {
  const std::size_t n = a.t.size();
  if (a.feet.empty()) return;
  // Vertical force balance: the feet carry m (g + z̈_CoM) whenever the robot stands on them.
  double ratio_sum = 0.0;
  std::size_t ratio_count = 0;
  const double M = a.motion.total_mass;
  for (std::size_t k = 0; k < n; ++k) {
    const double expected = M * (a.gravity + a.reference.com_acc(2, static_cast<Eigen::Index>(k)));
    if (!std::isfinite(a.actual.fz_total[k]) || !(expected > 0.0)) continue;
    ratio_sum += a.actual.fz_total[k] / expected;
    ++ratio_count;
  }
  const double ratio = ratio_count > 0 ? ratio_sum / static_cast<double>(ratio_count) : std::nan("");
  a.sanity.push_back({"vertical_force_balance", std::abs(ratio - 1.0) <= 0.05, ratio,
                      fmt::format("mean of ΣF_z / (m (g + z̈_CoM)) over {} samples in contact; expected 1 ± 0.05 "
                                  "(a wrong mass, sensor gain or unit shows here)", ratio_count)});
  for (const FootAnalysis& foot : a.feet) {
    // A sensor mounted or logged upside down reads a standing foot as a strongly negative F_z.
    std::size_t negative = 0, finite = 0;
    for (double fz : foot.fz) {
      if (!std::isfinite(fz)) continue;
      ++finite;
      if (fz < -a.options.contact.on_threshold_N) ++negative;
    }
    const double fraction = finite > 0 ? static_cast<double>(negative) / static_cast<double>(finite) : 0.0;
    a.sanity.push_back({"stance_force_sign:" + foot.geometry.sensor, fraction <= 0.01, fraction,
                        fmt::format("fraction of samples with F_z below −{} N (the on threshold); expected ≤ 0.01",
                                    a.options.contact.on_threshold_N)});
    // A sensor frame turned or offset puts the CoP of a loaded foot outside its sole.
    if (foot.geometry.sole_index < 0) continue;
    ZMPKIT_DEMAND_MSG(foot.cop_exact_sole_margin.size() == n, "the flags step measured the CoP's sole margins");
    std::size_t inside = 0, loaded = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const auto K = static_cast<Eigen::Index>(k);
      if (!foot.contact.in_contact[k] || !std::isfinite(foot.cop.exact.p(0, K)) || foot.sole_W[k].empty()) continue;
      ++loaded;
      if (foot.cop_exact_sole_margin[k] >= -a.options.spikes.max_outside_sole_m) ++inside;
    }
    const double share = loaded > 0 ? static_cast<double>(inside) / static_cast<double>(loaded) : 1.0;
    a.sanity.push_back({"sensor_frame:" + foot.geometry.sensor, share >= 0.95, share,
                        fmt::format("fraction of {} loaded samples whose exact CoP lies within {} m of the sole; "
                                    "expected ≥ 0.95", loaded, a.options.spikes.max_outside_sole_m)});
  }
}

}  // namespace

void CompareAll(ZmpAnalysis& a, const Trial& trial) {
  const std::vector<std::uint8_t> phase_group = ComparedPhaseOf(a.phase);
  const auto compare = [&](const std::string& name_a, const ZmpSeries& series_a, const std::string& name_b,
                           const ZmpSeries& series_b) { Compare(a, phase_group, name_a, series_a, name_b, series_b); };
  std::vector<const char*> references = {"zmp_eq4", "zmp_eq4_raw", "zmp_full", "zmp_full_raw", "zmp_eq5", "zmp_eq6"};
  // Eq.4 from logged link origins, when there is one (logged_links.h): first against the kinematics'.
  if (a.logged_links.has_eq4) {
    compare("zmp_eq4_logged", a.logged_links.eq4, "zmp_eq4", a.reference.eq4);
    compare("zmp_eq4_logged_raw", a.logged_links.eq4_raw, "zmp_eq4_raw", a.reference.eq4_raw);
    references.insert(references.end(), {"zmp_eq4_logged", "zmp_eq4_logged_raw"});
  }
  std::vector<std::string> actuals;
  if (!a.feet.empty()) actuals = {"zmp_actual", "zmp_actual_eq8"};
  for (const std::string& actual : actuals) {
    for (const char* reference : references) compare(reference, *a.FindZmp(reference), actual, *a.FindZmp(actual));
  }
  for (const char* target : {"planned_zmp", "true_cop"}) {
    const ZmpSeries* b = a.FindZmp(target);
    if (b == nullptr) continue;
    for (const char* reference : references) compare(reference, *a.FindZmp(reference), target, *b);
    for (const std::string& actual : actuals) compare(actual, *a.FindZmp(actual), target, *b);
  }
  // Each foot's CoP against the simulator's true CoP of its sole, where the trial has one.
  for (const FootAnalysis& foot : a.feet) {
    const Channel* truth = trial.Find(Role::kTrueCop, foot.geometry.sole);
    if (truth == nullptr || foot.geometry.sole.empty()) continue;
    ZmpSeries true_foot;
    true_foot.p.resize(2, static_cast<Eigen::Index>(a.t.size()));
    for (std::size_t k = 0; k < a.t.size(); ++k) {
      true_foot.p(0, static_cast<Eigen::Index>(k)) = truth->series.value(0, k);
      true_foot.p(1, static_cast<Eigen::Index>(k)) = truth->series.value(1, k);
    }
    for (const char* form : {"cop_exact:", "cop_eq8:"}) {
      const std::string name = form + foot.geometry.sensor;
      compare(name, *a.FindZmp(name), "true_cop:" + foot.geometry.sole, true_foot);
    }
  }
  CheckSensors(a);
}

}  // namespace zmpkit
