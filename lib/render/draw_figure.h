#pragma once
// Lays out and paints one Figure on a cairo context whose user space is in points (lib/render
// only): what every output (PNG, PDF, SVG, a video frame) draws through.

#include <string>
#include <vector>

#include <cairo.h>

#include "zmpkit/render/cairo_renderer.h"
#include "zmpkit/render/raster_figure.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// Unhinted metrics: text advances scale with the size, so PNG and PDF lay out identically.
void SetUnhintedFonts(cairo_t* cr);

/// Paints `figure` on `cr`; `decimation_px_per_pt` is the resolution long series are thinned for.
/// Returns empty, or cairo's complaint.
std::string DrawFigure(cairo_t* cr, const Figure& figure, const RenderOptions& options, double decimation_px_per_pt);

/// As DrawFigure, also giving each panel's plot area in `cr`'s user space [pt] with its x range,
/// as PlotArea (raster_figure.h) in points; the caller scales to its pixels.
std::string DrawFigure(cairo_t* cr, const Figure& figure, const RenderOptions& options, double decimation_px_per_pt,
                       std::vector<PlotArea>& areas_pt);

}  // namespace zmpkit::render
