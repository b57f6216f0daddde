// Golden images of the figure set of samples/trials/walk4-stabilized: every figure BuildFigureSet
// makes, rendered to PNG at 100 dpi, against tests/data/golden/<figure>.png by PSNR and SSIM
// computed through OpenCV (render/image_compare.h).
//
// Tolerances: PSNR >= 40 dB and SSIM >= 0.99, both required. On one machine the renderer is
// deterministic and a figure matches its golden exactly (PSNR ~361 dB in OpenCV, SSIM 1); the
// tolerance is for another machine's cairo, pixman, FreeType or libm drawing antialiased edges a
// little differently. Measured here on the figures with their ranges fixed (the tests below keep
// these true): every line of a figure moved by 1/20 px gives 45-53 dB (1/10 px: 39-47 dB), while one
// series moved by 3 px gives 26-38 dB and one series in another colour 38.9 dB. PSNR is the sharper
// of the two here: a thin line is little of a mostly white page, so SSIM stays above 0.99
// (0.995-0.997) for the 3 px move in fig3, fig4 and fig7; SSIM guards against changes of structure PSNR averages away
// (a blur, a pattern).
//
// Regenerate the goldens after a deliberate change of what the figures show:
//   ZMPKIT_UPDATE_GOLDENS=1 build/release/tests/golden_test
// (writes tests/data/golden/*.png; look at every changed PNG before committing it). A failing
// comparison writes the rendering and a picture of where it differs into the build tree,
// <build>/tests/golden_failures/<figure>.actual.png and <figure>.diff.png, and names them.

#include <cairo.h>
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "render/image_compare.h"
#include "render/layout.h"
#include "render/painter.h"
#include "support/test_paths.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/render/cairo_renderer.h"
#include "zmpkit/render/figures.h"
#include "zmpkit/render/robot_figure.h"

