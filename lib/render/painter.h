#pragma once
/// @file
/// Paints a laid-out Figure on a cairo context whose user space is in points (PNG surfaces are
/// scaled by dpi / 72 before). Shared by every output format, so PNG, PDF and SVG show the same.

#include <string>

#include <cairo.h>

#include "render/layout.h"
#include "render/text.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// Sets the context's font: `family` through fontconfig (cairo's toy text API on its FreeType
/// backend), upright, bold or normal, `size_pt` points.
void SelectFont(cairo_t* cr, const std::string& family, double size_pt, bool bold);

/// Measures with the real font on `cr` (text sanitized first, as drawing does).
class CairoTextMeasure final : public TextMeasure {
 public:
  CairoTextMeasure(cairo_t* cr, std::string family) : cr_(cr), family_(std::move(family)) {}
  double Width(std::string_view text, double size_pt, bool bold) const override;

 private:
  cairo_t* cr_;
  std::string family_;
};

/// Draws `figure` as `layout` (made for this figure) places it: its lines as the layout thinned them.
void PaintFigure(cairo_t* cr, const Figure& figure, const FigureLayout& layout, const std::string& font_family);

}  // namespace zmpkit::render
