#include "render/figure_assembly.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "render/figure_styles.h"
#include "zmpkit/core/assert.h"

namespace zmpkit::render {
std::optional<TimeWindow> ResolveWindow(std::span<const double> t, const FigureSetOptions& options,
                                        std::string& reason) {
  if (t.size() < 2) {
    reason = fmt::format("the trial has {} sample{}; a figure needs at least 2", t.size(), t.size() == 1 ? "" : "s");
    return std::nullopt;
  }
  const double begin = std::isnan(options.t_begin) ? t.front() : options.t_begin;
  const double end = std::isnan(options.t_end) ? t.back() : options.t_end;
  if (!(end > begin)) {
    reason = fmt::format("the time window [{:g}, {:g}] s is empty (its end must be after its begin)", begin, end);
    return std::nullopt;
  }
  // A window typed by hand ("2 3") must not lose the sample at 3 s to its rounding in the log.
  const double slack = 1e-9 * std::max(1.0, std::abs(t.back() - t.front()));
  TimeWindow window;
  window.first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), begin - slack) - t.begin());
  window.end = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), end + slack) - t.begin());
  if (window.end < window.first + 2) {
    reason = fmt::format("the time window [{:g}, {:g}] s holds {} sample{} of the trial ({:g} to {:g} s); a figure "
                         "needs at least 2",
                         begin, end, window.end > window.first ? window.end - window.first : 0,
                         window.end == window.first + 1 ? "" : "s", t.front(), t.back());
    return std::nullopt;
  }
  return window;
}

std::span<const double> SeriesRow(const SeriesRows& rows, Eigen::Index row, std::size_t n) {
  ZMPKIT_DEMAND_MSG(row < rows.rows() && static_cast<std::size_t>(rows.cols()) == n,
                    "a series of the analysis is not as long as its time base");
  return {rows.data() + row * rows.cols(), n};
}

TimeFigure::TimeFigure(FigureHeading heading, const FigureInput& input)
    : t_(input.analysis.t), window_(input.window), column_(input.options.column) {
  ZMPKIT_DEMAND(window_.end <= t_.size() && window_.size() >= 2);
  figure_.figure.name = std::move(heading.name);
  figure_.figure.title = std::move(heading.title);
  AddColumn("t [s]", Slice(t_));
}

std::size_t TimeFigure::AddPanel(std::string title, std::string y_label) {
  Panel panel;
  panel.title = std::move(title);
  panel.x_label = "time [s]";
  panel.y_label = std::move(y_label);
  panel.x_min = t_[window_.first];
  panel.x_max = t_[window_.end - 1];
  figure_.figure.panels.push_back(std::move(panel));
  return figure_.figure.panels.size() - 1;
}

std::vector<double> TimeFigure::Slice(std::span<const double> y) const {
  ZMPKIT_DEMAND(y.size() == t_.size());
  return {y.begin() + static_cast<std::ptrdiff_t>(window_.first), y.begin() + static_cast<std::ptrdiff_t>(window_.end)};
}

void TimeFigure::AddColumn(const std::string& name, std::vector<double> values) {
  if (std::find(figure_.csv_header.begin(), figure_.csv_header.end(), name) != figure_.csv_header.end()) return;
  figure_.csv_header.push_back(name);
  figure_.csv_columns.push_back(std::move(values));
}

void TimeFigure::AddLine(std::size_t panel_index, std::string label, LineStyle style, const std::string& column,
                         std::span<const double> y) {
  LineSeries line;
  line.label = std::move(label);
  line.style = std::move(style);
  line.x = Slice(t_);
  line.y = Slice(y);
  has_data_ = has_data_ || std::any_of(line.y.begin(), line.y.end(), [](double v) { return std::isfinite(v); });
  AddColumn(column, line.y);
  panel(panel_index).lines.push_back(std::move(line));
}

