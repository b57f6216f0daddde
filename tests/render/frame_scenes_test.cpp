// The scenes of a video frame: where an instant falls between samples, what is interpolated and
// what is held, and that the top view and the plots at t show exactly the state at t.
#include "zmpkit/render/frame_scenes.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "zmpkit/io/importer.h"

namespace zmpkit::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(LocateInstantTest, SplitsTimeIntoSampleAndFraction) {
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.4};
  const SampleInstant mid = LocateInstant(t, 0.3);
  EXPECT_EQ(mid.k, 2u);
  EXPECT_NEAR(mid.alpha, 0.5, 1e-12);
  const SampleInstant on = LocateInstant(t, 0.1);
  EXPECT_EQ(on.k, 1u);
  EXPECT_DOUBLE_EQ(on.alpha, 0.0);
  // Outside the samples: clamped to the ends.
  EXPECT_EQ(LocateInstant(t, -1.0).k, 0u);
  EXPECT_DOUBLE_EQ(LocateInstant(t, -1.0).alpha, 0.0);
  EXPECT_EQ(LocateInstant(t, 0.4).k, 3u);
  EXPECT_EQ(LocateInstant(t, 9.0).k, 3u);
  EXPECT_DOUBLE_EQ(LocateInstant(t, 9.0).alpha, 0.0);
}

TEST(InterpolateAtTest, LinearBetweenNeighboursAndNaNWhenEitherIsMasked) {
  const std::vector<double> y = {1.0, 3.0, kNaN, 7.0};
  EXPECT_DOUBLE_EQ(InterpolateAt(y, {0, 0.25}), 1.5);
  EXPECT_DOUBLE_EQ(InterpolateAt(y, {1, 0.0}), 3.0);  // on a sample: that sample, its NaN neighbour unused
  EXPECT_TRUE(std::isnan(InterpolateAt(y, {1, 0.5})));
  EXPECT_TRUE(std::isnan(InterpolateAt(y, {2, 0.5})));
  EXPECT_DOUBLE_EQ(InterpolateAt(y, {3, 0.0}), 7.0);
}

const ZmpAnalysis& Walk() {
  static const ZmpAnalysis analysis = [] {
    CollectingSink sink;
    std::optional<ImportedTrial> imported =
        ImportTrial(testing::Samples("trials/walk4-stabilized"), {}, sink);
    if (!imported) throw std::runtime_error("cannot import walk4-stabilized");
    std::optional<ZmpAnalysis> analyzed = Analyze(imported->trial, AnalysisOptions{}, sink, "walk4-stabilized");
    if (!analyzed) throw std::runtime_error("cannot analyse walk4-stabilized");
    return std::move(*analyzed);
  }();
  return analysis;
}

const Marker* FindMarker(const Panel& panel, Marker::Shape shape) {
  for (const Marker& m : panel.markers) {
    if (m.shape == shape && m.filled) return &m;
  }
  return nullptr;
}

