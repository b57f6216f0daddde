#include "render/draw_figure.h"

#include "render/layout.h"
#include "render/painter.h"

namespace zmpkit::render {

void SetUnhintedFonts(cairo_t* cr) {
  cairo_font_options_t* font_options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(font_options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(font_options, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr, font_options);
  cairo_font_options_destroy(font_options);
}

std::string DrawFigure(cairo_t* cr, const Figure& figure, const RenderOptions& options, double decimation_px_per_pt) {
  SetUnhintedFonts(cr);

  const CairoTextMeasure measure(cr, options.font_family);
  const FigureLayout layout = LayOutFigure(figure, options.font_size_pt, decimation_px_per_pt, measure);
  PaintFigure(cr, figure, layout, options.font_family);
  const cairo_status_t status = cairo_status(cr);
  return status == CAIRO_STATUS_SUCCESS ? std::string() : cairo_status_to_string(status);
}

}  // namespace zmpkit::render
