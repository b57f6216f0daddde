#include "render/figure_styles.h"

#include <array>

namespace zmpkit::render {
namespace {

// Dash patterns [pt], distinct at a glance when printed in grey.
const std::vector<double> kSolid;
const std::vector<double> kDashed{4.0, 2.0};
const std::vector<double> kDashDot{4.0, 1.5, 1.0, 1.5};
const std::vector<double> kDotted{1.0, 1.5};
const std::vector<double> kLongDash{7.0, 2.5};
const std::vector<double> kDashDotDot{4.0, 1.5, 1.0, 1.5, 1.0, 1.5};

constexpr Color kGrey{0.35, 0.35, 0.35, 1.0};

}  // namespace

LineStyle PaletteStyle(std::size_t index) {
  const std::array<LineStyle, 6> palette = {
      LineStyle{okabe_ito::kBlack, 1.0, kSolid},          LineStyle{okabe_ito::kBlue, 1.0, kDashed},
      LineStyle{okabe_ito::kVermilion, 1.0, kDashDot},    LineStyle{okabe_ito::kBluishGreen, 1.2, kDotted},
      LineStyle{okabe_ito::kReddishPurple, 1.0, kLongDash}, LineStyle{okabe_ito::kOrange, 1.0, kDashDotDot},
  };
  return palette[index % palette.size()];
}

LineStyle ActualStyle() { return PaletteStyle(0); }
LineStyle FullStyle() { return PaletteStyle(1); }
LineStyle Eq4Style() { return PaletteStyle(2); }
LineStyle PlannedStyle() { return {okabe_ito::kBluishGreen, 1.0, kLongDash}; }
LineStyle ComStyle() { return {okabe_ito::kReddishPurple, 1.2, kDotted}; }
LineStyle MainStyle() { return PaletteStyle(0); }
LineStyle RawStyle() { return {Color{0.62, 0.62, 0.62, 1.0}, 0.5, kSolid}; }
LineStyle GuideStyle() { return {Color{0.5, 0.5, 0.5, 1.0}, 0.5, kSolid}; }

LineStyle FootStyle(std::size_t foot) {
  LineStyle style = PaletteStyle(foot + 1);
  style.width_pt = 0.7;
  return style;
}

LineStyle OnThresholdStyle() { return {kGrey, 0.7, kDashed}; }
LineStyle OffThresholdStyle() { return {kGrey, 0.7, kDotted}; }

Color WithAlpha(Color color, double alpha) {
  color.a = alpha;
  return color;
}

Color FootFill(std::size_t foot, double alpha) {
  const std::array<Color, 4> fills = {okabe_ito::kSkyBlue, okabe_ito::kOrange, okabe_ito::kBluishGreen,
                                      okabe_ito::kReddishPurple};
  return WithAlpha(fills[foot % fills.size()], alpha);
}

Color DoubleSupportFill() { return Color{0.5, 0.5, 0.5, 0.18}; }
Color FlightFill() { return WithAlpha(okabe_ito::kYellow, 0.35); }
Color NearZeroForceFill() { return WithAlpha(okabe_ito::kYellow, 0.45); }
Color SupportOutline() { return kGrey; }

double FigureWidthMm(FigureSetOptions::Column column) {
  return column == FigureSetOptions::Column::kDouble ? 174.0 : 84.0;
}

double FigureHeightMm(FigureSetOptions::Column column, std::size_t panels) {
  const double width = FigureWidthMm(column);
  if (panels <= 1) return 0.75 * width;
  return (1.1 + 0.35 * static_cast<double>(panels - 2)) * width;
}

}  // namespace zmpkit::render
