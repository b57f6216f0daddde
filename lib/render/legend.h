#pragma once
/// @file
/// A panel's legend: which entries it lists, how large it is, and the corner where it covers the
/// least of what the panel draws.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "render/axes.h"
#include "render/geometry.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// One legend row: a swatch drawn like the item, and its label.
struct LegendEntry {
  enum class Kind { kLine, kBand, kPolygon, kMarker };
  Kind kind{Kind::kLine};
  std::string label;
  LineStyle line;          ///< kLine; the outline for kPolygon
  Color fill;              ///< kBand, kPolygon
  Marker marker;           ///< kMarker
};

/// The labelled items of a panel in drawing order (bands, polygons, lines, markers); of several
/// items with one label only the first is listed. Empty when the panel's legend is off.
std::vector<LegendEntry> LegendEntries(const Panel& panel);

/// What the legend should keep clear of, in page points: drawn segments, points (markers, line
/// samples), text boxes and filled areas.
struct DrawnMarks {
  std::vector<std::array<Point, 2>> segments;
  std::vector<Point> points;
  std::vector<Rect> texts;
  std::vector<std::vector<Point>> areas;  ///< filled polygons (footprints): covering inside them counts too
};

/// What `panel` draws inside its plot, in page points: the pieces of its thinned lines
/// (`thinned_lines`, one per line, NaN breaks), polygon edges and the filled polygons' areas, its
/// markers and vertical lines, and `text_boxes` (the vertical lines' labels).
DrawnMarks CollectMarks(const Panel& panel, const DataToPage& map, const std::vector<std::vector<Point>>& thinned_lines,
                        const std::vector<Rect>& text_boxes);

/// A covered text box counts as this many segments: covering a label hides more than a line piece.
inline constexpr std::size_t kTextWeight = 5;
/// So does a covered piece of a filled area: a box inside a footprint crosses none of its edges, yet
/// hides it.
inline constexpr std::size_t kAreaWeight = 5;

/// How much of `marks` lies under `box`: segments crossing it, points inside it, texts overlapping it
/// (weighted by kTextWeight), areas it overlaps by more than a border (weighted by kAreaWeight).
std::size_t CountCovered(const Rect& box, const DrawnMarks& marks);

/// The legend's proportions [pt], from the base font size.
struct LegendMetrics {
  double font_size{7.0};
  double row_height{8.4};
  double swatch_width{14.0};
  double swatch_gap{2.8};
  double padding{2.8};
  double column_gap{7.0};
  double inset{3.5};        ///< from the plot's edges
  static LegendMetrics For(double font_size_pt);
};

/// The size of a legend with entries whose labels are `text_widths` wide, filled column by column
/// into `columns` columns (fewer when fewer hold them with the same rows: 5 entries in 4 columns
/// take 2 rows of 3 columns).
struct LegendBox {
  double width{0.0}, height{0.0};
  int columns{1};
  int rows{0};
  std::vector<double> column_widths;  ///< swatch, gap and widest label of each column
};
LegendBox MeasureLegend(std::span<const double> text_widths, int columns, const LegendMetrics& metrics);

/// Where the legend goes: of the boxes for each column count and each corner (top right, top left,
/// bottom right, bottom left), one that fits inside the plot (less an inset) if any does, covering
/// least of `marks`; ties go to the smaller box, then to the corner listed first. When no box fits,
/// the one-column box in its best corner (it is clipped to the plot).
struct LegendPlacement {
  Rect box;
  LegendBox size;
};
LegendPlacement PlaceLegend(const Rect& plot, std::span<const double> text_widths, const LegendMetrics& metrics,
                            const DrawnMarks& marks);

/// The lowest legend box whose width fits inside the plot (the most columns; one column when none
/// fits), at the top right or the top left, whichever covers less of `marks` (right on a tie).
/// What a panel makes room for above its data when every placement covers some.
LegendPlacement FlattestLegend(const Rect& plot, std::span<const double> text_widths, const LegendMetrics& metrics,
                               const DrawnMarks& marks);

}  // namespace zmpkit::render
