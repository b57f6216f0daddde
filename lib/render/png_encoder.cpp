#include "render/png_encoder.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <vector>

namespace zmpkit::render {
namespace {

void AppendBytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
void NoFlush(png_structp) {}

// cairo stores premultiplied alpha; PNG wants it straight.
std::uint8_t Unpremultiply(std::uint32_t channel, std::uint32_t alpha) {
  return alpha == 0 ? 0 : static_cast<std::uint8_t>((channel * 255 + alpha / 2) / alpha);
}

bool Opaque(const std::uint8_t* data, int width, int height, int stride) {
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* line = data + static_cast<std::ptrdiff_t>(row) * stride;
    for (int x = 0; x < width; ++x) {
      std::uint32_t pixel;
      std::memcpy(&pixel, line + 4 * x, 4);
      if ((pixel >> 24) != 0xFF) return false;
    }
  }
  return true;
}

}  // namespace

std::string EncodePng(cairo_surface_t* surface) {
  cairo_surface_flush(surface);
  const int width = cairo_image_surface_get_width(surface);
  const int height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const std::uint8_t* data = cairo_image_surface_get_data(surface);
  if (data == nullptr || width <= 0 || height <= 0) return {};
  const bool opaque = Opaque(data, width, height, stride);
  const int channels = opaque ? 3 : 4;

  std::string bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png == nullptr ? nullptr : png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return {};
  }
  std::vector<std::uint8_t> row(static_cast<std::size_t>(width) * static_cast<std::size_t>(channels));
  // libpng reports errors by longjmp: nothing with a destructor may be created past this point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return {};
  }
  png_set_write_fn(png, &bytes, AppendBytes, NoFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
  png_write_info(png, info);
  for (int r = 0; r < height; ++r) {
    const std::uint8_t* line = data + static_cast<std::ptrdiff_t>(r) * stride;
    std::uint8_t* out = row.data();
    for (int x = 0; x < width; ++x, out += channels) {
      std::uint32_t pixel;
      std::memcpy(&pixel, line + 4 * x, 4);  // native-endian 0xAARRGGBB
      const std::uint32_t alpha = pixel >> 24;
      out[0] = Unpremultiply((pixel >> 16) & 0xFF, alpha);
      out[1] = Unpremultiply((pixel >> 8) & 0xFF, alpha);
      out[2] = Unpremultiply(pixel & 0xFF, alpha);
      if (!opaque) out[3] = static_cast<std::uint8_t>(alpha);
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

}  // namespace zmpkit::render
