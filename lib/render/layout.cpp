#include "render/layout.h"

#include <algorithm>
#include <cmath>

#include "render/decimate.h"

namespace zmpkit::render {

LayoutMetrics LayoutMetrics::For(double font_size_pt) {
  LayoutMetrics m;
  m.base_size = font_size_pt;
  m.title_size = font_size_pt + 1.0;
  m.note_size = std::max(font_size_pt - 1.0, 0.5 * font_size_pt);
  m.pad = 0.5 * font_size_pt;
  m.gap = 0.35 * font_size_pt;
  m.tick_length = 0.35 * font_size_pt;
  return m;
}

namespace {

// Tick labels closer than this [in font sizes] would read as one number.
constexpr double kXLabelSpacing = 1.0;
// Vertical room per y tick [in font sizes]: a label's height and as much again between labels.
constexpr double kYTickPitch = 1.7;
// Rounds of "margins from labels, labels from plot size" before the layout is taken as settled.
constexpr int kLayoutRounds = 4;
// Rows of vertical-line labels before they are allowed to overlap.
constexpr int kLabelRows = 3;
// Most of the plot height a legend's headroom may take.
constexpr double kMaxHeadroom = 0.5;

double WidestLabel(const AxisLayout& axis, double size, const TextMeasure& measure) {
  double widest = 0.0;
  for (const std::string& label : axis.labels) widest = std::max(widest, measure.Width(label, size, false));
  return widest;
}

AxisLayout YAxis(const Range& range, double plot_height, double size) {
  const int max_count = std::clamp(static_cast<int>(plot_height / (kYTickPitch * size)) + 1, 2, 8);
  AxisLayout axis;
  axis.ticks = NiceTicks(range.lo, range.hi, max_count);
  axis.labels = TickLabels(axis.ticks);
  return axis;
}

// The most ticks (up to 8) whose labels stay apart.
AxisLayout XAxis(const Range& range, double plot_width, double size, const TextMeasure& measure) {
  int max_count = 8;
  while (true) {
    AxisLayout axis;
    axis.ticks = NiceTicks(range.lo, range.hi, max_count);
    axis.labels = TickLabels(axis.ticks);
    const int count = static_cast<int>(axis.ticks.values.size());
    const double spacing = axis.ticks.step / range.span() * plot_width;
    if (count <= 2 || spacing >= WidestLabel(axis, size, measure) + kXLabelSpacing * size) return axis;
    max_count = std::min(max_count, count) - 1;
  }
}

// Labels go right of their line (left when that would leave the plot), each in the topmost row
// where it overlaps no other label and not `avoid` (the legend, when there is one).
std::vector<LineLabel> PlaceLineLabels(const Panel& panel, const DataToPage& map, const LayoutMetrics& m,
                                       const TextMeasure& measure, const Rect* avoid) {
  const double size = m.note_size;
  const double row_height = 1.2 * size;
  std::vector<LineLabel> placed;
  for (const VerticalLine& line : panel.vertical_lines) {
    if (line.label.empty() || !std::isfinite(line.x)) continue;
    if (line.x < map.ranges.x.lo || line.x > map.ranges.x.hi) continue;
    const double x = map.X(line.x);
    const double width = measure.Width(line.label, size, false);
    double left = x + 0.4 * m.gap;
    if (left + width > map.plot.right() - 1.0) left = x - 0.4 * m.gap - width;
    LineLabel label{SanitizeUtf8(line.label), {}, 0.0};
    // Rows below the legend are tried too; when none is free the label overlaps in the first row.
    const int rows = kLabelRows + (avoid != nullptr ? static_cast<int>(avoid->height / row_height) + 1 : 0);
    const auto box_in_row = [&](int row) {
      return Rect{left, map.plot.top + 0.4 * m.gap + row * row_height, width, row_height};
    };
    label.box = box_in_row(0);
    for (int row = 0; row < rows; ++row) {
      const Rect box = box_in_row(row);
      const bool free = (avoid == nullptr || !avoid->Overlaps(box)) &&
                        std::none_of(placed.begin(), placed.end(),
                                     [&](const LineLabel& other) { return other.box.Overlaps(box); });
      if (free) {
        label.box = box;
        break;
      }
    }
    label.baseline = label.box.top + 0.1 * size + kAscent * size;
    placed.push_back(std::move(label));
  }
  return placed;
}

// The highest and lowest page y of the lines, polygons and markers inside the plot's x span.
Range PageExtentOfData(const Panel& panel, const PanelLayout& p) {
  Range extent{INFINITY, -INFINITY};
  const Rect& plot = p.map.plot;
  const auto add = [&](Point q) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || q.x < plot.left || q.x > plot.right()) return;
    extent.lo = std::min(extent.lo, q.y);
    extent.hi = std::max(extent.hi, q.y);
  };
  for (const auto& line : p.lines) std::for_each(line.begin(), line.end(), add);
  for (const PolygonShape& polygon : panel.polygons) {
    for (const auto& vertex : polygon.vertices) add(p.map(vertex[0], vertex[1]));
  }
  for (const Marker& marker : panel.markers) add(p.map(marker.x, marker.y));
  return extent;
}

