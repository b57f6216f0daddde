#pragma once
// Bounds-checked reads of a C3D file's bytes in its processor's format (formats.md §6.4, the
// c3d.org manual): Intel (little-endian integers, IEEE floats), DEC (little-endian integers, VAX
// F-floats), SGI/MIPS (big-endian integers, IEEE floats). Every read past the end throws
// ParseError with the byte offset, which the reader turns into one diagnostic: a malformed file is
// never read out of bounds.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

namespace zmpkit::io::c3d {

enum class Processor { kIntel = 84, kDec = 85, kSgi = 86 };

const char* ToString(Processor processor);

/// A malformed file: `offset` is the byte it was found at (0-based), `what()` what was expected.
class ParseError : public std::runtime_error {
 public:
  ParseError(std::size_t offset, const std::string& what) : std::runtime_error(what), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

/// VAX F-float (the 4 bytes as stored: two little-endian 16-bit words, high word first) to a
/// float: swap the words, read as IEEE, divide by 4 (VAX's bias is 2 more and its hidden bit sits
/// one place lower). Exponent 0 is zero; with the sign bit set it is VAX's reserved operand: NaN.
inline float VaxToFloat(const std::uint8_t* b) {
  const std::uint32_t bits = static_cast<std::uint32_t>(b[2]) | static_cast<std::uint32_t>(b[3]) << 8 |
                             static_cast<std::uint32_t>(b[0]) << 16 | static_cast<std::uint32_t>(b[1]) << 24;
  if (((bits >> 23) & 0xffu) == 0) return (bits >> 31) ? std::numeric_limits<float>::quiet_NaN() : 0.0f;
  return std::bit_cast<float>(bits) / 4.0f;
}

/// A 16-bit word and a float in processor P's format, unchecked (the data section's loop is
/// instantiated once per processor, so these inline into it).
template <Processor P>
inline std::uint16_t LoadU16(const std::uint8_t* b) {
  return P == Processor::kSgi ? static_cast<std::uint16_t>(b[0] << 8 | b[1]) : static_cast<std::uint16_t>(b[1] << 8 | b[0]);
}
template <Processor P>
inline float LoadF32(const std::uint8_t* b) {
  if constexpr (P == Processor::kDec) {
    return VaxToFloat(b);
  } else if constexpr (P == Processor::kSgi) {
    return std::bit_cast<float>(static_cast<std::uint32_t>(b[0]) << 24 | static_cast<std::uint32_t>(b[1]) << 16 |
                                static_cast<std::uint32_t>(b[2]) << 8 | static_cast<std::uint32_t>(b[3]));
  } else {
    return std::bit_cast<float>(static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
                                static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24);
  }
}

/// The file's bytes with reads in its processor's format.
class Bytes {
 public:
  explicit Bytes(std::span<const std::uint8_t> data) : data_(data) {}
  std::size_t size() const { return data_.size(); }
  void set_processor(Processor processor) { processor_ = processor; }
  Processor processor() const { return processor_; }

  /// Throws unless [offset, offset + n) lies in the file; `what` names what was being read.
  void Need(std::size_t offset, std::size_t n, const char* what) const {
    if (offset > data_.size() || n > data_.size() - offset) {
      throw ParseError(offset, std::string("file ends (at byte ") + std::to_string(data_.size()) + ") inside " + what +
                                   " (" + std::to_string(n) + " bytes expected here)");
    }
  }
  std::uint8_t U8(std::size_t offset, const char* what) const {
    Need(offset, 1, what);
    return data_[offset];
  }
  std::int8_t I8(std::size_t offset, const char* what) const { return static_cast<std::int8_t>(U8(offset, what)); }
  std::uint16_t U16(std::size_t offset, const char* what) const {
    Need(offset, 2, what);
    return U16Unchecked(offset);
  }
  std::int16_t I16(std::size_t offset, const char* what) const { return static_cast<std::int16_t>(U16(offset, what)); }
  float F32(std::size_t offset, const char* what) const {
    Need(offset, 4, what);
    return F32Unchecked(offset);
  }
  std::string Text(std::size_t offset, std::size_t n, const char* what) const {
    Need(offset, n, what);
    return {reinterpret_cast<const char*>(data_.data() + offset), n};
  }

  // For the data section, whose extent is checked once before the loop.
  std::uint16_t U16Unchecked(std::size_t offset) const;
  float F32Unchecked(std::size_t offset) const;
  const std::uint8_t* data() const { return data_.data(); }

 private:
  std::span<const std::uint8_t> data_;
  Processor processor_{Processor::kIntel};
};

}  // namespace zmpkit::io::c3d

namespace zmpkit::io::c3d {

inline std::uint16_t Bytes::U16Unchecked(std::size_t offset) const {
  return processor_ == Processor::kSgi ? LoadU16<Processor::kSgi>(data_.data() + offset)
                                       : LoadU16<Processor::kIntel>(data_.data() + offset);
}

inline float Bytes::F32Unchecked(std::size_t offset) const {
  switch (processor_) {
    case Processor::kDec: return LoadF32<Processor::kDec>(data_.data() + offset);
    case Processor::kSgi: return LoadF32<Processor::kSgi>(data_.data() + offset);
    case Processor::kIntel: break;
  }
  return LoadF32<Processor::kIntel>(data_.data() + offset);
}

}  // namespace zmpkit::io::c3d
