#include "zmpkit/reports/html.h"

#include <fmt/format.h>

#include "zmpkit/reports/content_hash.h"

namespace zmpkit::reports {

std::string EscapeHtml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string SafeFileStem(std::string_view name) {
  std::string stem;
  for (char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    if (keep && stem.size() < 40) stem += c;
  }
  ContentHash hash;
  hash.Add(name);
  return fmt::format("{}{}{}", stem, stem.empty() ? "" : "-", hash.Hex().substr(0, 8));
}

}  // namespace zmpkit::reports
