// The viewer's frame on the sample walk and its masked variant: the layout tiles the frame, the
// frame is the same pixels each time it is drawn, the f_z plot shows the masked and flagged
// intervals, overlays only cover the composite, and clicks map back to the times drawn there.
#include "zmpkit/viewer/frame_composer.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_paths.h"
#include "viewer/masked_walk.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/render/frame_scenes.h"

namespace zmpkit::viewer {
namespace {

struct Loaded {
  ImportedTrial imported;
  ZmpAnalysis analysis;
};

Loaded Load(const std::filesystem::path& path) {
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(path, {}, sink);
  EXPECT_TRUE(imported);
  std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, path.string());
  EXPECT_TRUE(analysis);
  return {std::move(*imported), std::move(*analysis)};
}

const Loaded& Masked() {
  static const Loaded loaded = Load(testing::MaskedWalkTrial(testing::FreshTempDir("viewer_composer")));
  return loaded;
}

// The composer of the masked walk at the default options (nullptr when Create refuses it).
std::unique_ptr<FrameComposer> MaskedComposer(const Navigation& nav) {
  CollectingSink sink;
  return FrameComposer::Create(Masked().imported.trial, Masked().analysis, nav, {}, sink, "walk");
}

// How many pixels of `rect` differ between two RGBA images of the same size.
std::size_t Differing(const render::Image& a, const render::Image& b, const PixelRect& rect) {
  std::size_t count = 0;
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    for (int x = rect.x; x < rect.x + rect.width; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 4;
      if (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2]) ++count;
    }
  }
  return count;
}

TEST(ViewerLayout, PartsTileTheFrameWithoutOverlap) {
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}, std::pair{1920, 1080}}) {
    const ViewerLayout l = LayOutViewer(w, h);
    EXPECT_EQ(l.composite.width % 2, 0);
    EXPECT_EQ(l.composite.height % 2, 0);
    const long area = static_cast<long>(l.composite.width) * l.composite.height +
                      static_cast<long>(l.forces.width) * l.forces.height +
                      static_cast<long>(l.panel.width) * l.panel.height + static_cast<long>(l.slider.width) * l.slider.height;
    EXPECT_EQ(area, static_cast<long>(w) * h) << w << "x" << h;
    EXPECT_EQ(l.forces.y, l.composite.y + l.composite.height);
    EXPECT_EQ(l.panel.x, l.composite.width);
    EXPECT_EQ(l.slider.y, l.forces.y + l.forces.height);
    EXPECT_EQ(l.slider.y + l.slider.height, h);
    EXPECT_GT(l.track.width, w / 2);
  }
  ComposerOptions options;
  options.width = 641;
  EXPECT_NE(CheckComposerOptions(options).find("even sides"), std::string::npos);
  options.width = 638;
  EXPECT_FALSE(CheckComposerOptions(options).empty());
  options.width = 1280;
  EXPECT_TRUE(CheckComposerOptions(options).empty());
}

TEST(ViewerFrame, SameStateSamePixelsAndTheCursorChangesThem) {
  const Loaded& l = Masked();
  const Navigation nav(l.analysis);
  const std::unique_ptr<FrameComposer> composer = MaskedComposer(nav);
  ASSERT_TRUE(composer);
  ViewerState state;
  Seek(state, nav, 200);
  std::string error;
  ASSERT_TRUE(composer->Compose(state, error)) << error;
  const render::Image first = composer->ToImage();
  ASSERT_EQ(first.width, 1280);
  ASSERT_EQ(first.height, 720);
  Seek(state, nav, 201);
  ASSERT_TRUE(composer->Compose(state, error)) << error;
  const render::Image next = composer->ToImage();
  Seek(state, nav, 200);
  ASSERT_TRUE(composer->Compose(state, error)) << error;
  EXPECT_EQ(render::Psnr(first, composer->ToImage()), std::numeric_limits<double>::infinity());
  const ViewerLayout& layout = composer->layout();
  EXPECT_GT(Differing(first, next, layout.panel), 100u);   // the numbers changed
  EXPECT_GT(Differing(first, next, layout.slider), 10u);   // the knob moved
  EXPECT_GT(Differing(first, next, layout.forces), 10u);   // the cursor moved

  // The help overlay and the prompt cover the composite only.
  state.help = true;
  ASSERT_TRUE(composer->Compose(state, error)) << error;
  const render::Image help = composer->ToImage();
  EXPECT_GT(Differing(first, help, layout.composite), 10000u);
  EXPECT_EQ(Differing(first, help, layout.panel), 0u);
  EXPECT_EQ(Differing(first, help, layout.forces), 0u);
}

