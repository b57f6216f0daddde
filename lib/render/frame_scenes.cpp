// The top view and the time plots at one instant, for the video and the viewer (frame_scenes.h).
#include "zmpkit/render/frame_scenes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "render/figure_assembly.h"
#include "render/figure_styles.h"
#include "render/readable_range.h"
#include "zmpkit/core/assert.h"

namespace zmpkit::render {
namespace {

// Pieces of the top view's history, oldest lightest: enough steps that the fade looks smooth.
constexpr int kHistoryPieces = 6;
constexpr double kOldestAlpha = 0.15;
// Room around the top view's data [m], beyond the readable range's own; and around the force
// plot's values, as a fraction of their range.
constexpr double kTopViewPadM = 0.05;
constexpr double kPlotPadFraction = 0.08;

// One continuous planar series the frames draw.
struct Trace {
  const char* name;
  LineStyle style;
  Marker::Shape marker;
  std::span<const double> x, y;
};

std::vector<Trace> Traces(const ZmpAnalysis& a, bool with_com) {
  const std::size_t n = a.t.size();
  std::vector<Trace> traces;
  if (!a.feet.empty()) {
    traces.push_back({"zmp_actual", ActualStyle(), Marker::Shape::kCircle, SeriesRow(a.actual.exact.p, 0, n),
                      SeriesRow(a.actual.exact.p, 1, n)});
  }
  traces.push_back({"zmp_full", FullStyle(), Marker::Shape::kSquare, SeriesRow(a.reference.full.p, 0, n),
                    SeriesRow(a.reference.full.p, 1, n)});
  if (a.has_planned_zmp) {
    traces.push_back({"planned_zmp", PlannedStyle(), Marker::Shape::kTriangle, SeriesRow(a.planned_zmp.p, 0, n),
                      SeriesRow(a.planned_zmp.p, 1, n)});
  }
  if (with_com) {
    traces.push_back({"com", ComStyle(), Marker::Shape::kCross, SeriesRow(a.reference.com, 0, n),
                      SeriesRow(a.reference.com, 1, n)});
  }
  return traces;
}

// Samples [first, end) of `t` inside [t0, t1].
std::pair<std::size_t, std::size_t> SamplesWithin(std::span<const double> t, double t0, double t1) {
  const auto first = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t0) - t.begin());
  const auto end = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t1) - t.begin());
  return {first, std::max(first, end)};
}

struct Bounds {
  double min{std::numeric_limits<double>::infinity()};
  double max{-std::numeric_limits<double>::infinity()};
  void Add(double v) {
    if (std::isfinite(v)) {
      min = std::min(min, v);
      max = std::max(max, v);
    }
  }
  bool empty() const { return !(max >= min); }
};

// The polyline of (x, y) from time `from` to `to`: the samples strictly inside and both ends
// interpolated, so a frame's trace ends exactly at its instant.
void AppendPiece(std::span<const double> t, const Trace& trace, double from, double to, LineSeries& line) {
  const auto add = [&](double time) {
    const SampleInstant at = LocateInstant(t, time);
    line.x.push_back(InterpolateAt(trace.x, at));
    line.y.push_back(InterpolateAt(trace.y, at));
  };
  add(from);
  const auto [first, end] = SamplesWithin(t, from, to);
  for (std::size_t k = first; k < end; ++k) {
    if (t[k] <= from || t[k] >= to) continue;
    line.x.push_back(trace.x[k]);
    line.y.push_back(trace.y[k]);
  }
  add(to);
}

std::vector<std::array<double, 2>> Vertices(PolygonView polygon) {
  std::vector<std::array<double, 2>> vertices;
  vertices.reserve(polygon.size());
  for (const Eigen::Vector2d& v : polygon) vertices.push_back({v.x(), v.y()});
  return vertices;
}

std::string Title(const ZmpAnalysis& a, double t, bool with_time, const char* view) {
  return with_time ? fmt::format("{}  t = {:.3f} s", a.trial_name, t) : std::string(view);
}

}  // namespace

