#include "zmpkit/reports/trial_metrics.h"

#include <algorithm>
#include <cmath>

#include "zmpkit/analysis/analysis_lookup.h"

namespace zmpkit::reports {
namespace {

// The value of row `row` of `p` at time t by linear interpolation on the uniform time base; NaN
// outside the trial or when either neighbour is undefined (a masked sample stays masked).
double At(const SeriesRows& p, Eigen::Index row, const ZmpAnalysis& a, double t) {
  const double u = (t - a.t.front()) / a.dt;
  if (!(u >= 0.0)) return kNaN;
  const auto k = static_cast<Eigen::Index>(std::floor(u));
  if (k + 1 >= p.cols()) return k == p.cols() - 1 && u == static_cast<double>(k) ? p(row, k) : kNaN;
  const double w = u - static_cast<double>(k);
  return (1.0 - w) * p(row, k) + w * p(row, k + 1);
}

}  // namespace

TrialMetrics ComputeTrialMetrics(const ZmpAnalysis& a) {
  TrialMetrics m;
  if (!a.t.empty()) m.duration_s = a.t.back() - a.t.front();
  m.steps = static_cast<double>(a.steps.size());
  if (const Comparison* c = FindOverallComparison(a, "zmp_full", "zmp_actual")) {
    m.rms_x_m = c->x.rms;
    m.rms_y_m = c->y.rms;
    m.max_x_m = c->x.max_abs;
    m.max_y_m = c->y.max_abs;
  }
  if (const std::vector<double>* margin = FindMargin(a, "zmp_actual")) {
    double least = kNaN;
    std::size_t outside = 0;
    for (double d : *margin) {
      if (!std::isfinite(d)) continue;
      least = std::isnan(least) ? d : std::min(least, d);
      if (d < 0.0) ++outside;
    }
    m.min_margin_m = least;
    m.outside_time_s = static_cast<double>(outside) * a.dt;
  }
  if (!a.feet.empty()) {
    std::size_t masked = 0;
    for (const Flag& flag : a.flags) {
      if (flag.cause == FlagCause::kNearZeroForce) masked += flag.samples.size();
    }
    m.near_zero_force_time_s = static_cast<double>(masked) * a.dt;
  }
  for (const SanityCheck& s : a.sanity) {
    if (s.name == "vertical_force_balance") {
      m.mass_ratio = s.value;
      m.mass_ok = s.passed;
    }
  }
  return m;
}

void FillAnalysisTables(const ZmpAnalysis& a, TrialResult& r) {
  for (const Comparison& c : a.comparisons) {
    if (c.scope != "all") continue;
    r.comparisons.push_back({c.a, c.b, c.x.rms, c.y.rms, c.planar.rms, c.x.max_abs, c.y.max_abs, c.x.bias, c.y.bias,
                             static_cast<double>(c.planar.samples)});
  }
  for (const SanityCheck& s : a.sanity) r.sanity.push_back({s.name, s.passed, s.value, s.detail});
  for (const FootAnalysis& foot : a.feet) {
    for (const ContactEvent& e : foot.events) {
      r.events.push_back({foot.geometry.sensor, e.kind == ContactEventKind::kTouchdown ? "touchdown" : "liftoff", e.time_s});
    }
  }
  std::stable_sort(r.events.begin(), r.events.end(), [](const EventRow& x, const EventRow& y) { return x.t_s < y.t_s; });
  for (const Flag& flag : a.flags) {
    if (flag.samples.empty() || flag.samples.end > a.t.size()) continue;
    r.intervals.push_back({flag.series, std::string(ToString(flag.cause)), a.t[flag.samples.begin],
                           a.t[flag.samples.end - 1], flag.worst});
  }
}

StepCurveSums ComputeStepCurves(const ZmpAnalysis& a) {
  StepCurveSums sums;
  for (std::size_t c = 0; c < kStepCurves; ++c) {
    sums.sum[c].assign(kStepPoints, 0.0);
    sums.sum_sq[c].assign(kStepPoints, 0.0);
    sums.count[c].assign(kStepPoints, 0.0);
  }
  const ZmpSeries* actual = a.FindZmp("zmp_actual");
  const ZmpSeries* reference = a.FindZmp("zmp_full");
  if (a.feet.size() != 2 || actual == nullptr || reference == nullptr || a.t.size() < 2 || !(a.dt > 0.0)) return sums;
  for (const Step& step : a.steps) {
    if (step.foot > 1 || step.swing.begin >= a.t.size()) continue;
    const FootAnalysis& stance = a.feet[1 - step.foot];
    if (stance.sole_W.size() != a.t.size() || stance.sole_W[step.swing.begin].empty()) continue;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& v : stance.sole_W[step.swing.begin]) centre += v;
    centre /= static_cast<double>(stance.sole_W[step.swing.begin].size());
    // Lateral is positive towards the swinging foot: right of a left stance foot, left of a right one.
    const double side = stance.geometry.left ? -1.0 : 1.0;
    if (!(step.touchdown_s > step.liftoff_s)) continue;
    ++sums.steps;
    for (std::size_t k = 0; k < kStepPoints; ++k) {
      const double t = step.liftoff_s + (step.touchdown_s - step.liftoff_s) * static_cast<double>(k) /
                                            static_cast<double>(kStepPoints - 1);
      const double values[kStepCurves] = {At(actual->p, 0, a, t) - centre.x(), side * (At(actual->p, 1, a, t) - centre.y()),
                                          At(reference->p, 0, a, t) - centre.x(),
                                          side * (At(reference->p, 1, a, t) - centre.y())};
      for (std::size_t c = 0; c < kStepCurves; ++c) {
        if (!std::isfinite(values[c])) continue;
        sums.sum[c][k] += values[c];
        sums.sum_sq[c][k] += values[c] * values[c];
        sums.count[c][k] += 1.0;
      }
    }
  }
  return sums;
}

}  // namespace zmpkit::reports
