#include "zmpkit/render/image.h"

#include <cairo.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "render/cairo_image.h"
#include "render/file_output.h"
#include "render/png_encoder.h"

namespace zmpkit::render {

namespace {

std::uint8_t Unpremultiply(std::uint32_t channel, std::uint32_t alpha) {
  return static_cast<std::uint8_t>(alpha == 0 ? 0 : (channel * 255 + alpha / 2) / alpha);
}

std::uint32_t Premultiply(std::uint32_t channel, std::uint32_t alpha) { return (channel * alpha + 127) / 255; }

}  // namespace

Image ImageFromArgb32(cairo_surface_t* surface) {
  cairo_surface_flush(surface);
  Image image;
  image.width = cairo_image_surface_get_width(surface);
  image.height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  image.rgba.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4);
  std::uint8_t* out = image.rgba.data();
  for (int row = 0; row < image.height; ++row) {
    const unsigned char* line = data + static_cast<std::ptrdiff_t>(row) * stride;
    for (int column = 0; column < image.width; ++column) {
      std::uint32_t pixel;
      std::memcpy(&pixel, line + 4 * column, 4);
      const std::uint32_t alpha = pixel >> 24;
      *out++ = Unpremultiply((pixel >> 16) & 0xFF, alpha);
      *out++ = Unpremultiply((pixel >> 8) & 0xFF, alpha);
      *out++ = Unpremultiply(pixel & 0xFF, alpha);
      *out++ = static_cast<std::uint8_t>(alpha);
    }
  }
  return image;
}

std::optional<Image> ReadPng(const std::filesystem::path& path) {
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(png) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(png);
    return std::nullopt;
  }
  // cairo hands back ARGB32, RGB24 or A8 as the file was; paint it onto ARGB32 to read one layout.
  const int width = cairo_image_surface_get_width(png);
  const int height = cairo_image_surface_get_height(png);
  cairo_surface_t* argb = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(argb);
  cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
  cairo_set_source_surface(cr, png, 0.0, 0.0);
  cairo_paint(cr);
  const bool ok = cairo_status(cr) == CAIRO_STATUS_SUCCESS;
  cairo_destroy(cr);
  std::optional<Image> image;
  if (ok) image = ImageFromArgb32(argb);
  cairo_surface_destroy(argb);
  cairo_surface_destroy(png);
  return image;
}

cairo_surface_t* Argb32FromImage(const Image& image) {
  if (image.width <= 0 || image.height <= 0) return nullptr;
  if (image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4) {
    return nullptr;
  }
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    return nullptr;
  }
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const std::uint8_t* in = image.rgba.data();
  for (int row = 0; row < image.height; ++row) {
    unsigned char* line = data + static_cast<std::ptrdiff_t>(row) * stride;
    for (int column = 0; column < image.width; ++column, in += 4) {
      const std::uint32_t alpha = in[3];
      const std::uint32_t pixel = alpha << 24 | Premultiply(in[0], alpha) << 16 | Premultiply(in[1], alpha) << 8 |
                                  Premultiply(in[2], alpha);
      std::memcpy(line + 4 * column, &pixel, 4);
    }
  }
  cairo_surface_mark_dirty(surface);
  return surface;
}

bool WritePng(const Image& image, const std::filesystem::path& path) {
  cairo_surface_t* surface = Argb32FromImage(image);
  if (surface == nullptr) return false;
  const std::string bytes = EncodePng(surface);
  cairo_surface_destroy(surface);
  return !bytes.empty() && WriteFileBytes(path, bytes).empty();
}

double Psnr(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double squared = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i + 4 <= a.rgba.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a.rgba[i + c]) - static_cast<double>(b.rgba[i + c]);
      squared += d * d;
    }
    count += 3;
  }
  if (squared == 0.0) return std::numeric_limits<double>::infinity();
  const double mse = squared / static_cast<double>(count);
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace zmpkit::render
