// Fig.1 (robot_figure.h): the scene at one instant, rendered offscreen to fill the figure's image
// area at the output's resolution, with notes saying what is shown and how.
#include "zmpkit/render/robot_figure.h"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "render/figure_styles.h"
#include "zmpkit/render/offscreen_renderer.h"

namespace zmpkit::render {
namespace {

// Fig.1 is as tall as it is wide in one column (a standing robot), flatter across two.
constexpr double kSingleColumnAspect = 1.0;
constexpr double kDoubleColumnAspect = 0.6;

std::string FootList(const ZmpAnalysis& analysis) {
  std::vector<std::string> feet;
  for (std::size_t f = 0; f < analysis.feet.size(); ++f) {
    const char* colour = f == 0 ? "sky blue" : f == 1 ? "orange" : "palette";
    feet.push_back(fmt::format("{} {}", colour, analysis.feet[f].geometry.sensor));
  }
  return fmt::format("{}", fmt::join(feet, ", "));
}

}  // namespace

double RobotFigureImageDpi(ImageFormat format, const RenderOptions& options) {
  return format == ImageFormat::kPng ? options.dpi : kVectorImageDpi;
}

std::optional<FigureWithData> BuildRobotModelFigure(const RobotSceneBuilder& builder, const ZmpAnalysis& analysis,
                                                    const RobotFigureOptions& options,
                                                    const RenderOptions& render_options, double image_dpi,
                                                    std::string& reason) {
  double t = options.t;
  if (std::isnan(t)) {
    t = builder.FirstValidTime();
    if (std::isnan(t)) {
      reason = "no sample of the trial has a known base pose and joint positions";
      return std::nullopt;
    }
  } else if (!std::isfinite(t) || t < builder.StartTime() || t > builder.EndTime()) {
    reason = fmt::format("the time {} s is outside the trial's {} to {} s", t, builder.StartTime(), builder.EndTime());
    return std::nullopt;
  }
  if (!(std::isfinite(image_dpi) && image_dpi > 0.0)) {
    reason = fmt::format("the image resolution must be positive, not {} dpi", image_dpi);
    return std::nullopt;
  }

  FigureWithData out;
  Figure& figure = out.figure;
  figure.name = kFig1Name;
  figure.title = fmt::format("Fig.1 The robot model ({})", builder.model().name);
  figure.width_mm = FigureWidthMm(options.column);
  figure.height_mm = figure.width_mm *
                     (options.column == FigureSetOptions::Column::kSingle ? kSingleColumnAspect : kDoubleColumnAspect);

  Scene3DOptions scene_options;
  scene_options.preset = options.preset;
  scene_options.follow = true;
  scene_options.force_arrows = options.force_arrows;
  scene_options.markers = options.markers;
  const double scale = builder.ForceScale(scene_options);
  figure.notes.push_back(fmt::format("trial {}: t = {:.3f} s (of {:.3f} to {:.3f} s); camera {}, aimed at the CoM's "
                                     "ground projection",
                                     analysis.trial_name, t, builder.StartTime(), builder.EndTime(),
                                     ToString(options.preset)));
  if (options.force_arrows && !analysis.feet.empty()) {
    figure.notes.push_back(fmt::format("ground reaction forces at each foot's CoP, {:g} mm per N (the robot's weight "
                                       "{:.0f} N is {:.2f} m); {}",
                                       scale * 1e3, builder.model().TotalMass() * analysis.gravity,
                                       builder.model().TotalMass() * analysis.gravity * scale, FootList(analysis)));
  }
  if (options.markers) {
    figure.notes.push_back("black disc: actual net ZMP (feet); blue disc: full multibody reference ZMP (motion); "
                           "purple: CoM and its vertical projection");
  }
  const RobotSceneStats& stats = builder.stats();
  if (stats.skipped_mesh_files + stats.skipped_bad_shapes > 0) {
    figure.notes.push_back(fmt::format("not drawn: {} mesh file(s) not read, {} bad shape(s)", stats.skipped_mesh_files,
                                       stats.skipped_bad_shapes));
  }
  if (stats.links_as_stand_ins > 0) {
    figure.notes.push_back(fmt::format("{} of {} links drawn as stand-ins (joint spheres, rods, sole plates): no shape "
                                       "of theirs could be drawn",
                                       stats.links_as_stand_ins, stats.links));
  }

  // The image fills the area the notes leave, at the output's resolution.
  const std::optional<PageArea> area = ImageArea(figure, render_options);
  if (!area) {
    reason = "the figure cannot be laid out with these render options";
    return std::nullopt;
  }
  const int width = static_cast<int>(std::lround(area->width_mm / 25.4 * image_dpi));
  const int height = static_cast<int>(std::lround(area->height_mm / 25.4 * image_dpi));
  std::string error;
  OffscreenOptions offscreen;
  offscreen.samples = 4;  // drawn once: smooth edges are worth llvmpipe's time here
  std::unique_ptr<OffscreenRenderer3D> renderer = OffscreenRenderer3D::Create(width, height, offscreen, &error);
  if (!renderer) {
    reason = "the 3-D renderer: " + error;
    return std::nullopt;
  }
  scene_options.aspect = static_cast<double>(width) / height;
  auto image = std::make_shared<Image>();
  if (!renderer->Render(builder.At(t, scene_options), image.get())) {
    reason = "the 3-D renderer: " + renderer->last_error();
    return std::nullopt;
  }
  figure.image = std::move(image);

  const std::vector<Eigen::Vector3d> origins = builder.LinkOrigins(t);
  out.csv_header = {"link [#]", "t [s]", "p_WL.x [m]", "p_WL.y [m]", "p_WL.z [m]"};
  out.csv_columns.assign(5, {});
  for (std::size_t i = 0; i < origins.size(); ++i) {
    out.csv_columns[0].push_back(static_cast<double>(i));
    out.csv_columns[1].push_back(t);
    for (int axis = 0; axis < 3; ++axis) out.csv_columns[2 + static_cast<std::size_t>(axis)].push_back(origins[i](axis));
  }
  return out;
}

}  // namespace zmpkit::render
