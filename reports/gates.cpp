#include "zmpkit/reports/gates.h"

#include <algorithm>
#include <cmath>

namespace zmpkit::reports {
namespace {

// The larger of the x and y values; NaN when either is undefined (a gate on "x and y" needs both).
double Worse(double x, double y) { return std::isnan(x) || std::isnan(y) ? kNaN : std::max(x, y); }

}  // namespace

std::vector<GateResult> EvaluateGates(const QualityGates& g, const TrialResult& r) {
  std::vector<GateResult> rows;
  if (!r.ok) return rows;
  const TrialMetrics& m = r.metrics;
  const auto at_most = [&](const char* name, double limit, double value) {
    if (!std::isnan(limit)) rows.push_back({name, limit, value, !std::isnan(value) && value <= limit});
  };
  at_most("max_rms_error_m", g.max_rms_error_m, Worse(m.rms_x_m, m.rms_y_m));
  at_most("max_error_m", g.max_error_m, Worse(m.max_x_m, m.max_y_m));
  if (!std::isnan(g.min_margin_m)) {
    rows.push_back({"min_margin_m", g.min_margin_m, m.min_margin_m, !std::isnan(m.min_margin_m) && m.min_margin_m >= g.min_margin_m});
  }
  at_most("max_outside_time_s", g.max_outside_time_s, m.outside_time_s);
  at_most("max_near_zero_force_time_s", g.max_near_zero_force_time_s, m.near_zero_force_time_s);
  if (g.mass_check) rows.push_back({"mass_check", 1.0, m.mass_ratio, m.mass_ok});
  return rows;
}

}  // namespace zmpkit::reports
