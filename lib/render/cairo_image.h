#pragma once
/// @file
/// Between cairo's image surfaces and zmpkit's Image.

#include <cairo.h>

#include "zmpkit/render/image.h"

namespace zmpkit::render {

/// The pixels of a CAIRO_FORMAT_ARGB32 surface (premultiplied, native-endian words) as straight
/// RGBA bytes.
Image ImageFromArgb32(cairo_surface_t* surface);

/// A new CAIRO_FORMAT_ARGB32 surface holding `image` (the caller destroys it), or nullptr when the
/// image is empty or inconsistent (rgba not width * height * 4 bytes) or cairo cannot make it.
cairo_surface_t* Argb32FromImage(const Image& image);

}  // namespace zmpkit::render
