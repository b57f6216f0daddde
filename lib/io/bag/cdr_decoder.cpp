// The CDR walk over a parsed definition. Offsets are from the end of the 4-byte encapsulation
// header (CDR aligns relative to there). A count read from the message is checked against the
// bytes left (times the least its element can take) before any loop runs.

#include "io/bag/cdr_decoder.h"

#include <bit>
#include <cstring>
#include <limits>

#include <fmt/format.h>

namespace zmpkit::bag::cdr {

using ros2::FieldType;
using ros2::Primitive;

double Scalar::ToDouble() const {
  switch (type) {
    case Primitive::kFloat32: case Primitive::kFloat64: return f;
    case Primitive::kInt8: case Primitive::kInt16: case Primitive::kInt32: case Primitive::kInt64: return static_cast<double>(i);
    default: return static_cast<double>(u);
  }
}

namespace {

// std::byteswap is C++23 (GCC 13); GCC 12's builtins do the same.
template <typename T>
T ByteSwap(T value) {
  if constexpr (sizeof(T) == 1) return value;
  if constexpr (sizeof(T) == 2) return static_cast<T>(__builtin_bswap16(static_cast<std::uint16_t>(value)));
  if constexpr (sizeof(T) == 4) return static_cast<T>(__builtin_bswap32(static_cast<std::uint32_t>(value)));
  if constexpr (sizeof(T) == 8) return static_cast<T>(__builtin_bswap64(static_cast<std::uint64_t>(value)));
}

class Decoder {
 public:
  Decoder(const ros2::MessageDefinition& definition, std::span<const std::byte> body, bool swap, std::size_t max_align,
          Visitor& visitor)
      : definition_(definition), body_(body), swap_(swap), max_align_(max_align), visitor_(visitor),
        min_sizes_(definition.types.size(), 0) {}

  DecodeResult Run() {
    DecodeResult result;
    if (Struct(0)) {
      result.trailing_bytes = body_.size() - pos_;
    } else {
      result.error = std::move(error_);
    }
    return result;
  }

 private:
  bool Fail(const std::string& what) {
    error_ = fmt::format("field {}: {}", path_.empty() ? "(message)" : path_, what);
    return false;
  }
  bool Align(std::size_t size) {
    const std::size_t a = std::min(size, max_align_);
    const std::size_t aligned = (pos_ + a - 1) / a * a;
    if (aligned > body_.size()) return Short(aligned - pos_);
    pos_ = aligned;
    return true;
  }
  bool Short(std::size_t needed) {
    return Fail(fmt::format("{} bytes at offset {} run past the message's end ({} bytes after the header): the message is "
                            "shorter than its definition", needed, pos_, body_.size()));
  }
  template <typename T>
  bool Read(T& value) {
    if (!Align(sizeof(T))) return false;
    if (body_.size() - pos_ < sizeof(T)) return Short(sizeof(T));
    std::memcpy(&value, body_.data() + pos_, sizeof(T));
    if (swap_) value = ByteSwap(value);
    pos_ += sizeof(T);
    return true;
  }

  // The least bytes one value of `type` (without array) takes, alignment aside: bounds counts.
  std::size_t MinSize(const FieldType& type) {
    if (type.primitive != Primitive::kNested) return ros2::PrimitiveSize(type.primitive);
    std::size_t& size = min_sizes_[type.nested_index];
    if (size == 0) {
      std::size_t sum = 0;
      for (const ros2::Field& field : definition_.types[type.nested_index].fields) {
        const std::size_t one = MinSize(field.type);
        sum += field.type.array == FieldType::Array::kFixed ? one * field.type.array_size
               : field.type.array == FieldType::Array::kNone ? one : 4;
      }
      size = std::max<std::size_t>(sum, 1);  // an empty message is one uint8 in CDR
    }
    return size;
  }

  bool Struct(std::size_t index) {
    const ros2::MessageType& type = definition_.types[index];
    if (type.fields.empty()) {  // rosidl's structure_needs_at_least_one_member
      std::uint8_t ignored = 0;
      return Read(ignored);
    }
    for (const ros2::Field& field : type.fields) {
      const std::size_t mark = Push(field.name);
      if (!FieldValue(field.type)) return false;
      path_.resize(mark);
    }
    return true;
  }

  std::size_t Push(std::string_view name) {
    const std::size_t mark = path_.size();
    if (!path_.empty()) path_ += '.';
    path_ += name;
    return mark;
  }

  bool FieldValue(const FieldType& type) {
    std::uint64_t count = 0;
    switch (type.array) {
      case FieldType::Array::kNone: return One(type);
      case FieldType::Array::kFixed: count = type.array_size; break;
      case FieldType::Array::kBounded:
      case FieldType::Array::kUnbounded: {
        std::uint32_t length = 0;
        if (!Read(length)) return false;
        count = length;
        if (type.array == FieldType::Array::kBounded && count > type.array_size) {
          return Fail(fmt::format("a sequence of {} elements, its definition allows at most {}", count, type.array_size));
        }
        break;
      }
    }
    const std::size_t least = MinSize(type);
    if (count > (body_.size() - pos_) / least) {
      return Fail(fmt::format("{} elements need at least {} bytes, {} are left at offset {}: the message is shorter than its "
                              "definition", count, static_cast<double>(count) * static_cast<double>(least), body_.size() - pos_, pos_));
    }
    const std::size_t mark = path_.size();
    for (std::uint64_t k = 0; k < count; ++k) {
      path_ += '[';
      path_ += std::to_string(k);
      path_ += ']';
      if (!One(type)) return false;
      path_.resize(mark);
    }
    return true;
  }

