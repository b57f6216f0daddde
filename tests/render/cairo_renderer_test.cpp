// The cairo renderer: pixels where the data says, sizes, determinism, fonts, errors; and the layout
// pieces behind it (clipping, ranges, legend placement, text).

#include "zmpkit/render/cairo_renderer.h"
#include "render/svg_compact.h"

#include <cairo.h>
#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/axes.h"
#include "render/geometry.h"
#include "render/layout.h"
#include "render/legend.h"
#include "render/text.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/render/image.h"

namespace zmpkit::render {
namespace {

// cairo keeps fonts in process-wide caches and fontconfig keeps its configuration; dropping both
// at the end keeps LeakSanitizer's report (the asan preset fails on leaks) about zmpkit. FcFini is
// looked up in the fontconfig cairo has loaded, so the test needs no link of its own to it.
class CairoCaches final : public ::testing::Environment {
 public:
  void TearDown() override {
    cairo_debug_reset_static_data();
    using Fini = void (*)();
    if (void* fc_fini = ::dlsym(RTLD_DEFAULT, "FcFini")) reinterpret_cast<Fini>(fc_fini)();
  }
};
[[maybe_unused]] ::testing::Environment* const kCairoCaches = ::testing::AddGlobalTestEnvironment(new CairoCaches);

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr ImageFormat kAllFormats[] = {ImageFormat::kPng, ImageFormat::kPdf, ImageFormat::kSvg};

// A fresh directory per test, removed with it.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("zmpkit_render_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Rgb {
  int r, g, b;
};

Rgb PixelAt(const Image& image, int column, int row) {
  const std::size_t i = (static_cast<std::size_t>(row) * image.width + column) * 4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

bool IsRed(Rgb p) { return p.r > 200 && p.g < 70 && p.b < 70; }
bool IsBlue(Rgb p) { return p.b > 200 && p.r < 70 && p.g < 70; }
bool IsDark(Rgb p) { return p.r < 110 && p.g < 110 && p.b < 110; }

LineSeries Line(std::string label, Color color, std::vector<double> x, std::vector<double> y) {
  LineSeries line;
  line.label = std::move(label);
  line.style.color = color;
  line.x = std::move(x);
  line.y = std::move(y);
  return line;
}

// A figure with one of everything, for determinism and fonts.
Figure RichFigure() {
  Figure figure;
  figure.name = "rich";
  figure.title = "Reference ZMP (µ, °, ±)";
  Panel time;
  time.title = "sagittal";
  time.x_label = "time [s]";
  time.y_label = "x [m]";
  LineSeries motion = Line("from motion", {0.8, 0.1, 0.1, 1.0}, {}, {});
  LineSeries sensors = Line("from sensors", {0.1, 0.3, 0.8, 1.0}, {}, {});
  sensors.style.dash_pt = {3.0, 1.5};
  for (int i = 0; i < 3000; ++i) {
    const double t = i * 1e-3;
    motion.x.push_back(t);
    motion.y.push_back(0.05 * std::sin(3.0 * t));
    sensors.x.push_back(t);
    sensors.y.push_back(i > 1000 && i < 1100 ? kNaN : 0.05 * std::sin(3.0 * t + 0.3));
  }
  time.lines = {motion, sensors};
  const Color gray{0.5, 0.5, 0.5, 0.25};
  time.bands = {{0.5, 0.9, gray, "double support"}, {1.9, 2.2, gray, "double support"}};
  time.vertical_lines = {{1.5, {{0, 0, 0, 1}, 0.5, {1.0, 1.0}}, "touchdown"}};
  time.markers = {{"touchdown", Marker::Shape::kTriangle, 1.5, 0.0, 4.0, {0.1, 0.6, 0.1, 1.0}, true}};
  Panel top;
  top.title = "top view";
  top.x_label = "x [m]";
  top.y_label = "y [m]";
  top.equal_aspect = true;
  top.polygons = {{"left sole", {{{0.0, 0.05}}, {{0.2, 0.05}}, {{0.2, 0.13}}, {{0.0, 0.13}}}, {0.2, 0.4, 0.9, 0.3},
                   {{0.2, 0.4, 0.9, 1.0}, 0.6, {}}}};
  top.markers = {{"CoM", Marker::Shape::kCircle, 0.1, 0.0, 4.0, {0, 0, 0, 1}, false},
                 {"cross", Marker::Shape::kCross, 0.15, 0.02, 4.0, {0, 0, 0, 1}, false},
                 {"square", Marker::Shape::kSquare, 0.05, -0.02, 4.0, {0, 0, 1, 1}, true}};
  figure.panels = {time, top};
  figure.notes = {"Savitzky-Golay smoothing, 2nd order, 51 samples; contact threshold 20 N / 10 N",
                  "A long second note that has to be wrapped because it does not fit on one line of a single column"};
  return figure;
}

// A unit panel [0, 1] x [0, 1] with horizontal lines: red at y = 0.5, blue at y = 0.25.
Figure UnitPanelFigure() {
  Figure figure;
  Panel panel;
  panel.x_min = 0.0;
  panel.x_max = 1.0;
  panel.y_min = 0.0;
  panel.y_max = 1.0;
  panel.legend = false;
  panel.lines = {Line("", {1, 0, 0, 1}, {0.0, 1.0}, {0.5, 0.5}), Line("", {0, 0, 1, 1}, {0.0, 1.0}, {0.25, 0.25})};
  figure.panels = {panel};
  return figure;
}

// Where a colour lies in an image: mean row and the extent of its columns.
struct Found {
  int count{0};
  double mean_row{0.0};
  int min_row{1 << 30}, max_row{-1}, min_column{1 << 30}, max_column{-1};
};

template <typename Test>
Found FindPixels(const Image& image, Test test) {
  Found found;
  double rows = 0.0;
  for (int row = 0; row < image.height; ++row) {
    for (int column = 0; column < image.width; ++column) {
      if (!test(PixelAt(image, column, row))) continue;
      ++found.count;
      rows += row;
      found.min_row = std::min(found.min_row, row);
      found.max_row = std::max(found.max_row, row);
      found.min_column = std::min(found.min_column, column);
      found.max_column = std::max(found.max_column, column);
    }
  }
  if (found.count > 0) found.mean_row = rows / found.count;
  return found;
}

// The centre row of the first run of dark pixels met walking down (step +1) or up (step -1) a column.
double DarkRunCentre(const Image& image, int column, int from_row, int step) {
  int row = from_row;
  while (row >= 0 && row < image.height && !IsDark(PixelAt(image, column, row))) row += step;
  const int first = row;
  while (row >= 0 && row < image.height && IsDark(PixelAt(image, column, row))) row += step;
  return 0.5 * (first + row - step);
}

// ---------------------------------------------------------------------------------------------
// Formats and sizes

TEST(CairoRendererTest, ExtensionsRoundTrip) {
  EXPECT_EQ(Extension(ImageFormat::kPng), "png");
  EXPECT_EQ(Extension(ImageFormat::kPdf), "pdf");
  EXPECT_EQ(Extension(ImageFormat::kSvg), "svg");
  for (const ImageFormat format : kAllFormats) EXPECT_EQ(FormatFromExtension(Extension(format)), format);
  EXPECT_EQ(FormatFromExtension(".PDF"), ImageFormat::kPdf);
  EXPECT_FALSE(FormatFromExtension("jpg").has_value());
  EXPECT_FALSE(FormatFromExtension("").has_value());
}

TEST(CairoRendererTest, PngSizeFollowsMillimetresAndDpi) {
  Figure figure = UnitPanelFigure();  // 84 x 70 mm
  const Image at300 = RenderToImage(figure, {});
  EXPECT_EQ(at300.width, 992);   // round(84 / 25.4 * 300) = round(992.13)
  EXPECT_EQ(at300.height, 827);  // round(826.77)
  EXPECT_EQ(at300.rgba.size(), 992u * 827u * 4u);
  RenderOptions options;
  options.dpi = 96.0;
  figure.width_mm = 174.0;
  figure.height_mm = 50.0;
  const Image at96 = RenderToImage(figure, options);
  EXPECT_EQ(at96.width, static_cast<int>(std::lround(174.0 / 25.4 * 96.0)));  // 658
  EXPECT_EQ(at96.height, static_cast<int>(std::lround(50.0 / 25.4 * 96.0)));  // 189

  TempDir dir;
  CollectingSink sink;
  ASSERT_TRUE(RenderFigure(figure, ImageFormat::kPng, dir.path() / "f.png", options, sink));
  const std::optional<Image> read = ReadPng(dir.path() / "f.png");
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->width, at96.width);
  EXPECT_EQ(read->height, at96.height);
  EXPECT_EQ(read->rgba, at96.rgba);  // the file holds exactly the in-memory pixels
}

TEST(CairoRendererTest, VectorPagesAreInPoints) {
  const std::string svg = RenderToBytes(UnitPanelFigure(), ImageFormat::kSvg, {});
  ASSERT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("width=\"238.11"), std::string::npos);  // 84 mm = 238.11 pt
  EXPECT_NE(svg.find("height=\"198.42"), std::string::npos);  // 70 mm
  const std::string pdf = RenderToBytes(UnitPanelFigure(), ImageFormat::kPdf, {});
  ASSERT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 238.11"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Pixels where the data says

TEST(CairoRendererTest, HorizontalLinesLandOnTheirRows) {
  const Image image = RenderToImage(UnitPanelFigure(), {});
  const Found red = FindPixels(image, IsRed);
  const Found blue = FindPixels(image, IsBlue);
  ASSERT_GT(red.count, 500);
  ASSERT_GT(blue.count, 500);
  EXPECT_LE(red.max_row - red.min_row, 6);  // 1 pt at 300 dpi is 4.2 px

  // The plot's frame, found in a column a tenth into the plot (clear of ticks, grid and labels).
  const int column = static_cast<int>(red.min_column + 0.1 * (red.max_column - red.min_column));
  const double top = DarkRunCentre(image, column, 0, +1);
  const double bottom = DarkRunCentre(image, column, image.height - 1, -1);
  ASSERT_GT(bottom - top, 0.5 * image.height);
  EXPECT_NEAR(red.mean_row, top + 0.5 * (bottom - top), 2.0);
  EXPECT_NEAR(blue.mean_row, top + 0.75 * (bottom - top), 2.0);  // y grows upwards

  // The lines span the plot from frame to frame, and no further (clipped).
  const int row = static_cast<int>(std::lround(top + 0.7 * (bottom - top)));  // y = 0.3, between labels
  int left = 0;
  while (left < image.width && !IsDark(PixelAt(image, left, row))) ++left;
  int right = image.width - 1;
  while (right > 0 && !IsDark(PixelAt(image, right, row))) --right;
  EXPECT_NEAR(red.min_column, left, 3.0);
  EXPECT_NEAR(red.max_column, right, 3.0);
}

TEST(CairoRendererTest, NaNBreaksTheLine) {
  Figure figure = UnitPanelFigure();
  LineSeries& red = figure.panels[0].lines[0];
  red.x.clear();
  red.y.clear();
  for (int i = 0; i <= 100; ++i) {
    red.x.push_back(0.01 * i);
    red.y.push_back(i > 40 && i < 60 ? kNaN : 0.5);
  }
  const Image image = RenderToImage(figure, {});
  const Found all = FindPixels(image, IsRed);
  ASSERT_GT(all.count, 0);
  const auto red_in_column = [&](double fraction) {
    const int column = static_cast<int>(all.min_column + fraction * (all.max_column - all.min_column));
    for (int row = all.min_row; row <= all.max_row; ++row) {
      if (IsRed(PixelAt(image, column, row))) return true;
    }
    return false;
  };
  EXPECT_TRUE(red_in_column(0.3));
  EXPECT_FALSE(red_in_column(0.5));  // inside the gap (0.40, 0.60)
  EXPECT_TRUE(red_in_column(0.7));
}

TEST(CairoRendererTest, BandsAndPolygonsAreClippedToThePanel) {
  Figure figure = UnitPanelFigure();
  Panel& panel = figure.panels[0];
  panel.lines.clear();
  panel.bands = {{-5.0, 0.5, {0.0, 0.8, 0.0, 1.0}, ""}};
  // No outline: its stroke would straddle the fill's edge.
  panel.polygons = {
      {"", {{{0.7, 0.7}}, {{5.0, 0.7}}, {{5.0, 5.0}}, {{0.7, 5.0}}}, {1.0, 0.0, 0.0, 1.0}, {{}, 0.0, {}}}};
  const Image image = RenderToImage(figure, {});
  const Found band = FindPixels(image, [](Rgb p) { return p.g > 180 && p.r < 60 && p.b < 60; });
  const Found polygon = FindPixels(image, IsRed);
  ASSERT_GT(band.count, 1000);
  ASSERT_GT(polygon.count, 100);
  // The band fills the left half of the plot, full height; the polygon the top-right corner.
  const double plot_left = band.min_column;
  const double plot_right = polygon.max_column;
  EXPECT_NEAR(band.max_column, plot_left + 0.5 * (plot_right - plot_left), 2.0);
  EXPECT_NEAR(polygon.min_column, plot_left + 0.7 * (plot_right - plot_left), 2.0);
  const double plot_top = polygon.min_row;
  const double plot_bottom = band.max_row;
  EXPECT_NEAR(band.min_row, plot_top, 2.0);
  EXPECT_NEAR(polygon.max_row, plot_bottom - 0.7 * (plot_bottom - plot_top), 2.0);
  // Nothing outside: the band's left edge is the frame, not the page's edge.
  EXPECT_GT(band.min_column, 40);
  EXPECT_LT(polygon.max_column, image.width - 3);
  EXPECT_GT(polygon.min_row, 3);
}

TEST(CairoRendererTest, MarkersAndVerticalLinesAreDrawnWhereTheyAre) {
  Figure figure = UnitPanelFigure();
  Panel& panel = figure.panels[0];
  panel.lines.resize(1);  // red reference at y = 0.5 for the plot's extent
  panel.vertical_lines = {{0.25, {{0, 0, 1, 1}, 1.0, {}}, ""}};
  panel.markers = {{"", Marker::Shape::kSquare, 0.75, 0.25, 8.0, {0.0, 0.8, 0.0, 1.0}, true},
                   {"", Marker::Shape::kCircle, 2.0, 0.25, 8.0, {0.0, 0.8, 0.0, 1.0}, true}};  // outside
  const Image image = RenderToImage(figure, {});
  const Found red = FindPixels(image, IsRed);
  const Found blue = FindPixels(image, IsBlue);
  const Found green = FindPixels(image, [](Rgb p) { return p.g > 180 && p.r < 60 && p.b < 60; });
  ASSERT_GT(blue.count, 0);
  ASSERT_GT(green.count, 0);
  const double left = red.min_column, right = red.max_column;
  EXPECT_NEAR(0.5 * (blue.min_column + blue.max_column), left + 0.25 * (right - left), 2.0);
  EXPECT_LE(blue.max_column - blue.min_column, 6);
  // The square: 8 pt = 33 px a side, centred at x = 0.75; the circle outside the panel is not drawn.
  EXPECT_NEAR(0.5 * (green.min_column + green.max_column), left + 0.75 * (right - left), 2.0);
  EXPECT_NEAR(green.max_column - green.min_column, 8.0 / 72.0 * 300.0, 3.0);
  EXPECT_NEAR(green.max_row - green.min_row, 8.0 / 72.0 * 300.0, 3.0);
}

TEST(CairoRendererTest, FittedRangeShowsAOneSampleSpikeOfALongSeries) {
  Figure figure;
  Panel panel;
  panel.legend = false;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  LineSeries line = Line("", {1, 0, 0, 1}, {}, {});
  for (int i = 0; i < 60'000; ++i) {
    line.x.push_back(i * 1e-3);
    line.y.push_back(std::sin(i * 1e-3) + noise(rng));
  }
  line.y[33'333] = 10.0;
  panel.lines = {line};
  figure.panels = {panel};
  const Image image = RenderToImage(figure, {});
  // The bulk lies below y = 1.3, about 2/3 down the page; only the spike reaches the top third.
  const Found high = FindPixels(image, [&](Rgb p) { return IsRed(p); });
  ASSERT_GT(high.count, 0);
  EXPECT_LT(high.min_row, 0.3 * image.height);
  int spike_pixels = 0;
  for (int row = 0; row < static_cast<int>(0.3 * image.height); ++row) {
    for (int column = 0; column < image.width; ++column) spike_pixels += IsRed(PixelAt(image, column, row));
  }
  EXPECT_GT(spike_pixels, 10);
}

// ---------------------------------------------------------------------------------------------
// Determinism, fonts, size

TEST(CairoRendererTest, SameFigureGivesSameBytesInEveryFormat) {
  const Figure figure = RichFigure();
  Figure other = RichFigure();
  other.title = "another";
  TempDir dir;
  for (const ImageFormat format : kAllFormats) {
    SCOPED_TRACE(std::string(Extension(format)));
    const std::string first = RenderToBytes(figure, format, {});
    ASSERT_FALSE(first.empty());
    (void)RenderToBytes(other, format, {});  // cairo's process-wide counters move on
    EXPECT_EQ(RenderToBytes(figure, format, {}), first);
    CollectingSink sink;
    const fs::path a = dir.path() / ("a." + std::string(Extension(format)));
    const fs::path b = dir.path() / ("b." + std::string(Extension(format)));
    ASSERT_TRUE(RenderFigure(figure, format, a, {}, sink));
    ASSERT_TRUE(RenderFigure(figure, format, b, {}, sink));
    EXPECT_EQ(ReadAll(a), first);
    EXPECT_EQ(ReadAll(b), first);
    EXPECT_EQ(sink.diagnostics().size(), 0u);
  }
  const std::string pdf = RenderToBytes(figure, ImageFormat::kPdf, {});
  EXPECT_NE(pdf.find("20000101000000"), std::string::npos);  // the fixed creation date
}

TEST(CairoRendererTest, PdfEmbedsTrueTypeFontsNotType3) {
  if (std::system("command -v pdffonts > /dev/null 2>&1") != 0) GTEST_SKIP() << "pdffonts is not installed";
  TempDir dir;
  const fs::path path = dir.path() / "fonts.pdf";
  CollectingSink sink;
  ASSERT_TRUE(RenderFigure(RichFigure(), ImageFormat::kPdf, path, {}, sink));
  const std::string command = "pdffonts '" + path.string() + "' 2>&1";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  ASSERT_EQ(::pclose(pipe), 0) << output;
  EXPECT_EQ(output.find("Type 3"), std::string::npos) << output;
  EXPECT_NE(output.find("TrueType"), std::string::npos) << output;
  EXPECT_NE(output.find("DejaVuSans"), std::string::npos) << output;
  EXPECT_NE(output.find("yes yes"), std::string::npos) << output;  // embedded, subset
}

TEST(CairoRendererTest, SvgCarriesGlyphsAsCairoWritesThem) {
  const std::string svg = RenderToBytes(RichFigure(), ImageFormat::kSvg, {});
  EXPECT_NE(svg.find("id=\"glyph"), std::string::npos);
  EXPECT_NE(svg.find("xlink:href=\"#glyph"), std::string::npos);
}

TEST(CairoRendererTest, FourLongSeriesGiveSmallVectorFiles) {
  Figure figure;  // 84 x 70 mm, a single column
  Panel panel;
  panel.x_label = "time [s]";
  panel.y_label = "ZMP [m]";
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int k = 0; k < 4; ++k) {
    LineSeries line = Line("series " + std::to_string(k), {0.2 * k, 0.2, 0.6, 1.0}, {}, {});
    for (int i = 0; i < 60'000; ++i) {
      line.x.push_back(i * 1e-3);
      line.y.push_back(0.1 * std::sin(i * 1e-3 + k) + noise(rng));
    }
    panel.lines.push_back(std::move(line));
  }
  figure.panels = {panel};
  const std::string svg = RenderToBytes(figure, ImageFormat::kSvg, {});
  const std::string pdf = RenderToBytes(figure, ImageFormat::kPdf, {});
  EXPECT_LT(svg.size(), 400'000u);
  EXPECT_LT(pdf.size(), 400'000u);
  // Not small for having left the lines out: each is a path of over a thousand points in the SVG
  // (the plot is about 400 columns wide at kVectorDecimationDpi, up to 4 points a column).
  EXPECT_GT(std::count(svg.begin(), svg.end(), 'L'), 4 * 1000);
}

// ---------------------------------------------------------------------------------------------
// Errors and edge cases

TEST(CairoRendererTest, UnwritablePathReportsAndReturnsFalse) {
  TempDir dir;
  const fs::path blocker = dir.path() / "regular_file";
  std::ofstream(blocker) << "not a directory";
  for (const ImageFormat format : kAllFormats) {
    CollectingSink sink;
    const fs::path path = blocker / ("figure." + std::string(Extension(format)));
    EXPECT_FALSE(RenderFigure(RichFigure(), format, path, {}, sink));
    ASSERT_EQ(sink.error_count(), 1u);
    const std::string text = Format(sink.diagnostics()[0]);
    EXPECT_EQ(text.rfind(path.string() + ": error: cannot write", 0), 0u) << text;
    EXPECT_FALSE(fs::exists(path));
  }
}

TEST(CairoRendererTest, InvalidSizesAreReportedNotDrawn) {
  Figure figure = UnitPanelFigure();
  figure.width_mm = 0.0;
  EXPECT_EQ(RenderToImage(figure, {}).width, 0);
  EXPECT_TRUE(RenderToBytes(figure, ImageFormat::kPdf, {}).empty());
  TempDir dir;
  CollectingSink sink;
  EXPECT_FALSE(RenderFigure(figure, ImageFormat::kSvg, dir.path() / "f.svg", {}, sink));
  ASSERT_EQ(sink.error_count(), 1u);
  EXPECT_NE(sink.diagnostics()[0].message.find("cannot render"), std::string::npos);

  figure.width_mm = 84.0;
  RenderOptions options;
  options.dpi = kNaN;
  EXPECT_FALSE(CheckRenderable(figure, ImageFormat::kPng, options).empty());
  EXPECT_TRUE(CheckRenderable(figure, ImageFormat::kPdf, options).empty());  // dpi is for PNG only
  options.dpi = 300.0;
  figure.width_mm = 5000.0;  // 59 055 px
  EXPECT_FALSE(CheckRenderable(figure, ImageFormat::kPng, options).empty());
  options.font_size_pt = -1.0;
  EXPECT_FALSE(CheckRenderable(UnitPanelFigure(), ImageFormat::kSvg, options).empty());
}

TEST(CairoRendererTest, EmptyFigureRendersAWhitePage) {
  const Figure empty;
  const Image image = RenderToImage(empty, {});
  ASSERT_EQ(image.width, 992);
  EXPECT_TRUE(std::all_of(image.rgba.begin(), image.rgba.end(), [](std::uint8_t v) { return v == 255; }));
  TempDir dir;
  for (const ImageFormat format : kAllFormats) {
    CollectingSink sink;
    EXPECT_TRUE(RenderFigure(empty, format, dir.path() / ("e." + std::string(Extension(format))), {}, sink));
    EXPECT_FALSE(sink.has_errors());
  }
}

TEST(CairoRendererTest, HostileContentStillRenders) {
  Figure figure;
  figure.title = "bad \xff\xfe utf-8 \x01 and a tab\t";
  Panel empty_panel;  // no data at all
  Panel nasty;
  nasty.title = "\xc3";  // a truncated sequence
  nasty.lines = {Line("all NaN", {1, 0, 0, 1}, {kNaN, kNaN}, {kNaN, kNaN}),
                 Line("huge", {0, 1, 0, 1}, {0.0, 1.0, 2.0}, {0.0, 1e300, -1e300}),
                 Line("ragged", {0, 0, 1, 1}, {0.0, 1.0, 2.0}, {1.0})};
  nasty.lines[0].style.dash_pt = {-1.0, 2.0};
  nasty.lines[1].style.width_pt = kNaN;
  nasty.lines[2].style.dash_pt = {0.0, 0.0};
  nasty.bands = {{kNaN, 1.0, {0, 0, 0, 1}, "nan band"}, {2.0, -3.0, {2.0, -1.0, kNaN, 0.5}, "reversed"}};
  nasty.markers = {{"inf", Marker::Shape::kCross, kInf, 0.0, 4.0, {}, true},
                   {"tiny", Marker::Shape::kTriangle, 0.5, 0.5, -3.0, {}, false}};
  nasty.polygons = {{"nan vertex", {{{0.0, 0.0}}, {{kNaN, 1.0}}, {{1.0, 1.0}}}, {0, 0, 1, 0.5}, {}}};
  nasty.vertical_lines = {{kInf, {}, "inf"}, {0.5, {}, "a label that is far too long to fit in the panel at all"}};
  nasty.x_min = 0.0;
  nasty.x_max = 2.0;  // y fitted to the huge values
  figure.panels = {empty_panel, nasty};
  figure.notes = {"", "\n"};
  for (const ImageFormat format : kAllFormats) {
    EXPECT_FALSE(RenderToBytes(figure, format, {}).empty()) << Extension(format);
  }
  EXPECT_GT(RenderToImage(figure, {}).width, 0);
}

// ---------------------------------------------------------------------------------------------
// Images

TEST(ImageTest, PsnrOfIdenticalAndChangedImages) {
  const Image image = RenderToImage(RichFigure(), {});
  EXPECT_EQ(Psnr(image, image), std::numeric_limits<double>::infinity());
  Image changed = image;
  for (std::size_t i = 0; i < changed.rgba.size(); i += 4 * 997) changed.rgba[i] ^= 0x08;
  const double psnr = Psnr(image, changed);
  EXPECT_TRUE(std::isfinite(psnr));
  EXPECT_GT(psnr, 30.0);
  const Image smaller{image.width, image.height - 1,
                      std::vector<std::uint8_t>(4u * image.width * (image.height - 1), 255)};
  EXPECT_TRUE(std::isnan(Psnr(image, smaller)));
  EXPECT_EQ(Psnr(Image{}, Image{}), std::numeric_limits<double>::infinity());
}

TEST(ImageTest, PsnrMatchesItsDefinition) {
  // 10 x 10 pixels, one red value off by 255: MSE = 255^2 / 300, PSNR = 10 log10(300).
  Image a{10, 10, std::vector<std::uint8_t>(400, 0)};
  Image b = a;
  b.rgba[0] = 255;
  EXPECT_NEAR(Psnr(a, b), 10.0 * std::log10(300.0), 1e-12);
  b.rgba[0] = 0;
  b.rgba[3] = 17;  // alpha is ignored
  EXPECT_EQ(Psnr(a, b), std::numeric_limits<double>::infinity());
}

TEST(ImageTest, PngRoundTrip) {
  TempDir dir;
  Image opaque{7, 5, {}};
  Image translucent{7, 5, {}};
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 7 * 5; ++i) {
    for (int c = 0; c < 3; ++c) {
      const auto v = static_cast<std::uint8_t>(byte(rng));
      opaque.rgba.push_back(v);
      translucent.rgba.push_back(v);
    }
    opaque.rgba.push_back(255);
    translucent.rgba.push_back(static_cast<std::uint8_t>(128 + byte(rng) / 2));
  }
  ASSERT_TRUE(WritePng(opaque, dir.path() / "opaque.png"));
  const std::optional<Image> read = ReadPng(dir.path() / "opaque.png");
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->width, 7);
  EXPECT_EQ(read->height, 5);
  EXPECT_EQ(read->rgba, opaque.rgba);

  ASSERT_TRUE(WritePng(translucent, dir.path() / "translucent.png"));
  const std::optional<Image> back = ReadPng(dir.path() / "translucent.png");
  ASSERT_TRUE(back.has_value());
  for (std::size_t i = 0; i < translucent.rgba.size(); ++i) {
    EXPECT_NEAR(back->rgba[i], translucent.rgba[i], 2) << i;  // cairo stores premultiplied values
  }
}

TEST(ImageTest, BadInputsAreRefused) {
  TempDir dir;
  EXPECT_FALSE(ReadPng(dir.path() / "missing.png").has_value());
  std::ofstream(dir.path() / "text.png") << "not a png";
  EXPECT_FALSE(ReadPng(dir.path() / "text.png").has_value());
  EXPECT_FALSE(WritePng(Image{}, dir.path() / "empty.png"));
  EXPECT_FALSE(WritePng(Image{2, 2, std::vector<std::uint8_t>(15, 0)}, dir.path() / "short.png"));
  EXPECT_FALSE(WritePng(Image{1, 1, std::vector<std::uint8_t>(4, 0)}, dir.path() / "no" / "dir.png"));
}

// ---------------------------------------------------------------------------------------------
// Geometry

TEST(GeometryTest, ClipSegmentToRect) {
  const Rect rect{0.0, 0.0, 10.0, 5.0};
  Point a{2.0, 1.0}, b{8.0, 4.0};
  ASSERT_TRUE(ClipSegment(a, b, rect));  // inside: unchanged
  EXPECT_DOUBLE_EQ(a.x, 2.0);
  EXPECT_DOUBLE_EQ(b.y, 4.0);
  a = {-10.0, 2.5};
  b = {20.0, 2.5};
  ASSERT_TRUE(ClipSegment(a, b, rect));  // through: cut at both sides
  EXPECT_DOUBLE_EQ(a.x, 0.0);
  EXPECT_DOUBLE_EQ(b.x, 10.0);
  a = {5.0, 2.5};
  b = {5.0, 25.0};
  ASSERT_TRUE(ClipSegment(a, b, rect));
  EXPECT_DOUBLE_EQ(b.y, 5.0);
  a = {-1.0, -1.0};
  b = {-1.0, 9.0};  // parallel, outside
  EXPECT_FALSE(ClipSegment(a, b, rect));
  a = {-5.0, 4.0};
  b = {1.0, 10.0};  // diagonal past the corner
  EXPECT_FALSE(ClipSegment(a, b, rect));
  a = b = {3.0, 3.0};
  EXPECT_TRUE(ClipSegment(a, b, rect));
}

double Area(const std::vector<Point>& polygon) {
  double twice = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Point& p = polygon[k];
    const Point& q = polygon[(k + 1) % polygon.size()];
    twice += p.x * q.y - q.x * p.y;
  }
  return 0.5 * std::abs(twice);
}

