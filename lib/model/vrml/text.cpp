#include "model/vrml/text.h"

#include <fmt/format.h>

namespace zmpkit::vrml {

std::string Printable(std::string_view text, std::size_t max_length) {
  std::string out;
  const std::size_t n = text.size() < max_length ? text.size() : max_length;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      out += fmt::format("\\x{:02X}", c);
    }
  }
  if (text.size() > max_length) out += "...";
  return out;
}

std::string QuoteByte(unsigned char c) {
  if (c >= 0x20 && c < 0x7f) return fmt::format("'{}'", static_cast<char>(c));
  return fmt::format("byte 0x{:02X}", c);
}

}  // namespace zmpkit::vrml
