#include "model/vrml/lexer.h"

#include <charconv>
#include <cstdint>
#include <system_error>

#include <fmt/format.h>

#include "model/vrml/text.h"

namespace zmpkit::vrml {

namespace {

constexpr std::string_view kHeader = "#VRML V2.0";

bool IsWhitespace(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ',';
}

// Characters that end a token without belonging to it (ISO/IEC 14772-1 5.1.1).
bool IsDelimiter(unsigned char c) {
  return IsWhitespace(c) || c == '[' || c == ']' || c == '{' || c == '}' || c == '#' || c == '"';
}

// IdRestChars of the grammar: anything but control characters, space and " # ' , . [ \ ] { }.
// Bytes >= 0x80 are allowed so that UTF-8 names pass.
bool IsIdRest(unsigned char c) {
  if (c <= 0x20 || c == 0x7f) return false;
  switch (c) {
    case '"': case '#': case '\'': case ',': case '.': case '[': case '\\': case ']': case '{':
    case '}':
      return false;
    default:
      return true;
  }
}

// IdFirstChar additionally excludes digits, '+' and '-' (those start numbers).
bool IsIdFirst(unsigned char c) {
  return IsIdRest(c) && !(c >= '0' && c <= '9') && c != '+' && c != '-';
}

bool IsDigit(unsigned char c) { return c >= '0' && c <= '9'; }

// The length of the well-formed UTF-8 sequence at the start of `text` (1 for ASCII), or 0 if
// it is not one (stray continuation byte, truncated or overlong sequence, > U+10FFFF).
std::size_t Utf8SequenceLength(std::string_view text) {
  const auto c0 = static_cast<unsigned char>(text[0]);
  if (c0 < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80;
  unsigned char high = 0xBF;
  if (c0 >= 0xC2 && c0 <= 0xDF) {
    length = 2;
  } else if (c0 >= 0xE0 && c0 <= 0xEF) {
    length = 3;
    if (c0 == 0xE0) low = 0xA0;
    if (c0 == 0xED) high = 0x9F;  // no UTF-16 surrogates
  } else if (c0 >= 0xF0 && c0 <= 0xF4) {
    length = 4;
    if (c0 == 0xF0) low = 0x90;
    if (c0 == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (text.size() < length) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    if (c < (k == 1 ? low : 0x80) || c > (k == 1 ? high : 0xBF)) return 0;
  }
  return length;
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& path, DiagnosticSink& sink)
      : text_(text), path_(path), sink_(sink) {}

  std::optional<std::vector<Token>> Run() {
    if (!CheckHeader()) return std::nullopt;
    std::vector<Token> tokens;
    tokens.reserve(text_.size() / 4);
    while (true) {
      SkipWhitespaceAndComments();
      Token token;
      token.location = {line_, column_};
      if (pos_ >= text_.size()) {
        token.kind = TokenKind::kEnd;
        tokens.push_back(std::move(token));
        return tokens;
      }
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (c == '[' || c == ']' || c == '{' || c == '}') {
        token.kind = c == '[' ? TokenKind::kOpenBracket
                     : c == ']' ? TokenKind::kCloseBracket
                     : c == '{' ? TokenKind::kOpenBrace
                                : TokenKind::kCloseBrace;
        token.text = std::string(1, static_cast<char>(c));
        Advance();
      } else if (c == '"') {
        if (!LexString(token)) return std::nullopt;
      } else if (IsDigit(c) || c == '+' || c == '-' ||
                 (c == '.' && pos_ + 1 < text_.size() &&
                  IsDigit(static_cast<unsigned char>(text_[pos_ + 1])))) {
        if (!LexNumber(token)) return std::nullopt;
      } else if (c == '.') {
        token.kind = TokenKind::kPeriod;
        token.text = ".";
        Advance();
      } else if (IsIdFirst(c)) {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && IsIdRest(static_cast<unsigned char>(text_[pos_]))) {
          // Names may be UTF-8 (ISO/IEC 14772-1 5.1.1) but must be valid UTF-8: this is what
          // stops binary garbage at its first byte rather than deep inside a "name".
          const std::size_t length = Utf8SequenceLength(text_.substr(pos_));
          if (length == 0) {
            sink_.Error(path_, line_, column_,
                        fmt::format("{} is not valid UTF-8 in a name; expected a VRML97 text file",
                                    QuoteByte(static_cast<unsigned char>(text_[pos_]))));
            return std::nullopt;
          }
          for (std::size_t k = 0; k < length; ++k) Advance();
        }
        token.kind = TokenKind::kIdentifier;
        token.text = std::string(text_.substr(start, pos_ - start));
      } else {
        sink_.Error(path_, line_, column_,
                    fmt::format("unexpected character {} in VRML text; expected a name, a number, "
                                "a string or one of [ ] {{ }}",
                                QuoteByte(c)));
        return std::nullopt;
      }
      tokens.push_back(std::move(token));
    }
  }

 private:
  bool CheckHeader() {
    std::string_view rest = text_;
    if (rest.starts_with("\xEF\xBB\xBF")) {  // a UTF-8 byte-order mark, written by some editors
      rest.remove_prefix(3);
      pos_ = 3;
    }
    if (rest.empty()) {
      sink_.Error(path_, 1, 1, "empty file; expected a VRML97 file starting with '#VRML V2.0 utf8'");
      return false;
    }
    if (rest.starts_with(kHeader)) return true;
    const std::string first_line = Printable(rest.substr(0, rest.find('\n')), 40);
    if (rest.starts_with("#VRML V1.0")) {
      sink_.Error(path_, 1, 1, "VRML 1.0 files are not supported; expected '#VRML V2.0 utf8'");
    } else {
      sink_.Error(path_, 1, 1,
                  fmt::format("not a VRML97 file: the first line is \"{}\"; expected '#VRML V2.0 utf8'",
                              first_line));
    }
    return false;
  }

  void Advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  void SkipWhitespaceAndComments() {
    while (pos_ < text_.size()) {
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (IsWhitespace(c)) {
        Advance();
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') Advance();
      } else {
        return;
      }
    }
  }

  bool LexString(Token& token) {
    const SourceLocation start = {line_, column_};
    Advance();  // the opening quote
    std::string value;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      if (text_[pos_] == '\\') {
        // VRML97 5.3: a backslash escapes the next character (in practice `\"` and `\\`).
        Advance();
        if (pos_ >= text_.size()) break;
      }
      value.push_back(text_[pos_]);
      Advance();
    }
    if (pos_ >= text_.size()) {
      sink_.Error(path_, start.line, start.column,
                  "unterminated string: the file ends before its closing '\"'");
      return false;
    }
    Advance();  // the closing quote
    token.kind = TokenKind::kString;
    token.text = std::move(value);
    return true;
  }