TEST(ViewerFrame, ForcePlotShowsTheMaskedAndFlaggedIntervals) {
  const Loaded& l = Masked();
  const Navigation nav(l.analysis);
  // The analysis sees the blanked rows as masked intervals, and flags of its own.
  bool force_masked = false, motion_masked = false, near_zero = false;
  for (const FlaggedInterval& f : nav.flagged()) {
    force_masked = force_masked || (f.what == "masked: f_z lfsensor (left)" &&
                                    f.samples == SampleInterval{testing::kMaskedForceBegin, testing::kMaskedForceEnd});
    motion_masked = motion_masked || (f.what.rfind("masked: motion", 0) == 0 &&
                                      f.samples.begin <= testing::kMaskedMotionBegin &&
                                      f.samples.end >= testing::kMaskedMotionEnd);
    near_zero = near_zero || f.what.rfind("near_zero_force", 0) == 0;
  }
  EXPECT_TRUE(force_masked);
  EXPECT_TRUE(motion_masked);
  EXPECT_TRUE(near_zero);

  render::FrameSceneOptions scene;
  const render::FrameScenes scenes(l.analysis, scene);
  const render::Figure figure = scenes.Forces(l.analysis.t[155]);
  ASSERT_EQ(figure.panels.size(), 1u);
  const render::Panel& panel = figure.panels[0];
  ASSERT_EQ(panel.lines.size(), 2u);
  bool masked_band = false, near_zero_band = false;
  for (const render::Band& band : panel.bands) {
    masked_band = masked_band || (band.label == "F_z masked" && band.x0 == l.analysis.t[testing::kMaskedForceBegin] &&
                                  band.x1 == l.analysis.t[testing::kMaskedForceEnd - 1]);
    near_zero_band = near_zero_band || band.label == "near-zero F_z";
  }
  EXPECT_TRUE(masked_band);
  EXPECT_TRUE(near_zero_band);
  // A masked f_z is a gap in its line (NaN), never a zero, and has no cursor marker.
  EXPECT_TRUE(std::isnan(panel.lines[0].y[155]));
  EXPECT_EQ(panel.markers.size(), 1u);
  ASSERT_EQ(panel.vertical_lines.size(), 1u);
  EXPECT_DOUBLE_EQ(panel.vertical_lines[0].x, l.analysis.t[155]);
}

TEST(ViewerFrame, ClicksOnTheSliderAndTimePlotsGiveTheTimesDrawnThere) {
  const Loaded& l = Masked();
  const Navigation nav(l.analysis);
  const std::unique_ptr<FrameComposer> composer = MaskedComposer(nav);
  ASSERT_TRUE(composer);
  ViewerState state;
  std::string error;
  ASSERT_TRUE(composer->Compose(state, error)) << error;
  const ViewerLayout& layout = composer->layout();
  const double t0 = l.analysis.t.front(), t1 = l.analysis.t.back();
  const double mid_y = layout.slider.y + layout.slider.height / 2.0;
  EXPECT_NEAR(*composer->TimeAt(layout.track.x, mid_y), t0, 1e-9);
  EXPECT_NEAR(*composer->TimeAt(layout.track.x + layout.track.width, mid_y), t1, 1e-9);
  EXPECT_NEAR(*composer->TimeAt(layout.track.x + layout.track.width / 4.0, mid_y), t0 + (t1 - t0) / 4, 1e-9);
  EXPECT_NEAR(*composer->TimeAt(2.0, mid_y), t0, 1e-9);  // left of the track: the first sample
  EXPECT_FALSE(composer->TimeAt(layout.panel.x + 10, layout.panel.y + 10));

  // Across the f_z plot's width the times rise from about its window's start to its end.
  const double fy = layout.forces.y + layout.forces.height * 0.5;
  std::optional<double> left, right;
  for (int x = layout.forces.x; x < layout.forces.x + layout.forces.width && !left; ++x) left = composer->TimeAt(x, fy);
  for (int x = layout.forces.x + layout.forces.width - 1; x > layout.forces.x && !right; --x) right = composer->TimeAt(x, fy);
  ASSERT_TRUE(left && right);
  EXPECT_NEAR(*left, t0, 0.05 * (t1 - t0));  // the plot spans the whole trial (under 10 s)
  EXPECT_NEAR(*right, t1, 0.05 * (t1 - t0));
  // And on the composite's ZMP plots (its lower right quarter).
  const double cx = layout.composite.x + layout.composite.width * 0.75;
  std::optional<double> on_plots;
  for (int y = layout.composite.height / 2; y < layout.composite.height && !on_plots; ++y) on_plots = composer->TimeAt(cx, y);
  ASSERT_TRUE(on_plots);
  EXPECT_GT(*on_plots, t0);
  EXPECT_LT(*on_plots, t1);
}

}  // namespace
}  // namespace zmpkit::viewer
