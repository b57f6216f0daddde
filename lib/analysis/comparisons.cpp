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

// Motion that no body makes: the smoothed CoM acceleration of a walk stays well under a g; a base
// pose that jumps (an estimator's reset, a marker swap) puts it at tens of g.
void CheckMotion(ZmpAnalysis& a) {
  const std::size_t n = a.t.size();
  double worst = 0.0;
  std::size_t above = 0, known = 0;
  const double limit = a.options.max_com_acceleration_g * a.gravity;
  for (std::size_t k = 0; k < n; ++k) {
    const double norm = a.reference.com_acc.col(static_cast<Eigen::Index>(k)).norm();
    if (!std::isfinite(norm)) continue;
    ++known;
    worst = std::max(worst, norm);
    if (norm > limit) ++above;
  }
  const double worst_g = worst / a.gravity;
  a.sanity.push_back({"base_pose_jump", above == 0, worst_g,
                      fmt::format("largest smoothed CoM acceleration [g] over {} samples ({} above {} g); expected ≤ {} g "
                                  "(more: a base pose that jumps, which the reference ZMP then follows)",
                                  known, above, a.options.max_com_acceleration_g, a.options.max_com_acceleration_g)});
  if (a.feet.empty()) return;
  // The full reference ZMP outside the support polygon for much of the stance: a motion or a model
  // that does not describe the robot on its feet.
  const auto margin = std::find_if(a.margins.begin(), a.margins.end(), [](const auto& m) { return m.first == "zmp_full"; });
  if (margin == a.margins.end()) return;
  std::size_t stance = 0, outside = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (a.support_W[k].empty()) continue;
    ++stance;
    const double d = margin->second[k];
    if (std::isfinite(d) && d < -a.options.spikes.max_outside_sole_m) ++outside;
  }
  const double share = stance > 0 ? static_cast<double>(outside) / static_cast<double>(stance) : 0.0;
  a.sanity.push_back({"reference_zmp_in_support", share <= a.options.max_reference_outside_share, share,
                      fmt::format("share of {} stance samples ({:.3g} s) where zmp_full lies more than {} m outside the "
                                  "support polygon; expected ≤ {}",
                                  stance, static_cast<double>(stance) * a.dt, a.options.spikes.max_outside_sole_m,
                                  a.options.max_reference_outside_share)});
}