  bool LexNumber(Token& token) {
    const std::size_t start = pos_;
    const SourceLocation location = {line_, column_};
    while (pos_ < text_.size() && !IsDelimiter(static_cast<unsigned char>(text_[pos_]))) Advance();
    const std::string_view written = text_.substr(start, pos_ - start);
    token.kind = TokenKind::kNumber;
    token.text = std::string(written);

    std::string_view digits = written;
    bool negative = false;
    if (!digits.empty() && (digits[0] == '+' || digits[0] == '-')) {
      negative = digits[0] == '-';
      digits.remove_prefix(1);
    }
    // SFInt32 may be written in hexadecimal (0x...), VRML97 5.3.
    if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
      std::int64_t value = 0;
      const char* first = digits.data() + 2;
      const char* last = digits.data() + digits.size();
      const auto [end, error] = std::from_chars(first, last, value, 16);
      if (error == std::errc() && end == last) {
        token.number = static_cast<double>(negative ? -value : value);
        token.integer = true;
        return true;
      }
      return BadNumber(location, written);
    }
    const char* first = digits.data();
    const char* last = digits.data() + digits.size();
    const bool only_digits_etc =
        !digits.empty() && digits.find_first_not_of("0123456789.eE+-") == std::string_view::npos &&
        digits[0] != '+' && digits[0] != '-';
    if (!only_digits_etc) return BadNumber(location, written);
    double value = 0.0;
    const auto [end, error] = std::from_chars(first, last, value, std::chars_format::general);
    if (error == std::errc::result_out_of_range) {
      sink_.Error(path_, location.line, location.column,
                  fmt::format("number '{}' is out of the range of a double", Printable(written, 40)));
      return false;
    }
    if (error != std::errc() || end != last) return BadNumber(location, written);
    token.number = negative ? -value : value;
    token.integer = digits.find_first_of(".eE") == std::string_view::npos;
    return true;
  }

  bool BadNumber(SourceLocation location, std::string_view written) {
    sink_.Error(path_, location.line, location.column,
                fmt::format("malformed number '{}'; expected a decimal number such as -1.5e-3 or an "
                            "integer such as 12 or 0x1F",
                            Printable(written, 40)));
    return false;
  }

  std::string_view text_;
  const std::string& path_;
  DiagnosticSink& sink_;
  std::size_t pos_{0};
  int line_{1};
  int column_{1};
};

}  // namespace

std::string Describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::kEnd:
      return "end of file";
    case TokenKind::kString:
      return fmt::format("string \"{}\"", Printable(token.text, 40));
    case TokenKind::kNumber:
      return fmt::format("number {}", Printable(token.text, 40));
    case TokenKind::kIdentifier:
      return fmt::format("'{}'", Printable(token.text, 40));
    default:
      return fmt::format("'{}'", token.text);
  }
}

std::optional<std::vector<Token>> Tokenize(std::string_view text, const std::string& path,
                                           DiagnosticSink& sink) {
  return Lexer(text, path, sink).Run();
}

}  // namespace zmpkit::vrml