std::vector<double> LegendWidths(const std::vector<LegendEntry>& entries, const LegendMetrics& lm,
                                 const TextMeasure& measure) {
  std::vector<double> widths;
  for (const LegendEntry& entry : entries) widths.push_back(measure.Width(entry.label, lm.font_size, false));
  return widths;
}

// Everything of a panel that follows from its plot area and ranges.
PanelLayout LayOutAxesAndContents(const Panel& panel, const Rect& plot, const DataRanges& ranges,
                                  const LayoutMetrics& m, double px_per_pt, const TextMeasure& measure) {
  PanelLayout p;
  p.map = {plot, ranges};
  p.y = YAxis(ranges.y, plot.height, m.base_size);
  p.x = XAxis(ranges.x, plot.width, m.base_size, measure);
  for (const LineSeries& line : panel.lines) p.lines.push_back(ThinLine(line, p.map, px_per_pt));
  p.line_labels = PlaceLineLabels(panel, p.map, m, measure, nullptr);
  p.legend_entries = LegendEntries(panel);
  if (!p.legend_entries.empty()) {
    const LegendMetrics lm = LegendMetrics::For(m.base_size);
    const std::vector<double> widths = LegendWidths(p.legend_entries, lm, measure);
    std::vector<Rect> texts;
    for (const LineLabel& label : p.line_labels) texts.push_back(label.box);
    p.legend = PlaceLegend(plot, widths, lm, CollectMarks(panel, p.map, p.lines, texts));
  }
  return p;
}

PanelLayout LayOutPanel(const Panel& panel, const Rect& plot, const LayoutMetrics& m, double px_per_pt,
                        const TextMeasure& measure) {
  const DataRanges fitted = ResolveRanges(panel);
  DataRanges ranges = panel.equal_aspect ? EqualAspect(fitted, plot.width, plot.height) : fitted;
  PanelLayout p = LayOutAxesAndContents(panel, plot, ranges, m, px_per_pt, measure);

  const bool x_fitted = !(std::isfinite(panel.x_min) && std::isfinite(panel.x_max) && panel.x_min < panel.x_max);
  const bool y_fitted = !(std::isfinite(panel.y_min) && std::isfinite(panel.y_max) && panel.y_min < panel.y_max);
  if (p.legend_entries.empty()) return p;
  if (panel.equal_aspect && x_fitted && y_fitted) {
    // A top view cannot stretch one axis: when no corner is free, keep a band above the data for
    // the flattest legend, at the same scale when the equal-aspect slack allows, else a smaller one.
    const DrawnMarks data = CollectMarks(panel, p.map, p.lines, {});
    if (CountCovered(p.legend.box, data) > 0) {
      const LegendMetrics lm = LegendMetrics::For(m.base_size);
      const std::vector<double> widths = LegendWidths(p.legend_entries, lm, measure);
      const double share = (FlattestLegend(plot, widths, lm, data).box.height + 2.0 * lm.inset) / plot.height;
      if (share < kMaxHeadroom) {
        ranges = EqualAspectWithHeadroom(fitted, plot.width, plot.height, share);
        p = LayOutAxesAndContents(panel, plot, ranges, m, px_per_pt, measure);
        p.legend = FlattestLegend(plot, widths, lm, CollectMarks(panel, p.map, p.lines, {}));
      }
    }
  } else if ((y_fitted || panel.y_range_may_grow) && !panel.equal_aspect) {
    const Range extent = PageExtentOfData(panel, p);
    const DrawnMarks data = CollectMarks(panel, p.map, p.lines, {});
    if (extent.lo <= extent.hi && CountCovered(p.legend.box, data) > 0) {
      // Make room above the data for the flattest legend: grow hi until the data's top sits `share`
      // of the plot below the top edge, (hi' - data_hi) = share * (hi' - lo).
      const LegendMetrics lm = LegendMetrics::For(m.base_size);
      const std::vector<double> widths = LegendWidths(p.legend_entries, lm, measure);
      const double share = (FlattestLegend(plot, widths, lm, data).box.height + 2.0 * lm.inset) / plot.height;
      if (share < kMaxHeadroom) {
        // Data clipped above the panel counts as reaching its top edge, no further.
        const double data_hi = std::min(ranges.y.hi, ranges.y.lo + (plot.bottom() - extent.lo) / plot.height * ranges.y.span());
        ranges.y.hi = std::max(ranges.y.hi, (data_hi - share * ranges.y.lo) / (1.0 - share));
        p = LayOutAxesAndContents(panel, plot, ranges, m, px_per_pt, measure);
        p.legend = FlattestLegend(plot, widths, lm, CollectMarks(panel, p.map, p.lines, {}));
      }
    }
  }
  p.line_labels = PlaceLineLabels(panel, p.map, m, measure, &p.legend.box);
  return p;
}

}  // namespace

