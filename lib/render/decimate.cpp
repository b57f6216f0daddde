#include "render/decimate.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "zmpkit/core/assert.h"

namespace zmpkit::render {

namespace {

bool Defined(std::span<const double> x, std::span<const double> y, std::size_t i) {
  return std::isfinite(x[i]) && std::isfinite(y[i]);
}

// Appends the break sample `i` unless the kept list is empty or already ends in a break.
void KeepBreak(std::vector<std::size_t>& kept, std::span<const double> x, std::span<const double> y,
               std::size_t i) {
  if (!kept.empty() && Defined(x, y, kept.back())) kept.push_back(i);
}

// The samples of one pixel column seen so far.
struct Column {
  double index{0.0};
  std::size_t first{0}, lowest{0}, highest{0}, last{0};
};

void Flush(const Column& column, std::vector<std::size_t>& kept) {
  std::size_t order[4] = {column.first, column.lowest, column.highest, column.last};
  std::sort(order, order + 4);
  for (const std::size_t i : order) {
    if (kept.empty() || kept.back() != i) kept.push_back(i);
  }
}

// The distance from `p` to the segment a-b [px].
double SegmentDistance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double length_squared = dx * dx + dy * dy;
  const double along = length_squared > 0.0 ? ((px - ax) * dx + (py - ay) * dy) / length_squared : 0.0;
  const double t = std::clamp(along, 0.0, 1.0);
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

}  // namespace

bool IsNonDecreasing(std::span<const double> x) {
  double previous = -INFINITY;
  for (const double value : x) {
    if (std::isnan(value)) continue;
    if (value < previous) return false;
    previous = value;
  }
  return true;
}

std::vector<std::size_t> KeepColumnExtremes(std::span<const double> x_px, std::span<const double> y_px,
                                            double width_px) {
  ZMPKIT_DEMAND(x_px.size() == y_px.size());
  std::vector<std::size_t> kept;
  const double last_column = std::max(0.0, std::ceil(width_px));
  bool open = false;
  Column column;
  for (std::size_t i = 0; i < x_px.size(); ++i) {
    if (!Defined(x_px, y_px, i)) {
      if (open) Flush(column, kept);
      open = false;
      KeepBreak(kept, x_px, y_px, i);
      continue;
    }
    const double index = std::clamp(std::floor(x_px[i]), -1.0, last_column);
    if (!open || index != column.index) {
      if (open) Flush(column, kept);
      column = {index, i, i, i, i};
      open = true;
      continue;
    }
    if (y_px[i] < y_px[column.lowest]) column.lowest = i;
    if (y_px[i] > y_px[column.highest]) column.highest = i;
    column.last = i;
  }
  if (open) Flush(column, kept);
  return kept;
}

std::vector<std::size_t> KeepSpacedSamples(std::span<const double> x_px, std::span<const double> y_px,
                                           double min_distance_px) {
  ZMPKIT_DEMAND(x_px.size() == y_px.size());
  std::vector<std::size_t> kept;
  const double min_squared = min_distance_px * min_distance_px;
  bool in_run = false;
  std::size_t previous = 0;  // the sample before i, in the current run
  for (std::size_t i = 0; i < x_px.size(); ++i) {
    if (!Defined(x_px, y_px, i)) {
      if (in_run && kept.back() != previous) kept.push_back(previous);
      in_run = false;
      KeepBreak(kept, x_px, y_px, i);
      continue;
    }
    if (!in_run) {
      kept.push_back(i);
      in_run = true;
    } else {
      const std::size_t anchor = kept.back();
      const double dx = x_px[i] - x_px[anchor];
      const double dy = y_px[i] - y_px[anchor];
      if (dx * dx + dy * dy >= min_squared) kept.push_back(i);
    }
    previous = i;
  }
  if (in_run && kept.back() != previous) kept.push_back(previous);
  return kept;
}

std::vector<std::size_t> SimplifyRuns(std::span<const double> x_px, std::span<const double> y_px,
                                      std::span<const std::size_t> candidates, double tolerance_px) {
  ZMPKIT_DEMAND(x_px.size() == y_px.size());
  std::vector<std::size_t> kept;
  kept.reserve(candidates.size());
  std::vector<char> keep;
  std::vector<std::pair<std::size_t, std::size_t>> pending;  // spans [lo, hi] of the run still to check
  // Candidates [begin, end) are one unbroken run.
  const auto simplify = [&](std::size_t begin, std::size_t end) {
    if (begin >= end) return;
    const std::span<const std::size_t> run = candidates.subspan(begin, end - begin);
    keep.assign(run.size(), 0);
    keep.front() = keep.back() = 1;
    pending.assign(1, {0, run.size() - 1});
    while (!pending.empty()) {
      const auto [lo, hi] = pending.back();
      pending.pop_back();
      if (hi <= lo + 1) continue;
      const std::size_t a = run[lo], b = run[hi];
      double farthest = -1.0;
      std::size_t at = lo;
      for (std::size_t k = lo + 1; k < hi; ++k) {
        const std::size_t i = run[k];
        const double d = SegmentDistance(x_px[i], y_px[i], x_px[a], y_px[a], x_px[b], y_px[b]);
        if (d > farthest) {
          farthest = d;
          at = k;
        }
      }
      if (farthest > tolerance_px) {
        keep[at] = 1;
        pending.push_back({lo, at});
        pending.push_back({at, hi});
      }
    }
    for (std::size_t k = 0; k < run.size(); ++k) {
      if (keep[k]) kept.push_back(run[k]);
    }
  };
  std::size_t begin = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (Defined(x_px, y_px, candidates[k])) continue;
    simplify(begin, k);
    kept.push_back(candidates[k]);
    begin = k + 1;
  }
  simplify(begin, candidates.size());
  return kept;
}

std::vector<std::size_t> SelectSamplesToDraw(std::span<const double> x_px, std::span<const double> y_px,
                                             double width_px) {
  ZMPKIT_DEMAND(x_px.size() == y_px.size());
  if (static_cast<double>(x_px.size()) <= 2.0 * width_px) {
    std::vector<std::size_t> all;
    all.reserve(x_px.size());
    for (std::size_t i = 0; i < x_px.size(); ++i) {
      if (Defined(x_px, y_px, i)) {
        all.push_back(i);
      } else {
        KeepBreak(all, x_px, y_px, i);
      }
    }
    return all;
  }
  if (IsNonDecreasing(x_px)) return KeepColumnExtremes(x_px, y_px, width_px);
  const std::vector<std::size_t> spaced = KeepSpacedSamples(x_px, y_px, kMinTraceStepPx);
  return SimplifyRuns(x_px, y_px, spaced, kTraceTolerancePx);
}

std::vector<Point> ThinLine(const LineSeries& line, const DataToPage& map, double px_per_pt) {
  const std::size_t n = std::min(line.x.size(), line.y.size());
  std::vector<double> x_px(n), y_px(n);
  for (std::size_t i = 0; i < n; ++i) {
    x_px[i] = (map.X(line.x[i]) - map.plot.left) * px_per_pt;
    y_px[i] = map.Y(line.y[i]) * px_per_pt;
  }
  const std::vector<std::size_t> kept = SelectSamplesToDraw(x_px, y_px, map.plot.width * px_per_pt);
  std::vector<Point> points;
  points.reserve(kept.size());
  for (const std::size_t i : kept) {
    if (std::isfinite(x_px[i]) && std::isfinite(y_px[i])) {
      points.push_back({map.X(line.x[i]), map.Y(line.y[i])});
    } else {
      points.push_back({NAN, NAN});
    }
  }
  return points;
}

}  // namespace zmpkit::render
