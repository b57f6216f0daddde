#include "render/svg_compact.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace zmpkit::render {
namespace {

bool IsNumberChar(char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == 'e' || c == '+'; }

// Appends `text` (one number) rounded to `decimals`, without trailing zeros or a bare "-0".
void AppendRounded(std::string_view text, int decimals, std::string& out) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.find('.') == std::string_view::npos) {
    out.append(text);  // an integer, or not a plain number: as it was
    return;
  }
  char buffer[64];
  int length = std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  if (length <= 0 || length >= static_cast<int>(sizeof buffer)) {
    out.append(text);
    return;
  }
  std::string_view rounded(buffer, static_cast<std::size_t>(length));
  if (rounded.find('.') != std::string_view::npos) {
    while (rounded.back() == '0') rounded.remove_suffix(1);
    if (rounded.back() == '.') rounded.remove_suffix(1);
  }
  if (rounded == "-0") rounded = "0";
  out.append(rounded);
}

}  // namespace

std::string RoundSvgPathNumbers(std::string_view svg, int decimals) {
  constexpr std::string_view kOpen = " d=\"";
  std::string out;
  out.reserve(svg.size());
  std::size_t i = 0;
  for (std::size_t found = svg.find(kOpen); found != std::string_view::npos; found = svg.find(kOpen, i)) {
    const std::size_t begin = found + kOpen.size();
    const std::size_t close = svg.find('"', begin);
    if (close == std::string_view::npos) break;
    out.append(svg.substr(i, begin - i));
    for (std::size_t k = begin; k < close;) {
      if (!IsNumberChar(svg[k])) {
        out.push_back(svg[k++]);
        continue;
      }
      std::size_t e = k;
      while (e < close && IsNumberChar(svg[e])) ++e;
      AppendRounded(svg.substr(k, e - k), decimals, out);
      k = e;
    }
    out.push_back('"');
    i = close + 1;
  }
  out.append(svg.substr(i));
  return out;
}

}  // namespace zmpkit::render
