#include "zmpkit/reports/cross_figures.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace zmpkit::reports {
namespace {

// Okabe-Ito blue and vermillion, as the figure set uses for the actual and reference ZMPs.
constexpr render::Color kBlue{0.0, 114.0 / 255, 178.0 / 255, 1.0};
constexpr render::Color kVermillion{213.0 / 255, 94.0 / 255, 0.0, 1.0};

render::Color Faded(render::Color c, double alpha) {
  c.a = alpha;
  return c;
}

std::vector<double> Finite(const std::vector<TrialEntry>& entries, double TrialMetrics::*metric, double scale) {
  std::vector<double> values;
  for (const TrialEntry& e : entries) {
    const double v = e.result.metrics.*metric;
    if (e.result.ok && std::isfinite(v)) values.push_back(v * scale);
  }
  return values;
}

// A histogram panel: Sturges' bin count (5 to 30 bins) over the values' range.
render::Panel Histogram(const std::string& title, const std::string& x_label, const std::vector<double>& values) {
  render::Panel panel;
  panel.title = fmt::format("{} ({} trials)", title, values.size());
  panel.x_label = x_label;
  panel.y_label = "trials";
  panel.legend = false;
  double lo = *std::min_element(values.begin(), values.end());
  double hi = *std::max_element(values.begin(), values.end());
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  }
  const std::size_t bins =
      std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(std::log2(static_cast<double>(values.size())))) + 1, 5, 30);
  const double width = (hi - lo) / static_cast<double>(bins);
  std::vector<double> counts(bins, 0.0);
  for (double v : values) counts[std::min(bins - 1, static_cast<std::size_t>((v - lo) / width))] += 1.0;
  for (std::size_t b = 0; b < bins; ++b) {
    if (counts[b] == 0.0) continue;
    render::PolygonShape bar;
    const double x0 = lo + width * static_cast<double>(b), x1 = x0 + width;
    bar.vertices = {{x0, 0.0}, {x1, 0.0}, {x1, counts[b]}, {x0, counts[b]}};
    bar.fill = Faded(kBlue, 0.6);
    bar.outline = {kBlue, 0.5, {}};
    panel.polygons.push_back(bar);
  }
  panel.x_min = lo - 0.02 * (hi - lo);
  panel.x_max = hi + 0.02 * (hi - lo);
  panel.y_min = 0.0;
  panel.y_max = std::max(1.0, *std::max_element(counts.begin(), counts.end())) * 1.1;
  return panel;
}

void AddMeanBand(render::Panel& panel, const StepCurveStats& s, const std::string& label, render::Color color,
                 double& y_lo, double& y_hi) {
  render::LineSeries mean;
  mean.label = label + " mean";
  mean.style = {color, 1.0, {}};
  render::PolygonShape band;
  band.label = label + " ± SD";
  band.fill = Faded(color, 0.2);
  band.outline = {Faded(color, 0.0), 0.0, {}};
  std::vector<std::array<double, 2>> upper, lower;
  for (std::size_t k = 0; k < s.mean.size(); ++k) {
    const double pct = 100.0 * static_cast<double>(k) / static_cast<double>(s.mean.size() - 1);
    mean.x.push_back(pct);
    mean.y.push_back(s.mean[k] * 1e3);
    if (std::isfinite(s.mean[k])) {
      y_lo = std::min(y_lo, s.mean[k] * 1e3);
      y_hi = std::max(y_hi, s.mean[k] * 1e3);
    }
    if (std::isfinite(s.mean[k]) && std::isfinite(s.sd[k])) {
      upper.push_back({pct, (s.mean[k] + s.sd[k]) * 1e3});
      lower.push_back({pct, (s.mean[k] - s.sd[k]) * 1e3});
      y_lo = std::min(y_lo, lower.back()[1]);
      y_hi = std::max(y_hi, upper.back()[1]);
    }
  }
  if (upper.size() >= 2) {
    band.vertices = upper;
    band.vertices.insert(band.vertices.end(), lower.rbegin(), lower.rend());
    panel.polygons.push_back(band);
  }
  panel.lines.push_back(mean);
}

}  // namespace

