#pragma once
// walk4-stabilized imported, analysed and made into a RobotSceneBuilder once for the 3-D tests.

#include <stdexcept>
#include <string>

#include "support/test_paths.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/render/scene3d.h"

namespace zmpkit::render::testing3d {

struct TrialAndAnalysis {
  Trial trial;
  ZmpAnalysis analysis;
};

inline TrialAndAnalysis LoadSample(const std::string& name) {
  CollectingSink sink;
  std::optional<ImportedTrial> imported = ImportTrial(::zmpkit::testing::Samples("trials/" + name), {}, sink);
  if (!imported) throw std::runtime_error("cannot import " + name);
  std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, AnalysisOptions{}, sink, name);
  if (!analysis) throw std::runtime_error("cannot analyse " + name);
  return {std::move(imported->trial), std::move(*analysis)};
}

inline const TrialAndAnalysis& Walk() {
  static const TrialAndAnalysis walk = LoadSample("walk4-stabilized");
  return walk;
}

inline const RobotSceneBuilder& WalkBuilder() {
  static const RobotSceneBuilder builder = [] {
    CollectingSink sink;
    std::optional<RobotSceneBuilder> made = RobotSceneBuilder::Create(Walk().trial, Walk().analysis, sink, "walk");
    if (!made) throw std::runtime_error("cannot make the scene builder of walk4-stabilized");
    return std::move(*made);
  }();
  return builder;
}

}  // namespace zmpkit::render::testing3d
