#pragma once
/// @file
/// Text as the renderer is given it, made safe to draw, and the measuring the layout needs.

#include <string>
#include <string_view>
#include <vector>

namespace zmpkit::render {

/// Measures text as it will be drawn. The layout is computed with it before anything is drawn, and
/// the cairo renderer answers with the real font's metrics.
class TextMeasure {
 public:
  virtual ~TextMeasure() = default;
  /// Advance width of `text` [pt] at `size_pt`.
  virtual double Width(std::string_view text, double size_pt, bool bold) const = 0;
};

/// The text with every invalid UTF-8 byte replaced by '?' and every control character by a space.
/// cairo refuses invalid UTF-8 by putting the whole drawing into an error state.
std::string SanitizeUtf8(std::string_view text);

/// Breaks `text` at spaces into lines no wider than `width_pt`; a word wider than that gets a line
/// of its own. An empty text gives one empty line.
std::vector<std::string> WrapWords(std::string_view text, double width_pt, double size_pt,
                                   const TextMeasure& measure);

}  // namespace zmpkit::render
