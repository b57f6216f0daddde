#pragma once
/// @file
/// Page geometry of the renderer, in points (1/72 in) with y pointing down as cairo has it: points,
/// rectangles, and the clipping that keeps far-away data out of cairo's fixed-point range.

#include <vector>

namespace zmpkit::render {

struct Point {
  double x{0.0}, y{0.0};
};

struct Rect {
  double left{0.0}, top{0.0}, width{0.0}, height{0.0};
  double right() const { return left + width; }
  double bottom() const { return top + height; }
  double center_x() const { return left + 0.5 * width; }
  double center_y() const { return top + 0.5 * height; }
  /// Closed test: a point on the border is inside.
  bool Contains(Point p) const { return p.x >= left && p.x <= right() && p.y >= top && p.y <= bottom(); }
  /// The rectangle grown by `by` on every side (shrunk when negative, never below zero size).
  Rect Inflated(double by) const;
  /// True when the two rectangles share more than a border.
  bool Overlaps(const Rect& other) const;
};

/// Clips the segment a-b to `rect` (Liang-Barsky). False when no part of it is inside; else the
/// inside part is written to `a` and `b` (unchanged where they were inside already).
bool ClipSegment(Point& a, Point& b, const Rect& rect);

/// Clips a closed polygon to `rect` (Sutherland-Hodgman); an empty result when none of it is inside.
std::vector<Point> ClipPolygon(const std::vector<Point>& polygon, const Rect& rect);

}  // namespace zmpkit::render
