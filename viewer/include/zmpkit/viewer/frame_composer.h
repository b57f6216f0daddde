#pragma once
/// @file
/// The viewer's whole frame, drawn into one ARGB32 picture: the video's composite (the robot in 3D,
/// the top view, the ZMP plots with the cursor), the feet's f_z against time with phases, masked
/// and flagged intervals, the panel of numbers at the cursor, a slider over the whole trial, and
/// the help overlay or the go-to-time prompt when open. The window shows these pixels as they are
/// and the headless mode writes them to a PNG: one function draws both, so they are the same.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/trial.h"
#include "zmpkit/render/image.h"
#include "zmpkit/viewer/navigation.h"
#include "zmpkit/viewer/viewer_state.h"

namespace zmpkit::viewer {

struct PixelRect {
  int x{0}, y{0}, width{0}, height{0};
  bool Contains(double px, double py) const { return px >= x && px < x + width && py >= y && py < y + height; }
};

/// Where each part of the frame goes.
struct ViewerLayout {
  PixelRect composite;  ///< the video's composite (even sides)
  PixelRect forces;     ///< f_z against time, under the composite
  PixelRect panel;      ///< the numbers, right of both
  PixelRect slider;     ///< across the bottom
  PixelRect track;      ///< the slider's track: its left end is the first sample, its right the last
};

/// The layout of a width x height frame (CheckComposerOptions' sizes).
ViewerLayout LayOutViewer(int width, int height);

struct ComposerOptions {
  int width{1280}, height{720};
  std::string camera{"three-quarter"};  ///< the 3-D camera preset (scene3d.h)
  bool follow{true};                    ///< the 3-D camera follows the CoM's ground projection
  double history_s{2.0};                ///< the top view's fading traces [s]
  double plot_span_s{10.0};             ///< the time plots' window [s]
};

/// Why the options cannot make frames (even sides, at least 640 x 360, at most 4096 x 2304), or empty.
std::string CheckComposerOptions(const ComposerOptions& options);

class FrameComposer {
 public:
  /// Errors (options, a trial without a model, no OpenGL) go to `sink` with `path` and give
  /// nullptr. `trial`, `analysis` and `navigation` outlive the composer.
  static std::unique_ptr<FrameComposer> Create(const Trial& trial, const ZmpAnalysis& analysis,
                                               const Navigation& navigation, const ComposerOptions& options,
                                               DiagnosticSink& sink, const std::string& path);
  virtual ~FrameComposer() = default;

  /// Draws the frame of `state` (the cursor's sample, the panel, overlays). False with `error`.
  virtual bool Compose(const ViewerState& state, std::string& error) = 0;
  /// The frame: cairo ARGB32 words (native-endian 0xAARRGGBB, opaque), `stride()` bytes a row;
  /// what an X11 ZPixmap of depth 24 holds on a little-endian machine.
  virtual const std::uint8_t* pixels() const = 0;
  virtual int stride() const = 0;
  virtual const ViewerLayout& layout() const = 0;
  /// The frame as straight RGBA (the PNG written by the headless mode and the save key).
  virtual render::Image ToImage() const = 0;
  /// The trial time under pixel (x, y) of the last frame when it lies on a time plot (the ZMP
  /// plots, the f_z plot) or the slider; nullopt elsewhere.
  virtual std::optional<double> TimeAt(double x_px, double y_px) const = 0;
};

}  // namespace zmpkit::viewer
