#pragma once
/// @file
/// A Figure drawn into pixels someone else owns (a region of the viewer's frame), and where its
/// panels' data went, so a click on a time plot can be turned back into a time.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "zmpkit/render/cairo_renderer.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// Where one panel's plot area landed in a drawn picture [px, from the picture's top-left corner],
/// and the x range (time, for a time plot) it spans.
struct PlotArea {
  double left_px{0.0}, top_px{0.0}, width_px{0.0}, height_px{0.0};
  double x_lo{0.0}, x_hi{1.0};
  /// Closed test: the border is inside.
  bool Contains(double x_px, double y_px) const {
    return x_px >= left_px && x_px <= left_px + width_px && y_px >= top_px && y_px <= top_px + height_px;
  }
  /// The data x under pixel column `x_px` (linear, not clamped).
  double XAt(double x_px) const { return x_lo + (x_px - left_px) / width_px * (x_hi - x_lo); }
};

/// Borrowed pixels in cairo's ARGB32 format (native-endian 0xAARRGGBB words), `stride` bytes a row.
struct Argb32View {
  std::uint8_t* data{nullptr};
  int width{0}, height{0}, stride{0};
};

/// Draws `figure` at `options.dpi` over `target` (the figure's size in mm should be the target's
/// at that dpi; what falls outside is cut). Returns empty, or cairo's complaint. `areas`, when
/// given, gets one PlotArea per panel, in the target's pixels.
std::string DrawFigureArgb32(const Figure& figure, const RenderOptions& options, Argb32View target,
                             std::vector<PlotArea>* areas = nullptr);

}  // namespace zmpkit::render
