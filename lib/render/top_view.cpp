// The top view: where the feet stood and where the ZMPs and the CoM went, on equal axes, over the
// time window, with older history lighter (a whole walk's traces on top of each other are
// unreadable without it).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "render/figure_builders.h"
#include "render/figure_notes.h"
#include "render/figure_styles.h"
#include "render/readable_range.h"
#include "zmpkit/core/assert.h"

namespace zmpkit::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kHistorySegments = 5;
constexpr double kOldestAlpha = 0.2;
constexpr double kLegendBandMm = 12.0;  // with the equal-aspect slack, room for a 4-row legend of 7 pt text

struct Trace {
  std::string name;   // CSV stem
  std::string label;  // legend
  LineStyle style;
  std::span<const double> x, y;
};

// The columns of one CSV block; the blocks are padded to one length at the end.
struct Block {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;
  void Add(std::string name) {
    header.push_back(std::move(name));
    columns.emplace_back();
  }
};

// Sample boundaries of up to kHistorySegments pieces of equal time: piece i runs over samples
// [bounds[i], bounds[i + 1]] (sharing its last sample with the next piece, so the line stays whole).
std::vector<std::size_t> HistoryBounds(std::span<const double> t, const TimeWindow& window) {
  const std::size_t pieces = std::min(kHistorySegments, window.size() - 1);
  const double t0 = t[window.first], t1 = t[window.end - 1];
  std::vector<std::size_t> bounds{window.first};
  for (std::size_t i = 1; i < pieces; ++i) {
    const double at = t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(pieces);
    const auto k = static_cast<std::size_t>(std::lower_bound(t.begin() + static_cast<std::ptrdiff_t>(window.first),
                                                             t.begin() + static_cast<std::ptrdiff_t>(window.end), at) -
                                            t.begin());
    if (k > bounds.back() && k < window.end - 1) bounds.push_back(k);
  }
  bounds.push_back(window.end - 1);
  return bounds;
}

std::array<double, 2> Centroid(PolygonView polygon) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& v : polygon) sum += v;
  sum /= static_cast<double>(polygon.size());
  return {sum.x(), sum.y()};
}

std::vector<std::array<double, 2>> Vertices(PolygonView polygon) {
  std::vector<std::array<double, 2>> vertices;
  for (const Eigen::Vector2d& v : polygon) vertices.push_back({v.x(), v.y()});
  return vertices;
}

// The middle sample of the part of [begin, end) inside the window; nullopt when they do not meet.
std::optional<std::size_t> MiddleInWindow(SampleInterval interval, const TimeWindow& window) {
  const std::size_t b = std::max(interval.begin, window.first), e = std::min(interval.end, window.end);
  if (b >= e) return std::nullopt;
  return b + (e - 1 - b) / 2;
}

class TopViewBuilder {
 public:
  explicit TopViewBuilder(const FigureInput& input) : a_(input.analysis), window_(input.window), n_(a_.t.size()) {
    polygons_.Add("polygon [#]");
    polygons_.Add("polygon_kind [0 footprint / 1 support]");
    polygons_.Add("polygon_foot [#]");
    polygons_.Add("polygon_t [s]");
    polygons_.Add("polygon.x [m]");
    polygons_.Add("polygon.y [m]");
    touchdowns_.Add("touchdown.t [s]");
    touchdowns_.Add("touchdown.foot [#]");
    touchdowns_.Add("touchdown.x [m]");
    touchdowns_.Add("touchdown.y [m]");
    panel_.x_label = "x [m]";
    panel_.y_label = "y [m]";
    panel_.equal_aspect = true;
  }

  void AddFootprints() {
    for (std::size_t f = 0; f < a_.feet.size(); ++f) {
      const FootAnalysis& foot = a_.feet[f];
      if (foot.sole_W.size() != n_) continue;  // no sole: nothing to draw
      bool labelled = false;
      for (const SampleInterval& contact : foot.contact.contacts) {
        const std::optional<std::size_t> middle = MiddleInWindow(contact, window_);
        if (!middle || foot.sole_W[*middle].empty()) continue;
        PolygonShape shape;
        // Only the first of a kind names it in the legend.
        if (!labelled) shape.label = foot.geometry.sensor + " footprint";
        labelled = true;
        shape.vertices = Vertices(foot.sole_W[*middle]);
        shape.fill = FootFill(f, 0.25);
        shape.outline = LineStyle{FootStyle(f).color, 0.5, {}};
        AddPolygon(std::move(shape), 0.0, static_cast<double>(f), a_.t[*middle]);
      }
    }
  }

