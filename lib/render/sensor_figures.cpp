// The figures of the foot sensors: the paper's Fig.6 (the actual ZMP, spikes and all), the
// stability margin and the foot forces.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "render/figure_builders.h"
#include "render/figure_notes.h"
#include "render/figure_styles.h"
#include "zmpkit/core/assert.h"

namespace zmpkit::render {
namespace {

// The p-quantile (0..1) of sorted values, interpolated between order statistics.
double Quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// The panel's y range from the 1st to the 99th percentile of its lines' finite values, widened by
// 50 % (a quarter each side): Eq.8's spikes (τ/F with F → 0) run metres off while the CoP moves
// centimetres, and fitting them would flatten the walk to a line. When every value fits in that
// range anyway the panel is left to fit its data. Returns how many values lie off the panel.
std::size_t ClipToPercentiles(Panel& panel) {
  std::vector<double> values;
  for (const LineSeries& line : panel.lines) {
    for (double v : line.y) {
      if (std::isfinite(v)) values.push_back(v);
    }
  }
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double p1 = Quantile(values, 0.01), p99 = Quantile(values, 0.99);
  const double low = p1 - 0.25 * (p99 - p1), high = p99 + 0.25 * (p99 - p1);
  if (values.front() >= low && values.back() <= high) return 0;
  panel.y_min = low;
  panel.y_max = high;
  return static_cast<std::size_t>(
      std::count_if(values.begin(), values.end(), [&](double v) { return v < low || v > high; }));
}

std::string OffPanelText(const char* axis, std::size_t off) {
  return off == 0 ? fmt::format("{}: fitted, every value shown", axis) : fmt::format("{}: {} values off the panel", axis, off);
}

std::string FootName(const FootAnalysis& foot) {
  return fmt::format("{} ({})", foot.geometry.sensor, foot.geometry.left ? "left" : "right");
}

}  // namespace

std::optional<FigureWithData> BuildActualZmpFigure(const FigureInput& input, std::string& reason) {
  const ZmpAnalysis& a = input.analysis;
  ZMPKIT_DEMAND(!a.feet.empty());
  const std::size_t n = a.t.size();
  TimeFigure figure({kFig6Name, "Actual ZMP (Eq.8 per foot, unmasked)"}, input);
  const std::size_t x = figure.AddPanel("x (sagittal)", "ZMP x [m]");
  const std::size_t y = figure.AddPanel("y (lateral)", "ZMP y [m]");
  figure.panel(y).legend = false;
  const std::array<std::size_t, 2> both{x, y};
  for (std::size_t f = 0; f < a.feet.size(); ++f) {
    const std::string& sensor = a.feet[f].geometry.sensor;
    figure.AddBands(both, FlagMask(a, sensor, FlagCause::kNearZeroForce), sensor + " near-zero F_z",
                    FootFill(f, 0.3), "near_zero_force:" + sensor + " [1 = in band]");
  }
  for (std::size_t f = 0; f < a.feet.size(); ++f) {
    const std::string name = "cop_eq8_unmasked:" + a.feet[f].geometry.sensor;
    AddPointLines(figure, x, y, name, a.feet[f].geometry.sensor + " Eq.8 CoP", FootStyle(f), a.feet[f].cop.eq8_unmasked.p, n);
  }
  AddPointLines(figure, x, y, "zmp_actual", "zmp_actual (exact)", ActualStyle(), a.actual.exact.p, n);
  const std::size_t off_x = ClipToPercentiles(figure.panel(x));
  const std::size_t off_y = ClipToPercentiles(figure.panel(y));
  figure.AddNote(TrialNote(a, input.window));
  figure.AddNote("Eq.8: x = -τ_y / F_z, y = τ_x / F_z in the sensor frame, at every sample; bands: a foot out of "
                 "contact with a finite force");
  figure.AddNote(fmt::format("y ranges: 1st-99th percentile of the values drawn, widened by 50 % ({}; {})",
                             OffPanelText("x", off_x), OffPanelText("y", off_y)));
  figure.AddNote(ContactNote(a));
  figure.AddNote(WrenchNote(a));
  return figure.TakeIfData(reason);
}

std::optional<FigureWithData> BuildStabilityMarginFigure(const FigureInput& input, std::string& reason) {
  const ZmpAnalysis& a = input.analysis;
  ZMPKIT_DEMAND(!a.feet.empty());
  const std::size_t n = a.t.size();
  TimeFigure figure({kStabilityMarginName, "Stability margin (positive inside)"},
                    input);
  const std::size_t p = figure.AddPanel("", "margin [m]");
  const std::array<std::size_t, 1> panels{p};
  AddPhaseBands(figure, a, panels);
  figure.AddGuide(p, 0.0);
  struct Drawn {
    const char* name;
    const char* label;
    LineStyle style;
  };
  const Drawn drawn[] = {{"zmp_actual", "zmp_actual", ActualStyle()},
                         {"zmp_full", "zmp_full", FullStyle()},
                         {"com", "CoM projection", ComStyle()}};
  for (const Drawn& d : drawn) {
    const auto it = std::find_if(a.margins.begin(), a.margins.end(), [&d](const auto& m) { return m.first == d.name; });
    if (it == a.margins.end()) continue;
    ZMPKIT_DEMAND(it->second.size() == n);
    figure.AddLine(p, d.label, d.style, fmt::format("margin:{} [m]", d.name), it->second);
  }
  figure.AddNote(TrialNote(a, input.window));
  figure.AddNote("margin: signed distance to the edge of the hull of the soles in contact, positive inside; "
                 "undefined in flight");
  figure.AddNote(SmoothingNote(a));
  figure.AddNote(ContactNote(a));
  return figure.TakeIfData(reason);
}

std::optional<FigureWithData> BuildFootForcesFigure(const FigureInput& input, std::string& reason) {
  const ZmpAnalysis& a = input.analysis;
  ZMPKIT_DEMAND(!a.feet.empty());
  const std::size_t n = a.t.size();
  TimeFigure figure({kFootForcesName, "Vertical foot forces and contact"}, input);
  std::vector<std::size_t> panels;
  for (const FootAnalysis& foot : a.feet) panels.push_back(figure.AddPanel(FootName(foot), "F_z [N]"));
  for (std::size_t f = 0; f < a.feet.size(); ++f) {
    const FootAnalysis& foot = a.feet[f];
    const std::string& sensor = foot.geometry.sensor;
    const std::array<std::size_t, 1> own{panels[f]};
    ZMPKIT_DEMAND(foot.contact.in_contact.size() == n && foot.fz.size() == n);
    figure.AddBands(own, foot.contact.in_contact, "contact", FootFill(f, 0.2), "contact:" + sensor + " [1 = in band]");
    figure.AddBands(own, FlagMask(a, sensor, FlagCause::kNearZeroForce), "near-zero F_z",
                    NearZeroForceFill(), "near_zero_force:" + sensor + " [1 = in band]");
  }
  const ContactOptions& contact = a.options.contact;
  figure.AddLevel(panels, fmt::format("on {:g} N", contact.on_threshold_N), OnThresholdStyle(),
                  contact.on_threshold_N, "contact_on_threshold [N]");
  figure.AddLevel(panels, fmt::format("off {:g} N", contact.off_threshold_N), OffThresholdStyle(),
                  contact.off_threshold_N, "contact_off_threshold [N]");
  for (std::size_t f = 0; f < a.feet.size(); ++f) {
    const std::string& sensor = a.feet[f].geometry.sensor;
    LineStyle style = FootStyle(f);
    style.width_pt = 1.0;
    figure.AddLine(panels[f], "F_z " + sensor, style, "fz:" + sensor + " [N]", a.feet[f].fz);
  }
  figure.AddNote(TrialNote(a, input.window));
  figure.AddNote("F_z: the vertical force on the foot in world; near-zero F_z: out of contact with a finite force (CoP masked)");
  figure.AddNote(ContactNote(a));
  figure.AddNote(WrenchNote(a));
  return figure.TakeIfData(reason);
}

}  // namespace zmpkit::render
