#pragma once
// Internal to the MJCF reader: <default> classes. A class holds, per element kind (joint, geom,
// site, mesh, material, ...), the attribute values its elements get when they do not set them;
// a nested class starts from its parent's values (MuJoCo's cascade). The top <default> is class
// "main", the class of every element that names none and is under no `childclass`. Not installed.

#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "model/mjcf/documents.h"

namespace zmpkit::model_internal::mjcf {

class Defaults {
 public:
  Defaults();
  /// Reads a top-level <default> element and the classes nested in it. Errors (a nested class
  /// without a name, a class defined twice) go to `docs`. `visit` is called with each element of
  /// a class and its kind, for the reader's checks of attributes it does not use.
  template <typename Visit>
  void Read(const XMLElement* top, const Documents& docs, Visit&& visit) {
    ReadClass(top, nullptr, docs, [&](const XMLElement* e) { visit(e); });
  }
  bool Has(std::string_view name) const { return classes_.find(name) != classes_.end(); }
  /// The value of `attribute` for a `kind` element of class `name` (nullptr when the class
  /// does not set it), and the <default>'s element that sets it.
  std::pair<const char*, const XMLElement*> Lookup(std::string_view name, std::string_view kind,
                                                   std::string_view attribute) const;

 private:
  struct Value {
    std::string text;
    const XMLElement* at{nullptr};
  };
  using Kinds = std::map<std::string, std::map<std::string, Value, std::less<>>, std::less<>>;
  template <typename Visit>
  void ReadClass(const XMLElement* element, const Kinds* parent, const Documents& docs, Visit&& visit);

  std::map<std::string, Kinds, std::less<>> classes_;
};

template <typename Visit>
void Defaults::ReadClass(const XMLElement* element, const Kinds* parent, const Documents& docs, Visit&& visit) {
  const char* name_attr = element->Attribute("class");
  std::string name = name_attr != nullptr ? name_attr : "";
  if (parent == nullptr) name = "main";  // MuJoCo names the top class "main", whatever it says
  if (name.empty()) {
    docs.Error(element, "", "a nested <default> has no 'class' attribute; expected the name of the class it defines");
    return;
  }
  if (parent != nullptr && classes_.count(name) != 0) {
    docs.Error(element, name, fmt::format("default class '{}' is defined twice; expected unique class names", name));
    return;
  }
  // A top-level <default> (there may be several, in includes) adds to its class.
  Kinds kinds = parent != nullptr ? *parent : classes_[name];
  std::vector<const XMLElement*> nested;
  for (const XMLElement* e : docs.Children(element)) {
    if (std::string_view(e->Name()) == "default") {
      nested.push_back(e);
      continue;
    }
    auto& values = kinds[e->Name()];
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
      values[a->Name()] = Value{a->Value(), e};
    }
    visit(e);
  }
  const Kinds& stored = classes_[name] = std::move(kinds);
  for (const XMLElement* e : nested) ReadClass(e, &stored, docs, visit);
}

}  // namespace zmpkit::model_internal::mjcf
