#include "io/hdf5/yarp_logger_layout.h"

#include <fmt/format.h>

namespace zmpkit::io::hdf5 {

namespace {

bool IsBookkeeping(const std::string& name) { return name == "#refs#" || name == "#subsystem#"; }

void Walk(const File& file, const std::string& group, int depth, YarpLayout& layout) {
  if (depth > 32) throw Error(fmt::format("'{}': groups nested deeper than 32", group));
  const std::vector<Child> children = file.Children(group);
  const auto kind_of = [&](const char* name) {
    for (const Child& c : children) {
      if (c.name == name) return c.kind;
    }
    return Kind::kOther;
  };
  const std::string prefix = group == "/" ? "" : group;
  if (kind_of("description_list") == Kind::kDataset && layout.description_list_path.empty()) {
    layout.description_list_path = prefix + "/description_list";
    layout.description_list = file.ReadStrings(layout.description_list_path);
  }
  const Kind data = kind_of("data");
  if (data == Kind::kDataset) {
    if (kind_of("timestamps") != Kind::kDataset) {
      throw Error(fmt::format("'{}' has 'data' but no 'timestamps' dataset: a YARP logger signal needs both", group));
    }
    YarpSignal signal{group, {}};
    if (kind_of("elements_names") == Kind::kDataset) signal.elements_names = file.ReadStrings(prefix + "/elements_names");
    layout.signals.push_back(std::move(signal));
    return;
  }
  if (data == Kind::kGroup) {
    // robometry's text log: `data` a struct of cells (level, text), not numbers.
    layout.skipped.push_back(fmt::format("{}: 'data' is a group (a text log), not a numeric signal", group));
    return;
  }
  for (const Child& child : children) {
    if (child.kind == Kind::kGroup && !IsBookkeeping(child.name)) Walk(file, prefix + "/" + child.name, depth + 1, layout);
  }
}

bool Find(const File& file, const std::string& group, int depth) {
  if (depth > 32) return false;
  // A group with a `data` dataset: a signal (or one missing its timestamps, which the walk reports).
  const std::vector<Child> children = file.Children(group);
  for (const Child& c : children) {
    if (group != "/" && c.name == "data" && c.kind == Kind::kDataset) return true;
  }
  const std::string prefix = group == "/" ? "" : group;
  for (const Child& child : children) {
    if (child.kind == Kind::kGroup && !IsBookkeeping(child.name) && Find(file, prefix + "/" + child.name, depth + 1)) return true;
  }
  return false;
}

}  // namespace

YarpLayout FindYarpSignals(const File& file, const std::string& root) {
  YarpLayout layout;
  Walk(file, root, 0, layout);
  return layout;
}

bool HasYarpSignals(const File& file) { return Find(file, "/", 0); }

}  // namespace zmpkit::io::hdf5