TEST(GeometryTest, ClipPolygonToRect) {
  const std::vector<Point> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_NEAR(Area(ClipPolygon(square, {1.0, 1.0, 2.0, 2.0})), 1.0, 1e-12);
  EXPECT_NEAR(Area(ClipPolygon(square, {-1.0, -1.0, 5.0, 5.0})), 4.0, 1e-12);
  EXPECT_TRUE(ClipPolygon(square, {3.0, 3.0, 1.0, 1.0}).empty());
  const std::vector<Point> triangle{{-10, 0}, {10, 0}, {0, 10}};  // covers the unit square's top
  EXPECT_NEAR(Area(ClipPolygon(triangle, {-1.0, 0.0, 2.0, 1.0})), 2.0, 1e-12);
  EXPECT_TRUE(ClipPolygon({}, {0.0, 0.0, 1.0, 1.0}).empty());
}

// ---------------------------------------------------------------------------------------------
// Ranges

TEST(AxesTest, FittedRangesHaveFivePercentMargins) {
  Panel panel;
  panel.lines = {Line("", {}, {0.0, 5.0, 10.0, kNaN}, {-1.0, 1.0, 0.0, 99.0})};
  const DataRanges fitted = ResolveRanges(panel);
  EXPECT_DOUBLE_EQ(fitted.x.lo, -0.5);
  EXPECT_DOUBLE_EQ(fitted.x.hi, 10.5);
  EXPECT_DOUBLE_EQ(fitted.y.lo, -1.1);  // the NaN-x sample at y = 99 is not data
  EXPECT_DOUBLE_EQ(fitted.y.hi, 1.1);

  panel.x_min = 4.0;
  panel.x_max = 11.0;  // y fitted to what this window shows
  const DataRanges window = ResolveRanges(panel);
  EXPECT_DOUBLE_EQ(window.x.lo, 4.0);
  EXPECT_DOUBLE_EQ(window.y.lo, -0.05);
  EXPECT_DOUBLE_EQ(window.y.hi, 1.05);

  Panel bands_only;
  bands_only.bands = {{2.0, 4.0, {}, ""}};
  bands_only.vertical_lines = {{6.0, {}, ""}};
  const DataRanges from_bands = ResolveRanges(bands_only);
  EXPECT_DOUBLE_EQ(from_bands.x.lo, 1.8);
  EXPECT_DOUBLE_EQ(from_bands.x.hi, 6.2);
  EXPECT_DOUBLE_EQ(from_bands.y.lo, 0.0);  // nothing for y: [0, 1]
  EXPECT_DOUBLE_EQ(from_bands.y.hi, 1.0);
}

