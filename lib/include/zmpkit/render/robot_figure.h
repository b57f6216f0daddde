#pragma once
/// @file
/// Fig.1 of the figure set, `fig1_robot_model`: the robot model drawn in 3-D at one instant (the
/// paper's Fig.1), with the floor, the ground-reaction-force arrows at the feet's CoPs, the actual
/// and reference ZMPs and the CoM with its ground projection. The 3-D image is rendered offscreen
/// (offscreen_renderer.h) at the resolution of the output and placed on a Figure (scene.h) as its
/// image, so the cairo renderer writes it as PNG, PDF or SVG like every other figure.
///
/// CSV: one row per link, in the model's link order (RobotModel::links, parents first; the order of
/// `links` in `zmpkit model info --json`): `link [#]` (the index in that order), `t [s]` (the instant
/// shown, the same on every row), `p_WL.x [m]`, `p_WL.y [m]`, `p_WL.z [m]` (the link frame's origin
/// in world).

#include <limits>
#include <optional>
#include <string>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/render/cairo_renderer.h"
#include "zmpkit/render/figures.h"
#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {

inline constexpr const char* kFig1Name = "fig1_robot_model";

/// The resolution of Fig.1's 3-D image in PDF and SVG [dpi].
inline constexpr double kVectorImageDpi = 300.0;

struct RobotFigureOptions {
  /// The instant shown [s]; NaN: the first sample whose configuration is known.
  double t{std::numeric_limits<double>::quiet_NaN()};
  CameraPreset preset{CameraPreset::kThreeQuarter};
  FigureSetOptions::Column column{FigureSetOptions::Column::kSingle};  ///< 84 x 84 mm or 174 x 104 mm
  bool force_arrows{true};
  bool markers{true};
};

/// The resolution Fig.1's image is drawn at for `format`: the PNG's dpi, or kVectorImageDpi.
double RobotFigureImageDpi(ImageFormat format, const RenderOptions& options);

/// Fig.1 with its 3-D image drawn at `image_dpi` and its CSV, or nullopt with the reason in
/// `reason`: the time outside the trial or not finite, no sample with a known configuration, an
/// image size the renderer refuses, OSMesa failing. `render_options` gives the font the notes are
/// laid out with (the image fills the space they leave).
std::optional<FigureWithData> BuildRobotModelFigure(const RobotSceneBuilder& builder, const ZmpAnalysis& analysis,
                                                    const RobotFigureOptions& options,
                                                    const RenderOptions& render_options, double image_dpi,
                                                    std::string& reason);

}  // namespace zmpkit::render
