#pragma once
// CDR messages (ROS 2's serialization) decoded by the message definition the bag carries, into
// named values: `header.stamp.sec`, `position[3]`, `wrench.force.x`, `name[0]` (text).
// The encapsulation header picks the byte order: CDR (XCDR1, what ROS 2's rmw write: primitives
// aligned to their size, 8 at most) big- or little-endian, and plain XCDR2 (aligned to 4 at most)
// for final types; parameter lists (PL_CDR) and delimited XCDR2 are refused with their name.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/bag/ros2msg.h"

namespace zmpkit::bag::cdr {

/// One decoded number, kept exact: a 64-bit integer is not rounded until ToDouble.
struct Scalar {
  ros2::Primitive type{ros2::Primitive::kFloat64};
  double f{0.0};          ///< float32, float64
  std::int64_t i{0};      ///< signed integers
  std::uint64_t u{0};     ///< bool, byte, char, unsigned integers
  double ToDouble() const;
};

class Visitor {
 public:
  virtual ~Visitor() = default;
  virtual void Value(std::string_view path, const Scalar& value) = 0;
  virtual void Text(std::string_view path, std::string_view text) = 0;
};

struct DecodeResult {
  std::string error;             ///< empty on success; else the field, the offset and what was short or wrong
  std::size_t trailing_bytes{0}; ///< bytes after the last field (CDR pads to 4: more means another definition)
  bool ok() const { return error.empty(); }
};

/// Decodes `message` (with its 4-byte encapsulation header) as `definition`'s root type.
DecodeResult Decode(const ros2::MessageDefinition& definition, std::span<const std::byte> message, Visitor& visitor);

/// A message as flat named values, for callers that take everything.
struct FlatMessage {
  std::vector<std::pair<std::string, double>> numbers;
  std::vector<std::pair<std::string, std::string>> texts;
  std::optional<double> Number(std::string_view path) const;
  std::optional<std::string> TextOf(std::string_view path) const;
};
DecodeResult Flatten(const ros2::MessageDefinition& definition, std::span<const std::byte> message, FlatMessage& out);

}  // namespace zmpkit::bag::cdr
