#include "zmpkit/render/figures.h"

#include <optional>

#include "render/figure_assembly.h"
#include "render/figure_builders.h"

namespace zmpkit::render {
namespace {

struct FigureRecipe {
  const char* name;
  bool needs_feet;
  std::optional<FigureWithData> (*build)(const FigureInput&, std::string&);
};

// The order of the set (figures.h).
constexpr FigureRecipe kRecipes[] = {
    {kFig3Name, false, BuildReferenceZmpFigure},
    {kFig4Name, false, BuildPseudoZmpFigure},
    {kFig6Name, true, BuildActualZmpFigure},
    {kFig7Name, true, BuildReferenceVsActualFigure},
    {kTopViewName, false, BuildTopView},
    {kStabilityMarginName, true, BuildStabilityMarginFigure},
    {kFootForcesName, true, BuildFootForcesFigure},
    {kZmpErrorName, true, BuildZmpErrorFigure},
};

}  // namespace

FigureSet BuildFigureSet(const ZmpAnalysis& analysis, const FigureSetOptions& options) {
  FigureSet set;
  std::string reason;
  const std::optional<TimeWindow> window = ResolveWindow(analysis.t, options, reason);
  if (!window) {
    for (const FigureRecipe& recipe : kRecipes) set.skipped.push_back(std::string(recipe.name) + ": " + reason);
    return set;
  }
  const FigureInput input{analysis, *window, options};
  for (const FigureRecipe& recipe : kRecipes) {
    if (recipe.needs_feet && analysis.feet.empty()) {
      set.skipped.push_back(std::string(recipe.name) + ": the trial has no foot force sensors");
      continue;
    }
    reason.clear();
    if (std::optional<FigureWithData> figure = recipe.build(input, reason)) {
      set.figures.push_back(std::move(*figure));
    } else {
      set.skipped.push_back(std::string(recipe.name) + ": " + reason);
    }
  }
  return set;
}

}  // namespace zmpkit::render
