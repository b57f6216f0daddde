#pragma once
/// @file
/// The data ranges a panel shows and the map from data units to the page.

#include "render/geometry.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// A closed interval of data values; valid when lo < hi.
struct Range {
  double lo{0.0}, hi{1.0};
  double span() const { return hi - lo; }
};

struct DataRanges {
  Range x, y;
};

/// Share of the data's span added on each side of a fitted range.
inline constexpr double kFitMargin = 0.05;

/// The panel's ranges: as given where min < max (both finite), else fitted to what the panel draws
/// with kFitMargin on each side. x is fitted to lines, bands, polygons, markers and vertical lines;
/// y to lines, polygons and markers (bands and vertical lines span the full height). When only one
/// axis is fitted, only data inside the other axis's given range counts, so a zoom on a time window
/// fits y to what is seen. Data of zero width is padded by 5 % of its magnitude (1 when it is 0);
/// no data at all gives [0, 1].
DataRanges ResolveRanges(const Panel& panel);

/// Expands the range that is drawn at the larger scale, about its centre, so that one data unit is
/// as long on both axes in a plot of `width` x `height` (same units).
DataRanges EqualAspect(DataRanges ranges, double width, double height);

/// EqualAspect's ranges for a plot of `width` x `height` with the top `top_share` (0 <= share < 1) of
/// the height kept free of `ranges.y` (room for a legend above the data): the scale is the larger of
/// what `ranges.x` needs across the width and `ranges.y` needs in the rest of the height, x is centred
/// on `ranges.x` and `ranges.y` is centred in the rest.
DataRanges EqualAspectWithHeadroom(const DataRanges& ranges, double width, double height, double top_share);

/// Data units to page points in one panel (y up in data, down on the page).
struct DataToPage {
  Rect plot;
  DataRanges ranges;
  double X(double x) const { return plot.left + (x - ranges.x.lo) / ranges.x.span() * plot.width; }
  double Y(double y) const { return plot.bottom() - (y - ranges.y.lo) / ranges.y.span() * plot.height; }
  Point operator()(double x, double y) const { return {X(x), Y(y)}; }
};

}  // namespace zmpkit::render
