#pragma once
// A bounds-checked little-endian reader over bytes in memory, for the binary bag formats (MCAP
// records, their maps and arrays). Every read says whether the bytes were there: a length read from
// a file is checked against what is left before anything is taken or allocated.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

namespace zmpkit::bag {

class ByteCursor {
 public:
  explicit ByteCursor(std::span<const std::byte> bytes) : bytes_(bytes) {}

  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return bytes_.size() - offset_; }
  bool at_end() const { return offset_ == bytes_.size(); }

  bool U8(std::uint8_t& value) { return Fixed(value); }
  bool U16(std::uint16_t& value) { return Fixed(value); }
  bool U32(std::uint32_t& value) { return Fixed(value); }
  bool U64(std::uint64_t& value) { return Fixed(value); }

  /// `count` bytes as a view into the buffer (no copy).
  bool Bytes(std::uint64_t count, std::span<const std::byte>& value) {
    if (count > remaining()) return false;
    value = bytes_.subspan(offset_, static_cast<std::size_t>(count));
    offset_ += static_cast<std::size_t>(count);
    return true;
  }
  /// A uint32 byte length, then that many bytes (MCAP's String and length-prefixed Bytes).
  bool PrefixedBytes32(std::span<const std::byte>& value) {
    std::uint32_t length = 0;
    const std::size_t start = offset_;
    if (!U32(length) || !Bytes(length, value)) return Rewind(start);
    return true;
  }
  bool PrefixedBytes64(std::span<const std::byte>& value) {
    std::uint64_t length = 0;
    const std::size_t start = offset_;
    if (!U64(length) || !Bytes(length, value)) return Rewind(start);
    return true;
  }
  bool String(std::string& value) {
    std::span<const std::byte> bytes;
    if (!PrefixedBytes32(bytes)) return false;
    value.assign(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return true;
  }
  bool Skip(std::uint64_t count) {
    std::span<const std::byte> ignored;
    return Bytes(count, ignored);
  }

 private:
  template <typename T>
  bool Fixed(T& value) {
    if (sizeof(T) > remaining()) return false;
    // Little-endian on disk; zmpkit builds only for little-endian hosts (x86-64, aarch64).
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return true;
  }
  bool Rewind(std::size_t to) {
    offset_ = to;
    return false;
  }

  std::span<const std::byte> bytes_;
  std::size_t offset_{0};
};

static_assert(std::endian::native == std::endian::little, "the bag readers assume a little-endian host");

}  // namespace zmpkit::bag
