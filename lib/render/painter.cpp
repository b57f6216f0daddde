#include "render/painter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "render/cairo_image.h"
#include "render/geometry.h"
#include "render/legend.h"

namespace zmpkit::render {

namespace {

constexpr Color kInk{0.1, 0.1, 0.1, 1.0};
constexpr Color kNoteInk{0.25, 0.25, 0.25, 1.0};
constexpr Color kFrame{0.2, 0.2, 0.2, 1.0};
constexpr Color kGrid{0.87, 0.87, 0.87, 1.0};
constexpr Color kLegendBorder{0.6, 0.6, 0.6, 1.0};
constexpr double kFrameWidth = 0.5;   // [pt]
constexpr double kGridWidth = 0.3;    // [pt]
constexpr double kLegendOpacity = 0.8;
constexpr double kLabelOpacity = 0.75;
// Height of digits over the font size, for centring tick labels on their tick.
constexpr double kDigitHeight = 0.73;
// Geometry is kept up to this far outside the plot [pt] (then clipped): beyond any line width, so
// the cut ends never show, and well inside cairo's fixed-point range.
constexpr double kReach = 20.0;

bool Finite(Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }

double Unit(double value) { return std::isfinite(value) ? std::clamp(value, 0.0, 1.0) : 0.0; }

void SetColor(cairo_t* cr, const Color& color) {
  cairo_set_source_rgba(cr, Unit(color.r), Unit(color.g), Unit(color.b), Unit(color.a));
}

bool Visible(const Color& color) { return Unit(color.a) > 0.0; }

// Sets width, dash, caps and joins; false when the style draws nothing.
bool ApplyLineStyle(cairo_t* cr, const LineStyle& style) {
  if (!std::isfinite(style.width_pt) || style.width_pt <= 0.0 || !Visible(style.color)) return false;
  cairo_set_line_width(cr, style.width_pt);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // cairo refuses a dash with a negative or non-finite length, or all of them zero.
  double total = 0.0;
  bool valid = !style.dash_pt.empty();
  for (const double length : style.dash_pt) {
    valid = valid && std::isfinite(length) && length >= 0.0;
    total += valid ? length : 0.0;
  }
  if (valid && total > 0.0) {
    cairo_set_dash(cr, style.dash_pt.data(), static_cast<int>(style.dash_pt.size()), 0.0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);  // round caps would blur the dashes
  } else {
    cairo_set_dash(cr, nullptr, 0, 0.0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);  // an isolated sample stays visible as a dot
  }
  SetColor(cr, style.color);
  return true;
}

void StrokeLine(cairo_t* cr, Point a, Point b, double width, const Color& color) {
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_line_width(cr, width);
  SetColor(cr, color);
  cairo_move_to(cr, a.x, a.y);
  cairo_line_to(cr, b.x, b.y);
  cairo_stroke(cr);
}

enum class Align { kLeft, kCenter, kRight };

// Draws one line of text with its baseline at `at`, aligned there as asked.
void ShowText(cairo_t* cr, const std::string& family, std::string_view text, Point at, Align align, double size,
                bool bold, const Color& color) {
  const std::string clean = SanitizeUtf8(text);
  if (clean.empty()) return;
  SelectFont(cr, family, size, bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, clean.c_str(), &extents);
  double x = at.x;
  if (align == Align::kCenter) x -= 0.5 * extents.x_advance;
  if (align == Align::kRight) x -= extents.x_advance;
  SetColor(cr, color);
  cairo_move_to(cr, x, at.y);
  cairo_show_text(cr, clean.c_str());
  cairo_new_path(cr);
}

// Appends the polyline `points` (NaN breaks it) to the path, cut to `reach`.
void AppendPolyline(cairo_t* cr, const std::vector<Point>& points, const Rect& reach) {
  bool has_previous = false;
  Point previous, pen;
  bool pen_down = false;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Point p = points[k];
    if (!Finite(p)) {
      has_previous = pen_down = false;
      continue;
    }
    if (!has_previous) {
      const bool alone = k + 1 == points.size() || !Finite(points[k + 1]);
      if (alone && reach.Contains(p)) {  // a zero-length segment, drawn as a dot by round caps
        cairo_move_to(cr, p.x, p.y);
        cairo_line_to(cr, p.x, p.y);
      }
      previous = p;
      has_previous = true;
      continue;
    }
    Point a = previous, b = p;
    previous = p;
    if (!ClipSegment(a, b, reach)) {
      pen_down = false;
      continue;
    }
    if (!pen_down || a.x != pen.x || a.y != pen.y) cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
    pen = b;
    pen_down = true;
  }
}

void MarkerPath(cairo_t* cr, Marker::Shape shape, Point at, double size) {
  const double half = 0.5 * size;
  switch (shape) {
    case Marker::Shape::kCircle:
      cairo_new_sub_path(cr);
      cairo_arc(cr, at.x, at.y, half, 0.0, 2.0 * std::numbers::pi);
      break;
    case Marker::Shape::kSquare:
      cairo_rectangle(cr, at.x - half, at.y - half, size, size);
      break;
    case Marker::Shape::kTriangle: {  // equilateral, side `size`, centred on its centroid, apex up
      const double apex = size / std::sqrt(3.0);
      cairo_move_to(cr, at.x, at.y - apex);
      cairo_line_to(cr, at.x + half, at.y + 0.5 * apex);
      cairo_line_to(cr, at.x - half, at.y + 0.5 * apex);
      cairo_close_path(cr);
      break;
    }
    case Marker::Shape::kCross:
      cairo_move_to(cr, at.x - half, at.y - half);
      cairo_line_to(cr, at.x + half, at.y + half);
      cairo_move_to(cr, at.x - half, at.y + half);
      cairo_line_to(cr, at.x + half, at.y - half);
      break;
  }
}

void DrawMarker(cairo_t* cr, const Marker& marker, Point at, double size) {
  if (!std::isfinite(size) || size <= 0.0 || !Visible(marker.color)) return;
  MarkerPath(cr, marker.shape, at, size);
  SetColor(cr, marker.color);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  if (marker.shape == Marker::Shape::kCross) {
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_line_width(cr, std::max(0.5, size / 6.0));
    cairo_stroke(cr);
  } else if (marker.filled) {
    cairo_fill(cr);
  } else {
    cairo_set_line_width(cr, std::max(0.5, size / 8.0));
    cairo_stroke(cr);
  }
}

void PathPolygon(cairo_t* cr, const std::vector<Point>& polygon) {
  if (polygon.empty()) return;
  cairo_move_to(cr, polygon.front().x, polygon.front().y);
  for (std::size_t k = 1; k < polygon.size(); ++k) cairo_line_to(cr, polygon[k].x, polygon[k].y);
  cairo_close_path(cr);
}

void DrawPolygon(cairo_t* cr, const std::vector<Point>& polygon, const Color& fill, const LineStyle& outline) {
  if (polygon.size() < 2) return;
  if (Visible(fill)) {
    PathPolygon(cr, polygon);
    SetColor(cr, fill);
    cairo_fill(cr);
  }
  if (ApplyLineStyle(cr, outline)) {
    PathPolygon(cr, polygon);
    cairo_stroke(cr);
  }
}

void DrawLegend(cairo_t* cr, const std::vector<LegendEntry>& entries, const LegendPlacement& placement,
                const LayoutMetrics& m, const std::string& family) {
  if (entries.empty()) return;
  const LegendMetrics lm = LegendMetrics::For(m.base_size);
  const Rect& box = placement.box;

  cairo_rectangle(cr, box.left, box.top, box.width, box.height);
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, kLegendOpacity);
  cairo_fill_preserve(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_set_line_width(cr, 0.4);
  SetColor(cr, kLegendBorder);
  cairo_stroke(cr);

  double column_left = box.left + lm.padding;
  for (int column = 0; column < placement.size.columns; ++column) {
    for (int row = 0; row < placement.size.rows; ++row) {
      const std::size_t k = static_cast<std::size_t>(column * placement.size.rows + row);
      if (k >= entries.size()) break;
      const LegendEntry& entry = entries[k];
      const double middle = box.top + lm.padding + (row + 0.5) * lm.row_height;
      const Rect swatch{column_left, middle - 0.3 * lm.row_height, lm.swatch_width, 0.6 * lm.row_height};
      switch (entry.kind) {
        case LegendEntry::Kind::kLine:
          if (ApplyLineStyle(cr, entry.line)) {
            cairo_move_to(cr, swatch.left, middle);
            cairo_line_to(cr, swatch.right(), middle);
            cairo_stroke(cr);
          }
          break;
        case LegendEntry::Kind::kBand:
          cairo_rectangle(cr, swatch.left, swatch.top, swatch.width, swatch.height);
          SetColor(cr, entry.fill);
          cairo_fill(cr);
          break;
        case LegendEntry::Kind::kPolygon:
          DrawPolygon(cr,
                      {{swatch.left, swatch.top},
                       {swatch.right(), swatch.top},
                       {swatch.right(), swatch.bottom()},
                       {swatch.left, swatch.bottom()}},
                      entry.fill, entry.line);
          break;
        case LegendEntry::Kind::kMarker:
          DrawMarker(cr, entry.marker, {swatch.center_x(), middle}, std::min(entry.marker.size_pt, lm.row_height));
          break;
      }
      ShowText(cr, family, entry.label,
               {swatch.right() + lm.swatch_gap, middle + 0.5 * kDigitHeight * lm.font_size}, Align::kLeft,
               lm.font_size, false, kInk);
    }
    column_left += placement.size.column_widths[static_cast<std::size_t>(column)] + lm.column_gap;
  }
}

void PaintPanel(cairo_t* cr, const Panel& panel, const PanelLayout& p, const LayoutMetrics& m,
                const std::string& family) {
  const DataToPage& map = p.map;
  const Rect& plot = map.plot;
  const Rect reach = plot.Inflated(kReach);

  cairo_save(cr);
  cairo_rectangle(cr, plot.left, plot.top, plot.width, plot.height);
  cairo_clip(cr);

  for (const double x : p.x.ticks.values) {
    StrokeLine(cr, {map.X(x), plot.top}, {map.X(x), plot.bottom()}, kGridWidth, kGrid);
  }
  for (const double y : p.y.ticks.values) {
    StrokeLine(cr, {plot.left, map.Y(y)}, {plot.right(), map.Y(y)}, kGridWidth, kGrid);
  }

  for (const Band& band : panel.bands) {
    if (!std::isfinite(band.x0) || !std::isfinite(band.x1) || !Visible(band.fill)) continue;
    const double x0 = std::clamp(map.X(std::min(band.x0, band.x1)), reach.left, reach.right());
    const double x1 = std::clamp(map.X(std::max(band.x0, band.x1)), reach.left, reach.right());
    if (!(x1 > x0)) continue;
    cairo_rectangle(cr, x0, plot.top, x1 - x0, plot.height);
    SetColor(cr, band.fill);
    cairo_fill(cr);
  }

  for (const PolygonShape& shape : panel.polygons) {
    std::vector<Point> vertices;
    for (const auto& vertex : shape.vertices) {
      const Point q = map(vertex[0], vertex[1]);
      if (Finite(q)) vertices.push_back(q);
    }
    DrawPolygon(cr, ClipPolygon(vertices, reach), shape.fill, shape.outline);
  }

  for (std::size_t k = 0; k < panel.lines.size() && k < p.lines.size(); ++k) {
    if (!ApplyLineStyle(cr, panel.lines[k].style)) continue;
    AppendPolyline(cr, p.lines[k], reach);
    cairo_stroke(cr);
  }

  for (const VerticalLine& line : panel.vertical_lines) {
    if (!std::isfinite(line.x) || line.x < map.ranges.x.lo || line.x > map.ranges.x.hi) continue;
    if (!ApplyLineStyle(cr, line.style)) continue;
    const double x = map.X(line.x);
    cairo_move_to(cr, x, plot.top);
    cairo_line_to(cr, x, plot.bottom());
    cairo_stroke(cr);
  }
  for (const LineLabel& label : p.line_labels) {
    cairo_rectangle(cr, label.box.left - 0.5, label.box.top, label.box.width + 1.0, label.box.height);
    cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, kLabelOpacity);
    cairo_fill(cr);
    ShowText(cr, family, label.text, {label.box.left, label.baseline}, Align::kLeft, m.note_size, false, kInk);
  }

