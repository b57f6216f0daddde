#pragma once
/// @file
/// The field tables of the 54 standard VRML97 nodes (ISO/IEC 14772-1 clause 6), so the parser
/// can read each field by its type and reject a misspelt field name. Internal to the VRML loader.

#include <optional>
#include <string_view>

#include "model/vrml/ast.h"

namespace zmpkit::vrml {

/// True for the names of the standard VRML97 node types.
bool IsStandardNodeType(std::string_view node_type);

/// Whether the standard node type has a field table here. Script has none: its fields are
/// declared in its own body, so the parser reads them untyped.
bool HasFieldTable(std::string_view node_type);

/// The type of a field (field or exposedField) of a standard node, or nullopt when the node type
/// has no such field.
std::optional<FieldType> StandardFieldType(std::string_view node_type, std::string_view field_name);

}  // namespace zmpkit::vrml
