#pragma once
/// @file
/// The numbers at the cursor, as the lines of the viewer's panel: t, the sample, the phase, each
/// foot's f_z and contact, every ZMP, the error of the reference against the actual ZMP, the
/// margins, the flags active there. Pure text, so it is tested without drawing.

#include <cstddef>
#include <string>
#include <vector>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/viewer/navigation.h"

namespace zmpkit::viewer {

struct PanelLine {
  enum class Kind { kHeading, kValue, kWarning };
  Kind kind{Kind::kValue};
  std::string text;
};

/// The panel at sample k. Unknown values read "masked", never a number.
std::vector<PanelLine> NumbersAt(const ZmpAnalysis& analysis, const Navigation& navigation, std::size_t k);

}  // namespace zmpkit::viewer
