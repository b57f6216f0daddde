// The figures of the reference ZMP: the paper's Fig.3 (Eq.4), Fig.4 (Eq.6), Fig.7 (against the
// actual ZMP) and the error between the two.
#include <array>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "render/figure_builders.h"
#include "render/figure_notes.h"
#include "render/figure_styles.h"
#include "render/readable_range.h"
#include "zmpkit/analysis/metrics.h"
#include "zmpkit/core/assert.h"

namespace zmpkit::render {
namespace {

// Two panels, the x (sagittal) and y (lateral) components; the legend once, in the top one.
std::array<std::size_t, 2> AddXyPanels(TimeFigure& figure, const std::string& quantity) {
  const std::size_t x = figure.AddPanel("x (sagittal)", quantity + " x [m]");
  const std::size_t y = figure.AddPanel("y (lateral)", quantity + " y [m]");
  figure.panel(y).legend = false;
  return {x, y};
}

std::string ErrorStatsText(const char* axis, const ErrorStats& s) {
  if (s.samples == 0) return fmt::format("{} undefined (no sample with both)", axis);
  return fmt::format("{} RMS {:.1f} mm, max {:.1f} mm, bias {:.1f} mm ({} samples)", axis, 1e3 * s.rms,
                     1e3 * s.max_abs, 1e3 * s.bias, s.samples);
}

// The x and y panels' ranges kept readable (readable_range.h); a note when a value is off a panel.
void FitZmpPanels(TimeFigure& figure, const FigureInput& input, std::size_t x, std::size_t y) {
  const TimeWindow& w = input.window;
  const std::size_t off_x = FitReadableY(figure.panel(x), ZmpAxisAnchors(input.analysis, w.first, w.end, 0));
  if (y == kNoPanel) {
    if (off_x > 0) figure.AddNote(RangeNote({{"x", off_x}}));
    return;
  }
  const std::size_t off_y = FitReadableY(figure.panel(y), ZmpAxisAnchors(input.analysis, w.first, w.end, 1));
  if (off_x + off_y > 0) figure.AddNote(RangeNote({{"x", off_x}, {"y", off_y}}));
}

}  // namespace

std::optional<FigureWithData> BuildReferenceZmpFigure(const FigureInput& input, std::string& reason) {
  const ZmpAnalysis& a = input.analysis;
  const std::size_t n = a.t.size();
  TimeFigure figure({kFig3Name, "Reference ZMP, sagittal plane (Eq.4)"}, input);
  const std::size_t x = figure.AddPanel("", "ZMP x [m]");
  AddPointLines(figure, x, kNoPanel, "zmp_eq4_raw", "zmp_eq4_raw (raw)", RawStyle(), a.reference.eq4_raw.p, n);
  AddPointLines(figure, x, kNoPanel, "zmp_eq4", "zmp_eq4 (smoothed)", MainStyle(), a.reference.eq4.p, n);
  if (a.has_planned_zmp) {
    AddPointLines(figure, x, kNoPanel, "planned_zmp", "planned_zmp (the trial's plan)", PlannedStyle(),
                  a.planned_zmp.p, n);
  }
  figure.AddNote(TrialNote(a, input.window));
  figure.AddNote("Eq.4: multi-body ZMP of the links' point masses; " + PlaneNote(a));
  figure.AddNote(SmoothingNote(a));
  figure.AddNote(RawNote());
  FitZmpPanels(figure, input, x, kNoPanel);
  return figure.TakeIfData(reason);
}

std::optional<FigureWithData> BuildPseudoZmpFigure(const FigureInput& input, std::string& reason) {
  const ZmpAnalysis& a = input.analysis;
  const std::size_t n = a.t.size();
  TimeFigure figure({kFig4Name, "Pseudo ZMP (Eq.6, cart-table)"}, input);
  const auto [x, y] = AddXyPanels(figure, "ZMP");
  AddPointLines(figure, x, y, "zmp_eq6_raw", "zmp_eq6_raw (raw)", RawStyle(), a.reference.eq6_raw.p, n);
  AddPointLines(figure, x, y, "zmp_eq6", "zmp_eq6 (smoothed)", MainStyle(), a.reference.eq6.p, n);
  if (a.has_planned_zmp) {
    AddPointLines(figure, x, y, "planned_zmp", "planned_zmp (the trial's plan)", PlannedStyle(), a.planned_zmp.p, n);
  }
  figure.AddNote(TrialNote(a, input.window));
  figure.AddNote("Eq.6: the cart-table ZMP of the whole-body CoM at a constant height; " + HrefNote(a));
  figure.AddNote(SmoothingNote(a));
  figure.AddNote(RawNote());
  FitZmpPanels(figure, input, x, y);
  return figure.TakeIfData(reason);
}

std::optional<FigureWithData> BuildReferenceVsActualFigure(const FigureInput& input, std::string& reason) {
  const ZmpAnalysis& a = input.analysis;
  ZMPKIT_DEMAND(!a.feet.empty());
  const std::size_t n = a.t.size();
  TimeFigure figure({kFig7Name, "Reference ZMP against actual ZMP"}, input);
  const auto [x, y] = AddXyPanels(figure, "ZMP");
  const std::array<std::size_t, 2> both{x, y};
  AddPhaseBands(figure, a, both);
  AddPointLines(figure, x, y, "zmp_eq4", "zmp_eq4 (Eq.4)", Eq4Style(), a.reference.eq4.p, n);
  AddPointLines(figure, x, y, "zmp_full", "zmp_full (Eq.4 + spin)", FullStyle(), a.reference.full.p, n);
  AddPointLines(figure, x, y, "zmp_actual", "zmp_actual (sensors)", ActualStyle(), a.actual.exact.p, n);
  figure.AddNote(TrialNote(a, input.window));
  figure.AddNote(SmoothingNote(a));
  figure.AddNote(ContactNote(a));
  figure.AddNote(WrenchNote(a));
  FitZmpPanels(figure, input, x, y);
  return figure.TakeIfData(reason);
}

std::optional<FigureWithData> BuildZmpErrorFigure(const FigureInput& input, std::string& reason) {
  const ZmpAnalysis& a = input.analysis;
  ZMPKIT_DEMAND(!a.feet.empty());
  const std::size_t n = a.t.size();
  TimeFigure figure({kZmpErrorName, "ZMP error: zmp_full - zmp_actual"}, input);
  const auto [x, y] = AddXyPanels(figure, "error");
  const std::array<std::size_t, 2> both{x, y};
  AddPhaseBands(figure, a, both);
  std::array<std::vector<double>, 2> error;
  for (Eigen::Index axis = 0; axis < 2; ++axis) {
    const std::span<const double> full = SeriesRow(a.reference.full.p, axis, n);
    const std::span<const double> actual = SeriesRow(a.actual.exact.p, axis, n);
    std::vector<double>& e = error[static_cast<std::size_t>(axis)];
    e.resize(n);
    for (std::size_t k = 0; k < n; ++k) e[k] = full[k] - actual[k];  // NaN where either is undefined
  }
  figure.AddGuide(x, 0.0);
  figure.AddGuide(y, 0.0);
  figure.AddLine(x, "zmp_full - zmp_actual", MainStyle(), "zmp_full-zmp_actual.x [m]", error[0]);
  figure.AddLine(y, "zmp_full - zmp_actual", MainStyle(), "zmp_full-zmp_actual.y [m]", error[1]);

  // The statistics of exactly the samples drawn (over the whole trial they are the analysis's
  // "all" comparison of zmp_full against zmp_actual).
  const std::vector<double> t = figure.Slice(a.t);
  const std::vector<double> fx = figure.Slice(SeriesRow(a.reference.full.p, 0, n));
  const std::vector<double> fy = figure.Slice(SeriesRow(a.reference.full.p, 1, n));
  const std::vector<double> ax = figure.Slice(SeriesRow(a.actual.exact.p, 0, n));
  const std::vector<double> ay = figure.Slice(SeriesRow(a.actual.exact.p, 1, n));
  const ErrorStats sx = CompareSeries(fx, ax, t);
  const ErrorStats sy = CompareSeries(fy, ay, t);
  figure.AddNote(TrialNote(a, input.window));
  figure.AddNote(fmt::format("zmp_full - zmp_actual: {}; {}", ErrorStatsText("x", sx), ErrorStatsText("y", sy)));
  figure.AddNote(SmoothingNote(a));
  figure.AddNote(ContactNote(a));
  figure.AddNote(WrenchNote(a));
  // No anchors here: the bulk of the error alone sets the ranges, so a reference ZMP that diverges
  // for a moment does not hide the centimetres the rest of the trial is about.
  const std::size_t off_x = FitReadableY(figure.panel(x), ReadableRange{});
  const std::size_t off_y = FitReadableY(figure.panel(y), ReadableRange{});
  if (off_x + off_y > 0) {
    figure.AddNote(fmt::format("y ranges: the 1st-99th percentile of the error widened by 50 % ({}; {})",
                               OffPanelText("x", off_x), OffPanelText("y", off_y)));
  }
  return figure.TakeIfData(reason);
}

}  // namespace zmpkit::render
