#pragma once
/// @file
/// Between cairo's image surfaces and zmpkit's Image.

#include <cairo.h>

#include "zmpkit/render/image.h"

namespace zmpkit::render {

/// The pixels of a CAIRO_FORMAT_ARGB32 surface (premultiplied, native-endian words) as straight
/// RGBA bytes.
Image ImageFromArgb32(cairo_surface_t* surface);

}  // namespace zmpkit::render
