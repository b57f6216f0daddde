#pragma once
/// @file
/// Tokens of a VRML97 file (ISO/IEC 14772-1, clause 5): identifiers, numbers, strings and the
/// four brackets, each with its 1-based line and column. Commas are whitespace and `#` starts a
/// comment, as the standard says. Internal to the VRML loader.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::vrml {

struct SourceLocation {
  int line{0};
  int column{0};
};

enum class TokenKind {
  kIdentifier,
  kNumber,
  kString,
  kOpenBracket,   ///< [
  kCloseBracket,  ///< ]
  kOpenBrace,     ///< {
  kCloseBrace,    ///< }
  kPeriod,        ///< . (only in ROUTE statements: `ROUTE a.b TO c.d`)
  kEnd,           ///< end of file; its location is just past the last character
};

struct Token {
  TokenKind kind{TokenKind::kEnd};
  std::string text;      ///< identifier name, string contents (unescaped), number as written
  double number{0.0};    ///< kNumber: the value
  bool integer{false};   ///< kNumber: written without '.' or exponent (SFInt32 accepts only these)
  SourceLocation location;
};

/// A short human-readable form of a token for messages: `'abc'`, `"text"`, `'['`, `end of file`.
std::string Describe(const Token& token);

/// Splits `text` into tokens, ending with one kEnd token. The `#VRML V2.0` header line must be
/// the first line (it is a comment to the grammar but names the format). On the first bad byte,
/// unterminated string or malformed number, reports one error to `sink` and returns nullopt.
std::optional<std::vector<Token>> Tokenize(std::string_view text, const std::string& path,
                                           DiagnosticSink& sink);

}  // namespace zmpkit::vrml
