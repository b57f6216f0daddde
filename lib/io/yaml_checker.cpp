#include "io/yaml_checker.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/manifest_keys.h"

namespace zmpkit::io {

void YamlChecker::Error(const YAML::Node& node, std::string message) {
  const YAML::Mark mark = node.Mark();
  sink_.Error(path_, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0, std::move(message));
  ok_ = false;
}

void YamlChecker::Keys(const YAML::Node& node, std::span<const std::string_view> valid, std::string_view where) {
  if (!node.IsMap()) return;
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    const std::string nearest = NearestKey(key, valid);
    Error(entry.first, fmt::format("unknown key \"{}\" in {}{}; expected one of {}", key, where,
                                   nearest.empty() ? std::string() : fmt::format(" (did you mean \"{}\"?)", nearest),
                                   fmt::join(valid, ", ")));
  }
}

std::string YamlChecker::String(const YAML::Node& node, const char* what) {
  if (!node.IsScalar()) {
    Error(node, fmt::format("'{}' must be a single value", what));
    return {};
  }
  return node.Scalar();
}

}  // namespace zmpkit::io
