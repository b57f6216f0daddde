#pragma once
/// @file
/// What one frame of a video (or of the viewer) shows at an instant t: the top view and the time
/// plots of an analysis at t, as Figures (scene.h). Pure data like the figure set: a renderer draws
/// them, and a frame of the video is exactly the scene drawn here at that frame's time.
///
/// An instant between two samples is interpolated: continuous series (ZMPs, the CoM) linearly
/// between the samples either side of t (NaN when either is NaN: a masked sample stays a gap);
/// discrete state (contact, the support polygon, the phase) holds the last sample at or before t.
///
/// The axes are fixed over the whole span the frames cover (FrameSceneOptions::t_begin/t_end), so a
/// video's picture does not jump from frame to frame.

#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// Where a time falls among strictly increasing sample times: t = t[k] + alpha · (t[k+1] − t[k]),
/// 0 ≤ alpha < 1. Times before the first sample give (0, 0); at or after the last, (n−1, 0).
struct SampleInstant {
  std::size_t k{0};
  double alpha{0.0};
};

/// @pre `t` is not empty.
SampleInstant LocateInstant(std::span<const double> t, double time);

/// y linearly between y[k] and y[k+1] at `at` (y[k] itself when alpha is 0); NaN when either
/// neighbour used is NaN.
double InterpolateAt(std::span<const double> y, SampleInstant at);

struct FrameSceneOptions {
  int width_px{1280};             ///< the frame the Figures are sized for, at `dpi`
  int height_px{720};
  double dpi{144.0};              ///< the resolution they are drawn at (sets the text size in pixels)
  /// The span the frames cover [s]; NaN: the trial's first (last) sample. It fixes the axes.
  double t_begin{std::numeric_limits<double>::quiet_NaN()};
  double t_end{std::numeric_limits<double>::quiet_NaN()};
  double history_s{2.0};          ///< how far back the top view's traces reach, fading [s]
  /// The time plots show the whole span when it is at most this long; else a window this long
  /// that scrolls with t (t at its middle, clamped to the span's ends) [s].
  double plot_span_s{10.0};
  /// Titles name the trial and the instant ("walk  t = 1.234 s"); off, they name the view only
  /// ("top view", "ZMP against time"), for a composite whose other part shows the instant.
  bool time_in_title{true};
};

/// Why the options cannot make frames of `analysis` (a size or resolution that is not positive, a
/// span outside the trial or empty, a negative history), or empty when they can.
std::string CheckFrameSceneOptions(const ZmpAnalysis& analysis, const FrameSceneOptions& options);

/// The frames of one analysis. Made once (it fixes the axes over the span), asked for any t.
class FrameScenes {
 public:
  /// @pre CheckFrameSceneOptions(analysis, options) is empty (ZMPKIT_DEMAND); `analysis` outlives
  /// this object.
  FrameScenes(const ZmpAnalysis& analysis, const FrameSceneOptions& options);

  /// The span the frames cover [s].
  double t_begin() const { return t_begin_; }
  double t_end() const { return t_end_; }

  /// The top view at t: the soles in contact filled and the swinging ones outlined, the support
  /// polygon, the traces of zmp_actual, zmp_full, planned_zmp and the CoM's projection over the
  /// last history_s seconds (older parts lighter) with a marker at t, and the touchdowns so far.
  Figure TopView(double t) const;
  /// x and y of zmp_actual, zmp_full and planned_zmp against time with the double-support phases
  /// shaded, and a cursor at t with a marker on each series.
  Figure Plots(double t) const;
  /// Each foot's f_z against time over the plots' window, with the double-support phases, the
  /// samples where a foot's f_z is unknown (masked) and the analysis's flags (near-zero force, and
  /// the others: jumps, outside the sole or support) as bands, and a cursor at t (the viewer's).
  Figure Forces(double t) const;
  /// The time window the plots show at t: the whole span, or plot_span_s about t within it [s].
  std::pair<double, double> PlotWindow(double t) const;
  /// A frame's size in the Figures' millimetres: width_px (height_px) at dpi.
  double width_mm() const;
  double height_mm() const;

 private:
  /// An empty Figure of the frame's size named `name`, titled for the view at t.
  Figure FrameFigure(const char* name, double t, const char* view) const;

  struct Range {
    double min{0.0}, max{0.0};
  };
  const ZmpAnalysis& a_;
  FrameSceneOptions options_;
  double t_begin_{0.0}, t_end_{0.0};
  Range top_x_, top_y_;     // the top view's axes over the span
  Range plot_x_, plot_y_;   // the plots' value axes (x and y of the ZMPs) over the span
};

}  // namespace zmpkit::render
