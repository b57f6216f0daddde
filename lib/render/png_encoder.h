#pragma once
// PNG bytes from cairo's ARGB32 pixels (lib/render only), through libpng with settings chosen for
// speed: cairo's own writer takes libpng's defaults (zlib level 6, every filter tried on every
// row), which made PNG encoding 60 % of the figure set's time. Here: zlib level 1 and the Paeth
// filter alone (the one that wins on plots: flat areas and thin lines), about 3x faster for files
// 3-7 % larger (bench/RESULTS.md). Opaque images are written as RGB, others as RGBA.

#include <cstdint>
#include <string>

#include <cairo.h>

namespace zmpkit::render {

/// The PNG of an image surface (CAIRO_FORMAT_ARGB32), or empty when libpng fails.
std::string EncodePng(cairo_surface_t* surface);

}  // namespace zmpkit::render
