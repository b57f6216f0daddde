#include "model/choreonoid/yaml_values.h"

#include <cmath>
#include <system_error>

#include <fast_float/fast_float.h>
#include <fmt/format.h>

#include "zmpkit/core/frames.h"
#include "zmpkit/core/units.h"

namespace zmpkit::choreonoid {

int LineOf(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }
int ColumnOf(const YAML::Node& node) { return node.Mark().column >= 0 ? node.Mark().column + 1 : 0; }

double ValueReader::ToRadians(double angle) const { return degrees_ ? DegToRad(angle) : angle; }

void ValueReader::Error(const YAML::Node& node, std::string message) {
  sink_.Error(path_, LineOf(node), ColumnOf(node), std::move(message));
  failed_ = true;
}
void ValueReader::Warning(const YAML::Node& node, std::string message) {
  sink_.Warning(path_, LineOf(node), ColumnOf(node), std::move(message));
}
void ValueReader::Note(const YAML::Node& node, std::string message) {
  sink_.Note(path_, LineOf(node), ColumnOf(node), std::move(message));
}

YAML::Node ValueReader::Find(const YAML::Node& node, std::initializer_list<const char*> keys, std::string* found) {
  if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (const char* key : keys) {
    if (const YAML::Node value = node[key]) {
      if (found) *found = key;
      return value;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

std::optional<std::string> ValueReader::String(const YAML::Node& node, std::string_view what) {
  if (!node.IsScalar()) {
    Error(node, fmt::format("'{}' must be a single value, not a {}", what, node.IsMap() ? "map" : "list"));
    return std::nullopt;
  }
  return node.Scalar();
}

// Doubles are parsed from the exact text (fast_float rounds correctly), so a value means the same
// here as in any other reader of the file.
std::optional<double> ValueReader::Number(const YAML::Node& node, std::string_view what) {
  if (node.IsScalar()) {
    const std::string& text = node.Scalar();
    double value = 0;
    const char* first = text.data();
    if (!text.empty() && text[0] == '+') ++first;
    const auto result = fast_float::from_chars(first, text.data() + text.size(), value);
    if (result.ec == std::errc() && result.ptr == text.data() + text.size() && std::isfinite(value)) return value;
  }
  Error(node, fmt::format("'{}' is {}, expected a finite number", what,
                          node.IsScalar() ? fmt::format("\"{}\"", node.Scalar()) : std::string("not a single value")));
  return std::nullopt;
}

std::optional<int> ValueReader::Integer(const YAML::Node& node, std::string_view what) {
  const std::optional<double> value = Number(node, what);
  if (!value) return std::nullopt;
  if (*value != std::floor(*value) || std::abs(*value) > 1e9) {
    Error(node, fmt::format("'{}' is {}, expected a whole number", what, *value));
    return std::nullopt;
  }
  return static_cast<int>(*value);
}

std::optional<Eigen::Vector3d> ValueReader::Vector3(const YAML::Node& node, std::string_view what) {
  if (!node.IsSequence() || node.size() != 3) {
    Error(node, fmt::format("'{}' must be a list of 3 numbers [x, y, z]", what));
    return std::nullopt;
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const std::optional<double> value = Number(node[static_cast<std::size_t>(i)], what);
    if (!value) return std::nullopt;
    v[i] = *value;
  }
  return v;
}

std::optional<Eigen::Vector3d> ValueReader::Translation(const YAML::Node& node) {
  if (node.IsSequence() && node.size() > 0 && node[0].IsSequence()) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const YAML::Node& item : node) {
      const std::optional<Eigen::Vector3d> v = Vector3(item, "translation");
      if (!v) return std::nullopt;
      sum += *v;
    }
    return sum;
  }
  return Vector3(node, "translation");
}

std::optional<Eigen::Matrix3d> ValueReader::AxisAngle(const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 4) {
    Error(node, fmt::format("'rotation' must be [x, y, z, angle] (the angle in {}) or a list of those",
                            degrees_ ? "degrees" : "radians"));
    return std::nullopt;
  }
  double r[4];
  for (std::size_t i = 0; i < 4; ++i) {
    const std::optional<double> value = Number(node[i], "rotation");
    if (!value) return std::nullopt;
    r[i] = *value;
  }
  const Eigen::Vector3d axis(r[0], r[1], r[2]);
  if (axis.norm() < 1e-6) {
    Error(node, "the axis of 'rotation' is the zero vector; expected [x, y, z, angle] with a nonzero axis");
    return std::nullopt;
  }
  return AxisAngleToRotation(axis.normalized(), ToRadians(r[3]));
}

std::optional<Eigen::Matrix3d> ValueReader::Rotation(const YAML::Node& node) {
  if (node.IsSequence() && node.size() > 0 && node[0].IsSequence()) {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    for (const YAML::Node& item : node) {
      const std::optional<Eigen::Matrix3d> Ri = AxisAngle(item);
      if (!Ri) return std::nullopt;
      R = R * *Ri;
    }
    return R;
  }
  return AxisAngle(node);
}

std::optional<Eigen::Matrix3d> ValueReader::Inertia(const YAML::Node& node) {
  if (!node.IsSequence() || (node.size() != 9 && node.size() != 6)) {
    Error(node, "'inertia' must be a list of 9 numbers (row-major 3x3) or 6 (xx, xy, xz, yy, yz, zz) [kg m^2]");
    return std::nullopt;
  }
  std::vector<double> v;
  for (const YAML::Node& item : node) {
    const std::optional<double> value = Number(item, "inertia");
    if (!value) return std::nullopt;
    v.push_back(*value);
  }
  Eigen::Matrix3d I;
  if (v.size() == 9) {
    for (int i = 0; i < 9; ++i) I(i / 3, i % 3) = v[static_cast<std::size_t>(i)];
  } else {
    I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  }
  return I;
}

}  // namespace zmpkit::choreonoid