TEST(AxesTest, DegenerateDataIsPadded) {
  Panel constant;
  constant.lines = {Line("", {}, {1.0, 2.0}, {9.81, 9.81})};
  const DataRanges c = ResolveRanges(constant);
  EXPECT_NEAR(c.y.lo, 9.81 * 0.95, 1e-12);
  EXPECT_NEAR(c.y.hi, 9.81 * 1.05, 1e-12);
  Panel zero;
  zero.markers = {{"", Marker::Shape::kCircle, 0.0, 0.0, 4.0, {}, true}};
  const DataRanges z = ResolveRanges(zero);
  EXPECT_DOUBLE_EQ(z.x.lo, -1.0);
  EXPECT_DOUBLE_EQ(z.y.hi, 1.0);
  const DataRanges none = ResolveRanges(Panel{});
  EXPECT_DOUBLE_EQ(none.x.lo, 0.0);
  EXPECT_DOUBLE_EQ(none.x.hi, 1.0);
  Panel reversed;
  reversed.x_min = 3.0;
  reversed.x_max = 1.0;  // min >= max: fitted
  reversed.lines = {Line("", {}, {0.0, 2.0}, {0.0, 1.0})};
  EXPECT_DOUBLE_EQ(ResolveRanges(reversed).x.hi, 2.1);
}

