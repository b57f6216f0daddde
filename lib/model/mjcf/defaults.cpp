#include "model/mjcf/defaults.h"

namespace zmpkit::model_internal::mjcf {

Defaults::Defaults() { classes_["main"]; }

std::pair<const char*, const XMLElement*> Defaults::Lookup(std::string_view name, std::string_view kind,
                                                           std::string_view attribute) const {
  const auto cls = classes_.find(name);
  if (cls == classes_.end()) return {nullptr, nullptr};
  const auto values = cls->second.find(kind);
  if (values == cls->second.end()) return {nullptr, nullptr};
  const auto value = values->second.find(attribute);
  if (value == values->second.end()) return {nullptr, nullptr};
  return {value->second.text.c_str(), value->second.at};
}

}  // namespace zmpkit::model_internal::mjcf
