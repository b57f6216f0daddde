// Where the legend goes when the data leaves no corner free: filled areas count as covered, and an
// equal-aspect panel (a top view) keeps a band above its data for the legend instead of drawing the
// legend over the footprints.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/axes.h"
#include "render/layout.h"
#include "render/legend.h"
#include "render/text.h"

namespace zmpkit::render {
namespace {

// Every character 0.55 em wide: enough to lay out without a font.
class FixedWidthMeasure final : public TextMeasure {
 public:
  double Width(std::string_view text, double size_pt, bool) const override {
    return 0.55 * size_pt * static_cast<double>(text.size());
  }
};

TEST(LegendCoverageTest, ABoxInsideAFilledPolygonCoversIt) {
  DrawnMarks marks;
  marks.areas = {{{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}, {0.0, 100.0}}};
  EXPECT_EQ(CountCovered({10.0, 10.0, 20.0, 20.0}, marks), kAreaWeight);  // inside, no edge crossed
  EXPECT_EQ(CountCovered({90.0, 90.0, 20.0, 20.0}, marks), kAreaWeight);  // over a corner
  EXPECT_EQ(CountCovered({100.0, 0.0, 20.0, 20.0}, marks), 0u);           // sharing the border only
  EXPECT_EQ(CountCovered({150.0, 150.0, 20.0, 20.0}, marks), 0u);
}

TEST(LegendCoverageTest, OnlyFilledPolygonsAreAreas) {
  Panel panel;
  PolygonShape filled, outline;
  filled.vertices = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  filled.fill = {0.5, 0.5, 1.0, 0.25};
  outline.vertices = filled.vertices;
  outline.fill = {0.0, 0.0, 0.0, 0.0};
  panel.polygons = {filled, outline};
  const DataToPage map{{0.0, 0.0, 100.0, 100.0}, {{-1.0, 2.0}, {-1.0, 2.0}}};
  const DrawnMarks marks = CollectMarks(panel, map, {}, {});
  ASSERT_EQ(marks.areas.size(), 1u);
  EXPECT_EQ(marks.segments.size(), 8u);  // both outlines
  // A box inside the square [0, 1]^2 (page x 33..67, y 33..67) crosses no edge but covers the fill.
  EXPECT_EQ(CountCovered({40.0, 40.0, 10.0, 10.0}, marks), kAreaWeight);
}

TEST(EqualAspectWithHeadroomTest, ClosedForms) {
  // x governs the scale (2 units over 200 pt): the same scale as EqualAspect, the data moved down.
  const DataRanges wide = EqualAspectWithHeadroom({{0.0, 2.0}, {0.0, 1.0}}, 200.0, 200.0, 0.25);
  EXPECT_DOUBLE_EQ(wide.x.lo, 0.0);
  EXPECT_DOUBLE_EQ(wide.x.hi, 2.0);
  EXPECT_DOUBLE_EQ(wide.y.lo, -0.25);  // (150 pt * 0.01 - 1) / 2 under the data
  EXPECT_DOUBLE_EQ(wide.y.hi, 1.75);   // the top quarter, [1.25, 1.75], is free
  // y governs: 1 unit in the lower half of 100 pt; x widened about its centre to match.
  const DataRanges tall = EqualAspectWithHeadroom({{0.0, 1.0}, {0.0, 1.0}}, 100.0, 100.0, 0.5);
  EXPECT_DOUBLE_EQ(tall.x.lo, -0.5);
  EXPECT_DOUBLE_EQ(tall.x.hi, 1.5);
  EXPECT_DOUBLE_EQ(tall.y.lo, 0.0);
  EXPECT_DOUBLE_EQ(tall.y.hi, 2.0);
  // No headroom is EqualAspect.
  const DataRanges none = EqualAspectWithHeadroom({{0.0, 2.0}, {0.0, 1.0}}, 200.0, 200.0, 0.0);
  const DataRanges plain = EqualAspect({{0.0, 2.0}, {0.0, 1.0}}, 200.0, 200.0);
  EXPECT_DOUBLE_EQ(none.y.lo, plain.y.lo);
  EXPECT_DOUBLE_EQ(none.y.hi, plain.y.hi);
}

// A top view in miniature: two rows of filled footprints and a trace over the whole plot, eight
// legend entries, 84 mm wide: no corner of the plot is free.
Figure CrowdedTopView() {
  Figure figure;
  figure.width_mm = 84.0;
  figure.height_mm = 55.0;  // little slack above the footprints once the scale is equal
  Panel panel;
  panel.equal_aspect = true;
  panel.x_label = "x [m]";
  panel.y_label = "y [m]";
  const std::vector<std::string> labels = {"lfsensor footprint", "rfsensor footprint", "support (double)",
                                           "zmp_actual", "zmp_full", "planned_zmp", "CoM projection"};
  for (int step = 0; step < 4; ++step) {
    PolygonShape foot;
    const double x = 0.2 * step - 0.1, y = step % 2 == 0 ? 0.09 : -0.09;
    foot.vertices = {{x - 0.11, y - 0.06}, {x + 0.11, y - 0.06}, {x + 0.11, y + 0.06}, {x - 0.11, y + 0.06}};
    foot.fill = {0.3, 0.6, 0.9, 0.25};
    foot.label = labels[static_cast<std::size_t>(step % 2)];
    panel.polygons.push_back(foot);
  }
  for (std::size_t k = 2; k < labels.size(); ++k) {
    LineSeries line;
    line.label = labels[k];
    for (int i = 0; i <= 200; ++i) {
      line.x.push_back(-0.2 + 0.0045 * i);
      line.y.push_back(0.1 * std::sin(0.1 * i + static_cast<double>(k)));
    }
    panel.lines.push_back(line);
  }
  Marker touchdown;
  touchdown.label = "touchdown";
  touchdown.x = 0.3;
  touchdown.y = 0.09;
  panel.markers.push_back(touchdown);
  figure.panels = {panel};
  return figure;
}

TEST(LegendLayoutTest, AnEqualAspectPanelKeepsABandAboveItsDataForTheLegend) {
  const Figure figure = CrowdedTopView();
  const FixedWidthMeasure measure;
  const PanelLayout p = LayOutFigure(figure, 7.0, 300.0 / 72.0, measure).panels[0];
  const DrawnMarks data = CollectMarks(figure.panels[0], p.map, p.lines, {});
  EXPECT_EQ(CountCovered(p.legend.box, data), 0u) << "the legend covers data";
  // It took the band: the plain equal-aspect ranges left no free corner.
  const DataRanges plain = EqualAspect(ResolveRanges(figure.panels[0]), p.map.plot.width, p.map.plot.height);
  EXPECT_GT(p.map.ranges.y.hi, plain.y.hi + 0.01);
  // Inside the plot, and the scale still equal on both axes.
  EXPECT_GE(p.legend.box.top, p.map.plot.top);
  EXPECT_LE(p.legend.box.right(), p.map.plot.right());
  EXPECT_NEAR(p.map.X(1.0) - p.map.X(0.0), p.map.Y(0.0) - p.map.Y(1.0), 1e-9);
  // Every footprint is drawn whole, below the legend.
  for (const PolygonShape& foot : figure.panels[0].polygons) {
    for (const auto& v : foot.vertices) {
      EXPECT_TRUE(p.map.plot.Contains(p.map(v[0], v[1])));
      EXPECT_GT(p.map.Y(v[1]), p.legend.box.bottom());
    }
  }
}

TEST(LegendLayoutTest, AGivenEqualAspectRangeIsKept) {
  Figure figure = CrowdedTopView();
  figure.panels[0].x_min = -0.3;
  figure.panels[0].x_max = 0.7;
  figure.panels[0].y_min = -0.2;
  figure.panels[0].y_max = 0.2;
  const FixedWidthMeasure measure;
  const PanelLayout p = LayOutFigure(figure, 7.0, 300.0 / 72.0, measure).panels[0];
  const DataRanges expected = EqualAspect(ResolveRanges(figure.panels[0]), p.map.plot.width, p.map.plot.height);
  EXPECT_DOUBLE_EQ(p.map.ranges.y.lo, expected.y.lo);
  EXPECT_DOUBLE_EQ(p.map.ranges.y.hi, expected.y.hi);
}

}  // namespace
}  // namespace zmpkit::render