SampleInstant LocateInstant(std::span<const double> t, double time) {
  ZMPKIT_DEMAND_MSG(!t.empty(), "LocateInstant needs at least one sample");
  if (!(time > t.front())) return {0, 0.0};
  if (time >= t.back()) return {t.size() - 1, 0.0};
  const auto next = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin());
  const std::size_t k = next - 1;
  return {k, (time - t[k]) / (t[next] - t[k])};
}

double InterpolateAt(std::span<const double> y, SampleInstant at) {
  if (at.alpha == 0.0 || at.k + 1 >= y.size()) return y[at.k];
  return y[at.k] + at.alpha * (y[at.k + 1] - y[at.k]);  // NaN on either side gives NaN
}

std::string CheckFrameSceneOptions(const ZmpAnalysis& analysis, const FrameSceneOptions& options) {
  if (analysis.t.size() < 2) {
    return fmt::format("the trial has {} sample{}; frames need at least 2", analysis.t.size(),
                       analysis.t.size() == 1 ? "" : "s");
  }
  if (options.width_px < 16 || options.height_px < 16) {
    return fmt::format("a frame must be at least 16 x 16 pixels, not {} x {}", options.width_px, options.height_px);
  }
  if (!(options.dpi > 0.0) || !std::isfinite(options.dpi)) {
    return fmt::format("the resolution must be positive, not {} dpi", options.dpi);
  }
  if (!(options.history_s >= 0.0) || !std::isfinite(options.history_s)) {
    return fmt::format("the top view's history must be 0 s or more, not {} s", options.history_s);
  }
  if (!(options.plot_span_s > 0.0) || !std::isfinite(options.plot_span_s)) {
    return fmt::format("the plots' span must be positive, not {} s", options.plot_span_s);
  }
  const double first = analysis.t.front(), last = analysis.t.back();
  const double begin = std::isnan(options.t_begin) ? first : options.t_begin;
  const double end = std::isnan(options.t_end) ? last : options.t_end;
  if (!(end > begin) || begin < first || end > last) {
    return fmt::format("the span [{:g}, {:g}] s must be non-empty and within the trial's {:g} to {:g} s", begin, end,
                       first, last);
  }
  return {};
}

FrameScenes::FrameScenes(const ZmpAnalysis& analysis, const FrameSceneOptions& options)
    : a_(analysis), options_(options) {
  const std::string problem = CheckFrameSceneOptions(analysis, options);
  ZMPKIT_DEMAND_MSG(problem.empty(), problem);
  t_begin_ = std::isnan(options.t_begin) ? a_.t.front() : options.t_begin;
  t_end_ = std::isnan(options.t_end) ? a_.t.back() : options.t_end;

  // Fixed axes over the span, readable (readable_range.h): the soles, the support polygons and the
  // actual ZMP always in view, the other traces by their bulk, so one that diverges runs off the
  // frame instead of shrinking the walk to a dot.
  const auto [first, end] = SamplesWithin(a_.t, t_begin_, t_end_);
  const auto in_span = [first = first, end = end](std::span<const double> v) { return v.subspan(first, end - first); };
  ReadableRange top_x, top_y;
  ReadableRange plot_x = ZmpAxisAnchors(a_, first, end, 0), plot_y = ZmpAxisAnchors(a_, first, end, 1);
  for (const Trace& trace : Traces(a_, /*with_com=*/true)) {
    const bool actual = std::string_view(trace.name) == "zmp_actual";
    const bool plotted = std::string_view(trace.name) != "com";
    if (actual) {
      top_x.Anchor(in_span(trace.x));
      top_y.Anchor(in_span(trace.y));
    } else {
      top_x.Other(in_span(trace.x));
      top_y.Other(in_span(trace.y));
    }
    if (plotted) {
      plot_x.Other(in_span(trace.x));
      plot_y.Other(in_span(trace.y));
    }
  }
  for (const FootAnalysis& foot : a_.feet) {
    if (foot.sole_W.size() != a_.t.size()) continue;
    for (std::size_t k = first; k < end; ++k) {
      for (const Eigen::Vector2d& v : foot.sole_W[k]) {
        top_x.Anchor(v.x());
        top_y.Anchor(v.y());
      }
    }
  }
  const auto padded = [](const ReadableRange& range, double pad) {
    const std::optional<ReadableFit> fit = range.Fit();
    return fit ? Range{fit->lo - pad, fit->hi + pad} : Range{-0.5, 0.5};
  };
  top_x_ = padded(top_x, kTopViewPadM);
  top_y_ = padded(top_y, kTopViewPadM);
  plot_x_ = padded(plot_x, 0.0);
  plot_y_ = padded(plot_y, 0.0);
}

