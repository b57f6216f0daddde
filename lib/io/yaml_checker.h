#pragma once
// A YAML section's reader base: every error at its node's line and column in the file, a map's keys
// checked strictly (an unknown key is an error naming the nearest valid one: a typo such as
// "rpy_units" must not pass as if it were absent), single values. The trial manifest's reader
// (manifest.cpp) and the MAT importer's `datasets:` section (hdf5/mat_datasets.cpp) build on it.

#include <span>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::io {

class YamlChecker {
 public:
  YamlChecker(std::string path, DiagnosticSink& sink) : path_(std::move(path)), sink_(sink) {}
  /// No error was reported.
  bool ok() const { return ok_; }
  /// The node's 1-based line, 0 when unknown.
  static int Line(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

  void Error(const YAML::Node& node, std::string message);
  /// Every key of the map `node` (in `where`, as the message names it) must be one of `valid`.
  void Keys(const YAML::Node& node, std::span<const std::string_view> valid, std::string_view where);
  /// The node's text, or empty after an error when it is not a single value.
  std::string String(const YAML::Node& node, const char* what);

 protected:
  std::string path_;
  DiagnosticSink& sink_;
  bool ok_{true};
};

}  // namespace zmpkit::io
