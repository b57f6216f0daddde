// Fig.1 through the figure path: the 3-D image placed on a Figure and written as PNG, PDF and SVG,
// its resolution following the output's, its CSV the link origins, its notes, and the times it
// must refuse.
#include "zmpkit/render/robot_figure.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "render3d_test_support.h"
#include "zmpkit/render/cairo_renderer.h"

namespace zmpkit::render {
namespace {

std::optional<FigureWithData> Fig1(const RobotFigureOptions& options, double dpi, std::string& reason) {
  return BuildRobotModelFigure(testing3d::WalkBuilder(), testing3d::Walk().analysis, options, RenderOptions{}, dpi,
                               reason);
}

TEST(RobotFigure, RendersInEveryFormat) {
  std::string reason;
  RenderOptions png;
  png.dpi = 100.0;
  const std::optional<FigureWithData> fig = Fig1({}, RobotFigureImageDpi(ImageFormat::kPng, png), reason);
  ASSERT_TRUE(fig) << reason;
  EXPECT_EQ(fig->figure.name, "fig1_robot_model");
  ASSERT_TRUE(fig->figure.image);
  EXPECT_TRUE(fig->figure.panels.empty());

  // The 3-D image fills the image area at the PNG's resolution: one image pixel per page pixel.
  const std::optional<PageArea> area = ImageArea(fig->figure, png);
  ASSERT_TRUE(area);
  EXPECT_NEAR(fig->figure.image->width, area->width_mm / 25.4 * 100.0, 0.5);
  EXPECT_NEAR(fig->figure.image->height, area->height_mm / 25.4 * 100.0, 0.5);

  const Image page = RenderToImage(fig->figure, png);
  ASSERT_GT(page.width, 0);
  EXPECT_EQ(page.width, static_cast<int>(std::lround(84.0 / 25.4 * 100.0)));
  // The page shows the 3-D image: the middle of the image area is the scene, not the white page.
  const int cx = static_cast<int>((area->left_mm + 0.5 * area->width_mm) / 25.4 * 100.0);
  const int cy = static_cast<int>((area->top_mm + 0.5 * area->height_mm) / 25.4 * 100.0);
  const std::uint8_t* p = page.rgba.data() + 4 * (static_cast<std::size_t>(cy) * page.width + cx);
  const std::uint8_t* q = fig->figure.image->rgba.data() +
                          4 * (static_cast<std::size_t>(fig->figure.image->height / 2) * fig->figure.image->width +
                               fig->figure.image->width / 2);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], q[c], 24) << "channel " << c;

  const std::string png_bytes = RenderToBytes(fig->figure, ImageFormat::kPng, png);
  EXPECT_EQ(png_bytes.substr(1, 3), "PNG");
  // PDF and SVG embed the pixels (drawn at 300 dpi for them).
  std::optional<FigureWithData> vector_fig = Fig1({}, RobotFigureImageDpi(ImageFormat::kPdf, png), reason);
  ASSERT_TRUE(vector_fig) << reason;
  EXPECT_NEAR(vector_fig->figure.image->width, area->width_mm / 25.4 * kVectorImageDpi, 0.5);
  const std::string pdf = RenderToBytes(vector_fig->figure, ImageFormat::kPdf, png);
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  EXPECT_NE(pdf.find("/Subtype /Image"), std::string::npos);
  const std::string svg = RenderToBytes(vector_fig->figure, ImageFormat::kSvg, png);
  EXPECT_NE(svg.find("<image"), std::string::npos);
  EXPECT_NE(svg.find("data:image/png;base64"), std::string::npos);
  // Deterministic, like the rest of the set.
  EXPECT_EQ(RenderToBytes(vector_fig->figure, ImageFormat::kPdf, png), pdf);
}

TEST(RobotFigure, ItsCsvIsTheLinkOriginsAtItsTime) {
  std::string reason;
  RobotFigureOptions options;
  const RobotSceneBuilder& builder = testing3d::WalkBuilder();
  options.t = 0.5 * (builder.StartTime() + builder.EndTime());
  options.preset = CameraPreset::kSide;
  const std::optional<FigureWithData> fig = Fig1(options, 50.0, reason);
  ASSERT_TRUE(fig) << reason;
  const std::vector<std::string> header = {"link [#]", "t [s]", "p_WL.x [m]", "p_WL.y [m]", "p_WL.z [m]"};
  EXPECT_EQ(fig->csv_header, header);
  const std::vector<Eigen::Vector3d> origins = builder.LinkOrigins(options.t);
  ASSERT_EQ(fig->csv_columns[0].size(), builder.model().links.size());
  for (std::size_t i = 0; i < origins.size(); ++i) {
    EXPECT_EQ(fig->csv_columns[0][i], static_cast<double>(i));
    EXPECT_EQ(fig->csv_columns[1][i], options.t);
    for (std::size_t axis = 0; axis < 3; ++axis) EXPECT_EQ(fig->csv_columns[2 + axis][i], origins[i](static_cast<Eigen::Index>(axis)));
  }
  // The feet are on the floor and the base above them.
  const int waist = builder.model().FindLink("WAIST");
  ASSERT_GE(waist, 0);
  EXPECT_GT(fig->csv_columns[4][static_cast<std::size_t>(waist)], 0.5);
  // The notes say the trial, the time and the camera.
  const std::string notes = fmt::format("{}", fmt::join(fig->figure.notes, "\n"));
  EXPECT_NE(notes.find("walk4-stabilized"), std::string::npos) << notes;
  EXPECT_NE(notes.find(fmt::format("t = {:.3f} s", options.t)), std::string::npos) << notes;
  EXPECT_NE(notes.find("camera side"), std::string::npos) << notes;
  EXPECT_NE(notes.find("mm per N"), std::string::npos) << notes;
}

TEST(RobotFigure, RefusesTimesOutsideTheTrialAndBadResolutions) {
  std::string reason;
  RobotFigureOptions options;
  options.t = testing3d::WalkBuilder().EndTime() + 1.0;
  EXPECT_FALSE(Fig1(options, 100.0, reason));
  EXPECT_NE(reason.find("outside the trial"), std::string::npos) << reason;
  options.t = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(Fig1(options, 100.0, reason));
  options.t = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Fig1(options, 0.0, reason));
  EXPECT_FALSE(Fig1(options, -3.0, reason));
  // So large an image that the renderer refuses it: a reason, not a crash.
  EXPECT_FALSE(Fig1(options, 1e5, reason));
  EXPECT_NE(reason.find("3-D renderer"), std::string::npos) << reason;
}

}  // namespace
}  // namespace zmpkit::render
