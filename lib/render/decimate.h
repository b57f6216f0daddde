#pragma once
/// @file
/// Which samples of a long polyline are worth drawing. A log of 60 s at 1 kHz has far more samples
/// than a figure has pixel columns; drawing them all makes PDFs and SVGs of megabytes that look the
/// same as a few thousand well-chosen points. The choice never drops a spike and keeps the drawn
/// shape identical to the eye.

#include <cstddef>
#include <span>
#include <vector>

#include "render/axes.h"
#include "render/geometry.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// How close two kept points of a non-monotonic trace may be [px].
inline constexpr double kMinTraceStepPx = 0.25;
/// How far a sample of a non-monotonic trace left out by SimplifyRuns may lie from the line drawn [px].
inline constexpr double kTraceTolerancePx = 0.25;

/// True when the finite x values never decrease (NaN samples are skipped).
bool IsNonDecreasing(std::span<const double> x);

/// For x that never decreases: per pixel column (floor of x), the first, lowest, highest and last
/// sample of the column, in their order. Columns left of 0 and right of `width_px` are each merged
/// into one, as nothing of them is visible but the segment that enters the panel.
std::vector<std::size_t> KeepColumnExtremes(std::span<const double> x_px, std::span<const double> y_px,
                                            double width_px);

/// For any trace: the first and last sample of each unbroken run, and every sample at least
/// `min_distance_px` from the sample kept before it.
std::vector<std::size_t> KeepSpacedSamples(std::span<const double> x_px, std::span<const double> y_px,
                                           double min_distance_px);

/// Of `candidates` (ascending sample indices, where a sample with x or y NaN is a break, as
/// KeepSpacedSamples gives them), the ones each unbroken run needs so that every candidate left out
/// lies within `tolerance_px` of the polyline through those kept (Douglas-Peucker: the sample farthest
/// from the chord is kept and both halves are done again). The ends of every run and every break are
/// kept; so is a spike, which lies far from any chord. The indices ascend.
std::vector<std::size_t> SimplifyRuns(std::span<const double> x_px, std::span<const double> y_px,
                                      std::span<const std::size_t> candidates, double tolerance_px);

/// The samples to draw of a polyline given in device pixels, x measured from the panel's left edge
/// and `width_px` the panel's width. All of them when there are at most 2 × width_px; else
/// KeepColumnExtremes when x never decreases, and when it does KeepSpacedSamples with
/// kMinTraceStepPx simplified by SimplifyRuns within kTraceTolerancePx (so every sample lies within
/// kMinTraceStepPx + kTraceTolerancePx of the line drawn: a long x-y trace, like a top view's, costs
/// points where it bends, not where it runs straight).
///
/// The indices ascend. A sample where x or y is NaN breaks the line; the first of each run of
/// them is kept (as the break) unless nothing was kept before it.
std::vector<std::size_t> SelectSamplesToDraw(std::span<const double> x_px, std::span<const double> y_px,
                                             double width_px);

/// The samples of `line` worth drawing (SelectSamplesToDraw at `px_per_pt` device pixels per
/// point), in page points, with NaN points where the line breaks.
std::vector<Point> ThinLine(const LineSeries& line, const DataToPage& map, double px_per_pt);

}  // namespace zmpkit::render