  bool One(const FieldType& type) {
    Scalar s;
    s.type = type.primitive;
    switch (type.primitive) {
      case Primitive::kBool: case Primitive::kByte: case Primitive::kChar: case Primitive::kUint8: {
        std::uint8_t v = 0;
        if (!Read(v)) return false;
        s.u = v;
        break;
      }
      case Primitive::kInt8: { std::int8_t v = 0; if (!Read(v)) return false; s.i = v; break; }
      case Primitive::kInt16: { std::int16_t v = 0; if (!Read(v)) return false; s.i = v; break; }
      case Primitive::kUint16: { std::uint16_t v = 0; if (!Read(v)) return false; s.u = v; break; }
      case Primitive::kInt32: { std::int32_t v = 0; if (!Read(v)) return false; s.i = v; break; }
      case Primitive::kUint32: { std::uint32_t v = 0; if (!Read(v)) return false; s.u = v; break; }
      case Primitive::kInt64: { std::int64_t v = 0; if (!Read(v)) return false; s.i = v; break; }
      case Primitive::kUint64: { std::uint64_t v = 0; if (!Read(v)) return false; s.u = v; break; }
      case Primitive::kFloat32: {
        std::uint32_t bits = 0;
        if (!Read(bits)) return false;
        s.f = std::bit_cast<float>(bits);
        break;
      }
      case Primitive::kFloat64: {
        std::uint64_t bits = 0;
        if (!Read(bits)) return false;
        s.f = std::bit_cast<double>(bits);
        break;
      }
      case Primitive::kString: return String(type);
      case Primitive::kWString: return Fail("wstring fields are not decoded by zmpkit (no numeric value in them)");
      case Primitive::kNested: return Struct(type.nested_index);
    }
    if (s.type == Primitive::kBool && s.u > 1) return Fail(fmt::format("a bool of value {} at offset {}", s.u, pos_ - 1));
    visitor_.Value(path_, s);
    return true;
  }

  bool String(const FieldType& type) {
    std::uint32_t length = 0;
    if (!Read(length)) return false;
    if (length > body_.size() - pos_) {
      return Fail(fmt::format("a string of {} bytes at offset {} runs past the message's end ({} bytes left): the message is "
                              "shorter than its definition", length, pos_, body_.size() - pos_));
    }
    std::string_view text(reinterpret_cast<const char*>(body_.data() + pos_), length);
    pos_ += length;
    if (!text.empty() && text.back() == '\0') text.remove_suffix(1);  // CDR counts the terminating NUL
    if (type.string_bound != 0 && text.size() > type.string_bound) {
      return Fail(fmt::format("a string of {} characters, its definition allows at most {}", text.size(), type.string_bound));
    }
    visitor_.Text(path_, text);
    return true;
  }

  const ros2::MessageDefinition& definition_;
  std::span<const std::byte> body_;
  bool swap_;
  std::size_t max_align_;
  Visitor& visitor_;
  std::vector<std::size_t> min_sizes_;
  std::size_t pos_{0};
  std::string path_;
  std::string error_;
};

class FlatVisitor final : public Visitor {
 public:
  explicit FlatVisitor(FlatMessage& out) : out_(out) {}
  void Value(std::string_view path, const Scalar& value) override { out_.numbers.emplace_back(std::string(path), value.ToDouble()); }
  void Text(std::string_view path, std::string_view text) override { out_.texts.emplace_back(std::string(path), std::string(text)); }

 private:
  FlatMessage& out_;
};

}  // namespace

DecodeResult Decode(const ros2::MessageDefinition& definition, std::span<const std::byte> message, Visitor& visitor) {
  DecodeResult result;
  if (message.size() < 4) {
    result.error = fmt::format("a message of {} bytes has no 4-byte CDR encapsulation header", message.size());
    return result;
  }
  const auto kind = static_cast<std::uint8_t>(message[1]);
  if (message[0] != std::byte{0} || kind > 0x0B) {
    result.error = fmt::format("encapsulation header {:02x} {:02x}: not a CDR representation", static_cast<unsigned>(message[0]), kind);
    return result;
  }
  // 0/1 CDR (XCDR1) BE/LE; 6/7 plain XCDR2 BE/LE. Others need member ids or headers ROS 2 types lack.
  static const char* const kNames[] = {"CDR_BE", "CDR_LE", "PL_CDR_BE", "PL_CDR_LE", "?", "?", "CDR2_BE", "CDR2_LE",
                                       "D_CDR2_BE", "D_CDR2_LE", "PL_CDR2_BE", "PL_CDR2_LE"};
  if (kind != 0 && kind != 1 && kind != 6 && kind != 7) {
    result.error = fmt::format("encapsulation {} is not decoded by zmpkit (it reads CDR_LE/BE and CDR2_LE/BE)", kNames[kind]);
    return result;
  }
  const bool little = (kind & 1) != 0;
  const std::size_t max_align = kind >= 6 ? 4 : 8;
  return Decoder(definition, message.subspan(4), little != (std::endian::native == std::endian::little), max_align, visitor).Run();
}

DecodeResult Flatten(const ros2::MessageDefinition& definition, std::span<const std::byte> message, FlatMessage& out) {
  FlatVisitor visitor(out);
  return Decode(definition, message, visitor);
}

std::optional<double> FlatMessage::Number(std::string_view path) const {
  for (const auto& [name, value] : numbers) {
    if (name == path) return value;
  }
  return std::nullopt;
}

std::optional<std::string> FlatMessage::TextOf(std::string_view path) const {
  for (const auto& [name, text] : texts) {
    if (name == path) return text;
  }
  return std::nullopt;
}

}  // namespace zmpkit::bag::cdr