TEST(AxesTest, EqualAspectExpandsTheShorterRange) {
  const DataRanges square{{0.0, 1.0}, {0.0, 1.0}};
  const DataRanges wide = EqualAspect(square, 200.0, 100.0);
  EXPECT_DOUBLE_EQ(wide.x.lo, -0.5);
  EXPECT_DOUBLE_EQ(wide.x.hi, 1.5);
  EXPECT_DOUBLE_EQ(wide.y.lo, 0.0);
  const DataRanges tall = EqualAspect({{0.0, 4.0}, {-1.0, 1.0}}, 100.0, 100.0);
  EXPECT_DOUBLE_EQ(tall.x.span(), 4.0);
  EXPECT_DOUBLE_EQ(tall.y.lo, -2.0);
  EXPECT_DOUBLE_EQ(tall.y.hi, 2.0);
  const DataToPage map{{0.0, 0.0, 200.0, 100.0}, wide};
  EXPECT_DOUBLE_EQ(map.X(1.0) - map.X(0.0), map.Y(0.0) - map.Y(1.0));
}

// ---------------------------------------------------------------------------------------------
// Legend

TEST(LegendTest, EntriesAreTheFirstOfEachLabel) {
  Panel panel;
  panel.bands = {{0, 1, {}, "double support"}, {2, 3, {}, "double support"}, {4, 5, {}, ""}};
  panel.lines = {Line("ZMP", {}, {}, {}), Line("", {}, {}, {})};
  panel.markers = {{"touchdown", Marker::Shape::kTriangle, 0, 0, 4, {}, true},
                   {"touchdown", Marker::Shape::kTriangle, 1, 0, 4, {}, true}};
  const std::vector<LegendEntry> entries = LegendEntries(panel);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].label, "double support");
  EXPECT_EQ(entries[0].kind, LegendEntry::Kind::kBand);
  EXPECT_EQ(entries[1].kind, LegendEntry::Kind::kLine);
  EXPECT_EQ(entries[2].kind, LegendEntry::Kind::kMarker);
  panel.legend = false;
  EXPECT_TRUE(LegendEntries(panel).empty());
}

