#pragma once
// One function per figure of the set (lib/render only). Each returns the figure with its CSV, or
// nullopt with `reason` set when the window holds nothing finite to draw. The ones that need foot
// sensors are only called when the analysis has feet (BuildFigureSet decides).

#include <optional>
#include <string>

#include "render/figure_assembly.h"

namespace zmpkit::render {

inline constexpr const char* kFig3Name = "fig3_reference_zmp";
inline constexpr const char* kFig4Name = "fig4_pseudo_zmp";
inline constexpr const char* kFig6Name = "fig6_actual_zmp";
inline constexpr const char* kFig7Name = "fig7_reference_vs_actual";
inline constexpr const char* kTopViewName = "top_view";
inline constexpr const char* kStabilityMarginName = "stability_margin";
inline constexpr const char* kFootForcesName = "foot_forces";
inline constexpr const char* kZmpErrorName = "zmp_error";

// reference_figures.cpp: from the motion (and, for fig7 and the error, the feet).
std::optional<FigureWithData> BuildReferenceZmpFigure(const FigureInput& input, std::string& reason);
std::optional<FigureWithData> BuildPseudoZmpFigure(const FigureInput& input, std::string& reason);
std::optional<FigureWithData> BuildReferenceVsActualFigure(const FigureInput& input, std::string& reason);
std::optional<FigureWithData> BuildZmpErrorFigure(const FigureInput& input, std::string& reason);

// sensor_figures.cpp: from the feet.
std::optional<FigureWithData> BuildActualZmpFigure(const FigureInput& input, std::string& reason);
std::optional<FigureWithData> BuildStabilityMarginFigure(const FigureInput& input, std::string& reason);
std::optional<FigureWithData> BuildFootForcesFigure(const FigureInput& input, std::string& reason);

// top_view.cpp
std::optional<FigureWithData> BuildTopView(const FigureInput& input, std::string& reason);

}  // namespace zmpkit::render
