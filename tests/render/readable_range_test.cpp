// Readable axis ranges (render/readable_range.h): closed-form cases of the rule, and a walk whose
// reference ZMP diverges, which must not set the scale of any figure or of the video's frames.
#include "render/readable_range.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_paths.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/render/figures.h"
#include "zmpkit/render/frame_scenes.h"

namespace zmpkit::render {
namespace {

TEST(ReadableRangeTest, EverythingShownWhenNothingDiverges) {
  ReadableRange range;
  range.Anchor(std::vector<double>{0.0, 1.0});
  range.Other(std::vector<double>{0.2, 0.5, 1.6, NAN});  // 1.6: within 3x the readable range
  const auto fit = range.Fit();
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->off_panel, 0u);
  EXPECT_NEAR(fit->lo, 0.0 - 0.05 * 1.6, 1e-12);  // the hull [0, 1.6], 5 % each side
  EXPECT_NEAR(fit->hi, 1.6 + 0.05 * 1.6, 1e-12);
}

TEST(ReadableRangeTest, ADivergingSeriesReachesOneAnchorSpanBeyondTheAnchors) {
  // Anchors over [0, 1]; the other series follows them for 700 samples, then runs to 10^6 for 300
  // (far more than 1 % of it: the percentiles alone would keep the divergence).
  ReadableRange range;
  range.Anchor(std::vector<double>{0.0, 1.0});
  std::vector<double> other;
  for (int k = 0; k < 700; ++k) other.push_back(k / 700.0);
  for (int k = 0; k < 300; ++k) other.push_back(std::exp(0.05 * k));
  range.Other(other);
  const auto fit = range.Fit();
  ASSERT_TRUE(fit);
  // [0, 1 + one span] = [0, 2], 5 % of that each side.
  EXPECT_NEAR(fit->lo, -0.1, 1e-12);
  EXPECT_NEAR(fit->hi, 2.1, 1e-12);
  std::size_t beyond = 0;
  for (double v : other) beyond += v > 2.1 ? 1 : 0;
  EXPECT_EQ(fit->off_panel, beyond);
  EXPECT_GT(beyond, 280u);
}

TEST(ReadableRangeTest, WithoutAnchorsThePercentilesClipSpikes) {
  // 1000 samples on [0, 1], ten spikes at 100: the 1st-99th percentile [0.01.., 0.99..] widened.
  std::vector<double> values;
  for (int k = 0; k < 1000; ++k) values.push_back(k / 999.0);
  for (int k = 0; k < 10; ++k) values.push_back(100.0);
  ReadableRange range;
  range.Other(values);
  const auto fit = range.Fit();
  ASSERT_TRUE(fit);
  EXPECT_FALSE(fit->anchored);
  EXPECT_LT(fit->hi, 2.0);
  EXPECT_GT(fit->lo, -1.0);
  EXPECT_EQ(fit->off_panel, 10u);
  EXPECT_FALSE(ReadableRange{}.Fit());  // nothing finite: nothing to fit
}

TEST(ReadableRangeTest, APanelIsOnlyGivenARangeWhenSomethingIsOffIt) {
  Panel quiet;
  quiet.lines.push_back({"a", {}, {0.0, 1.0}, {0.0, 1.0}});
  EXPECT_EQ(FitReadableY(quiet, ReadableRange{}), 0u);
  EXPECT_EQ(quiet.y_min, 0.0);  // left for the renderer to fit (and to make room for the legend)
  EXPECT_EQ(quiet.y_max, 0.0);
  Panel spiky = quiet;
  std::vector<double> y(200, 0.5);
  y[100] = 1e3;
  std::vector<double> x(200);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = static_cast<double>(k);
  spiky.lines.push_back({"b", {}, x, y});
  ReadableRange anchors;
  anchors.Anchor(std::vector<double>{0.0, 1.0});
  EXPECT_EQ(FitReadableY(spiky, anchors), 1u);
  EXPECT_LT(spiky.y_max, 2.2);
  EXPECT_TRUE(spiky.y_range_may_grow);
}

// walk4-stabilized with its zmp_full diverging exponentially over the last third of the walk, as
// a reference ZMP does when a controller loses the robot.
ZmpAnalysis DivergingWalk() {
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(testing::Samples("trials/walk4-stabilized"), {}, sink);
  if (!imported) throw std::runtime_error("cannot import walk4-stabilized");
  std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, "walk4");
  if (!analysis) throw std::runtime_error("cannot analyse walk4-stabilized");
  const auto n = static_cast<Eigen::Index>(analysis->t.size());
  for (Eigen::Index k = 2 * n / 3; k < n; ++k) {
    const double grow = std::exp(0.05 * static_cast<double>(k - 2 * n / 3));
    analysis->reference.full.p(0, k) *= grow;
    analysis->reference.full.p(1, k) *= grow;
  }
  for (auto& [name, margin] : analysis->margins) {  // its margin runs away with it
    if (name != "zmp_full") continue;
    for (std::size_t k = margin.size() * 2 / 3; k < margin.size(); ++k) {
      margin[k] = -std::exp(0.05 * static_cast<double>(k - margin.size() * 2 / 3));
    }
  }
  return std::move(*analysis);
}