FigureLayout LayOutFigure(const Figure& figure, double font_size_pt, double decimation_px_per_pt,
                          const TextMeasure& measure) {
  FigureLayout layout;
  const LayoutMetrics m = LayoutMetrics::For(font_size_pt);
  const double f = m.base_size;
  layout.metrics = m;
  layout.width_pt = figure.width_mm * kPointsPerMm;
  layout.height_pt = figure.height_mm * kPointsPerMm;
  const double width = layout.width_pt;

  double top = m.pad;
  if (!figure.title.empty()) {
    layout.title_baseline = {0.5 * width, top + kAscent * m.title_size};
    top += (kAscent + kDescent) * m.title_size + m.gap;
  }

  for (const std::string& note : figure.notes) {
    for (std::string& line : WrapWords(SanitizeUtf8(note), width - 2.0 * m.pad, m.note_size, measure)) {
      layout.note_lines.push_back(std::move(line));
    }
  }
  double bottom = layout.height_pt - m.pad;
  layout.notes_left = m.pad;
  layout.note_line_height = 1.2 * m.note_size;
  if (!layout.note_lines.empty()) {
    const double lines = static_cast<double>(layout.note_lines.size());
    layout.first_note_baseline = bottom - (lines - 1.0) * layout.note_line_height - kDescent * m.note_size;
    bottom = layout.first_note_baseline - kAscent * m.note_size - m.gap;
  }

  layout.image_area = {m.pad, top, std::max(0.0, width - 2.0 * m.pad), std::max(0.0, bottom - top)};
  if (figure.image && figure.image->width > 0 && figure.image->height > 0) {
    const Rect& area = layout.image_area;
    const double scale = std::min(area.width / figure.image->width, area.height / figure.image->height);
    const double w = scale * figure.image->width, h = scale * figure.image->height;
    layout.image_box = {area.center_x() - 0.5 * w, area.center_y() - 0.5 * h, w, h};
  }

  const std::size_t panel_count = figure.panels.size();
  if (panel_count == 0) return layout;
  const double block = (bottom - top) / static_cast<double>(panel_count);
  bool any_y_label = false;
  for (const Panel& panel : figure.panels) any_y_label = any_y_label || !panel.y_label.empty();
  const double label_column = any_y_label ? (kAscent + kDescent) * f + m.gap : 0.0;

  // Margins and tick labels depend on each other (and on the ranges, for equal-aspect panels):
  // start from a guess and repeat until they agree.
  double left = m.pad + label_column + measure.Width("0.00", f, false) + m.gap;
  double right = m.pad + 0.5 * measure.Width("0.00", f, false);
  layout.panels.resize(panel_count);
  for (int round = 0; round < kLayoutRounds; ++round) {
    double widest_y = 0.0;
    double overhang = 0.0;  // of the last x tick label past the plot's right edge
    for (std::size_t i = 0; i < panel_count; ++i) {
      const Panel& panel = figure.panels[i];
      const double block_top = top + static_cast<double>(i) * block;
      // Without a title, room for the top y tick label's upper half.
      const double head = panel.title.empty() ? 0.6 * f : (kAscent + kDescent) * m.title_size + m.gap;
      double foot = 1.5 * m.gap + (kAscent + kDescent) * f;
      if (!panel.x_label.empty()) foot += 0.5 * m.gap + (kAscent + kDescent) * f;
      const Rect plot{left, block_top + head, std::max(1.0, width - left - right),
                      std::max(1.0, block - head - foot)};
      PanelLayout& p = layout.panels[i];
      p = LayOutPanel(panel, plot, m, decimation_px_per_pt, measure);
      widest_y = std::max(widest_y, WidestLabel(p.y, f, measure));
      if (!p.x.labels.empty()) {
        const double half = 0.5 * measure.Width(p.x.labels.back(), f, false);
        overhang = std::max(overhang, half - (plot.right() - p.map.X(p.x.ticks.values.back())));
      }
      p.title_baseline = {plot.center_x(), plot.top - 0.6 * m.gap - kDescent * m.title_size};
      p.x_tick_baseline = plot.bottom() + m.gap + kAscent * f;
      p.x_label_baseline = {plot.center_x(), p.x_tick_baseline + kDescent * f + 0.5 * m.gap + kAscent * f};
      p.y_tick_right = plot.left - m.gap;
      p.y_label_baseline = {m.pad + kAscent * f, plot.center_y()};
    }
    const double new_left = m.pad + label_column + widest_y + m.gap;
    const double new_right = std::max(m.pad, overhang + 1.0);
    if (std::abs(new_left - left) < 1e-3 && std::abs(new_right - right) < 1e-3) break;
    left = new_left;
    right = new_right;
  }
  return layout;
}

}  // namespace zmpkit::render