  for (const Marker& marker : panel.markers) {
    const Point at = map(marker.x, marker.y);
    if (!Finite(at) || !reach.Contains(at)) continue;
    DrawMarker(cr, marker, at, marker.size_pt);
  }

  DrawLegend(cr, p.legend_entries, p.legend, m, family);
  cairo_restore(cr);

  // The frame, inward ticks on the bottom and left, and the labels, outside the clip.
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_set_line_width(cr, kFrameWidth);
  SetColor(cr, kFrame);
  cairo_rectangle(cr, plot.left, plot.top, plot.width, plot.height);
  cairo_stroke(cr);
  for (std::size_t k = 0; k < p.x.ticks.values.size(); ++k) {
    const double x = map.X(p.x.ticks.values[k]);
    StrokeLine(cr, {x, plot.bottom()}, {x, plot.bottom() - m.tick_length}, kFrameWidth, kFrame);
    ShowText(cr, family, p.x.labels[k], {x, p.x_tick_baseline}, Align::kCenter, m.base_size, false, kInk);
  }
  for (std::size_t k = 0; k < p.y.ticks.values.size(); ++k) {
    const double y = map.Y(p.y.ticks.values[k]);
    StrokeLine(cr, {plot.left, y}, {plot.left + m.tick_length, y}, kFrameWidth, kFrame);
    ShowText(cr, family, p.y.labels[k], {p.y_tick_right, y + 0.5 * kDigitHeight * m.base_size}, Align::kRight,
             m.base_size, false, kInk);
  }
  ShowText(cr, family, panel.x_label, p.x_label_baseline, Align::kCenter, m.base_size, false, kInk);
  if (!panel.y_label.empty()) {
    cairo_save(cr);
    cairo_translate(cr, p.y_label_baseline.x, p.y_label_baseline.y);
    cairo_rotate(cr, -0.5 * std::numbers::pi);
    ShowText(cr, family, panel.y_label, {0.0, 0.0}, Align::kCenter, m.base_size, false, kInk);
    cairo_restore(cr);
  }
  ShowText(cr, family, panel.title, p.title_baseline, Align::kCenter, m.title_size, false, kInk);
}

