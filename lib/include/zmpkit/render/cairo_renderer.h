#pragma once
/// @file
/// Draws a Figure (scene.h) with cairo to PNG, PDF or SVG, or into memory. The renderer only draws:
/// what a figure shows was decided when it was built. It decides the layout (margins fitted to the
/// tick labels, nice ticks, the legend's corner) and what of a long series is worth drawing.
///
/// Text is set with cairo's text API in a real font found through fontconfig (DejaVu Sans by
/// default); PDFs embed it as a TrueType subset. Output is deterministic: the same Figure and
/// options give the same bytes in every format, run after run.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/render/image.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

enum class ImageFormat { kPng, kPdf, kSvg };

/// The file extension of a format, without the dot: "png", "pdf", "svg".
std::string_view Extension(ImageFormat format);

/// The format of an extension, with or without the dot, in any case ("PDF", ".svg"); nullopt when
/// it names none.
std::optional<ImageFormat> FormatFromExtension(std::string_view extension);

struct RenderOptions {
  double dpi{300.0};                 ///< PNG resolution; vector formats are in points (1/72 in)
  std::string font_family{"DejaVu Sans"};
  double font_size_pt{7.0};          ///< journal figure text size; titles +1 pt, notes -1 pt
};

/// Resolution at which series are thinned for vector formats [dpi]. A column is then 0.17 mm wide,
/// narrower than the thinnest series line (0.5 pt = 0.18 mm), so the first, lowest, highest and last
/// sample per column draw what every sample would; 300 dpi drew the same picture at twice the size.
inline constexpr double kVectorDecimationDpi = 150.0;

/// Why `figure` cannot be drawn with `options` in `format` (a size or resolution that is not
/// positive and finite, a PNG over cairo's 32767 pixels a side), or empty when it can.
std::string CheckRenderable(const Figure& figure, ImageFormat format, const RenderOptions& options);

/// Draws `figure` into `path`. False after reporting to `sink` (path: error: cannot write ...) when
/// the file cannot be written, or (path: error: cannot render ...) when CheckRenderable objects;
/// never throws for either.
bool RenderFigure(const Figure& figure, ImageFormat format, const std::filesystem::path& path,
                  const RenderOptions& options, DiagnosticSink& sink);

/// The bytes RenderFigure would write; empty when CheckRenderable objects.
std::string RenderToBytes(const Figure& figure, ImageFormat format, const RenderOptions& options);

/// A rectangle on a figure's page [mm], from the page's top-left corner.
struct PageArea {
  double left_mm{0.0}, top_mm{0.0}, width_mm{0.0}, height_mm{0.0};
};

/// Where a Figure::image goes on `figure`'s page as laid out with `options`' font: the space
/// between the title and the notes, inside the page's padding (the image is fitted into it with
/// its aspect kept, so an image of this area's aspect fills it). nullopt when CheckRenderable
/// objects to the figure as a vector figure (its size or the font size).
std::optional<PageArea> ImageArea(const Figure& figure, const RenderOptions& options);

/// In memory, for tests and for the video: the PNG's pixels, round(width_mm / 25.4 * dpi) by
/// round(height_mm / 25.4 * dpi). An empty image when CheckRenderable objects.
Image RenderToImage(const Figure& figure, const RenderOptions& options);

}  // namespace zmpkit::render
