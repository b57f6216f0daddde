#pragma once
// ROS 2 message definitions as MCAP's `ros2msg` schemas carry them (and rosbag2's sqlite3
// message_definitions table): the root type's fields, then each nested type in a section after a
// line of '=' and `MSG: pkg/Name`. Builtin types, fixed arrays `T[N]`, bounded `T[<=N]` and
// unbounded `T[]` sequences, bounded strings `string<=N`, defaults and constants.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::bag::ros2 {

enum class Primitive {
  kBool, kByte, kChar, kFloat32, kFloat64, kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kInt64, kUint64,
  kString, kWString, kNested,
};

/// Bytes a primitive takes in CDR (strings: their length prefix; kNested: 0).
std::size_t PrimitiveSize(Primitive primitive);
std::string_view PrimitiveName(Primitive primitive);

struct FieldType {
  Primitive primitive{Primitive::kInt32};
  std::string nested;            ///< kNested: the type's full name, "geometry_msgs/Vector3"
  std::size_t nested_index{0};   ///< kNested: its index in MessageDefinition::types
  enum class Array { kNone, kFixed, kBounded, kUnbounded };
  Array array{Array::kNone};
  std::uint64_t array_size{0};   ///< kFixed: the count; kBounded: the most elements
  std::uint64_t string_bound{0}; ///< string<=N: N; 0 for an unbounded string
};

struct Field {
  std::string name;
  FieldType type;
  std::string default_value;  ///< as written after the name (empty: none)
  int line{0};                ///< 1-based line in the definition text
};

struct Constant {
  std::string name;
  FieldType type;
  std::string value;  ///< as written after '='
  int line{0};
};

struct MessageType {
  std::string name;  ///< "pkg/Name" (the `/msg/` of ROS 2 names left out, so both spellings meet)
  std::vector<Field> fields;
  std::vector<Constant> constants;
};

/// A message type with every type it uses. types[0] is the root; a nested field refers to
/// types[nested_index]. No type contains itself (the parser refuses cycles).
struct MessageDefinition {
  std::vector<MessageType> types;
  const MessageType& root() const { return types.front(); }
};

/// "sensor_msgs/msg/JointState" and "sensor_msgs/JointState" -> "sensor_msgs/JointState".
std::string CanonicalTypeName(std::string_view name);

/// Parses the definition of `type_name` (the schema's name) from `text`. Errors go to `sink` with
/// `where` as the path (the bag and topic) and name the definition's line. nullopt after an error.
std::optional<MessageDefinition> ParseRos2Msg(std::string_view type_name, std::string_view text, const std::string& where,
                                              DiagnosticSink& sink);

}  // namespace zmpkit::bag::ros2
