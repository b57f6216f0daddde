#pragma once
// The notes under each figure (lib/render only): the trial and the settings that shaped the data,
// from ZmpAnalysis::options, so a figure read on its own says how it was made.

#include <string>

#include "render/figure_assembly.h"
#include "zmpkit/analysis/analysis.h"

namespace zmpkit::render {

/// "trial walk4-stabilized: 0 to 5.86 s, 100 Hz", or windowed "trial walk4-stabilized: 2 to 3 s of 0 to 5.86 s, 100 Hz".
std::string TrialNote(const ZmpAnalysis& analysis, const TimeWindow& window);
/// "motion: Butterworth 2nd order 25 Hz zero-phase; Savitzky-Golay order 3, 0.03 s (5 samples)".
std::string SmoothingNote(const ZmpAnalysis& analysis);
/// What the raw series are.
std::string RawNote();
/// "contact: on 30 N, off 15 N, min 0.03 s / 0.03 s (contact / gap)".
std::string ContactNote(const ZmpAnalysis& analysis);
/// "foot wrenches: as logged; mass below the sensors added back".
std::string WrenchNote(const ZmpAnalysis& analysis);
/// "h_ref 0.54 m (mean CoM height above the ZMP plane)".
std::string HrefNote(const ZmpAnalysis& analysis);
/// "ZMP plane z = 0 m, g = 9.80665 m/s²".
std::string PlaneNote(const ZmpAnalysis& analysis);

}  // namespace zmpkit::render