  void AddSupportPolygons() {
    if (a_.support_W.size() != n_) return;
    // The hull at the middle of each double support, where it differs from a footprint; a window
    // with no double support shows the single supports instead.
    std::vector<std::size_t> instants;
    bool double_support = true;
    for (const bool want_double : {true, false}) {
      for (const PhaseInterval& phase : a_.phases) {
        if (phase.phase == Phase::kFlight || (phase.phase == Phase::kDouble) != want_double) continue;
        const std::optional<std::size_t> middle = MiddleInWindow(phase.samples, window_);
        if (middle && a_.support_W[*middle].size() >= 3) instants.push_back(*middle);
      }
      if (!instants.empty()) break;
      double_support = false;
    }
    bool labelled = false;
    for (std::size_t k : instants) {
      PolygonShape shape;
      if (!labelled) shape.label = double_support ? "support (double)" : "support";
      labelled = true;
      shape.vertices = Vertices(a_.support_W[k]);
      shape.fill = Color{0.0, 0.0, 0.0, 0.0};
      shape.outline = LineStyle{SupportOutline(), 0.6, {3.0, 1.5}};
      AddPolygon(std::move(shape), 1.0, kNaN, a_.t[k]);
    }
  }

  void AddTraces() {
    std::vector<Trace> traces;
    if (!a_.feet.empty()) {
      traces.push_back({"zmp_actual", "zmp_actual", ActualStyle(), SeriesRow(a_.actual.exact.p, 0, n_),
                        SeriesRow(a_.actual.exact.p, 1, n_)});
    }
    traces.push_back({"zmp_full", "zmp_full", FullStyle(), SeriesRow(a_.reference.full.p, 0, n_),
                      SeriesRow(a_.reference.full.p, 1, n_)});
    if (a_.has_planned_zmp) {
      traces.push_back({"planned_zmp", "planned_zmp", PlannedStyle(), SeriesRow(a_.planned_zmp.p, 0, n_),
                        SeriesRow(a_.planned_zmp.p, 1, n_)});
    }
    traces.push_back({"com", "CoM projection", ComStyle(), SeriesRow(a_.reference.com, 0, n_),
                      SeriesRow(a_.reference.com, 1, n_)});

    const std::vector<std::size_t> bounds = HistoryBounds(a_.t, window_);
    const std::size_t pieces = bounds.size() - 1;
    segment_s_ = (a_.t[window_.end - 1] - a_.t[window_.first]) / static_cast<double>(pieces);
    segments_ = pieces;
    samples_.Add("t [s]");
    samples_.columns[0].assign(a_.t.begin() + static_cast<std::ptrdiff_t>(window_.first),
                               a_.t.begin() + static_cast<std::ptrdiff_t>(window_.end));
    for (const Trace& trace : traces) {
      const auto in_window = [&](std::span<const double> v) { return v.subspan(window_.first, window_.size()); };
      if (trace.name == "zmp_actual") {
        range_x_.Anchor(in_window(trace.x));
        range_y_.Anchor(in_window(trace.y));
      } else {
        range_x_.Other(in_window(trace.x));
        range_y_.Other(in_window(trace.y));
        others_.push_back({in_window(trace.x), in_window(trace.y)});
      }
      samples_.Add(trace.name + ".x [m]");
      samples_.columns.back().assign(trace.x.begin() + static_cast<std::ptrdiff_t>(window_.first),
                                     trace.x.begin() + static_cast<std::ptrdiff_t>(window_.end));
      samples_.Add(trace.name + ".y [m]");
      samples_.columns.back().assign(trace.y.begin() + static_cast<std::ptrdiff_t>(window_.first),
                                     trace.y.begin() + static_cast<std::ptrdiff_t>(window_.end));
      for (std::size_t i = 0; i < pieces; ++i) {
        LineSeries line;
        const bool newest = i + 1 == pieces;
        if (newest) line.label = trace.label;  // the solid piece stands for the trace in the legend
        line.style = trace.style;
        line.style.color.a = pieces == 1 ? 1.0
                                         : kOldestAlpha + (1.0 - kOldestAlpha) * static_cast<double>(i) /
                                                              static_cast<double>(pieces - 1);
        for (std::size_t k = bounds[i]; k <= bounds[i + 1]; ++k) {
          line.x.push_back(trace.x[k]);
          line.y.push_back(trace.y[k]);
          has_data_ = has_data_ || (std::isfinite(trace.x[k]) && std::isfinite(trace.y[k]));
        }
        panel_.lines.push_back(std::move(line));
      }
    }
  }

