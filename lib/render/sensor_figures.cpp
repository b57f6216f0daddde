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
#include "render/readable_range.h"
#include "zmpkit/core/assert.h"

namespace zmpkit::render {
namespace {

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
  const std::size_t off_x = FitReadableY(figure.panel(x), ZmpAxisAnchors(a, input.window.first, input.window.end, 0));
  const std::size_t off_y = FitReadableY(figure.panel(y), ZmpAxisAnchors(a, input.window.first, input.window.end, 1));
  figure.AddNote(TrialNote(a, input.window));
  figure.AddNote("Eq.8: x = -τ_y / F_z, y = τ_x / F_z in the sensor frame, at every sample; bands: a foot out of "
                 "contact with a finite force");
  figure.AddNote(RangeNote({{"x", off_x}, {"y", off_y}}));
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
  ReadableRange anchors;
  for (const Drawn& d : drawn) {
    const auto it = std::find_if(a.margins.begin(), a.margins.end(), [&d](const auto& m) { return m.first == d.name; });
    if (it == a.margins.end()) continue;
    ZMPKIT_DEMAND(it->second.size() == n);
    figure.AddLine(p, d.label, d.style, fmt::format("margin:{} [m]", d.name), it->second);
    // The actual ZMP's margin and the polygon's edge (zero) always in view; a reference that
    // diverges runs off the panel.
    if (std::string_view(d.name) == "zmp_actual") {
      anchors.Anchor(std::span<const double>(it->second).subspan(input.window.first, input.window.size()));
    }
  }
  figure.AddNote(TrialNote(a, input.window));
  figure.AddNote("margin: signed distance to the edge of the hull of the soles in contact, positive inside; "
                 "undefined in flight");
  figure.AddNote(SmoothingNote(a));
  figure.AddNote(ContactNote(a));
  anchors.Anchor(0.0);
  if (const std::size_t off = FitReadableY(figure.panel(p), anchors); off > 0) {
    figure.AddNote(fmt::format("y range: zmp_actual's margin and zero always in view; the other margins by their "
                               "bulk (1st-99th percentile widened by 50 %, at most one anchor span beyond; {})",
                               OffPanelText("margin", off)));
  }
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
