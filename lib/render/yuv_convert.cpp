#include "render/yuv_convert.h"

#include <cstring>

#include "analysis/vector_clones.h"  // also an AVX2 copy of the row loops

namespace zmpkit::render {
namespace {

// BT.709 in limited range, times 2^14 and rounded (the Cb and Cr rows sum to 0, so grey stays 128):
//   Y  =  16 + 0.18259 R + 0.61423 G + 0.06201 B
//   Cb = 128 − 0.10064 R − 0.33857 G + 0.43922 B
//   Cr = 128 + 0.43922 R − 0.39894 G − 0.04027 B
constexpr int kShift = 14;
constexpr int kYr = 2992, kYg = 10064, kYb = 1016;
constexpr int kUr = -1649, kUg = -5547, kUb = 7196;
constexpr int kVr = 7196, kVg = -6536, kVb = -660;

// One row of luma. Simple enough for the compiler to vectorise.
ZMPKIT_VECTOR_CLONES void LumaRow(const std::uint32_t* __restrict pixels, int width, std::uint8_t* __restrict y) {
  for (int x = 0; x < width; ++x) {
    const std::uint32_t p = pixels[x];
    const int r = static_cast<int>((p >> 16) & 0xFF), g = static_cast<int>((p >> 8) & 0xFF),
              b = static_cast<int>(p & 0xFF);
    y[x] = static_cast<std::uint8_t>(16 + ((kYr * r + kYg * g + kYb * b + (1 << (kShift - 1))) >> kShift));
  }
}

// One row of chroma from two rows of pixels: each 2x2 block's mean.
ZMPKIT_VECTOR_CLONES void ChromaRow(const std::uint32_t* __restrict row0, const std::uint32_t* __restrict row1, int width,
               std::uint8_t* __restrict u, std::uint8_t* __restrict v) {
  for (int x = 0; x < width / 2; ++x) {
    const std::uint32_t a = row0[2 * x], b = row0[2 * x + 1], c = row1[2 * x], d = row1[2 * x + 1];
    // Summed channels are 4 × the mean: the rounding shift takes 2 more bits.
    const int r = static_cast<int>(((a >> 16) & 0xFF) + ((b >> 16) & 0xFF) + ((c >> 16) & 0xFF) + ((d >> 16) & 0xFF));
    const int g = static_cast<int>(((a >> 8) & 0xFF) + ((b >> 8) & 0xFF) + ((c >> 8) & 0xFF) + ((d >> 8) & 0xFF));
    const int bl = static_cast<int>((a & 0xFF) + (b & 0xFF) + (c & 0xFF) + (d & 0xFF));
    constexpr int kHalf = 1 << (kShift + 1);
    u[x] = static_cast<std::uint8_t>(128 + ((kUr * r + kUg * g + kUb * bl + kHalf) >> (kShift + 2)));
    v[x] = static_cast<std::uint8_t>(128 + ((kVr * r + kVg * g + kVb * bl + kHalf) >> (kShift + 2)));
  }
}

}  // namespace

void Argb32ToYuv420(const std::uint8_t* argb, int stride, int width, int height, const YuvPlanes& out) {
  // cairo's strides are multiples of 4 and its data 4-byte aligned, so rows are read as words.
  const auto row = [&](int r) { return reinterpret_cast<const std::uint32_t*>(argb + static_cast<std::ptrdiff_t>(r) * stride); };
  for (int r = 0; r < height; r += 2) {
    LumaRow(row(r), width, out.y + static_cast<std::ptrdiff_t>(r) * out.y_stride);
    LumaRow(row(r + 1), width, out.y + static_cast<std::ptrdiff_t>(r + 1) * out.y_stride);
    ChromaRow(row(r), row(r + 1), width, out.u + static_cast<std::ptrdiff_t>(r / 2) * out.u_stride,
              out.v + static_cast<std::ptrdiff_t>(r / 2) * out.v_stride);
  }
}

}  // namespace zmpkit::render
