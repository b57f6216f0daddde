#pragma once
/// @file
/// What to draw, decided once and drawn by any renderer (DESIGN.md: the scene step, as MuJoCo splits
/// mjv_ from mjr_). A Figure is pure data: panels with their axes, series, shaded intervals,
/// polygons, markers and text, in data units. The figure set (figures.h) builds Figures from an
/// analysis; the cairo renderer (cairo_renderer.h) draws them to PNG, PDF or SVG. No renderer decides
/// what a figure shows, and no scene code knows about pixels.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "zmpkit/render/image.h"

namespace zmpkit::render {

/// An sRGB colour with alpha, each 0..1.
struct Color {
  double r{0.0}, g{0.0}, b{0.0}, a{1.0};
};

/// How a line is drawn. Colours and dashes are chosen together so series stay apart in grayscale.
struct LineStyle {
  Color color;
  double width_pt{1.0};            ///< line width [pt]
  std::vector<double> dash_pt;     ///< on/off lengths [pt]; empty = solid
};

/// A polyline in data units. NaN in x or y breaks the line (a masked sample is a gap, never a zero).
struct LineSeries {
  std::string label;               ///< legend text; empty = not in the legend
  LineStyle style;
  std::vector<double> x, y;
};

/// Vertical bands over an x range (contact phases, masked intervals).
struct Band {
  double x0{0.0}, x1{0.0};
  Color fill;
  std::string label;               ///< legend text of the band's kind; the first band of a label is listed
};

/// A closed polygon in data units (soles, the support polygon in a top view).
struct PolygonShape {
  std::string label;
  std::vector<std::array<double, 2>> vertices;
  Color fill;                      ///< alpha 0 = no fill
  LineStyle outline;
};

/// A marker at a point (touchdowns, the CoM, a ZMP at the current time).
struct Marker {
  enum class Shape { kCircle, kCross, kSquare, kTriangle };
  std::string label;
  Shape shape{Shape::kCircle};
  double x{0.0}, y{0.0};
  double size_pt{4.0};
  Color color;
  bool filled{true};
};

/// A vertical line at x (a cursor, an event), with an optional label at its top.
struct VerticalLine {
  double x{0.0};
  LineStyle style;
  std::string label;
};

/// One set of axes.
struct Panel {
  std::string title;               ///< above the panel; may be empty
  std::string x_label, y_label;    ///< with units: "time [s]", "x [m]"
  /// Axis ranges; when min >= max the renderer fits the data (with a 5 % margin).
  double x_min{0.0}, x_max{0.0}, y_min{0.0}, y_max{0.0};
  /// A given y range that may still grow upwards for the legend, as a fitted one does (a range
  /// chosen to clip a diverging series, not one the user fixed).
  bool y_range_may_grow{false};
  bool equal_aspect{false};        ///< one data unit is as long on both axes (top views)
  std::vector<Band> bands;         ///< drawn first
  std::vector<PolygonShape> polygons;
  std::vector<LineSeries> lines;
  std::vector<VerticalLine> vertical_lines;
  std::vector<Marker> markers;     ///< drawn last
  bool legend{true};
};

/// A figure: panels stacked top to bottom sharing the page's width, a caption of notes below (the
/// settings that shaped the data: filters, thresholds), and its size. A figure may show a raster
/// picture instead of panels (Fig.1's 3-D rendering): `image`, drawn between the title and the
/// notes, as large as fits with its aspect kept and centred (ImageArea in cairo_renderer.h says
/// where); PDF and SVG embed its pixels.
struct Figure {
  std::string name;                ///< file stem: "fig3_reference_zmp"
  std::string title;               ///< drawn at the top
  std::vector<Panel> panels;
  std::shared_ptr<const Image> image;  ///< drawn when set; a figure with an image has no panels
  std::vector<std::string> notes;  ///< one line each, drawn under the panels in a smaller font
  double width_mm{84.0};           ///< a journal's single column (84 mm) or double (174 mm)
  double height_mm{70.0};
};

}  // namespace zmpkit::render