TEST(FrameScenesTest, TopViewMarksTheInterpolatedZmpAndEndsItsTraceThere) {
  const ZmpAnalysis& a = Walk();
  const FrameScenes scenes(a, FrameSceneOptions{});
  const std::size_t k = a.t.size() / 2;
  ASSERT_TRUE(std::isfinite(a.actual.exact.p(0, k)) && std::isfinite(a.actual.exact.p(0, k + 1)));
  const double t = a.t[k] + 0.3 * (a.t[k + 1] - a.t[k]);
  const Figure figure = scenes.TopView(t);
  ASSERT_EQ(figure.panels.size(), 1u);
  const Panel& panel = figure.panels[0];
  EXPECT_TRUE(panel.equal_aspect);

  // zmp_actual's marker (the filled circle) at 0.7 of sample k and 0.3 of sample k + 1.
  const Marker* actual = FindMarker(panel, Marker::Shape::kCircle);
  ASSERT_NE(actual, nullptr);
  EXPECT_NEAR(actual->x, 0.7 * a.actual.exact.p(0, k) + 0.3 * a.actual.exact.p(0, k + 1), 1e-12);
  EXPECT_NEAR(actual->y, 0.7 * a.actual.exact.p(1, k) + 0.3 * a.actual.exact.p(1, k + 1), 1e-12);

  // The newest piece of its trace (the labelled one) ends at the marker.
  const LineSeries* newest = nullptr;
  for (const LineSeries& line : panel.lines) {
    if (line.label == "zmp_actual") newest = &line;
  }
  ASSERT_NE(newest, nullptr);
  EXPECT_NEAR(newest->x.back(), actual->x, 1e-12);
  EXPECT_NEAR(newest->y.back(), actual->y, 1e-12);
  EXPECT_EQ(newest->style.color.a, 1.0);  // the newest is opaque; older pieces fade

  // The support polygon held from sample k.
  bool found_support = false;
  for (const PolygonShape& polygon : panel.polygons) {
    if (polygon.label != "support polygon") continue;
    found_support = true;
    ASSERT_EQ(polygon.vertices.size(), a.support_W[k].size());
    for (std::size_t v = 0; v < polygon.vertices.size(); ++v) {
      EXPECT_DOUBLE_EQ(polygon.vertices[v][0], a.support_W[k][v].x());
    }
  }
  EXPECT_TRUE(found_support);
}

TEST(FrameScenesTest, AxesStayFixedFromFrameToFrame) {
  const ZmpAnalysis& a = Walk();
  const FrameScenes scenes(a, FrameSceneOptions{});
  const Panel first = scenes.TopView(a.t.front()).panels[0];
  const Panel last = scenes.TopView(a.t.back()).panels[0];
  EXPECT_EQ(first.x_min, last.x_min);
  EXPECT_EQ(first.x_max, last.x_max);
  EXPECT_LT(first.x_min, first.x_max);
  const Figure p0 = scenes.Plots(a.t.front()), p1 = scenes.Plots(a.t.back());
  EXPECT_EQ(p0.panels[0].y_min, p1.panels[0].y_min);
  EXPECT_EQ(p0.panels[1].y_max, p1.panels[1].y_max);
}

TEST(FrameScenesTest, PlotsPutTheCursorAtTAndScrollWhenTheSpanIsLong) {
  const ZmpAnalysis& a = Walk();
  FrameSceneOptions options;
  options.plot_span_s = 2.0;  // shorter than the walk: the window scrolls
  const FrameScenes scenes(a, options);
  const double t = 3.01;
  const Figure figure = scenes.Plots(t);
  ASSERT_EQ(figure.panels.size(), 2u);
  for (const Panel& panel : figure.panels) {
    ASSERT_EQ(panel.vertical_lines.size(), 1u);
    EXPECT_DOUBLE_EQ(panel.vertical_lines[0].x, t);
    EXPECT_NEAR(panel.x_min, t - 1.0, 1e-12);
    EXPECT_NEAR(panel.x_max, t + 1.0, 1e-12);
  }
  // Near the start the window is clamped to the span.
  const Figure early = scenes.Plots(a.t.front() + 0.1);
  EXPECT_DOUBLE_EQ(early.panels[0].x_min, a.t.front());
  EXPECT_NEAR(early.panels[0].x_max, a.t.front() + 2.0, 1e-12);
}

TEST(FrameScenesTest, RejectsBadOptions) {
  const ZmpAnalysis& a = Walk();
  FrameSceneOptions options;
  EXPECT_EQ(CheckFrameSceneOptions(a, options), "");
  options.width_px = 0;
  EXPECT_NE(CheckFrameSceneOptions(a, options).find("16 x 16"), std::string::npos);
  options = {};
  options.t_begin = a.t.back() + 1.0;
  EXPECT_NE(CheckFrameSceneOptions(a, options).find("within the trial"), std::string::npos);
  options = {};
  options.history_s = -1.0;
  EXPECT_NE(CheckFrameSceneOptions(a, options).find("history"), std::string::npos);
}

}  // namespace
}  // namespace zmpkit::render
