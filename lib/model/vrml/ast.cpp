#include "model/vrml/ast.h"

#include <array>
#include <utility>

namespace zmpkit::vrml {

namespace {
constexpr std::array<std::pair<FieldType, std::string_view>, 20> kFieldTypeNames{{
    {FieldType::kSFBool, "SFBool"},         {FieldType::kSFColor, "SFColor"},
    {FieldType::kSFFloat, "SFFloat"},       {FieldType::kSFImage, "SFImage"},
    {FieldType::kSFInt32, "SFInt32"},       {FieldType::kSFNode, "SFNode"},
    {FieldType::kSFRotation, "SFRotation"}, {FieldType::kSFString, "SFString"},
    {FieldType::kSFTime, "SFTime"},         {FieldType::kSFVec2f, "SFVec2f"},
    {FieldType::kSFVec3f, "SFVec3f"},       {FieldType::kMFColor, "MFColor"},
    {FieldType::kMFFloat, "MFFloat"},       {FieldType::kMFInt32, "MFInt32"},
    {FieldType::kMFNode, "MFNode"},         {FieldType::kMFRotation, "MFRotation"},
    {FieldType::kMFString, "MFString"},     {FieldType::kMFTime, "MFTime"},
    {FieldType::kMFVec2f, "MFVec2f"},       {FieldType::kMFVec3f, "MFVec3f"},
}};
}  // namespace

std::string_view ToString(FieldType type) {
  for (const auto& [t, name] : kFieldTypeNames) {
    if (t == type) return name;
  }
  return "untyped";
}

std::optional<FieldType> FieldTypeFromName(std::string_view name) {
  for (const auto& [t, n] : kFieldTypeNames) {
    if (n == name) return t;
  }
  return std::nullopt;
}

const InterfaceField* ProtoDeclaration::Find(std::string_view field_name) const {
  for (const InterfaceField& field : interface) {
    if (field.name == field_name) return &field;
  }
  return nullptr;
}

const Field* Node::Find(std::string_view field_name) const {
  // The last occurrence wins, as in other VRML browsers (the parser warns about repeats).
  for (auto it = fields.rbegin(); it != fields.rend(); ++it) {
    if (it->name == field_name) return &*it;
  }
  return nullptr;
}

}  // namespace zmpkit::vrml
