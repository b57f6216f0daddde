#pragma once
/// @file
/// Where everything of a figure goes on the page, decided before anything is drawn: panels stacked
/// top to bottom sharing the width, plot areas aligned on a left margin fitted to the widest tick
/// label, ticks chosen to fit, the notes wrapped under the panels. All in points, y down.

#include <string>
#include <vector>

#include "render/axes.h"
#include "render/geometry.h"
#include "render/legend.h"
#include "render/text.h"
#include "render/ticks.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// Share of the font size above (ascent) and below (descent) the baseline that layout reserves.
inline constexpr double kAscent = 0.76;
inline constexpr double kDescent = 0.24;

/// The sizes the layout derives from the base font size [pt].
struct LayoutMetrics {
  double base_size{7.0};    ///< tick labels, axis labels, legend
  double title_size{8.0};   ///< figure and panel titles: base + 1
  double note_size{6.0};    ///< notes and vertical-line labels: base - 1
  double pad{3.5};          ///< around the page
  double gap{2.45};         ///< between a label and what it labels
  double tick_length{2.45};
  static LayoutMetrics For(double font_size_pt);
};

struct AxisLayout {
  AxisTicks ticks;
  std::vector<std::string> labels;  ///< one per tick
};

/// A vertical line's label at the top of the plot, beside its line.
struct LineLabel {
  std::string text;          ///< sanitized
  Rect box;
  double baseline{0.0};
};

struct PanelLayout {
  DataToPage map;            ///< the plot area and the ranges it shows
  AxisLayout x, y;
  std::vector<std::vector<Point>> lines;  ///< each line thinned (decimate.h), page points, NaN breaks
  std::vector<LineLabel> line_labels;
  std::vector<LegendEntry> legend_entries;
  LegendPlacement legend;    ///< meaningful when legend_entries is not empty
  Point title_baseline;      ///< centre of the title's baseline
  double x_tick_baseline{0.0};
  Point x_label_baseline;    ///< centre of the x label's baseline
  double y_tick_right{0.0};  ///< where the y tick labels end
  Point y_label_baseline;    ///< centre of the (upright-reading, rotated) y label's baseline
};

struct FigureLayout {
  double width_pt{0.0}, height_pt{0.0};
  LayoutMetrics metrics;
  Point title_baseline;      ///< centre of the figure title's baseline
  std::vector<PanelLayout> panels;
  std::vector<std::string> note_lines;  ///< the notes, wrapped to the page width
  double notes_left{0.0}, first_note_baseline{0.0}, note_line_height{0.0};
  /// Between the title and the notes, inside the padding: where a Figure::image may go.
  Rect image_area;
  /// The image fitted into image_area with its aspect kept, centred; zero size without an image.
  Rect image_box;
};

/// Page points per millimetre.
inline constexpr double kPointsPerMm = 72.0 / 25.4;

/// Lays out `figure` with text measured by `measure`, thinning its lines at `decimation_px_per_pt`
/// device pixels per point. The notes are sanitized (SanitizeUtf8) before they are wrapped;
/// `measure` should sanitize what else it is given, as drawing will.
///
/// The legend goes where it covers least (PlaceLegend). When that still covers data and the
/// panel's y range is fitted (not given, not equal-aspect), the range grows upwards just enough
/// for the flattest legend (FlattestLegend) to sit above the data, if that costs less than half
/// the plot, and that legend is used. An equal-aspect panel with both ranges fitted cannot stretch
/// one axis: it keeps a band of that height free above its data instead (EqualAspectWithHeadroom,
/// the data drawn smaller only when the equal-aspect slack is too short), under the same limit.
/// Filled polygons count as covered when the legend lies over their inside (CountCovered).
/// Vertical-line labels are placed last, clear of the legend.
FigureLayout LayOutFigure(const Figure& figure, double font_size_pt, double decimation_px_per_pt,
                          const TextMeasure& measure);

}  // namespace zmpkit::render