std::pair<double, double> FrameScenes::PlotWindow(double t) const {
  // The whole span when it is short enough, else a window that scrolls with t.
  if (t_end_ - t_begin_ <= options_.plot_span_s) return {t_begin_, t_end_};
  const double w0 = std::clamp(t - options_.plot_span_s / 2, t_begin_, t_end_ - options_.plot_span_s);
  return {w0, w0 + options_.plot_span_s};
}

double FrameScenes::width_mm() const { return options_.width_px / options_.dpi * 25.4; }
double FrameScenes::height_mm() const { return options_.height_px / options_.dpi * 25.4; }

Figure FrameScenes::FrameFigure(const char* name, double t, const char* view) const {
  Figure figure;
  figure.name = name;
  figure.title = Title(a_, t, options_.time_in_title, view);
  figure.width_mm = width_mm();
  figure.height_mm = height_mm();
  return figure;
}

Figure FrameScenes::TopView(double t) const {
  const std::span<const double> time(a_.t);
  const SampleInstant at = LocateInstant(time, t);
  Figure figure = FrameFigure("top_view_frame", t, "top view");
  Panel& panel = figure.panels.emplace_back();
  panel.x_label = "x [m]";
  panel.y_label = "y [m]";
  panel.equal_aspect = true;
  panel.x_min = top_x_.min;
  panel.x_max = top_x_.max;
  panel.y_min = top_y_.min;
  panel.y_max = top_y_.max;

  // Where each foot stands at t (held from the last sample), and where it stood since the span began.
  for (std::size_t f = 0; f < a_.feet.size(); ++f) {
    const FootAnalysis& foot = a_.feet[f];
    if (foot.sole_W.size() != a_.t.size()) continue;
    const std::string name = foot.geometry.sensor;
    for (const ContactEvent& event : foot.events) {
      if (event.kind != ContactEventKind::kTouchdown || !(event.time_s >= t_begin_) || event.time_s > t) continue;
      const PolygonView sole = foot.sole_W[std::min(event.sample, a_.t.size() - 1)];
      if (sole.empty()) continue;
      const std::array<double, 2> c = [&] {
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        for (const Eigen::Vector2d& v : sole) sum += v;
        sum /= static_cast<double>(sole.size());
        return std::array<double, 2>{sum.x(), sum.y()};
      }();
      panel.markers.push_back({"", Marker::Shape::kTriangle, c[0], c[1], 3.0, FootStyle(f).color, false});
    }
    const PolygonView sole = foot.sole_W[at.k];
    if (sole.empty()) continue;
    PolygonShape shape;
    const bool in_contact = foot.contact.in_contact.size() == a_.t.size() && foot.contact.in_contact[at.k] != 0;
    shape.label = name + (in_contact ? " in contact" : " swinging");
    shape.vertices = Vertices(sole);
    shape.fill = in_contact ? FootFill(f, 0.35) : Color{0.0, 0.0, 0.0, 0.0};
    shape.outline = LineStyle{FootStyle(f).color, in_contact ? 0.8 : 0.5, in_contact ? std::vector<double>{}
                                                                                      : std::vector<double>{2.0, 1.5}};
    panel.polygons.push_back(std::move(shape));
  }
  if (a_.support_W.size() == a_.t.size() && a_.support_W[at.k].size() >= 3) {
    PolygonShape support;
    support.label = "support polygon";
    support.vertices = Vertices(a_.support_W[at.k]);
    support.fill = Color{0.0, 0.0, 0.0, 0.0};
    support.outline = LineStyle{SupportOutline(), 0.8, {3.0, 1.5}};
    panel.polygons.push_back(std::move(support));
  }

  // The traces over the history, oldest piece lightest; the newest piece carries the legend label.
  const double from = std::max(t_begin_, t - options_.history_s);
  for (const Trace& trace : Traces(a_, /*with_com=*/true)) {
    if (t > from) {
      for (int piece = 0; piece < kHistoryPieces; ++piece) {
        const double p0 = from + (t - from) * piece / kHistoryPieces;
        const double p1 = from + (t - from) * (piece + 1) / kHistoryPieces;
        LineSeries line;
        if (piece == kHistoryPieces - 1) line.label = trace.name;
        line.style = trace.style;
        const double alpha = kOldestAlpha + (1.0 - kOldestAlpha) * (piece + 1) / kHistoryPieces;
        line.style.color = WithAlpha(trace.style.color, alpha);
        AppendPiece(time, trace, p0, p1, line);
        panel.lines.push_back(std::move(line));
      }
    }
    const double x = InterpolateAt(trace.x, at), y = InterpolateAt(trace.y, at);
    if (std::isfinite(x) && std::isfinite(y)) {
      panel.markers.push_back({t > from ? "" : trace.name, trace.marker, x, y, 4.0, trace.style.color, true});
    }
  }
  return figure;
}

