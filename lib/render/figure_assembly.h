#pragma once
// Building blocks of the figure set (lib/render only): the time window, and the assembly of a
// time figure and its CSV in one step, so the CSV columns are by construction the numbers drawn.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/render/figures.h"

namespace zmpkit::render {

/// Why a figure with nothing finite to draw is skipped.
inline constexpr const char* kNothingToPlot = "no finite value to plot in the time window";

/// The samples a figure shows: [first, end) of the analysis's time base.
struct TimeWindow {
  std::size_t first{0};
  std::size_t end{0};
  std::size_t size() const { return end - first; }
};

/// The samples of `t` within [options.t_begin, options.t_end] (NaN ends: the trial's own), or
/// nullopt with `reason` when the trial or the window holds fewer than 2 samples.
std::optional<TimeWindow> ResolveWindow(std::span<const double> t, const FigureSetOptions& options,
                                        std::string& reason);

/// Row `row` of a series of `n` samples.
/// @pre the row exists and the series is n long (ZMPKIT_DEMAND: Analyze makes every series so).
std::span<const double> SeriesRow(const SeriesRows& rows, Eigen::Index row, std::size_t n);

/// What a figure is, before its panels.
struct FigureHeading {
  std::string name;
  std::string title;
};

/// Everything a figure builder reads.
struct FigureInput {
  const ZmpAnalysis& analysis;
  TimeWindow window;
  FigureSetOptions options;
};

/// One figure of panels against time and its CSV, built together.
class TimeFigure {
 public:
  TimeFigure(FigureHeading heading, const FigureInput& input);

  /// A panel over the window's time span; returns its index.
  std::size_t AddPanel(std::string title, std::string y_label);
  Panel& panel(std::size_t index) { return figure_.figure.panels.at(index); }

  /// `y` (the whole trial's samples) over the window, drawn in `panel` and written as `column`
  /// (once, when several panels draw the same series).
  void AddLine(std::size_t panel, std::string label, LineStyle style, const std::string& column,
               std::span<const double> y);
  /// Bands over the runs of `mask` (the whole trial's samples) in the window, in each of `panels`,
  /// and the mask as a 0/1 column; nothing when the window holds no run.
  void AddBands(std::span<const std::size_t> panels, std::span<const std::uint8_t> mask, const std::string& label,
                Color fill, const std::string& column);
  /// A horizontal line at `value` across the window (two points) in each of `panels`, and
  /// `value` as a constant column.
  void AddLevel(std::span<const std::size_t> panels, const std::string& label, LineStyle style, double value,
                const std::string& column);
  /// An unlabelled horizontal guide (the zero line); not data, so no column.
  void AddGuide(std::size_t panel, double value);
  void AddNote(std::string note) { figure_.figure.notes.push_back(std::move(note)); }

  /// The window's samples of `y`.
  std::vector<double> Slice(std::span<const double> y) const;
  /// Whether any line added by AddLine has a finite value in the window.
  bool HasData() const { return has_data_; }
  /// The figure, sized for its panels; nullopt with `reason` when no line has a finite value.
  std::optional<FigureWithData> TakeIfData(std::string& reason);

 private:
  void AddColumn(const std::string& name, std::vector<double> values);

  std::span<const double> t_;
  TimeWindow window_;
  FigureSetOptions::Column column_;
  FigureWithData figure_;
  bool has_data_{false};
};

/// A panel index meaning "not drawn".
inline constexpr std::size_t kNoPanel = static_cast<std::size_t>(-1);

/// A 2-D series `p` (rows x, y) drawn as its x in `x_panel` and its y in `y_panel` (either may be
/// kNoPanel), written as the columns "<name>.x [m]" and "<name>.y [m]".
void AddPointLines(TimeFigure& figure, std::size_t x_panel, std::size_t y_panel, const std::string& name,
                   const std::string& label, const LineStyle& style, const SeriesRows& p, std::size_t n);

/// 1 at the samples in `phase`.
std::vector<std::uint8_t> PhaseMask(const ZmpAnalysis& analysis, Phase phase);
/// 1 at the samples of the flags of `series` with `cause`.
std::vector<std::uint8_t> FlagMask(const ZmpAnalysis& analysis, const std::string& series, FlagCause cause);
/// Double support (and flight, where there is any) as bands in `panels`.
void AddPhaseBands(TimeFigure& figure, const ZmpAnalysis& analysis, std::span<const std::size_t> panels);

}  // namespace zmpkit::render