TEST(LegendTest, BoxSizeAndColumns) {
  const LegendMetrics m = LegendMetrics::For(7.0);
  const std::vector<double> widths{30.0, 10.0, 20.0, 5.0, 5.0};
  const LegendBox one = MeasureLegend(widths, 1, m);
  EXPECT_EQ(one.rows, 5);
  EXPECT_DOUBLE_EQ(one.width, 2 * m.padding + m.swatch_width + m.swatch_gap + 30.0);
  EXPECT_DOUBLE_EQ(one.height, 2 * m.padding + 5 * m.row_height);
  const LegendBox four = MeasureLegend(widths, 4, m);  // 2 rows hold 5 in 3 columns
  EXPECT_EQ(four.columns, 3);
  EXPECT_EQ(four.rows, 2);
  ASSERT_EQ(four.column_widths.size(), 3u);
  EXPECT_DOUBLE_EQ(four.column_widths[0], m.swatch_width + m.swatch_gap + 30.0);
  EXPECT_DOUBLE_EQ(four.column_widths[2], m.swatch_width + m.swatch_gap + 5.0);
}

TEST(LegendTest, GoesToTheCornerWithTheFewestMarks) {
  const Rect plot{0.0, 0.0, 200.0, 100.0};
  const LegendMetrics m = LegendMetrics::For(7.0);
  const std::vector<double> widths{40.0, 40.0};
  DrawnMarks marks;
  EXPECT_EQ(PlaceLegend(plot, widths, m, marks).box.left + PlaceLegend(plot, widths, m, marks).box.width,
            plot.right() - m.inset);  // empty: top right
  // Data crowding the top half: the legend goes to the bottom, on the emptier side.
  for (int i = 0; i < 200; ++i) marks.points.push_back({static_cast<double>(i), 10.0 + (i % 30)});
  for (int i = 0; i < 50; ++i) marks.points.push_back({150.0 + i, 90.0});
  const LegendPlacement placed = PlaceLegend(plot, widths, m, marks);
  EXPECT_EQ(CountCovered(placed.box, marks), 0u);
  EXPECT_DOUBLE_EQ(placed.box.left, m.inset);  // bottom left
  EXPECT_DOUBLE_EQ(placed.box.bottom(), plot.bottom() - m.inset);
  // Text under a box weighs more than a few line pieces.
  DrawnMarks text;
  text.texts = {{10.0, 10.0, 20.0, 8.0}};
  text.segments = {{Point{150.0, 0.0}, Point{150.0, 100.0}}};
  EXPECT_EQ(CountCovered({0.0, 0.0, 50.0, 50.0}, text), kTextWeight);
  EXPECT_EQ(CountCovered({140.0, 0.0, 50.0, 50.0}, text), 1u);
}

