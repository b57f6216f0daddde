#include "render/video_canvas.h"

#include <algorithm>
#include <bit>
#include <optional>
#include <vector>

#include <cairo.h>
#include <fmt/format.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "render/cairo_image.h"
#include "render/draw_figure.h"
#include "render/painter.h"
#include "render/video_robot.h"
#include "zmpkit/render/frame_scenes.h"

namespace zmpkit::render {
namespace {

// cairo's ARGB32 words are B, G, R, A in memory on a little-endian machine: what OpenCV's BGRA
// copy below writes. A big-endian port would copy as ARGB instead.
static_assert(std::endian::native == std::endian::little, "the 3-D copy assumes little-endian ARGB32");

// Video text is set larger than a journal's 7 pt: a frame is watched, not printed.
constexpr double kVideoFontPt = 9.0;

// The resolution a region's figure is drawn at: text of about a fortieth of the region's height,
// never below 90 dpi (11 px text).
double RegionDpi(int height_px) { return std::clamp(height_px / 5.0, 90.0, 200.0); }

enum class RegionKind { kRobot, kTopView, kPlots };

struct Region {
  RegionKind kind;
  int x, y, width, height;
};

// What a 2-D region's frames show: the video's span and settings at the region's size.
FrameSceneOptions SceneOptions(const Region& where, const VideoOptions& options) {
  FrameSceneOptions scene;
  scene.width_px = where.width;
  scene.height_px = where.height;
  scene.dpi = RegionDpi(where.height);
  scene.t_begin = options.t_begin;
  scene.t_end = options.t_end;
  scene.history_s = options.history_s;
  scene.plot_span_s = options.plot_span_s;
  scene.time_in_title = options.layout != VideoLayout::kComposite;  // the robot's corner shows it
  return scene;
}

std::vector<Region> Regions(VideoLayout layout, int width, int height) {
  const int left = width / 2, right = width - left, top = height / 2, bottom = height - top;
  switch (layout) {
    case VideoLayout::kRobot:
      return {{RegionKind::kRobot, 0, 0, width, height}};
    case VideoLayout::kTopView:
      return {{RegionKind::kTopView, 0, 0, width, height}};
    case VideoLayout::kPlots:
      return {{RegionKind::kPlots, 0, 0, width, height}};
    case VideoLayout::kComposite:
      return {{RegionKind::kRobot, 0, 0, left, height},
              {RegionKind::kTopView, left, 0, right, top},
              {RegionKind::kPlots, left, top, right, bottom}};
  }
  return {};
}

// One 2-D region: its part of the frame's surface and the scenes it draws.
struct FigureRegion {
  RegionKind kind;
  int x, y;                  // the region's top-left corner in the frame [px]
  cairo_surface_t* surface;  // a view of the frame's surface: drawing here draws there
  FrameScenes scenes;
  RenderOptions render;
};

struct RobotRegion {
  Region where;
  std::unique_ptr<RobotFrames> frames;
  Image image;
};

class VideoCanvas final : public VideoFrameRenderer {
 public:
  VideoCanvas(int width, int height, std::string trial_name)
      : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height)), trial_name_(std::move(trial_name)) {}
  ~VideoCanvas() override {
    for (FigureRegion& region : figures_) cairo_surface_destroy(region.surface);
    cairo_surface_destroy(surface_);
  }
  VideoCanvas(const VideoCanvas&) = delete;
  VideoCanvas& operator=(const VideoCanvas&) = delete;

  bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }

  void AddFigureRegion(const Region& where, const ZmpAnalysis& analysis, const FrameSceneOptions& scene) {
    RenderOptions render;
    render.dpi = scene.dpi;
    render.font_size_pt = kVideoFontPt;
    cairo_surface_t* view = cairo_surface_create_for_rectangle(surface_, where.x, where.y, where.width, where.height);
    figures_.push_back({where.kind, where.x, where.y, view, FrameScenes(analysis, scene), render});
  }

  void AddRobotRegion(const Region& where, std::unique_ptr<RobotFrames> frames) {
    robot_ = RobotRegion{where, std::move(frames), {}};
  }

  bool Draw(double t, std::string& error) override {
    plot_areas_.clear();
    for (FigureRegion& region : figures_) {
      const Figure figure = region.kind == RegionKind::kTopView ? region.scenes.TopView(t) : region.scenes.Plots(t);
      cairo_t* cr = cairo_create(region.surface);
      const double scale = region.render.dpi / 72.0;
      cairo_scale(cr, scale, scale);
      std::vector<PlotArea> areas_pt;
      error = DrawFigure(cr, figure, region.render, scale, areas_pt);
      cairo_destroy(cr);
      if (!error.empty()) return false;
      if (region.kind == RegionKind::kPlots) {
        for (PlotArea area : areas_pt) {  // points of the region -> pixels of the frame
          area.left_px = region.x + area.left_px * scale;
          area.top_px = region.y + area.top_px * scale;
          area.width_px *= scale;
          area.height_px *= scale;
          plot_areas_.push_back(area);
        }
      }
    }
    if (robot_) return DrawRobot(t, error);
    cairo_surface_flush(surface_);
    return true;
  }

  const std::uint8_t* pixels() const override { return cairo_image_surface_get_data(surface_); }
  int stride() const override { return cairo_image_surface_get_stride(surface_); }
  Image ToImage() const override { return ImageFromArgb32(surface_); }
  std::optional<double> TimeAt(double x_px, double y_px) const override {
    for (const PlotArea& area : plot_areas_) {
      if (area.Contains(x_px, y_px)) return area.XAt(x_px);
    }
    return std::nullopt;
  }

 private:
  bool DrawRobot(double t, std::string& error) {
    RobotRegion& robot = *robot_;
    if (!robot.frames->Render(t, robot.image, error)) return false;
    const Region& r = robot.where;
    if (robot.image.width != r.width || robot.image.height != r.height) {
      error = fmt::format("the 3-D view came back {} x {}, not {} x {}", robot.image.width, robot.image.height, r.width,
                          r.height);
      return false;
    }
    cairo_surface_flush(surface_);
    const cv::Mat source(r.height, r.width, CV_8UC4, robot.image.rgba.data());
    cv::Mat frame(cairo_image_surface_get_height(surface_), cairo_image_surface_get_width(surface_), CV_8UC4,
                  cairo_image_surface_get_data(surface_), static_cast<std::size_t>(stride()));
    cv::Mat target = frame(cv::Rect(r.x, r.y, r.width, r.height));
    cv::cvtColor(source, target, cv::COLOR_RGBA2BGRA);  // into the region, in place
    cairo_surface_mark_dirty_rectangle(surface_, r.x, r.y, r.width, r.height);

    // The instant, over the 3-D view's top left corner.
    cairo_t* cr = cairo_create(surface_);
    const double dpi = RegionDpi(r.height);
    cairo_translate(cr, r.x, r.y);
    cairo_scale(cr, dpi / 72.0, dpi / 72.0);
    SelectFont(cr, "DejaVu Sans", kVideoFontPt + 1.0, true);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, 8.0, 8.0 + kVideoFontPt + 1.0);
    const std::string label = fmt::format("{}  t = {:.3f} s", trial_name_, t);
    cairo_show_text(cr, label.c_str());
    const cairo_status_t status = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_flush(surface_);
    if (status != CAIRO_STATUS_SUCCESS) {
      error = cairo_status_to_string(status);
      return false;
    }
    return true;
  }

  cairo_surface_t* surface_;
  std::string trial_name_;
  std::vector<FigureRegion> figures_;
  std::optional<RobotRegion> robot_;
  std::vector<PlotArea> plot_areas_;  // the time plots' plot areas in the last frame [frame px]
};

}  // namespace

std::unique_ptr<VideoFrameRenderer> MakeVideoCanvas(const Trial& trial, const ZmpAnalysis& analysis,
                                                    const VideoOptions& options, std::string& error) {
  if (error = CheckVideoOptions(options); !error.empty()) return nullptr;
  auto canvas = std::make_unique<VideoCanvas>(options.width, options.height, analysis.trial_name);
  if (!canvas->ok()) {
    error = fmt::format("cannot make a {} x {} frame", options.width, options.height);
    return nullptr;
  }
  for (const Region& region : Regions(options.layout, options.width, options.height)) {
    if (region.kind == RegionKind::kRobot) {
      std::unique_ptr<RobotFrames> frames =
          RobotFrames::Create(trial, analysis, options, region.width, region.height, error);
      if (!frames) return nullptr;
      canvas->AddRobotRegion(region, std::move(frames));
      continue;
    }
    const FrameSceneOptions scene = SceneOptions(region, options);
    if (error = CheckFrameSceneOptions(analysis, scene); !error.empty()) return nullptr;
    canvas->AddFigureRegion(region, analysis, scene);
  }
  return canvas;
}

}  // namespace zmpkit::render
