#pragma once
/// @file
/// An 8-bit RGBA raster in memory (what RenderToImage draws, what the video will encode), PNG
/// reading and writing, and the PSNR the tests compare renderings with.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace zmpkit::render {

/// An 8-bit RGBA image: row-major, 4 bytes per pixel (R, G, B, A), not premultiplied.
struct Image {
  int width{0}, height{0};
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes
};

/// Reads a PNG file (through cairo); nullopt when it cannot be read or is not a PNG.
std::optional<Image> ReadPng(const std::filesystem::path& path);

/// Writes `image` as a PNG file; false when the image is empty or inconsistent (rgba not
/// width * height * 4 bytes) or the file cannot be written.
bool WritePng(const Image& image, const std::filesystem::path& path);

/// Peak signal-to-noise ratio over the R, G and B channels [dB] (alpha is ignored): +inf for
/// identical images (two empty ones included), NaN when the sizes differ.
double Psnr(const Image& a, const Image& b);

}  // namespace zmpkit::render