// ---------------------------------------------------------------------------------------------
// Text and layout

// Every character 0.55 em wide: enough to lay out without a font.
class FixedWidthMeasure final : public TextMeasure {
 public:
  double Width(std::string_view text, double size_pt, bool) const override {
    return 0.55 * size_pt * static_cast<double>(text.size());
  }
};

TEST(TextTest, SanitizeUtf8) {
  EXPECT_EQ(SanitizeUtf8("plain [m/s^2]"), "plain [m/s^2]");
  EXPECT_EQ(SanitizeUtf8("µm, 90°, ±"), "µm, 90°, ±");
  EXPECT_EQ(SanitizeUtf8("a\xff" "b"), "a?b");
  EXPECT_EQ(SanitizeUtf8("cut \xc3"), "cut ?");
  EXPECT_EQ(SanitizeUtf8("\xc0\xaf"), "??");          // overlong '/'
  EXPECT_EQ(SanitizeUtf8("\xed\xa0\x80"), "???");     // a surrogate
  EXPECT_EQ(SanitizeUtf8("tab\tnew\nline"), "tab new line");
}

TEST(TextTest, WrapWordsAtTheWidth) {
  const FixedWidthMeasure measure;  // 10 pt text: 5.5 pt per character
  const std::vector<std::string> lines = WrapWords("aaa bbb ccc dddddddddddd e", 40.0, 10.0, measure);
  EXPECT_EQ(lines, (std::vector<std::string>{"aaa bbb", "ccc", "dddddddddddd", "e"}));
  EXPECT_EQ(WrapWords("", 40.0, 10.0, measure), std::vector<std::string>{""});
  EXPECT_EQ(WrapWords("  two   spaces ", 400.0, 10.0, measure), std::vector<std::string>{"two spaces"});
}

