#pragma once
// The figure set's one palette (lib/render only): colours from the Okabe-Ito set, each paired with
// its own dash pattern so series stay apart in grayscale and for colour-blind readers, and the
// page sizes of a journal's columns.

#include <cstddef>

#include "zmpkit/render/figures.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// Okabe & Ito's colour-blind-safe set (sRGB).
namespace okabe_ito {
inline constexpr Color kBlack{0.0, 0.0, 0.0, 1.0};
inline constexpr Color kOrange{230 / 255.0, 159 / 255.0, 0.0, 1.0};
inline constexpr Color kSkyBlue{86 / 255.0, 180 / 255.0, 233 / 255.0, 1.0};
inline constexpr Color kBluishGreen{0.0, 158 / 255.0, 115 / 255.0, 1.0};
inline constexpr Color kYellow{240 / 255.0, 228 / 255.0, 66 / 255.0, 1.0};
inline constexpr Color kBlue{0.0, 114 / 255.0, 178 / 255.0, 1.0};
inline constexpr Color kVermilion{213 / 255.0, 94 / 255.0, 0.0, 1.0};
inline constexpr Color kReddishPurple{204 / 255.0, 121 / 255.0, 167 / 255.0, 1.0};
}  // namespace okabe_ito

/// The series styles, in the order a figure hands them out: black solid, blue dashed, vermilion
/// dash-dot, bluish green dotted, reddish purple long dashes, orange dash-dot-dot; then again.
LineStyle PaletteStyle(std::size_t index);

/// What each kind of series is drawn with, the same in every figure.
LineStyle ActualStyle();     ///< zmp_actual: black solid
LineStyle FullStyle();       ///< zmp_full: blue dashed
LineStyle Eq4Style();        ///< zmp_eq4 beside others: vermilion dash-dot
LineStyle PlannedStyle();    ///< planned_zmp: bluish green long dashes
LineStyle ComStyle();        ///< the CoM's projection: reddish purple dotted
LineStyle MainStyle();       ///< the one series a figure is about: black solid
LineStyle RawStyle();        ///< a raw (unsmoothed) companion: thin, light grey
LineStyle GuideStyle();      ///< a zero line: thin grey, not in the legend
/// A foot's series (left foot 0 blue dashed, right foot 1 vermilion dash-dot, more feet go on
/// through the palette); thin, since per-foot CoPs spike.
LineStyle FootStyle(std::size_t foot);
LineStyle OnThresholdStyle();   ///< contact on threshold: dark grey dashed
LineStyle OffThresholdStyle();  ///< contact off threshold: dark grey dotted

Color WithAlpha(Color color, double alpha);
Color FootFill(std::size_t foot, double alpha);  ///< light tints: sky blue, orange, ...
Color DoubleSupportFill();
Color FlightFill();
Color NearZeroForceFill();
Color SupportOutline();

/// 84 mm (one column) or 174 mm (two).
double FigureWidthMm(FigureSetOptions::Column column);
/// 0.75 of the width for one panel, 1.1 for two, 0.35 more for each further panel.
double FigureHeightMm(FigureSetOptions::Column column, std::size_t panels);

}  // namespace zmpkit::render
