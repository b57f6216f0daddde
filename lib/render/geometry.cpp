#include "render/geometry.h"

#include <algorithm>

namespace zmpkit::render {

Rect Rect::Inflated(double by) const {
  Rect grown{left - by, top - by, width + 2.0 * by, height + 2.0 * by};
  if (grown.width < 0.0) {
    grown.left = center_x();
    grown.width = 0.0;
  }
  if (grown.height < 0.0) {
    grown.top = center_y();
    grown.height = 0.0;
  }
  return grown;
}

bool Rect::Overlaps(const Rect& other) const {
  return left < other.right() && other.left < right() && top < other.bottom() && other.top < bottom();
}

bool ClipSegment(Point& a, Point& b, const Rect& rect) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  double t0 = 0.0;
  double t1 = 1.0;
  // Each boundary as p * t <= q; p == 0 means the segment runs parallel to it.
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - rect.left, rect.right() - a.x, a.y - rect.top, rect.bottom() - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) {
      if (t > t1) return false;
      t0 = std::max(t0, t);
    } else {
      if (t < t0) return false;
      t1 = std::min(t1, t);
    }
  }
  const Point start = a;
  if (t1 < 1.0) b = {start.x + t1 * dx, start.y + t1 * dy};
  if (t0 > 0.0) a = {start.x + t0 * dx, start.y + t0 * dy};
  return true;
}

namespace {

// One Sutherland-Hodgman pass against the half-plane where `inside` holds; `cut` gives the
// crossing of an edge that leaves or enters it.
template <typename Inside, typename Cut>
std::vector<Point> ClipAgainst(const std::vector<Point>& polygon, Inside inside, Cut cut) {
  std::vector<Point> out;
  if (polygon.empty()) return out;
  out.reserve(polygon.size() + 4);
  Point previous = polygon.back();
  bool previous_inside = inside(previous);
  for (const Point& current : polygon) {
    const bool current_inside = inside(current);
    if (current_inside != previous_inside) out.push_back(cut(previous, current));
    if (current_inside) out.push_back(current);
    previous = current;
    previous_inside = current_inside;
  }
  return out;
}

Point CutAtX(Point a, Point b, double x) {
  const double t = (x - a.x) / (b.x - a.x);
  return {x, a.y + t * (b.y - a.y)};
}

Point CutAtY(Point a, Point b, double y) {
  const double t = (y - a.y) / (b.y - a.y);
  return {a.x + t * (b.x - a.x), y};
}

}  // namespace

std::vector<Point> ClipPolygon(const std::vector<Point>& polygon, const Rect& rect) {
  const double x0 = rect.left, x1 = rect.right(), y0 = rect.top, y1 = rect.bottom();
  std::vector<Point> out = ClipAgainst(
      polygon, [x0](Point p) { return p.x >= x0; }, [x0](Point a, Point b) { return CutAtX(a, b, x0); });
  out = ClipAgainst(
      out, [x1](Point p) { return p.x <= x1; }, [x1](Point a, Point b) { return CutAtX(a, b, x1); });
  out = ClipAgainst(
      out, [y0](Point p) { return p.y >= y0; }, [y0](Point a, Point b) { return CutAtY(a, b, y0); });
  out = ClipAgainst(
      out, [y1](Point p) { return p.y <= y1; }, [y1](Point a, Point b) { return CutAtY(a, b, y1); });
  return out;
}

}  // namespace zmpkit::render