TEST(LayoutTest, PanelsStackAndShareTheWidth) {
  Figure figure = RichFigure();
  figure.height_mm = 100.0;
  Panel third;
  third.y_label = "F [N]";
  third.lines = {Line("", {}, {0.0, 1.0}, {-1500.0, 1500.0})};  // the widest tick labels
  figure.panels.push_back(third);
  const FixedWidthMeasure measure;
  const FigureLayout layout = LayOutFigure(figure, 7.0, 300.0 / 72.0, measure);
  ASSERT_EQ(layout.panels.size(), 3u);
  EXPECT_NEAR(layout.width_pt, 84.0 / 25.4 * 72.0, 1e-9);
  const Rect& first = layout.panels[0].map.plot;
  double widest = 0.0;
  for (const PanelLayout& p : layout.panels) {
    for (const std::string& label : p.y.labels) widest = std::max(widest, measure.Width(label, 7.0, false));
  }
  for (std::size_t i = 0; i < layout.panels.size(); ++i) {
    const PanelLayout& p = layout.panels[i];
    EXPECT_DOUBLE_EQ(p.map.plot.left, first.left) << i;
    EXPECT_DOUBLE_EQ(p.map.plot.width, first.width) << i;
    EXPECT_GE(p.y.ticks.values.size(), 3u) << i;
    EXPECT_LE(p.y.ticks.values.size(), 8u);
    if (i > 0) {
      EXPECT_GT(p.map.plot.top, layout.panels[i - 1].x_label_baseline.y) << i;
    }
  }
  // The left margin holds the widest y tick label ("-1500") and the rotated y label.
  EXPECT_GE(first.left - layout.metrics.gap, widest + layout.metrics.pad);
  EXPECT_LE(first.left, widest + layout.metrics.pad + 2.0 * layout.metrics.gap + 7.0 + 1e-9);
  // The notes come under the last panel and inside the page.
  ASSERT_GE(layout.note_lines.size(), 3u);  // the second note is wrapped
  EXPECT_GT(layout.first_note_baseline, layout.panels.back().x_label_baseline.y);
  EXPECT_LE(layout.first_note_baseline + (layout.note_lines.size() - 1) * layout.note_line_height,
            layout.height_pt - layout.metrics.pad);
  // The equal-aspect panel draws one metre as long across as up.
  const DataToPage& top = layout.panels[1].map;
  EXPECT_NEAR(top.X(1.0) - top.X(0.0), top.Y(0.0) - top.Y(1.0), 1e-9);
}

