#pragma once
/// @file
/// Reading the values of a Choreonoid `.body` file (YAML through yaml-cpp) with diagnostics that
/// name the file, line and column of the node at fault. Internal to the .body loader.
///
/// Choreonoid reads most keys under two spellings, the snake_case of format 2.0 and the camelCase
/// of format 1.0 (`joint_type` / `jointType`); `Find` takes both.

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::choreonoid {

/// 1-based line and column of a node (0 when yaml-cpp does not know).
int LineOf(const YAML::Node& node);
int ColumnOf(const YAML::Node& node);

class ValueReader {
 public:
  ValueReader(std::string path, DiagnosticSink& sink) : path_(std::move(path)), sink_(sink) {}

  const std::string& path() const { return path_; }
  bool failed() const { return failed_; }
  /// Angles (rotations, revolute joint ranges and velocities) are in degrees unless the header
  /// says `angleUnit: radian`, as in Choreonoid.
  void set_degrees(bool degrees) { degrees_ = degrees; }
  bool degrees() const { return degrees_; }
  double ToRadians(double angle) const;

  void Error(const YAML::Node& node, std::string message);
  void Warning(const YAML::Node& node, std::string message);
  void Note(const YAML::Node& node, std::string message);

  /// The value of the first of `keys` present in the map `node`, or an undefined node. `found`
  /// (when given) receives the key that matched.
  static YAML::Node Find(const YAML::Node& node, std::initializer_list<const char*> keys,
                         std::string* found = nullptr);

  /// A scalar as text; nullopt with an error naming `what` when the node is not a scalar.
  std::optional<std::string> String(const YAML::Node& node, std::string_view what);
  /// A number parsed from the scalar's exact text; nullopt with an error otherwise.
  std::optional<double> Number(const YAML::Node& node, std::string_view what);
  std::optional<int> Integer(const YAML::Node& node, std::string_view what);
  /// A list of exactly three numbers.
  std::optional<Eigen::Vector3d> Vector3(const YAML::Node& node, std::string_view what);
  /// `translation`: [x, y, z], or a list of such vectors, summed (Choreonoid's rule).
  std::optional<Eigen::Vector3d> Translation(const YAML::Node& node);
  /// `rotation`: [x, y, z, angle] (axis normalised, angle in the file's unit), or a list of
  /// them composed left to right (R = R1 R2 ...), as Choreonoid's scene reader does.
  std::optional<Eigen::Matrix3d> Rotation(const YAML::Node& node);
  /// `inertia`: 9 values row-major or 6 (xx, xy, xz, yy, yz, zz).
  std::optional<Eigen::Matrix3d> Inertia(const YAML::Node& node);

 private:
  std::optional<Eigen::Matrix3d> AxisAngle(const YAML::Node& node);

  std::string path_;
  DiagnosticSink& sink_;
  bool failed_{false};
  bool degrees_{true};
};

}  // namespace zmpkit::choreonoid
