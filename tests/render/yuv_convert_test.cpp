// The frames' colour conversion against the BT.709 limited-range formula in floating point, and
// the values every player agrees on (white, black, the primaries).
#include "render/yuv_convert.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace zmpkit::render {
namespace {

std::uint32_t Argb(int r, int g, int b) {
  return 0xFF000000u | (static_cast<std::uint32_t>(r) << 16) | (static_cast<std::uint32_t>(g) << 8) |
         static_cast<std::uint32_t>(b);
}

struct Yuv {
  double y, u, v;
};

// Rec. ITU-R BT.709: Kr = 0.2126, Kb = 0.0722; limited range scales Y by 219/255 and Cb, Cr by 224/255.
Yuv Reference(double r, double g, double b) {
  const double kr = 0.2126, kb = 0.0722, kg = 1.0 - kr - kb;
  const double luma = kr * r + kg * g + kb * b;
  return {16.0 + 219.0 / 255.0 * luma, 128.0 + 224.0 / 255.0 * (b - luma) / (2.0 * (1.0 - kb)),
          128.0 + 224.0 / 255.0 * (r - luma) / (2.0 * (1.0 - kr))};
}

struct Planes {
  int width, height;
  std::vector<std::uint8_t> y, u, v;
  Planes(int w, int h) : width(w), height(h), y(w * h), u(w * h / 4), v(w * h / 4) {}
  YuvPlanes View() { return {y.data(), u.data(), v.data(), width, width / 2, width / 2}; }
};

Planes Convert(const std::vector<std::uint32_t>& pixels, int width, int height) {
  Planes planes(width, height);
  Argb32ToYuv420(reinterpret_cast<const std::uint8_t*>(pixels.data()), width * 4, width, height, planes.View());
  return planes;
}

TEST(Argb32ToYuv420Test, WhiteBlackAndPrimaries) {
  const struct {
    int r, g, b, y, u, v;
  } cases[] = {{255, 255, 255, 235, 128, 128}, {0, 0, 0, 16, 128, 128},  {128, 128, 128, 126, 128, 128},
               {255, 0, 0, 63, 102, 240},      {0, 255, 0, 173, 42, 26}, {0, 0, 255, 32, 240, 118}};
  for (const auto& c : cases) {
    const Planes p = Convert(std::vector<std::uint32_t>(4, Argb(c.r, c.g, c.b)), 2, 2);
    for (std::uint8_t y : p.y) EXPECT_EQ(y, c.y) << c.r << " " << c.g << " " << c.b;
    EXPECT_EQ(p.u[0], c.u) << c.r << " " << c.g << " " << c.b;
    EXPECT_EQ(p.v[0], c.v) << c.r << " " << c.g << " " << c.b;
  }
}

// Rounding to an integer (0.5) plus the 14-bit coefficients' own rounding (at most 3 × 255 × 2^-15).
constexpr double kTolerance = 0.5 + 3.0 * 255.0 / 32768.0;

TEST(Argb32ToYuv420Test, MatchesTheFormulaWithinRoundingAndAveragesEachBlock) {
  const int width = 64, height = 32;
  std::vector<std::uint32_t> pixels(width * height);
  for (int row = 0; row < height; ++row) {
    for (int x = 0; x < width; ++x) pixels[row * width + x] = Argb(4 * x, 255 - 8 * row, (x * row) % 256);
  }
  const Planes p = Convert(pixels, width, height);
  for (int row = 0; row < height; ++row) {
    for (int x = 0; x < width; ++x) {
      const std::uint32_t q = pixels[row * width + x];
      const Yuv want = Reference((q >> 16) & 0xFF, (q >> 8) & 0xFF, q & 0xFF);
      EXPECT_LE(std::abs(p.y[row * width + x] - want.y), kTolerance) << x << "," << row;
    }
  }
  for (int row = 0; row < height / 2; ++row) {
    for (int x = 0; x < width / 2; ++x) {
      double r = 0, g = 0, b = 0;
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const std::uint32_t q = pixels[(2 * row + dy) * width + 2 * x + dx];
          r += ((q >> 16) & 0xFF) / 4.0;
          g += ((q >> 8) & 0xFF) / 4.0;
          b += (q & 0xFF) / 4.0;
        }
      }
      const Yuv want = Reference(r, g, b);
      EXPECT_LE(std::abs(p.u[row * width / 2 + x] - want.u), kTolerance) << x << "," << row;
      EXPECT_LE(std::abs(p.v[row * width / 2 + x] - want.v), kTolerance) << x << "," << row;
    }
  }
}

}  // namespace
}  // namespace zmpkit::render
