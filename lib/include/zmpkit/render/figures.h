#pragma once
/// @file
/// The figure set of one analysis: the paper's Fig.3-7 and the plots a reader of a walking log
/// needs beside them (a top view, the stability margin, the foot forces, the ZMP error), each as a
/// Figure (scene.h) with the numbers behind it. Nothing here draws: a renderer turns the Figures
/// into files, and FigureCsv turns the numbers into the CSV shipped beside each file.
///
/// The figures (names are file stems):
/// - `fig3_reference_zmp`: Eq.4's reference ZMP x against time, raw and smoothed, with the planned
///   ZMP where the trial has one (the paper's Fig.3).
/// - `fig4_pseudo_zmp`: Eq.6's cart-table ZMP, x and y panels, raw and smoothed (Fig.4).
/// - `fig6_actual_zmp`: each foot's Eq.8 CoP at every sample (`cop_eq8_unmasked:*`, spikes and
///   all, Fig.6) and the net exact `zmp_actual`, x and y panels, with bands where a foot carries
///   near-zero force. Its spikes run off the panel instead of squashing it (the readable ranges below).
/// - `fig7_reference_vs_actual`: `zmp_full` and `zmp_eq4` against `zmp_actual`, x and y (Fig.7).
/// - `top_view`: equal-aspect x-y: footprints, support polygons, traces of `zmp_actual`,
///   `zmp_full`, `planned_zmp` and the CoM's ground projection, touchdowns; history fades.
/// - `stability_margin`: the signed margin of `zmp_actual`, `zmp_full` and the CoM against time.
/// - `foot_forces`: one panel per foot: f_z, contact, the contact thresholds, near-zero force.
/// - `zmp_error`: `zmp_full − zmp_actual`, x and y, with its RMS, max and bias in the notes.
/// Every figure's notes name the trial, the time span and the settings that shaped its data.
///
/// Readable ranges (render/readable_range.h): the soles, the support polygons and the actual ZMP
/// (for the margins: zmp_actual's margin and zero) are always in view; the other series count with
/// their 1st-99th percentile widened by 50 %, at most one anchor span beyond the anchors, and only
/// when showing everything would take more than three times that. A diverging reference ZMP or
/// Eq.8's spikes then run off the panel, and a note counts the values off each panel. The zmp_error
/// figure has no anchors: its percentiles alone. The video's and the viewer's fixed axes follow
/// the same rule.
///
/// CSV layout (FigureWithData::csv_header/csv_columns; FigureCsv writes it):
/// Header cells hold no commas, so the CSV needs no quoting.
/// - Time figures: one row per sample of the window. Column 0 is `t [s]`; then every plotted
///   series in panel order, named `<series>.<axis> [unit]` (`zmp_eq4.x [m]`,
///   `cop_eq8_unmasked:lfsensor.y [m]`), `fz:<sensor> [N]`, `margin:<series> [m]`,
///   `zmp_full-zmp_actual.x [m]`; each kind of band as a 0/1 column of the samples it covers
///   (`double_support [1 = in band]`, `contact:<sensor> [1 = in band]`,
///   `near_zero_force:<sensor> [1 = in band]`), present when the window holds such a band; each
///   labelled horizontal level (a contact threshold) as a constant column
///   (`contact_on_threshold [N]`). A series drawn in several panels is one column. Unlabelled lines
///   (the zero line) are guides and have no column. A band covering samples [b, e) spans from
///   halfway between samples b-1 and b to halfway between e-1 and e, clipped to the window.
/// - `top_view`: three blocks side by side, each starting at row 0; a block shorter than the table
///   is padded with NaN (its first column is never NaN in a real row).
///   1. traces, one row per sample of the window: `t [s]`, then `<trace>.x [m]`, `<trace>.y [m]`
///      for `zmp_actual`, `zmp_full`, `planned_zmp` and `com` (the ones drawn);
///   2. polygons, one row per vertex, in drawing order: `polygon [#]` (0, 1, ...), `polygon_kind
///      [0 footprint / 1 support]`, `polygon_foot [#]` (index into ZmpAnalysis::feet; NaN for a
///      support polygon), `polygon_t [s]` (the instant it shows), `polygon.x [m]`, `polygon.y [m]`;
///   3. touchdowns, one row per marker: `touchdown.t [s]`, `touchdown.foot [#]`, `touchdown.x [m]`,
///      `touchdown.y [m]`.

#include <limits>
#include <string>
#include <vector>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

struct FigureSetOptions {
  enum class Column { kSingle, kDouble } column{Column::kSingle};  ///< 84 mm or 174 mm wide
  /// The time window of the time plots and the top view [s], both ends inclusive; NaN = the
  /// trial's first (or last) sample.
  double t_begin{std::numeric_limits<double>::quiet_NaN()};
  double t_end{std::numeric_limits<double>::quiet_NaN()};
};

/// One figure of the set with the numbers behind it.
struct FigureWithData {
  Figure figure;
  std::vector<std::string> csv_header;           ///< with units: "t [s]", "zmp_eq4.x [m]"
  std::vector<std::vector<double>> csv_columns;  ///< same length each; NaN = undefined
};

struct FigureSet {
  std::vector<FigureWithData> figures;  ///< in the order of the list above, the skipped ones left out
  /// One line per figure not built: "<name>: <reason>" ("fig6_actual_zmp: the trial has no foot
  /// force sensors").
  std::vector<std::string> skipped;
};

/// Builds every figure the analysis and the window allow. A trial without foot sensors skips the
/// figures that need them (the top view is built without its footprints, support polygons and
/// actual trace); a window holding fewer than 2 samples, or a trial of fewer than 2, skips all.
/// A figure with no finite value to plot in the window is skipped too.
/// @pre `analysis` is as Analyze made it (every series as long as `analysis.t`; ZMPKIT_DEMAND).
FigureSet BuildFigureSet(const ZmpAnalysis& analysis, const FigureSetOptions& options);

/// The CSV text of one figure's data: the header line, then one line per row; "nan" for an
/// undefined (non-finite) value, 9 significant digits otherwise. A header cell holding a comma or
/// a quote is quoted. Columns shorter than the longest are padded with "nan".
std::string FigureCsv(const FigureWithData& figure);

}  // namespace zmpkit::render
