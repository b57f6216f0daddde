#pragma once
// Smaller SVG files (lib/render only). cairo writes path coordinates with up to six decimals of a
// point; at 0.01 pt (3.5 µm, a hundredth of a 300-dpi pixel) nothing drawn moves to the eye, and
// a 60 s, 1 kHz trial's time plots shrink by about a third (bench/RESULTS.md).

#include <string>
#include <string_view>

namespace zmpkit::render {

/// `svg` with every number inside a path's `d="..."` attribute rounded to `decimals` decimals,
/// trailing zeros dropped ("12.340000" -> "12.34", "-0.004" -> "0" at 2). Nothing else changes.
std::string RoundSvgPathNumbers(std::string_view svg, int decimals);

}  // namespace zmpkit::render
