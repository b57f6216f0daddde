#pragma once
/// @file
/// The generic VRML97 scene graph the parser builds: nodes with typed fields, PROTO and
/// EXTERNPROTO declarations, shared nodes (DEF/USE). It knows nothing about robots; the builder
/// (builder.h) reads OpenHRP's Humanoid/Joint/Segment out of it. Internal to the VRML loader.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/vrml/lexer.h"

namespace zmpkit::vrml {

/// The field types of VRML97 (ISO/IEC 14772-1 clause 5). kUnknown is a value parsed without
/// knowing its type (a field of a node type the parser has no table for, e.g. Script).
enum class FieldType {
  kUnknown,
  kSFBool, kSFColor, kSFFloat, kSFImage, kSFInt32, kSFNode, kSFRotation, kSFString, kSFTime,
  kSFVec2f, kSFVec3f,
  kMFColor, kMFFloat, kMFInt32, kMFNode, kMFRotation, kMFString, kMFTime, kMFVec2f, kMFVec3f,
};

std::string_view ToString(FieldType type);
std::optional<FieldType> FieldTypeFromName(std::string_view name);

struct Node;
using NodePtr = std::shared_ptr<Node>;

/// A field's value, whatever its type: numbers (flattened: an SFVec3f is three, an MFRotation
/// 4n), strings, booleans or nodes. An SFNode NULL is an empty `nodes`.
struct FieldValue {
  FieldType type{FieldType::kUnknown};
  SourceLocation location;  ///< the value's first token
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::vector<bool> bools;
  std::vector<NodePtr> nodes;
  /// Inside a PROTO body, `field IS interfaceField` leaves the value empty and names the
  /// interface field here.
  std::string is_reference;
};

struct Field {
  std::string name;
  SourceLocation location;  ///< the field name
  FieldValue value;
};

/// One entry of a PROTO's interface: `exposedField SFVec3f translation 0 0 0`.
struct InterfaceField {
  std::string kind;  ///< field, exposedField, eventIn or eventOut
  FieldType type{FieldType::kUnknown};
  std::string name;
  SourceLocation location;
  std::optional<FieldValue> default_value;  ///< none for events and EXTERNPROTO fields
};

struct ProtoDeclaration {
  std::string name;
  SourceLocation location;
  bool external{false};          ///< EXTERNPROTO: the interface only, the body is elsewhere
  std::vector<std::string> urls;  ///< EXTERNPROTO
  std::vector<InterfaceField> interface;
  std::vector<NodePtr> body;  ///< parsed (so errors in it are found) but not instantiated

  const InterfaceField* Find(std::string_view field_name) const;
};

struct Node {
  std::string type;      ///< Transform, Joint, ...
  std::string def_name;  ///< the DEF name, empty when none
  SourceLocation location;  ///< the node type name
  std::shared_ptr<const ProtoDeclaration> proto;  ///< set for PROTO instances
  std::vector<Field> fields;  ///< as written, in order

  /// The field as written on this node, or nullptr.
  const Field* Find(std::string_view field_name) const;
};

/// One parsed file.
struct Document {
  std::string path;  ///< as used in diagnostics
  std::vector<NodePtr> roots;
  std::vector<std::shared_ptr<const ProtoDeclaration>> protos;
  SourceLocation end;  ///< just past the last character
};

}  // namespace zmpkit::vrml