TEST(LayoutTest, FittedRangeMakesRoomForTheLegend) {
  Figure figure;
  figure.height_mm = 80.0;
  Panel panel;
  LineSeries a = Line("first series", {1, 0, 0, 1}, {}, {});
  LineSeries b = Line("second series", {0, 0, 1, 1}, {}, {});
  for (int i = 0; i <= 400; ++i) {  // fills the whole plot: no corner is free
    a.x.push_back(i * 0.01);
    a.y.push_back(std::sin(i * 0.05));
    b.x.push_back(i * 0.01);
    b.y.push_back(std::cos(i * 0.05));
  }
  panel.lines = {a, b};
  figure.panels = {panel};
  const FixedWidthMeasure measure;
  const PanelLayout fitted = LayOutFigure(figure, 7.0, 300.0 / 72.0, measure).panels[0];
  const DataRanges plain = ResolveRanges(panel);
  EXPECT_GT(fitted.map.ranges.y.hi, plain.y.hi + 0.05);  // grown above the 5 % margin
  EXPECT_DOUBLE_EQ(fitted.map.ranges.y.lo, plain.y.lo);
  for (const auto& line : fitted.lines) {
    for (const Point& p : line) {
      if (std::isfinite(p.y)) {
        EXPECT_GT(p.y, fitted.legend.box.bottom());
      }
    }
  }
  // A given range is the figure's decision: kept, legend over the data.
  figure.panels[0].y_min = -1.0;
  figure.panels[0].y_max = 1.0;
  const PanelLayout given = LayOutFigure(figure, 7.0, 300.0 / 72.0, measure).panels[0];
  EXPECT_DOUBLE_EQ(given.map.ranges.y.hi, 1.0);
}

}  // namespace
}  // namespace zmpkit::render

namespace zmpkit::render {
namespace {

TEST(RoundSvgPathNumbersTest, RoundsOnlyNumbersInsidePathData) {
  const std::string svg =
      R"(<svg width="84.5pt"><path d="M 12.340000 -0.004 L 3.141592 100 Z" stroke-width="0.123456"/>)"
      R"(<path d="M1.005,2.999"/></svg>)";
  EXPECT_EQ(RoundSvgPathNumbers(svg, 2),
            R"(<svg width="84.5pt"><path d="M 12.34 0 L 3.14 100 Z" stroke-width="0.123456"/>)"
            R"(<path d="M1,3"/></svg>)");
  EXPECT_EQ(RoundSvgPathNumbers("no paths", 2), "no paths");
  EXPECT_EQ(RoundSvgPathNumbers(R"(<path d="M 1.5 2.25)", 1), R"(<path d="M 1.5 2.25)");  // unterminated: kept
}

}  // namespace
}  // namespace zmpkit::render