namespace zmpkit::render {
namespace {

namespace fs = std::filesystem;

// cairo's and fontconfig's process-wide caches dropped at the end, so LeakSanitizer (the asan
// preset) reports on zmpkit only; FcFini is looked up in the fontconfig cairo has loaded.
class CairoCaches final : public ::testing::Environment {
 public:
  void TearDown() override {
    cairo_debug_reset_static_data();
    using Fini = void (*)();
    if (void* fc_fini = ::dlsym(RTLD_DEFAULT, "FcFini")) reinterpret_cast<Fini>(fc_fini)();
  }
};
[[maybe_unused]] ::testing::Environment* const kCairoCaches = ::testing::AddGlobalTestEnvironment(new CairoCaches);

constexpr double kGoldenDpi = 100.0;   // small files; the lines and text still several pixels apart
constexpr double kMinPsnrDb = 40.0;    // an RMS difference of 2.6 levels over the whole figure
constexpr double kMinSsim = 0.99;

// Every figure of the set, in its order (figures.h); walk4-stabilized has foot sensors and a plan,
// so none is skipped.
const std::vector<std::string> kFigureNames = {"fig3_reference_zmp", "fig4_pseudo_zmp", "fig6_actual_zmp",
                                               "fig7_reference_vs_actual", "top_view", "stability_margin",
                                               "foot_forces", "zmp_error"};

bool UpdatingGoldens() {
  const char* value = std::getenv("ZMPKIT_UPDATE_GOLDENS");
  return value != nullptr && std::string(value) == "1";
}

fs::path GoldenPath(const std::string& name) { return testing::TestData("golden/" + name + ".png"); }

struct Walk {
  Trial trial;
  ZmpAnalysis analysis;
};

const Walk& WalkTrial() {
  static const Walk walk = [] {
    CollectingSink sink;
    std::optional<ImportedTrial> imported = ImportTrial(testing::Samples("trials/walk4-stabilized"), {}, sink);
    if (!imported) throw std::runtime_error("cannot import walk4-stabilized");
    std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, "walk4-stabilized");
    if (!analysis) throw std::runtime_error("cannot analyse walk4-stabilized");
    return Walk{std::move(imported->trial), std::move(*analysis)};
  }();
  return walk;
}

const FigureSet& WalkFigures() {
  static const FigureSet set = BuildFigureSet(WalkTrial().analysis, FigureSetOptions{});
  return set;
}

const Figure& WalkFigure(const std::string& name) {
  for (const FigureWithData& f : WalkFigures().figures) {
    if (f.figure.name == name) return f.figure;
  }
  throw std::runtime_error("the figure set has no " + name);
}

RenderOptions GoldenOptions() {
  RenderOptions options;
  options.dpi = kGoldenDpi;
  return options;
}

struct Similarity {
  double psnr_db{0.0}, ssim{0.0};
  bool WithinTolerance() const { return psnr_db >= kMinPsnrDb && ssim >= kMinSsim; }
};

Similarity Compare(const Image& expected, const Image& actual) {
  return {testing::PsnrCv(expected, actual), testing::Ssim(expected, actual)};
}

// Passes when `actual` is within tolerance of the golden `name`; otherwise writes the actual image
// and the difference picture into the build tree and says where.
::testing::AssertionResult MatchesGolden(const std::string& name, const Image& actual) {
  const std::optional<Image> golden = ReadPng(GoldenPath(name));
  if (!golden) {
    return ::testing::AssertionFailure() << GoldenPath(name).string() << " cannot be read; make it with "
                                         << "ZMPKIT_UPDATE_GOLDENS=1 (see the top of tests/render/golden_test.cpp)";
  }
  const fs::path failures = ZMPKIT_GOLDEN_FAILURE_DIR;
  const fs::path actual_path = failures / (name + ".actual.png");
  const fs::path diff_path = failures / (name + ".diff.png");
  const auto keep = [&](const std::string& why) {
    std::error_code ignored;
    fs::create_directories(failures, ignored);
    WritePng(actual, actual_path);
    const Image diff = testing::DifferenceImage(*golden, actual);
    if (!diff.rgba.empty()) WritePng(diff, diff_path);
    const std::string where = diff.rgba.empty() ? std::string() : ", where it differs: " + diff_path.string();
    return ::testing::AssertionFailure() << name << ": " << why << "; the rendering is " << actual_path.string()
                                         << where << "; the golden is " << GoldenPath(name).string();
  };
  if (golden->width != actual.width || golden->height != actual.height) {
    return keep(fmt::format("{}x{} px, the golden is {}x{} px", actual.width, actual.height, golden->width,
                            golden->height));
  }
  const Similarity s = Compare(*golden, actual);
  if (!s.WithinTolerance()) {
    return keep(fmt::format("PSNR {:.2f} dB (>= {} wanted), SSIM {:.5f} (>= {} wanted)", s.psnr_db, kMinPsnrDb,
                            s.ssim, kMinSsim));
  }
  // A pass leaves nothing behind from an earlier failure to mislead.
  std::error_code ignored;
  fs::remove(actual_path, ignored);
  fs::remove(diff_path, ignored);
  return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------------------------------------
// The goldens

class GoldenFigureTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenFigureTest, MatchesItsGolden) {
  const std::string& name = GetParam();
  const Image actual = RenderToImage(WalkFigure(name), GoldenOptions());
  ASSERT_FALSE(actual.rgba.empty()) << name << " did not render";
  if (UpdatingGoldens()) {
    ASSERT_TRUE(WritePng(actual, GoldenPath(name))) << "cannot write " << GoldenPath(name);
    std::cout << "updated " << GoldenPath(name).string() << "\n";
    return;
  }
  EXPECT_TRUE(MatchesGolden(name, actual));
}

std::string FigureName(const ::testing::TestParamInfo<std::string>& param) { return param.param; }

// Fig.1, the robot in 3-D (OSMesa's llvmpipe rasterises in software, so its pixels are as fixed on
// one machine as cairo's), drawn as `zmpkit figures` draws it, at the goldens' resolution.
TEST(GoldenRobotFigureTest, MatchesItsGolden) {
  CollectingSink sink;
  const std::optional<RobotSceneBuilder> builder =
      RobotSceneBuilder::Create(WalkTrial().trial, WalkTrial().analysis, sink, "walk4-stabilized");
  ASSERT_TRUE(builder);
  std::string reason;
  const std::optional<FigureWithData> figure =
      BuildRobotModelFigure(*builder, WalkTrial().analysis, {}, GoldenOptions(), kGoldenDpi, reason);
  ASSERT_TRUE(figure) << reason;
  const Image actual = RenderToImage(figure->figure, GoldenOptions());
  ASSERT_FALSE(actual.rgba.empty());
  if (UpdatingGoldens()) {
    ASSERT_TRUE(WritePng(actual, GoldenPath(kFig1Name)));
    std::cout << "updated " << GoldenPath(kFig1Name).string() << "\n";
    return;
  }
  EXPECT_TRUE(MatchesGolden(kFig1Name, actual));
}

INSTANTIATE_TEST_SUITE_P(WalkFourStabilized, GoldenFigureTest, ::testing::ValuesIn(kFigureNames), FigureName);

TEST(GoldenSetTest, EveryFigureOfTheSetHasAGoldenAndNoGoldenIsStale) {
  std::set<std::string> built;
  for (const FigureWithData& f : WalkFigures().figures) built.insert(f.figure.name);
  EXPECT_TRUE(WalkFigures().skipped.empty()) << WalkFigures().skipped.front();
  EXPECT_EQ(built, std::set<std::string>(kFigureNames.begin(), kFigureNames.end()))
      << "a figure was added to or dropped from the set: update kFigureNames and the goldens";
  if (UpdatingGoldens()) return;  // the goldens are being written
  std::set<std::string> goldens;
  for (const fs::directory_entry& entry : fs::directory_iterator(testing::TestData("golden"))) {
    if (entry.path().extension() == ".png") goldens.insert(entry.path().stem().string());
  }
  built.insert(kFig1Name);  // drawn beside the set, from the trial's model (GoldenRobotFigureTest)
  EXPECT_EQ(goldens, built) << "tests/data/golden holds a PNG for each figure of the set and Fig.1, and nothing else";
}

// ---------------------------------------------------------------------------------------------
// The comparison can fail, and tolerates what it should

// The layout the renderer computes for `figure` at the golden dpi (the same steps as PaintRaster).
FigureLayout GoldenLayout(const Figure& figure) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  cairo_font_options_t* font_options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(font_options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(font_options, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr, font_options);
  cairo_font_options_destroy(font_options);
  const RenderOptions options = GoldenOptions();
  const CairoTextMeasure measure(cr, options.font_family);
  FigureLayout layout = LayOutFigure(figure, options.font_size_pt, options.dpi / 72.0, measure);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return layout;
}

// `figure` with every panel's ranges given as the renderer fitted them at the golden dpi, so that
// moving one line moves that line only (a fitted range would follow it). The tests that move lines
// compare against this figure drawn, not against the golden: with given ranges the layout makes no
// room for a legend (LayOutFigure), so fig7's legend, for one, sits elsewhere.
Figure WithRangesFixed(const Figure& figure) {
  const FigureLayout layout = GoldenLayout(figure);
  Figure fixed = figure;
  for (std::size_t p = 0; p < fixed.panels.size(); ++p) {
    const DataRanges& r = layout.panels[p].map.ranges;
    fixed.panels[p].x_min = r.x.lo;
    fixed.panels[p].x_max = r.x.hi;
    fixed.panels[p].y_min = r.y.lo;
    fixed.panels[p].y_max = r.y.hi;
    fixed.panels[p].y_range_may_grow = false;  // fixed means fixed: no second legend headroom
  }
  return fixed;
}

// Data units per pixel along y in panel `panel` of `figure` at the golden dpi.
double DataPerPixelY(const Figure& figure, std::size_t panel) {
  const FigureLayout layout = GoldenLayout(figure);
  const DataToPage& map = layout.panels.at(panel).map;
  return map.ranges.y.span() / (map.plot.height * kGoldenDpi / 72.0);
}

// `figure` (ranges fixed) with the lines of panel `panel` for which `pick(line)` holds moved up by
// `pixels`.
template <typename Pick>
Figure Moved(const Figure& figure, std::size_t panel, double pixels, Pick pick) {
  Figure moved = figure;
  const double dy = pixels * DataPerPixelY(figure, panel);
  for (LineSeries& line : moved.panels.at(panel).lines) {
    if (!pick(line)) continue;
    for (double& y : line.y) y += dy;
  }
  return moved;
}

std::optional<Image> Golden(const std::string& name) { return ReadPng(GoldenPath(name)); }

// Lines of one series: the same colour (its opacity aside) and dashes. The top view draws each
// trace as pieces of fading history; a time plot draws a series as one line per panel.
bool SameSeries(const LineSeries& a, const LineSeries& b) {
  return a.style.color.r == b.style.color.r && a.style.color.g == b.style.color.g &&
         a.style.color.b == b.style.color.b && a.style.dash_pt == b.style.dash_pt;
}

// Each figure with its ranges fixed, drawn, and drawn again with the first series of its first panel
// (or every line of every panel) moved up by `pixels`.
template <typename Check>
void ForEachFigureMoved(double pixels, bool every_line, Check check) {
  for (const std::string& name : kFigureNames) {
    const Figure reference = WithRangesFixed(WalkFigure(name));
    ASSERT_FALSE(reference.panels.empty() || reference.panels[0].lines.empty()) << name;
    Figure moved = reference;
    if (every_line) {
      for (std::size_t p = 0; p < moved.panels.size(); ++p) {
        moved = Moved(moved, p, pixels, [](const LineSeries&) { return true; });
      }
    } else {
      const LineSeries first = reference.panels[0].lines[0];
      moved = Moved(moved, 0, pixels, [&](const LineSeries& line) { return SameSeries(line, first); });
    }
    check(name, Compare(RenderToImage(reference, GoldenOptions()), RenderToImage(moved, GoldenOptions())));
  }
}

TEST(GoldenComparisonTest, OneSeriesMovedByThreePixelsFailsInEveryFigure) {
  // Measured: 26-38 dB, SSIM 0.969-0.997 (SSIM alone would let fig3, fig4 and fig7 through: a thin
  // line is little of a mostly white page; PSNR is the sharper test here). Not caught alone:
  // one piece of the top view's fading history (45 dB for the oldest, 20 % opaque; 43 dB for the
  // newest): the whole trace is its line.
  ForEachFigureMoved(3.0, false, [](const std::string& name, const Similarity& s) {
    EXPECT_FALSE(s.WithinTolerance()) << name << ": PSNR " << s.psnr_db << " dB, SSIM " << s.ssim;
    EXPECT_LT(s.psnr_db, 38.5) << name;
  });
}

TEST(GoldenComparisonTest, EveryLineMovedByATwentiethOfAPixelIsWithinTolerance) {
  // What the tolerance lets through: antialiasing changed along every line of the figure, as
  // another machine's rasterizer could. Measured: 45-53 dB, SSIM >= 0.9994. (A tenth of a pixel
  // gives 39-47 dB: the tolerance is not loose.)
  ForEachFigureMoved(0.05, true, [](const std::string& name, const Similarity& s) {
    EXPECT_TRUE(s.WithinTolerance()) << name << ": PSNR " << s.psnr_db << " dB, SSIM " << s.ssim;
    EXPECT_LT(s.psnr_db, 100.0) << name << ": the move changed no pixel, so this shows nothing";
  });
}

TEST(GoldenComparisonTest, OneSeriesInAnotherColourFails) {
  if (UpdatingGoldens()) GTEST_SKIP() << "updating the goldens";
  const std::string name = "fig7_reference_vs_actual";
  const std::optional<Image> golden = Golden(name);
  ASSERT_TRUE(golden) << GoldenPath(name);
  Figure recoloured = WalkFigure(name);
  ASSERT_FALSE(recoloured.panels.empty());
  ASSERT_FALSE(recoloured.panels[0].lines.empty());
  // One series (zmp_eq4, in both panels, legend swatch included) in another hue: a palette slip.
  const std::string label = recoloured.panels[0].lines[0].label;
  for (Panel& panel : recoloured.panels) {
    for (LineSeries& line : panel.lines) {
      if (line.label == label) line.style.color = Color{0.8, 0.2, 0.6, line.style.color.a};
    }
  }
  const Similarity s = Compare(*golden, RenderToImage(recoloured, GoldenOptions()));
  // Measured: 38.9 dB, SSIM 0.9988.
  EXPECT_FALSE(s.WithinTolerance()) << "PSNR " << s.psnr_db << " dB, SSIM " << s.ssim;
}

TEST(GoldenComparisonTest, FailureLeavesTheRenderingAndTheDifferenceInTheBuildTree) {
  if (UpdatingGoldens()) GTEST_SKIP() << "updating the goldens";
  const std::string name = "zmp_error";
  ASSERT_TRUE(Golden(name)) << GoldenPath(name);
  Figure changed = WalkFigure(name);
  changed.title = "a different title";
  const ::testing::AssertionResult result = MatchesGolden(name, RenderToImage(changed, GoldenOptions()));
  ASSERT_FALSE(result);
  const fs::path failures = ZMPKIT_GOLDEN_FAILURE_DIR;
  const std::string message = result.message();
  EXPECT_NE(message.find((failures / (name + ".actual.png")).string()), std::string::npos) << message;
  EXPECT_NE(message.find((failures / (name + ".diff.png")).string()), std::string::npos) << message;
  const std::optional<Image> actual = ReadPng(failures / (name + ".actual.png"));
  const std::optional<Image> diff = ReadPng(failures / (name + ".diff.png"));
  ASSERT_TRUE(actual && diff);
  EXPECT_EQ(diff->width, actual->width);
  // The title row is red in the difference picture; the panels below are not.
  const auto red_pixels_in_rows = [&](int first, int last) {
    int count = 0;
    for (int row = first; row < last; ++row) {
      for (int column = 0; column < diff->width; ++column) {
        const std::size_t i = (static_cast<std::size_t>(row) * diff->width + column) * 4;
        if (diff->rgba[i] == 255 && diff->rgba[i + 1] < 128) ++count;
      }
    }
    return count;
  };
  EXPECT_GT(red_pixels_in_rows(0, diff->height / 10), 20);
  EXPECT_EQ(red_pixels_in_rows(diff->height / 4, diff->height), 0);
  // Matching again clears them.
  ASSERT_TRUE(MatchesGolden(name, RenderToImage(WalkFigure(name), GoldenOptions())));
  EXPECT_FALSE(fs::exists(failures / (name + ".actual.png")));
  EXPECT_FALSE(fs::exists(failures / (name + ".diff.png")));
}

// ---------------------------------------------------------------------------------------------
// The measures themselves

Image Uniform(int width, int height, std::uint8_t level) {
  Image image{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4, level)};
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

TEST(ImageCompareTest, SsimOfUniformImagesHasItsClosedForm) {
  // No variance: SSIM is the luminance term alone, (2ab + C1) / (a^2 + b^2 + C1), at every pixel.
  const double c1 = (0.01 * 255.0) * (0.01 * 255.0);
  const double a = 100.0, b = 120.0;
  EXPECT_NEAR(testing::Ssim(Uniform(32, 24, 100), Uniform(32, 24, 120)), (2 * a * b + c1) / (a * a + b * b + c1),
              1e-9);
  EXPECT_DOUBLE_EQ(testing::Ssim(Uniform(32, 24, 7), Uniform(32, 24, 7)), 1.0);
}

TEST(ImageCompareTest, PsnrAgreesWithTheRenderersOwn) {
  Image a = Uniform(40, 30, 200), b = a;
  for (std::size_t i = 0; i < b.rgba.size(); i += 4 * 7) b.rgba[i + 1] = 40;  // every 7th pixel's green
  EXPECT_NEAR(testing::PsnrCv(a, b), Psnr(a, b), 1e-9);
  EXPECT_GT(testing::PsnrCv(a, a), 300.0);  // OpenCV: 20 log10(255 / DBL_EPSILON)
}

TEST(ImageCompareTest, StructureCountsBeyondTheMeanLevel) {
  // A checkerboard against a grey of its mean: PSNR is poor and SSIM near zero (no shared structure).
  Image checker = Uniform(32, 32, 0), grey = Uniform(32, 32, 128);
  for (int row = 0; row < 32; ++row) {
    for (int column = 0; column < 32; ++column) {
      const std::uint8_t v = (row + column) % 2 == 0 ? 0 : 255;
      for (int c = 0; c < 3; ++c) checker.rgba[(static_cast<std::size_t>(row) * 32 + column) * 4 + c] = v;
    }
  }
  EXPECT_LT(testing::Ssim(checker, grey), 0.05);
  EXPECT_LT(testing::PsnrCv(checker, grey), 10.0);
}

TEST(ImageCompareTest, MismatchedOrTinyImagesAreNaN) {
  EXPECT_TRUE(std::isnan(testing::Ssim(Uniform(32, 24, 1), Uniform(24, 32, 1))));
  EXPECT_TRUE(std::isnan(testing::PsnrCv(Uniform(32, 24, 1), Uniform(24, 32, 1))));
  EXPECT_TRUE(std::isnan(testing::Ssim(Uniform(8, 8, 1), Uniform(8, 8, 1))));  // smaller than the window
  EXPECT_TRUE(testing::DifferenceImage(Uniform(4, 4, 1), Uniform(4, 5, 1)).rgba.empty());
}

}  // namespace
}  // namespace zmpkit::render
