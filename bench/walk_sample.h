#pragma once
// The benchmarks' sample trial, walk4-stabilized, imported and analysed once per program.
// Needs ZMPKIT_SAMPLES_DIR (bench/CMakeLists.txt).

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/io/importer.h"

namespace zmpkit::bench {

struct WalkSample {
  Trial trial;
  ZmpAnalysis analysis;
};

inline const WalkSample& Walk() {
  static const WalkSample sample = [] {
    CollectingSink sink;
    std::optional<ImportedTrial> imported =
        ImportTrial(std::filesystem::path(ZMPKIT_SAMPLES_DIR) / "trials/walk4-stabilized", {}, sink);
    if (!imported) throw std::runtime_error("cannot import walk4-stabilized");
    std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, "walk4-stabilized");
    if (!analysis) throw std::runtime_error("cannot analyse walk4-stabilized");
    return WalkSample{std::move(imported->trial), std::move(*analysis)};
  }();
  return sample;
}

}  // namespace zmpkit::bench
