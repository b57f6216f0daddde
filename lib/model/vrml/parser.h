#pragma once
/// @file
/// A VRML97 parser (ISO/IEC 14772-1 clause 5 grammar): nodes, DEF/USE, PROTO and EXTERNPROTO
/// declarations with their interfaces and default values, ROUTEs (checked and dropped), Script
/// interfaces. Fields of standard nodes and of PROTO instances are read by their declared type,
/// so a wrong field name or a value of the wrong type is reported where it is written.
/// Internal to the VRML loader.

#include <optional>
#include <string>
#include <vector>

#include "model/vrml/ast.h"

namespace zmpkit::vrml {

/// Parses a whole file (from Tokenize). On the first error, reports it to `sink` with the
/// file, line and column and returns nullopt; warnings (a field given twice) do not stop it.
std::optional<Document> Parse(const std::vector<Token>& tokens, const std::string& path,
                              DiagnosticSink& sink);

}  // namespace zmpkit::vrml
