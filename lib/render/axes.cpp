#include "render/axes.h"

#include <algorithm>
#include <cmath>

namespace zmpkit::render {

namespace {

bool Given(double min, double max) { return std::isfinite(min) && std::isfinite(max) && min < max; }

// The extent of the values added so far; empty until the first finite value.
struct Extent {
  double lo{INFINITY}, hi{-INFINITY};
  void Add(double value) {
    if (!std::isfinite(value)) return;
    lo = std::min(lo, value);
    hi = std::max(hi, value);
  }
  bool empty() const { return lo > hi; }
};

Range Fitted(const Extent& extent) {
  if (extent.empty()) return {0.0, 1.0};
  if (extent.lo == extent.hi) {
    const double pad = extent.lo == 0.0 ? 1.0 : kFitMargin * std::abs(extent.lo);
    return {extent.lo - pad, extent.hi + pad};
  }
  const double margin = kFitMargin * (extent.hi - extent.lo);
  Range range{extent.lo - margin, extent.hi + margin};
  if (!std::isfinite(range.lo) || !std::isfinite(range.hi)) range = {extent.lo, extent.hi};
  return range;
}

bool Inside(double value, const Range& range) { return value >= range.lo && value <= range.hi; }

}  // namespace

DataRanges ResolveRanges(const Panel& panel) {
  const bool x_given = Given(panel.x_min, panel.x_max);
  const bool y_given = Given(panel.y_min, panel.y_max);
  DataRanges ranges;
  if (x_given) ranges.x = {panel.x_min, panel.x_max};
  if (y_given) ranges.y = {panel.y_min, panel.y_max};
  if (x_given && y_given) return ranges;

  Extent x, y;
  // A point counts for an axis being fitted when its other coordinate is seen.
  const auto add_point = [&](double px, double py) {
    if (!std::isfinite(px) || !std::isfinite(py)) return;
    if (!x_given && (!y_given || Inside(py, ranges.y))) x.Add(px);
    if (!y_given && (!x_given || Inside(px, ranges.x))) y.Add(py);
  };
  for (const LineSeries& line : panel.lines) {
    const std::size_t n = std::min(line.x.size(), line.y.size());
    for (std::size_t i = 0; i < n; ++i) add_point(line.x[i], line.y[i]);
  }
  for (const PolygonShape& polygon : panel.polygons) {
    for (const auto& vertex : polygon.vertices) add_point(vertex[0], vertex[1]);
  }
  for (const Marker& marker : panel.markers) add_point(marker.x, marker.y);
  if (!x_given) {
    for (const Band& band : panel.bands) {
      if (!std::isfinite(band.x0) || !std::isfinite(band.x1)) continue;
      x.Add(band.x0);
      x.Add(band.x1);
    }
    for (const VerticalLine& line : panel.vertical_lines) x.Add(line.x);
    ranges.x = Fitted(x);
  }
  if (!y_given) ranges.y = Fitted(y);
  return ranges;
}

DataRanges EqualAspect(DataRanges ranges, double width, double height) {
  if (!(width > 0.0) || !(height > 0.0)) return ranges;
  const double x_scale = width / ranges.x.span();
  const double y_scale = height / ranges.y.span();
  const auto widen = [](Range& range, double span) {
    const double centre = 0.5 * (range.lo + range.hi);
    range = {centre - 0.5 * span, centre + 0.5 * span};
  };
  if (x_scale > y_scale) {
    widen(ranges.x, width / y_scale);
  } else if (y_scale > x_scale) {
    widen(ranges.y, height / x_scale);
  }
  return ranges;
}

DataRanges EqualAspectWithHeadroom(const DataRanges& ranges, double width, double height, double top_share) {
  if (!(width > 0.0) || !(height > 0.0) || !(top_share >= 0.0 && top_share < 1.0)) {
    return EqualAspect(ranges, width, height);
  }
  const double rest = (1.0 - top_share) * height;
  const double units_per_pt = std::max(ranges.x.span() / width, ranges.y.span() / rest);
  const double x_span = units_per_pt * width, y_span = units_per_pt * height;
  const double x_centre = 0.5 * (ranges.x.lo + ranges.x.hi);
  const double below = 0.5 * (units_per_pt * rest - ranges.y.span());  // free room under the data
  DataRanges out;
  out.x = {x_centre - 0.5 * x_span, x_centre + 0.5 * x_span};
  out.y = {ranges.y.lo - below, ranges.y.lo - below + y_span};
  return out;
}

}  // namespace zmpkit::render