  void AddTouchdowns() {
    bool labelled = false;  // one legend entry: the marker's colour is its foot's
    for (std::size_t f = 0; f < a_.feet.size(); ++f) {
      const FootAnalysis& foot = a_.feet[f];
      for (const ContactEvent& event : foot.events) {
        if (event.kind != ContactEventKind::kTouchdown || event.sample < window_.first || event.sample >= window_.end) {
          continue;
        }
        // Where the foot landed: its sole's centre, else its sensor.
        std::array<double, 2> at{kNaN, kNaN};
        if (foot.sole_W.size() == n_ && !foot.sole_W[event.sample].empty()) {
          at = Centroid(foot.sole_W[event.sample]);
        } else if (f < a_.motion.foot_motion.size()) {
          const SeriesRows& p = a_.motion.foot_motion[f].p_WS;
          at = {SeriesRow(p, 0, n_)[event.sample], SeriesRow(p, 1, n_)[event.sample]};
        }
        Marker marker;
        if (!labelled) marker.label = "touchdown";
        labelled = true;
        marker.shape = Marker::Shape::kTriangle;
        marker.x = at[0];
        marker.y = at[1];
        marker.color = FootStyle(f).color;
        const double time = std::isfinite(event.time_s) ? event.time_s : a_.t[event.sample];
        touchdowns_.columns[0].push_back(time);
        touchdowns_.columns[1].push_back(static_cast<double>(f));
        touchdowns_.columns[2].push_back(at[0]);
        touchdowns_.columns[3].push_back(at[1]);
        panel_.markers.push_back(std::move(marker));
      }
    }
  }

  std::optional<FigureWithData> Finish(const FigureInput& input, std::string& reason) {
    if (!has_data_ && panel_.polygons.empty()) {
      reason = kNothingToPlot;
      return std::nullopt;
    }
    FigureWithData out;
    Figure& figure = out.figure;
    figure.name = kTopViewName;
    figure.title = "Top view: feet, ZMP and CoM";
    figure.notes.push_back(TrialNote(a_, window_));
    figure.notes.push_back(fmt::format("history: {} piece{} of {:.3g} s each, older ones lighter", segments_,
                                       segments_ == 1 ? "" : "s", segment_s_));
    if (a_.feet.empty()) {
      figure.notes.push_back("no foot sensors: no footprints, support polygons, touchdowns or actual ZMP");
    } else {
      figure.notes.push_back("footprints: each sole at the middle of its contact; support polygons: the hull at the "
                             "middle of each double support");
      figure.notes.push_back(ContactNote(a_));
    }
    figure.notes.push_back(SmoothingNote(a_));
    if (const std::size_t off = FitReadableRanges(); off > 0) {
      figure.notes.push_back(fmt::format("ranges: the soles, the support polygons and zmp_actual always in view; the "
                                         "other traces by their bulk (1st-99th percentile widened by 50 %, at most one "
                                         "span of those beyond); {} points of them off the panel",
                                         off));
    }
    figure.width_mm = FigureWidthMm(input.options.column);
    figure.height_mm = HeightFor(figure.width_mm);
    figure.panels.push_back(std::move(panel_));

    std::size_t rows = 0;
    for (const Block* block : {&samples_, &polygons_, &touchdowns_}) {
      for (const auto& column : block->columns) rows = std::max(rows, column.size());
    }
    for (Block* block : {&samples_, &polygons_, &touchdowns_}) {
      for (std::size_t c = 0; c < block->columns.size(); ++c) {
        block->columns[c].resize(rows, kNaN);
        out.csv_header.push_back(block->header[c]);
        out.csv_columns.push_back(std::move(block->columns[c]));
      }
    }
    return out;
  }

