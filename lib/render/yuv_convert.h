#pragma once
// cairo's ARGB32 pixels to the YUV 4:2:0 planes H.264 encodes (lib/render only). swscale did this
// at a quarter of a top-view frame's whole cost; a fixed-point loop the compiler vectorises takes
// a fraction of that (bench/RESULTS.md). BT.709 coefficients, limited range (Y 16..235, Cb/Cr
// 16..240), chroma as the mean of each 2x2 block: what the stream's tags say.

#include <cstdint>

namespace zmpkit::render {

struct YuvPlanes {
  std::uint8_t* y;
  std::uint8_t* u;
  std::uint8_t* v;
  int y_stride, u_stride, v_stride;  ///< bytes between rows
};

/// Converts `height` rows of `width` ARGB32 pixels (native-endian 0xAARRGGBB words, alpha ignored:
/// the frames are opaque) `stride` bytes apart. @pre width and height are even.
void Argb32ToYuv420(const std::uint8_t* argb, int stride, int width, int height, const YuvPlanes& out);

}  // namespace zmpkit::render