void CheckSensors(ZmpAnalysis& a, const RobotModel& model) {
  const std::size_t n = a.t.size();
  if (a.feet.empty()) return;
  // Vertical force balance: the feet carry m (g + z̈_CoM) whenever the robot stands on them. Over
  // the samples in contact (a contact detection that misses part of the load reads high), and over
  // every sample with each foot's force as measured (a swing foot's bias counts).
  double ratio_sum = 0.0;
  std::size_t ratio_count = 0;
  double all_force = 0.0, all_expected = 0.0;
  std::size_t all_count = 0;
  const double M = a.motion.total_mass;
  for (std::size_t k = 0; k < n; ++k) {
    const double expected = M * (a.gravity + a.reference.com_acc(2, static_cast<Eigen::Index>(k)));
    if (!(expected > 0.0)) continue;
    double sum = 0.0;
    for (const FootAnalysis& foot : a.feet) sum += foot.fz[k];
    if (std::isfinite(sum)) {
      all_force += sum;
      all_expected += expected;
      ++all_count;
    }
    if (!std::isfinite(a.actual.fz_total[k])) continue;
    ratio_sum += a.actual.fz_total[k] / expected;
    ++ratio_count;
  }
  const double ratio = ratio_count > 0 ? ratio_sum / static_cast<double>(ratio_count) : std::nan("");
  a.sanity.push_back({"vertical_force_balance", std::abs(ratio - 1.0) <= 0.05, ratio,
                      fmt::format("mean of ΣF_z / (m (g + z̈_CoM)) over {} samples in contact; expected 1 ± 0.05 "
                                  "(a wrong mass, sensor gain or unit shows here)", ratio_count)});
  const double all_ratio = all_count > 0 ? all_force / all_expected : std::nan("");
  a.sanity.push_back({"vertical_force_balance_all", std::abs(all_ratio - 1.0) <= 0.05, all_ratio,
                      fmt::format("Σ_k ΣF_z / Σ_k m (g + z̈_CoM) over all {} samples, every foot as measured; expected "
                                  "1 ± 0.05 (against vertical_force_balance: a contact detection that drops load, or a "
                                  "swing foot's bias)", all_count)});
  // A foot is loaded when it carries a share of the weight either way up: a swing foot's bias
  // (tens of N) is not a load.
  const double loaded_N = std::max(a.options.contact.on_threshold_N, 0.2 * M * a.gravity);
  for (const FootAnalysis& foot : a.feet) {
    // A sensor mounted or logged upside down reads a standing foot as a strongly negative F_z.
    std::size_t negative = 0, loaded = 0;
    for (double fz : foot.fz) {
      if (!(std::abs(fz) > loaded_N)) continue;
      ++loaded;
      if (fz < 0.0) ++negative;
    }
    const double fraction = loaded > 0 ? static_cast<double>(negative) / static_cast<double>(loaded) : 0.0;
    a.sanity.push_back({"stance_force_sign:" + foot.geometry.sensor, fraction <= 0.01, fraction,
                        fmt::format("fraction of {} loaded samples (|F_z| > {:.4g} N, 20 % of m g) whose F_z is "
                                    "negative; expected ≤ 0.01 (more: a sensor upside down)", loaded, loaded_N)});
    // A sensor frame turned or offset puts the CoP of a loaded foot outside its sole.
    if (foot.geometry.sole_index < 0) continue;
    ZMPKIT_DEMAND_MSG(foot.cop_exact_sole_margin.size() == n, "the flags step measured the CoP's sole margins");
    std::size_t inside = 0, in_contact = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const auto K = static_cast<Eigen::Index>(k);
      if (!foot.contact.in_contact[k] || !std::isfinite(foot.cop.exact.p(0, K)) || foot.sole_W[k].empty()) continue;
      ++in_contact;
      if (foot.cop_exact_sole_margin[k] >= -a.options.spikes.max_outside_sole_m) ++inside;
    }
    const double share = in_contact > 0 ? static_cast<double>(inside) / static_cast<double>(in_contact) : 1.0;
    a.sanity.push_back({"sensor_frame:" + foot.geometry.sensor, share >= 0.95, share,
                        fmt::format("fraction of {} loaded samples whose exact CoP lies within {} m of the sole; "
                                    "expected ≥ 0.95", in_contact, a.options.spikes.max_outside_sole_m)});
    // A sole standing far from the ZMP plane: a base height, a plane height or a sole frame that is
    // off (the CoPs are then computed on the wrong plane).
    const Sole& sole = model.soles[static_cast<std::size_t>(foot.geometry.sole_index)];
    const Sensor& sensor = model.sensors[static_cast<std::size_t>(foot.geometry.sensor_index)];
    const Eigen::Vector3d p_SF = (sensor.X_LS.inverse() * sole.X_LF).p;
    const FootMotion& motion = a.motion.foot_motion[static_cast<std::size_t>(&foot - a.feet.data())];
    std::vector<double> distance;
    for (std::size_t k = 0; k < n; ++k) {
      const auto K = static_cast<Eigen::Index>(k);
      if (!foot.contact.in_contact[k]) continue;
      const double z = motion.p_WS(2, K) + motion.R_WS(6, K) * p_SF.x() + motion.R_WS(7, K) * p_SF.y() +
                       motion.R_WS(8, K) * p_SF.z();
      if (std::isfinite(z)) distance.push_back(std::abs(z - a.plane_z));
    }
    double median = std::nan("");
    if (!distance.empty()) {
      const auto mid = distance.begin() + static_cast<std::ptrdiff_t>(distance.size() / 2);
      std::nth_element(distance.begin(), mid, distance.end());
      median = *mid;
    }
    a.sanity.push_back({"sole_on_plane:" + foot.geometry.sensor,
                        distance.empty() || median <= a.options.max_sole_plane_distance_m, median,
                        fmt::format("median distance [m] of the sole's origin from the ZMP plane (z = {} m) over {} "
                                    "samples in contact; expected ≤ {} m (more: the base height, the plane height or "
                                    "the sole frame is off)",
                                    a.plane_z, distance.size(), a.options.max_sole_plane_distance_m)});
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
  CheckSensors(a, *trial.model());
  CheckMotion(a);
}

}  // namespace zmpkit
