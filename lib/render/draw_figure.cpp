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
  std::vector<PlotArea> unused;
  return DrawFigure(cr, figure, options, decimation_px_per_pt, unused);
}

std::string DrawFigure(cairo_t* cr, const Figure& figure, const RenderOptions& options, double decimation_px_per_pt,
                       std::vector<PlotArea>& areas_pt) {
  SetUnhintedFonts(cr);

  const CairoTextMeasure measure(cr, options.font_family);
  const FigureLayout layout = LayOutFigure(figure, options.font_size_pt, decimation_px_per_pt, measure);
  PaintFigure(cr, figure, layout, options.font_family);
  areas_pt.clear();
  for (const PanelLayout& panel : layout.panels) {
    const Rect& plot = panel.map.plot;
    areas_pt.push_back({plot.left, plot.top, plot.width, plot.height, panel.map.ranges.x.lo, panel.map.ranges.x.hi});
  }
  const cairo_status_t status = cairo_status(cr);
  return status == CAIRO_STATUS_SUCCESS ? std::string() : cairo_status_to_string(status);
}

std::string DrawFigureArgb32(const Figure& figure, const RenderOptions& options, Argb32View target,
                             std::vector<PlotArea>* areas) {
  cairo_surface_t* surface =
      cairo_image_surface_create_for_data(target.data, CAIRO_FORMAT_ARGB32, target.width, target.height, target.stride);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    const std::string error = cairo_status_to_string(cairo_surface_status(surface));
    cairo_surface_destroy(surface);
    return error;
  }
  cairo_t* cr = cairo_create(surface);
  const double scale = options.dpi / 72.0;
  cairo_scale(cr, scale, scale);
  std::vector<PlotArea> areas_pt;
  const std::string error = DrawFigure(cr, figure, options, scale, areas_pt);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_destroy(surface);
  if (areas) {
    areas->clear();
    for (PlotArea area : areas_pt) {
      area.left_px *= scale;
      area.top_px *= scale;
      area.width_px *= scale;
      area.height_px *= scale;
      areas->push_back(area);
    }
  }
  return error;
}

}  // namespace zmpkit::render
