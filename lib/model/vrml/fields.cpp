#include "model/vrml/fields.h"

#include <cmath>

#include <fmt/format.h>

#include "model/vrml/text.h"
#include "zmpkit/core/frames.h"

namespace zmpkit::vrml {

const FieldValue* FindValue(const Node& node, std::string_view name) {
  if (const Field* field = node.Find(name)) return &field->value;
  if (node.proto) {
    if (const InterfaceField* declared = node.proto->Find(name)) {
      if (declared->default_value) return &*declared->default_value;
    }
  }
  return nullptr;
}

std::string NodeLabel(const Node& node) {
  if (node.def_name.empty()) return node.type;
  return fmt::format("{} '{}'", node.type, Printable(node.def_name, 60));
}

SourceLocation FieldReader::LocationOf(const Node& node, std::string_view name) {
  if (const Field* field = node.Find(name)) return field->value.location;
  return node.location;
}

void FieldReader::Error(const Document& doc, SourceLocation at, std::string message) {
  failed_ = true;
  sink_.Error(doc.path, at.line, at.column, std::move(message));
}
void FieldReader::Warning(const Document& doc, SourceLocation at, std::string message) {
  sink_.Warning(doc.path, at.line, at.column, std::move(message));
}
void FieldReader::Note(const Document& doc, SourceLocation at, std::string message) {
  sink_.Note(doc.path, at.line, at.column, std::move(message));
}

const std::vector<double>* FieldReader::FixedNumbers(const Document& doc, const Node& node,
                                                     std::string_view name, std::size_t count,
                                                     std::string_view what) {
  const FieldValue* value = FindValue(node, name);
  if (!value) return nullptr;
  if (value->numbers.size() != count) {
    Error(doc, LocationOf(node, name),
          fmt::format("field '{}' of {} holds {} numbers; expected {}", name, NodeLabel(node),
                      value->numbers.size(), what));
    return nullptr;
  }
  for (const double x : value->numbers) {
    if (!std::isfinite(x)) {
      Error(doc, LocationOf(node, name),
            fmt::format("field '{}' of {} holds {}; expected finite numbers", name, NodeLabel(node), x));
      return nullptr;
    }
  }
  return &value->numbers;
}

double FieldReader::Float(const Document& doc, const Node& node, std::string_view name,
                          double fallback) {
  const std::vector<double>* numbers = FixedNumbers(doc, node, name, 1, "1 (a number)");
  return numbers ? (*numbers)[0] : fallback;
}

int FieldReader::Int(const Document& doc, const Node& node, std::string_view name, int fallback) {
  const std::vector<double>* numbers = FixedNumbers(doc, node, name, 1, "1 (an integer)");
  if (!numbers) return fallback;
  const double x = (*numbers)[0];
  if (x != std::floor(x) || std::abs(x) > 2147483647.0) {
    Error(doc, LocationOf(node, name),
          fmt::format("field '{}' of {} is {}; expected an integer", name, NodeLabel(node), x));
    return fallback;
  }
  return static_cast<int>(x);
}

bool FieldReader::Bool(const Document& doc, const Node& node, std::string_view name, bool fallback) {
  const FieldValue* value = FindValue(node, name);
  if (!value) return fallback;
  if (value->bools.size() != 1) {
    Error(doc, LocationOf(node, name),
          fmt::format("field '{}' of {} is not TRUE or FALSE", name, NodeLabel(node)));
    return fallback;
  }
  return value->bools[0];
}

Eigen::Vector3d FieldReader::Vec3(const Document& doc, const Node& node, std::string_view name,
                                  const Eigen::Vector3d& fallback) {
  const std::vector<double>* numbers = FixedNumbers(doc, node, name, 3, "3 (x y z)");
  return numbers ? Eigen::Vector3d((*numbers)[0], (*numbers)[1], (*numbers)[2]) : fallback;
}

Eigen::Matrix3d FieldReader::Rotation(const Document& doc, const Node& node, std::string_view name) {
  const std::vector<double>* numbers = FixedNumbers(doc, node, name, 4, "4 (axis x y z, angle)");
  if (!numbers) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d axis((*numbers)[0], (*numbers)[1], (*numbers)[2]);
  const double angle = (*numbers)[3];
  const double norm = axis.norm();
  if (norm < 1e-12) {
    // "0 0 0 0" is written for "no rotation" by some exporters; only a real angle needs an axis.
    if (angle == 0.0) return Eigen::Matrix3d::Identity();
    Error(doc, LocationOf(node, name),
          fmt::format("field '{}' of {} rotates by {} rad about a zero axis; expected a non-zero axis",
                      name, NodeLabel(node), angle));
    return Eigen::Matrix3d::Identity();
  }
  // VRML does not require a unit axis (SampleRobot writes 0.707107 0.707107 with 6 digits).
  return AxisAngleToRotation(axis / norm, angle);
}

std::string FieldReader::String(const Document& doc, const Node& node, std::string_view name,
                                std::string fallback) {
  const FieldValue* value = FindValue(node, name);
  if (!value) return fallback;
  if (value->strings.size() != 1) {
    Error(doc, LocationOf(node, name),
          fmt::format("field '{}' of {} holds {} strings; expected one", name, NodeLabel(node),
                      value->strings.size()));
    return fallback;
  }
  return value->strings[0];
}

std::vector<double> FieldReader::Numbers(const Document& doc, const Node& node, std::string_view name) {
  const FieldValue* value = FindValue(node, name);
  if (!value) return {};
  for (const double x : value->numbers) {
    if (!std::isfinite(x)) {
      Error(doc, LocationOf(node, name),
            fmt::format("field '{}' of {} holds {}; expected finite numbers", name, NodeLabel(node), x));
      return {};
    }
  }
  return value->numbers;
}

const std::vector<NodePtr>& FieldReader::Nodes(const Node& node, std::string_view name) const {
  static const std::vector<NodePtr> kNone;
  const FieldValue* value = FindValue(node, name);
  return value ? value->nodes : kNone;
}

}  // namespace zmpkit::vrml