// The image scaled into `box` (bilinear where it is resampled; PDF and SVG keep its pixels).
void DrawImage(cairo_t* cr, const Image& image, const Rect& box) {
  if (!(box.width > 0.0) || !(box.height > 0.0)) return;
  cairo_surface_t* surface = Argb32FromImage(image);
  if (surface == nullptr) return;
  cairo_save(cr);
  cairo_rectangle(cr, box.left, box.top, box.width, box.height);
  cairo_clip(cr);
  cairo_translate(cr, box.left, box.top);
  cairo_scale(cr, box.width / image.width, box.height / image.height);
  cairo_set_source_surface(cr, surface, 0.0, 0.0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_BILINEAR);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(surface);
}

}  // namespace

void SelectFont(cairo_t* cr, const std::string& family, double size_pt, bool bold) {
  cairo_select_font_face(cr, family.c_str(), CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_pt);
}

double CairoTextMeasure::Width(std::string_view text, double size_pt, bool bold) const {
  const std::string clean = SanitizeUtf8(text);
  if (clean.empty()) return 0.0;
  SelectFont(cr_, family_, size_pt, bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, clean.c_str(), &extents);
  return extents.x_advance;
}

void PaintFigure(cairo_t* cr, const Figure& figure, const FigureLayout& layout, const std::string& font_family) {
  const LayoutMetrics& m = layout.metrics;
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);  // the whole surface: a PNG's last, partly covered pixel row too
  if (figure.image) DrawImage(cr, *figure.image, layout.image_box);

  ShowText(cr, font_family, figure.title, layout.title_baseline, Align::kCenter, m.title_size, true, kInk);
  for (std::size_t i = 0; i < figure.panels.size() && i < layout.panels.size(); ++i) {
    PaintPanel(cr, figure.panels[i], layout.panels[i], m, font_family);
  }
  for (std::size_t k = 0; k < layout.note_lines.size(); ++k) {
    const double baseline = layout.first_note_baseline + static_cast<double>(k) * layout.note_line_height;
    ShowText(cr, font_family, layout.note_lines[k], {layout.notes_left, baseline}, Align::kLeft, m.note_size, false,
             kNoteInk);
  }
}

}  // namespace zmpkit::render