bool AnyContains(const std::vector<std::string>& notes, const std::string& part) {
  for (const std::string& note : notes) {
    if (note.find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(ReadableRangeTest, ADivergingReferenceZmpSetsTheScaleOfNoFigure) {
  const ZmpAnalysis a = DivergingWalk();
  double reach_x = 0.0, reach_y = 0.0;  // the extent of the soles and the actual ZMP
  {
    const ReadableRange x = ZmpAxisAnchors(a, 0, a.t.size(), 0), y = ZmpAxisAnchors(a, 0, a.t.size(), 1);
    reach_x = x.Fit()->hi - x.Fit()->lo;
    reach_y = y.Fit()->hi - y.Fit()->lo;
  }
  ASSERT_LT(reach_x, 2.0);
  const double diverged = a.reference.full.p.row(0).tail(1)(0);
  ASSERT_GT(std::abs(diverged), 1e3);
  const FigureSet set = BuildFigureSet(a, {});
  for (const char* name : {"fig7_reference_vs_actual", "top_view"}) {
    SCOPED_TRACE(name);
    const FigureWithData* f = nullptr;
    for (const FigureWithData& figure : set.figures) f = figure.figure.name == name ? &figure : f;
    ASSERT_NE(f, nullptr);
    const Panel& panel = f->figure.panels[0];
    // Given, and at most the anchors and one more of their span on each side, padded.
    ASSERT_LT(panel.y_min, panel.y_max);
    const double span = panel.y_max - panel.y_min;
    EXPECT_LT(span, 1.1 * 3.0 * (name == std::string("top_view") ? reach_y : reach_x));
    EXPECT_TRUE(AnyContains(f->figure.notes, "off the panel")) << f->figure.notes.size();
  }
  // The stability margin: zmp_full's margin diverges with it.
  for (const FigureWithData& f : set.figures) {
    if (f.figure.name != "stability_margin") continue;
    EXPECT_LT(f.figure.panels[0].y_max - f.figure.panels[0].y_min, 2.0);
    EXPECT_TRUE(AnyContains(f.figure.notes, "off the panel"));
  }
  // The video's and the viewer's fixed axes over the span.
  const FrameScenes scenes(a, FrameSceneOptions{});
  const Figure top = scenes.TopView(a.t.back());
  EXPECT_LT(top.panels[0].x_max - top.panels[0].x_min, 3.0 * reach_x + 0.2);
  const Figure plots = scenes.Plots(a.t.back());
  EXPECT_LT(plots.panels[0].y_max - plots.panels[0].y_min, 3.3 * reach_x);
}

}  // namespace
}  // namespace zmpkit::render