Figure FrameScenes::Plots(double t) const {
  const std::span<const double> time(a_.t);
  const SampleInstant at = LocateInstant(time, t);
  const auto [w0, w1] = PlotWindow(t);
  const auto [first, end] = SamplesWithin(time, w0, w1);

  Figure figure = FrameFigure("plots_frame", t, "ZMP against time");
  const std::vector<Trace> traces = Traces(a_, /*with_com=*/false);
  for (int axis = 0; axis < 2; ++axis) {
    Panel& panel = figure.panels.emplace_back();
    panel.x_label = axis == 1 ? "time [s]" : "";
    panel.y_label = axis == 0 ? "ZMP x [m]" : "ZMP y [m]";
    panel.x_min = w0;
    panel.x_max = w1;
    const Range& range = axis == 0 ? plot_x_ : plot_y_;
    panel.y_min = range.min;
    panel.y_max = range.max;
    panel.legend = axis == 0;
    bool labelled = false;
    for (const PhaseInterval& phase : a_.phases) {
      if (phase.phase != Phase::kDouble) continue;
      const std::size_t b = std::max(phase.samples.begin, first), e = std::min(phase.samples.end, end);
      if (b >= e) continue;
      panel.bands.push_back({time[b], time[e - 1], DoubleSupportFill(), labelled ? "" : "double support"});
      labelled = true;
    }
    for (const Trace& trace : traces) {
      const std::span<const double> values = axis == 0 ? trace.x : trace.y;
      LineSeries line;
      line.label = trace.name;
      line.style = trace.style;
      line.x.assign(time.begin() + static_cast<std::ptrdiff_t>(first), time.begin() + static_cast<std::ptrdiff_t>(end));
      line.y.assign(values.begin() + static_cast<std::ptrdiff_t>(first),
                    values.begin() + static_cast<std::ptrdiff_t>(end));
      panel.lines.push_back(std::move(line));
      const double value = InterpolateAt(values, at);
      if (std::isfinite(value)) {
        panel.markers.push_back({"", trace.marker, t, value, 3.5, trace.style.color, true});
      }
    }
    panel.vertical_lines.push_back({t, LineStyle{Color{0.8, 0.1, 0.1, 1.0}, 0.8, {}}, ""});
  }
  return figure;
}

}  // namespace zmpkit::render