 private:
  // The panel's ranges when a trace other than zmp_actual would run far off (readable_range.h);
  // returns how many of those traces' points are then off the panel. When none is, the renderer
  // fits everything drawn, as before.
  std::size_t FitReadableRanges() {
    for (const PolygonShape& polygon : panel_.polygons) {
      for (const auto& v : polygon.vertices) {
        range_x_.Anchor(v[0]);
        range_y_.Anchor(v[1]);
      }
    }
    const std::optional<ReadableFit> fx = range_x_.Fit(), fy = range_y_.Fit();
    if (!fx || !fy) return 0;
    std::size_t off = 0;
    for (const auto& [x, y] : others_) {
      for (std::size_t k = 0; k < x.size(); ++k) {
        if (!std::isfinite(x[k]) || !std::isfinite(y[k])) continue;
        if (x[k] < fx->lo || x[k] > fx->hi || y[k] < fy->lo || y[k] > fy->hi) ++off;
      }
    }
    if (off == 0) return 0;
    panel_.x_min = fx->lo;
    panel_.x_max = fx->hi;
    panel_.y_min = fy->lo;
    panel_.y_max = fy->hi;
    return off;
  }

  void AddPolygon(PolygonShape shape, double kind, double foot, double t) {
    const auto id = static_cast<double>(panel_.polygons.size());
    for (const auto& v : shape.vertices) {
      polygons_.columns[0].push_back(id);
      polygons_.columns[1].push_back(kind);
      polygons_.columns[2].push_back(foot);
      polygons_.columns[3].push_back(t);
      polygons_.columns[4].push_back(v[0]);
      polygons_.columns[5].push_back(v[1]);
    }
    panel_.polygons.push_back(std::move(shape));
  }

  // As tall as the drawing's extent asks, within 0.75 and 1.1 of the width (room for the labels and
  // the notes included: a walk is long and narrow), plus a band for the legend above the data: in a
  // corner it would cover the footprints (the layout makes the band, LayOutFigure). The legend is
  // set in points, so its band is a fixed height, not a share of the width.
  double HeightFor(double width_mm) const {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    auto extend = [&](double x, double y) {
      if (!std::isfinite(x) || !std::isfinite(y)) return;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    };
    if (panel_.x_min < panel_.x_max && panel_.y_min < panel_.y_max) {  // the readable ranges, when set
      extend(panel_.x_min, panel_.y_min);
      extend(panel_.x_max, panel_.y_max);
    } else {
      for (const LineSeries& line : panel_.lines) {
        for (std::size_t i = 0; i < line.x.size(); ++i) extend(line.x[i], line.y[i]);
      }
      for (const PolygonShape& polygon : panel_.polygons) {
        for (const auto& v : polygon.vertices) extend(v[0], v[1]);
      }
    }
    if (!(x1 > x0) || !(y1 >= y0)) return 0.75 * width_mm;
    return std::min(width_mm * std::clamp((y1 - y0) / (x1 - x0) + 0.45, 0.75, 1.1) + kLegendBandMm, 1.1 * width_mm);
  }

  const ZmpAnalysis& a_;
  TimeWindow window_;
  std::size_t n_;
  Panel panel_;
  Block samples_, polygons_, touchdowns_;
  ReadableRange range_x_, range_y_;  // zmp_actual and the polygons anchor them
  std::vector<std::pair<std::span<const double>, std::span<const double>>> others_;  // the other traces in the window
  bool has_data_{false};
  std::size_t segments_{0};
  double segment_s_{0.0};
};

}  // namespace

std::optional<FigureWithData> BuildTopView(const FigureInput& input, std::string& reason) {
  TopViewBuilder builder(input);
  builder.AddFootprints();
  builder.AddSupportPolygons();
  builder.AddTraces();
  builder.AddTouchdowns();
  return builder.Finish(input, reason);
}

}  // namespace zmpkit::render