StepCurveStats CombineStepCurves(const std::vector<TrialEntry>& entries, std::size_t curve) {
  std::vector<double> sum(kStepPoints, 0.0), sum_sq(kStepPoints, 0.0), count(kStepPoints, 0.0);
  for (const TrialEntry& e : entries) {
    const StepCurveSums& s = e.result.step_curves;
    if (!e.result.ok || s.sum[curve].size() != kStepPoints || s.sum_sq[curve].size() != kStepPoints ||
        s.count[curve].size() != kStepPoints) {
      continue;
    }
    for (std::size_t k = 0; k < kStepPoints; ++k) {
      sum[k] += s.sum[curve][k];
      sum_sq[k] += s.sum_sq[curve][k];
      count[k] += s.count[curve][k];
    }
  }
  StepCurveStats stats;
  for (std::size_t k = 0; k < kStepPoints; ++k) {
    const double n = count[k];
    const double mean = n >= 1.0 ? sum[k] / n : kNaN;
    // max(0, .) because rounding can take the difference of nearly equal sums below zero.
    const double sd = n >= 2.0 ? std::sqrt(std::max(0.0, sum_sq[k] / n - mean * mean)) : kNaN;
    stats.mean.push_back(mean);
    stats.sd.push_back(sd);
    stats.count.push_back(n);
  }
  return stats;
}

std::vector<render::Figure> BuildCrossFigures(const std::vector<TrialEntry>& entries, std::vector<std::string>& skipped) {
  std::vector<render::Figure> figures;
  const auto histograms = [&](const std::string& name, const std::string& title, const std::string& note,
                              std::vector<std::tuple<std::string, std::string, double TrialMetrics::*, double>> panels) {
    render::Figure figure;
    figure.name = name;
    figure.title = title;
    figure.width_mm = 120.0;
    for (const auto& [panel_title, x_label, metric, scale] : panels) {
      const std::vector<double> values = Finite(entries, metric, scale);
      if (!values.empty()) figure.panels.push_back(Histogram(panel_title, x_label, values));
    }
    if (figure.panels.empty()) {
      skipped.push_back(name + ": no trial has a value");
      return;
    }
    figure.height_mm = 12.0 + 45.0 * static_cast<double>(figure.panels.size());
    figure.notes.push_back(note + "; trials that failed are left out");
    figures.push_back(std::move(figure));
  };
  histograms("cross_rms_error", "RMS reference − actual ZMP error over trials", "zmp_full − zmp_actual over each whole trial",
             {{"RMS error x", "RMS error x [mm]", &TrialMetrics::rms_x_m, 1e3},
              {"RMS error y", "RMS error y [mm]", &TrialMetrics::rms_y_m, 1e3}});
  histograms("cross_max_error", "Largest reference − actual ZMP error over trials",
             "zmp_full − zmp_actual over each whole trial",
             {{"max |error| x", "max |error x| [mm]", &TrialMetrics::max_x_m, 1e3},
              {"max |error| y", "max |error y| [mm]", &TrialMetrics::max_y_m, 1e3}});
  histograms("cross_margin", "Stability margin of the actual ZMP over trials",
             "zmp_actual's signed distance to its support polygon's edge, positive inside",
             {{"minimum margin", "minimum margin of zmp_actual [mm]", &TrialMetrics::min_margin_m, 1e3},
              {"time outside the support polygon", "time outside [s]", &TrialMetrics::outside_time_s, 1.0}});

  render::Figure steps;
  steps.name = "cross_step_zmp";
  steps.title = "Step-normalized ZMP, mean ± SD over all steps";
  steps.width_mm = 120.0;
  steps.height_mm = 110.0;
  double total_steps = 0.0;
  for (const TrialEntry& e : entries) total_steps += e.result.ok ? static_cast<double>(e.result.step_curves.steps) : 0.0;
  const char* const axes[2] = {"x from the stance sole's centre [mm]", "lateral, towards the swing foot [mm]"};
  for (std::size_t axis = 0; axis < 2; ++axis) {
    render::Panel panel;
    panel.title = axis == 0 ? "x (along world x)" : "lateral";
    panel.x_label = "step: lift-off (0 %) to touchdown (100 %) [%]";
    panel.y_label = axes[axis];
    double y_lo = INFINITY, y_hi = -INFINITY;
    AddMeanBand(panel, CombineStepCurves(entries, axis), "zmp_actual", kBlue, y_lo, y_hi);
    AddMeanBand(panel, CombineStepCurves(entries, 2 + axis), "zmp_full", kVermillion, y_lo, y_hi);
    if (!(y_hi >= y_lo)) continue;
    const double pad = std::max(1.0, 0.08 * (y_hi - y_lo));
    panel.x_min = 0.0;
    panel.x_max = 100.0;
    panel.y_min = y_lo - pad;
    panel.y_max = y_hi + pad;
    steps.panels.push_back(panel);
  }
  if (steps.panels.empty()) {
    skipped.push_back("cross_step_zmp: no trial has a step with both ZMPs defined");
  } else {
    steps.notes.push_back(fmt::format("{} steps of all analysed trials; relative to the stance sole's centre at lift-off",
                                      total_steps));
    figures.push_back(std::move(steps));
  }
  return figures;
}

}  // namespace zmpkit::reports