void TimeFigure::AddBands(std::span<const std::size_t> panels, std::span<const std::uint8_t> mask,
                          const std::string& label, Color fill, const std::string& column) {
  ZMPKIT_DEMAND(mask.size() == t_.size());
  std::vector<Band> bands;
  std::vector<double> values(window_.size(), 0.0);
  std::size_t k = window_.first;
  while (k < window_.end) {
    if (!mask[k]) {
      ++k;
      continue;
    }
    const std::size_t b = k;
    while (k < window_.end && mask[k]) values[k++ - window_.first] = 1.0;
    // Halfway between samples, so the bands of neighbouring phases tile the time axis.
    const double x0 = b == window_.first ? t_[b] : 0.5 * (t_[b - 1] + t_[b]);
    const double x1 = k == window_.end ? t_[k - 1] : 0.5 * (t_[k - 1] + t_[k]);
    bands.push_back(Band{x0, x1, fill, label});
  }
  if (bands.empty()) return;
  for (std::size_t p : panels) panel(p).bands.insert(panel(p).bands.end(), bands.begin(), bands.end());
  AddColumn(column, std::move(values));
}

void TimeFigure::AddLevel(std::span<const std::size_t> panels, const std::string& label, LineStyle style, double value,
                          const std::string& column) {
  for (std::size_t p : panels) {
    LineSeries line;
    line.label = label;
    line.style = style;
    line.x = {t_[window_.first], t_[window_.end - 1]};
    line.y = {value, value};
    panel(p).lines.push_back(std::move(line));
  }
  AddColumn(column, std::vector<double>(window_.size(), value));
}

void TimeFigure::AddGuide(std::size_t panel_index, double value) {
  LineSeries line;
  line.style = GuideStyle();
  line.x = {t_[window_.first], t_[window_.end - 1]};
  line.y = {value, value};
  // Guides go first, under the data.
  std::vector<LineSeries>& lines = panel(panel_index).lines;
  lines.insert(lines.begin(), std::move(line));
}

std::optional<FigureWithData> TimeFigure::TakeIfData(std::string& reason) {
  if (!has_data_) {
    reason = kNothingToPlot;
    return std::nullopt;
  }
  figure_.figure.width_mm = FigureWidthMm(column_);
  figure_.figure.height_mm = FigureHeightMm(column_, figure_.figure.panels.size());
  return std::move(figure_);
}

void AddPointLines(TimeFigure& figure, std::size_t x_panel, std::size_t y_panel, const std::string& name,
                   const std::string& label, const LineStyle& style, const SeriesRows& p, std::size_t n) {
  if (x_panel != kNoPanel) figure.AddLine(x_panel, label, style, name + ".x [m]", SeriesRow(p, 0, n));
  if (y_panel != kNoPanel) figure.AddLine(y_panel, label, style, name + ".y [m]", SeriesRow(p, 1, n));
}

std::vector<std::uint8_t> PhaseMask(const ZmpAnalysis& analysis, Phase phase) {
  const std::size_t n = analysis.t.size();
  ZMPKIT_DEMAND(analysis.phase.size() == n);
  std::vector<std::uint8_t> mask(n, 0);
  for (std::size_t k = 0; k < n; ++k) mask[k] = analysis.phase[k] == phase ? 1 : 0;
  return mask;
}

std::vector<std::uint8_t> FlagMask(const ZmpAnalysis& analysis, const std::string& series, FlagCause cause) {
  const std::size_t n = analysis.t.size();
  std::vector<std::uint8_t> mask(n, 0);
  for (const Flag& flag : analysis.flags) {
    if (flag.cause != cause || flag.series != series) continue;
    for (std::size_t k = flag.samples.begin; k < flag.samples.end && k < n; ++k) mask[k] = 1;
  }
  return mask;
}

void AddPhaseBands(TimeFigure& figure, const ZmpAnalysis& analysis, std::span<const std::size_t> panels) {
  figure.AddBands(panels, PhaseMask(analysis, Phase::kDouble), "double support", DoubleSupportFill(),
                  "double_support [1 = in band]");
  figure.AddBands(panels, PhaseMask(analysis, Phase::kFlight), "flight", FlightFill(), "flight [1 = in band]");
}

}  // namespace zmpkit::render
