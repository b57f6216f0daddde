// The C3D header block and the processor type, which decides how every later number is read.

#include <cmath>

#include <fmt/format.h>

#include "io/c3d/c3d_file.h"

namespace zmpkit::io::c3d {

const char* ToString(Processor processor) {
  switch (processor) {
    case Processor::kIntel: return "Intel";
    case Processor::kDec: return "DEC (VAX floats)";
    case Processor::kSgi: return "SGI/MIPS (big-endian)";
  }
  return "?";
}

namespace {

// Header word w (1-based, as the manual numbers them) is at byte 2(w-1).
std::size_t Word(int w) { return static_cast<std::size_t>(2 * (w - 1)); }

}  // namespace

Header ReadHeader(const Bytes& bytes) {
  Header h;
  h.parameter_block = bytes.U8(0, "the header");
  h.points = bytes.U16(Word(2), "the header's point count");
  h.analog_per_frame = bytes.U16(Word(3), "the header's analog count");
  h.first_frame = bytes.U16(Word(4), "the header's first frame");
  h.last_frame = bytes.U16(Word(5), "the header's last frame");
  h.scale = bytes.F32(Word(7), "the header's scale factor");
  h.data_block = bytes.U16(Word(9), "the header's data block");
  h.analog_samples_per_frame = bytes.U16(Word(10), "the header's analog samples per frame");
  h.rate_hz = bytes.F32(Word(11), "the header's frame rate");
  return h;
}

Processor DetectProcessor(const Bytes& bytes, std::size_t parameter_block) {
  const std::size_t at = (parameter_block - 1) * 512 + 3;
  const std::uint8_t type = bytes.U8(at, "the parameter section's processor type");
  if (type < 84 || type > 86) {
    throw ParseError(at, fmt::format("processor type {} in the parameter section's 4th byte; expected 84 (Intel), 85 "
                                     "(DEC) or 86 (SGI/MIPS)",
                                     type));
  }
  return static_cast<Processor>(type);
}

}  // namespace zmpkit::io::c3d
