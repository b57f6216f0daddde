#include "render/legend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace zmpkit::render {
namespace {

// An overlap smaller than this [pt^2] is a shared border or rounding, not covering.
constexpr double kMinCoveredArea = 0.25;

// The area of a simple polygon (shoelace), either orientation.
double Area(const std::vector<Point>& polygon) {
  double twice = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Point& a = polygon[k];
    const Point& b = polygon[(k + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * std::abs(twice);
}

}  // namespace

std::vector<LegendEntry> LegendEntries(const Panel& panel) {
  std::vector<LegendEntry> entries;
  if (!panel.legend) return entries;
  std::set<std::string> listed;
  const auto add = [&](LegendEntry entry) {
    if (entry.label.empty() || !listed.insert(entry.label).second) return;
    entries.push_back(std::move(entry));
  };
  for (const Band& band : panel.bands) {
    add({LegendEntry::Kind::kBand, band.label, {}, band.fill, {}});
  }
  for (const PolygonShape& polygon : panel.polygons) {
    add({LegendEntry::Kind::kPolygon, polygon.label, polygon.outline, polygon.fill, {}});
  }
  for (const LineSeries& line : panel.lines) {
    add({LegendEntry::Kind::kLine, line.label, line.style, {}, {}});
  }
  for (const Marker& marker : panel.markers) {
    add({LegendEntry::Kind::kMarker, marker.label, {}, {}, marker});
  }
  return entries;
}

DrawnMarks CollectMarks(const Panel& panel, const DataToPage& map, const std::vector<std::vector<Point>>& thinned_lines,
                        const std::vector<Rect>& text_boxes) {
  const Rect& plot = map.plot;
  DrawnMarks marks;
  const auto finite = [](Point p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  const auto add_segment = [&](Point a, Point b) {
    if (ClipSegment(a, b, plot)) marks.segments.push_back({a, b});
  };
  for (const std::vector<Point>& line : thinned_lines) {
    for (std::size_t k = 0; k < line.size(); ++k) {
      if (!finite(line[k])) continue;
      const bool starts = k == 0 || !finite(line[k - 1]);
      const bool ends = k + 1 == line.size() || !finite(line[k + 1]);
      if (starts && ends && plot.Contains(line[k])) marks.points.push_back(line[k]);
      if (!ends) add_segment(line[k], line[k + 1]);
    }
  }
  for (const PolygonShape& polygon : panel.polygons) {
    std::vector<Point> vertices;
    for (const auto& vertex : polygon.vertices) {
      const Point p = map(vertex[0], vertex[1]);
      if (finite(p)) vertices.push_back(p);
    }
    for (std::size_t k = 0; k < vertices.size(); ++k) add_segment(vertices[k], vertices[(k + 1) % vertices.size()]);
    if (polygon.fill.a > 0.0 && vertices.size() >= 3) {
      std::vector<Point> inside = ClipPolygon(vertices, plot);
      if (!inside.empty()) marks.areas.push_back(std::move(inside));
    }
  }
  for (const Marker& marker : panel.markers) {
    const Point p = map(marker.x, marker.y);
    if (finite(p) && plot.Contains(p)) marks.points.push_back(p);
  }
  for (const VerticalLine& line : panel.vertical_lines) {
    const double x = map.X(line.x);
    if (std::isfinite(x)) add_segment({x, plot.top}, {x, plot.bottom()});
  }
  marks.texts = text_boxes;
  return marks;
}

std::size_t CountCovered(const Rect& box, const DrawnMarks& marks) {
  std::size_t covered = 0;
  for (const auto& segment : marks.segments) {
    Point a = segment[0], b = segment[1];
    if (ClipSegment(a, b, box)) ++covered;
  }
  for (const Point& point : marks.points) {
    if (box.Contains(point)) ++covered;
  }
  for (const Rect& text : marks.texts) {
    if (box.Overlaps(text)) covered += kTextWeight;
  }
  for (const std::vector<Point>& area : marks.areas) {
    if (Area(ClipPolygon(area, box)) > kMinCoveredArea) covered += kAreaWeight;
  }
  return covered;
}

LegendMetrics LegendMetrics::For(double font_size_pt) {
  const double f = font_size_pt;
  return {f, 1.2 * f, 2.0 * f, 0.4 * f, 0.4 * f, 1.0 * f, 0.5 * f};
}

LegendBox MeasureLegend(std::span<const double> text_widths, int columns, const LegendMetrics& metrics) {
  LegendBox box;
  const int count = static_cast<int>(text_widths.size());
  box.columns = std::clamp(columns, 1, std::max(count, 1));
  box.rows = (count + box.columns - 1) / box.columns;
  if (box.rows > 0) box.columns = (count + box.rows - 1) / box.rows;  // 5 in 4 columns is 5 in 3
  double width = 0.0;
  for (int column = 0; column < box.columns; ++column) {
    double widest = 0.0;
    for (int row = 0; row < box.rows; ++row) {
      const int k = column * box.rows + row;
      if (k < count) widest = std::max(widest, text_widths[static_cast<std::size_t>(k)]);
    }
    box.column_widths.push_back(metrics.swatch_width + metrics.swatch_gap + widest);
    width += box.column_widths.back();
  }
  width += static_cast<double>(box.columns - 1) * metrics.column_gap;
  box.width = width + 2.0 * metrics.padding;
  box.height = static_cast<double>(box.rows) * metrics.row_height + 2.0 * metrics.padding;
  return box;
}

LegendPlacement PlaceLegend(const Rect& plot, std::span<const double> text_widths, const LegendMetrics& metrics,
                            const DrawnMarks& marks) {
  const Rect inner = plot.Inflated(-metrics.inset);
  LegendPlacement best;
  bool best_fits = false;
  std::size_t best_covered = std::numeric_limits<std::size_t>::max();
  double best_area = std::numeric_limits<double>::infinity();
  const int count = static_cast<int>(text_widths.size());
  for (int columns = 1; columns <= std::max(count, 1); ++columns) {
    const LegendBox size = MeasureLegend(text_widths, columns, metrics);
    if (size.columns != columns) continue;  // the same box as a smaller count
    const bool fits = size.width <= inner.width && size.height <= inner.height;
    if (!fits && columns > 1) continue;
    const double area = size.width * size.height;
    const Rect corners[4] = {
        {inner.right() - size.width, inner.top, size.width, size.height},
        {inner.left, inner.top, size.width, size.height},
        {inner.right() - size.width, inner.bottom() - size.height, size.width, size.height},
        {inner.left, inner.bottom() - size.height, size.width, size.height},
    };
    for (const Rect& box : corners) {
      const std::size_t covered = CountCovered(box, marks);
      // A later place must cover clearly less (5 %) to win: between near-equal places the earlier
      // one stays, so a data change of a fraction of a pixel never flips the legend to another corner.
      const bool clearly_less = best_covered == std::numeric_limits<std::size_t>::max() || covered * 20 < best_covered * 19;
      const bool less = clearly_less || (covered == best_covered && area < best_area);
      const bool better = (fits && !best_fits) || (fits == best_fits && less);
      if (better) {
        best = {box, size};
        best_fits = fits;
        best_covered = covered;
        best_area = area;
      }
    }
  }
  return best;
}

LegendPlacement FlattestLegend(const Rect& plot, std::span<const double> text_widths, const LegendMetrics& metrics,
                               const DrawnMarks& marks) {
  const Rect inner = plot.Inflated(-metrics.inset);
  LegendBox flattest = MeasureLegend(text_widths, 1, metrics);
  const int count = static_cast<int>(text_widths.size());
  for (int columns = 2; columns <= count; ++columns) {
    const LegendBox size = MeasureLegend(text_widths, columns, metrics);
    if (size.columns != columns || size.width > inner.width) continue;
    if (size.height < flattest.height) flattest = size;
  }
  const Rect right{inner.right() - flattest.width, inner.top, flattest.width, flattest.height};
  const Rect left{inner.left, inner.top, flattest.width, flattest.height};
  return {CountCovered(left, marks) < CountCovered(right, marks) ? left : right, flattest};
}

}  // namespace zmpkit::render