namespace zmpkit::render {
namespace {

// The bands of the force plot: where a foot's f_z is unknown, and where the analysis flagged a series.
Color MaskedFill() { return {0.45, 0.45, 0.45, 0.35}; }
Color SpikeFill() { return {0.85, 0.15, 0.15, 0.15}; }

// Runs of samples in [first, end) where `value` is true, as bands from t[begin] to t[end - 1].
template <typename Pred>
void AddRuns(std::span<const double> time, std::size_t first, std::size_t end, Pred value, Color fill,
             const char* label, Panel& panel) {
  bool labelled = false;
  for (std::size_t k = first; k < end;) {
    if (!value(k)) {
      ++k;
      continue;
    }
    const std::size_t b = k;
    while (k < end && value(k)) ++k;
    // A one-sample run is given a sample's width so it shows.
    const double x1 = k - 1 > b ? time[k - 1] : (k < time.size() ? time[k] : time[b]);
    panel.bands.push_back({time[b], x1, fill, labelled ? "" : label});
    labelled = true;
  }
}

}  // namespace

Figure FrameScenes::Forces(double t) const {
  const std::span<const double> time(a_.t);
  const SampleInstant at = LocateInstant(time, t);
  const auto [w0, w1] = PlotWindow(t);
  const auto [first, end] = SamplesWithin(time, w0, w1);

  Figure figure = FrameFigure("forces_frame", t, "vertical foot forces");
  Panel& panel = figure.panels.emplace_back();
  panel.x_label = "time [s]";
  panel.y_label = "F_z [N]";
  panel.x_min = w0;
  panel.x_max = w1;
  // The value axis is fixed over the whole span, as the ZMP plots' are.
  const auto [span_first, span_end] = SamplesWithin(time, t_begin_, t_end_);
  Bounds fz;
  for (const FootAnalysis& foot : a_.feet) {
    for (std::size_t k = span_first; k < span_end && k < foot.fz.size(); ++k) fz.Add(foot.fz[k]);
  }
  fz.Add(0.0);
  const double pad = kPlotPadFraction * std::max(fz.max - fz.min, 1.0);
  panel.y_min = fz.min - pad;
  panel.y_max = fz.max + pad;

  AddRuns(time, first, end, [this](std::size_t k) { return a_.phase[k] == Phase::kDouble; }, DoubleSupportFill(),
          "double support", panel);
  AddRuns(time, first, end,
          [this](std::size_t k) {
            return std::any_of(a_.feet.begin(), a_.feet.end(),
                               [k](const FootAnalysis& foot) { return k < foot.fz.size() && std::isnan(foot.fz[k]); });
          },
          MaskedFill(), "F_z masked", panel);
  std::vector<std::uint8_t> near_zero(time.size(), 0), spike(time.size(), 0);
  for (const Flag& flag : a_.flags) {
    std::vector<std::uint8_t>& mask = flag.cause == FlagCause::kNearZeroForce ? near_zero : spike;
    for (std::size_t k = flag.samples.begin; k < flag.samples.end && k < mask.size(); ++k) mask[k] = 1;
  }
  AddRuns(time, first, end, [&near_zero](std::size_t k) { return near_zero[k] != 0; }, NearZeroForceFill(),
          "near-zero F_z", panel);
  AddRuns(time, first, end, [&spike](std::size_t k) { return spike[k] != 0; }, SpikeFill(), "flagged", panel);

  for (std::size_t f = 0; f < a_.feet.size(); ++f) {
    const FootAnalysis& foot = a_.feet[f];
    if (foot.fz.size() != time.size()) continue;
    LineSeries line;
    line.label = fmt::format("F_z {} ({})", foot.geometry.sensor, foot.geometry.left ? "left" : "right");
    line.style = FootStyle(f);
    line.x.assign(time.begin() + static_cast<std::ptrdiff_t>(first), time.begin() + static_cast<std::ptrdiff_t>(end));
    line.y.assign(foot.fz.begin() + static_cast<std::ptrdiff_t>(first),
                  foot.fz.begin() + static_cast<std::ptrdiff_t>(end));
    panel.lines.push_back(std::move(line));
    const double value = InterpolateAt(foot.fz, at);
    if (std::isfinite(value)) panel.markers.push_back({"", Marker::Shape::kCircle, t, value, 3.5, FootStyle(f).color, true});
  }
  panel.vertical_lines.push_back({t, LineStyle{Color{0.8, 0.1, 0.1, 1.0}, 0.8, {}}, ""});
  return figure;
}

}  // namespace zmpkit::render
