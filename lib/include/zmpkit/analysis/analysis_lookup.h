#pragma once
/// @file
/// Looking up one result of an analysis by name: the overall comparison of two series, and the
/// support margin of a series. For the summaries of the CLI and of the batch reports, which both
/// read a few named numbers out of a ZmpAnalysis.

#include <string_view>
#include <vector>

#include "zmpkit/analysis/analysis.h"

namespace zmpkit {

/// The comparison of series `name_a` against `name_b` over the whole trial (scope "all"), or nullptr.
inline const Comparison* FindOverallComparison(const ZmpAnalysis& a, std::string_view name_a, std::string_view name_b) {
  for (const Comparison& c : a.comparisons) {
    if (c.a == name_a && c.b == name_b && c.scope == "all") return &c;
  }
  return nullptr;
}

/// The signed margin of series `name` to the support polygon, sample by sample, or nullptr.
inline const std::vector<double>* FindMargin(const ZmpAnalysis& a, std::string_view name) {
  for (const auto& [series, margin] : a.margins) {
    if (series == name) return &margin;
  }
  return nullptr;
}

}  // namespace zmpkit
