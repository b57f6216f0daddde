#pragma once
/// @file
/// The `elements` of a Choreonoid `.body` link: Transform, Group, RigidBody, Visual, Collision,
/// Shape, Resource and devices, nested. Internal to the .body loader.
///
/// As Choreonoid's StdBodyLoader: a Transform's (and every transform-derived node's) translation
/// and rotation apply to what it holds; a RigidBody's centre of mass and inertia are taken into
/// the link frame through the transforms above it; sensors take the pose of the transforms above
/// them and their own. Shapes outside any Visual/Collision node are both.

#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "model/choreonoid/yaml_values.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::choreonoid {

/// A body's mass properties in the link frame: mass, CoM, inertia about the CoM.
struct MassPart {
  double mass{0.0};
  Eigen::Vector3d p_LC{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d I_C_L{Eigen::Matrix3d::Zero()};
};

/// What a link's elements hold, in the link frame.
struct LinkContents {
  std::vector<MassPart> parts;  ///< the RigidBody elements, in file order
  std::vector<VisualShape> visuals;
  std::vector<int> visual_lines;  ///< the line of each visual's Shape
  std::vector<VisualShape> collisions;
  std::vector<int> collision_lines;
  std::vector<Sensor> sensors;  ///< `link` left for the caller
  std::vector<int> sensor_lines;
};

/// Combines mass parts as Choreonoid does: total mass, mass-weighted CoM, inertias summed about
/// that CoM by the parallel-axis theorem. A total mass of zero gives a zero CoM and inertia.
MassPart CombineMassParts(const std::vector<MassPart>& parts);

class ElementReader {
 public:
  /// `directory`: the .body file's folder, for relative resource uris.
  ElementReader(ValueReader& reader, std::filesystem::path directory)
      : reader_(reader), directory_(std::move(directory)) {}

  /// Reads a link's `elements` (a list of nodes with `type`, one such node, or a map from type to
  /// node) into `out`.
  void Read(const YAML::Node& elements, LinkContents& out);

 private:
  enum class Target { kBoth, kVisual, kCollision };
  void ReadElements(const YAML::Node& elements, const RigidTransform& X_LT, Target target, int depth,
                    LinkContents& out);
  void ReadNode(const YAML::Node& node, const std::string& type, const RigidTransform& X_LT, Target target,
                int depth, LinkContents& out);
  // The node's own translation/rotation applied to X_LT; false after an error.
  bool Local(const YAML::Node& node, const RigidTransform& X_LT, RigidTransform& X_LN);
  void ReadShape(const YAML::Node& node, const RigidTransform& X_LT, Target target, LinkContents& out);
  void ReadGeometry(const YAML::Node& geometry, const RigidTransform& X_LS, const Eigen::Vector4d& rgba,
                    int line, Target target, LinkContents& out);
  bool ReadMesh(const YAML::Node& geometry, bool triangles_only, VisualShape& shape);
  void ReadRigidBody(const YAML::Node& node, const RigidTransform& X_LB, LinkContents& out);
  void AddShape(VisualShape shape, int line, Target target, LinkContents& out);
  std::string ResolveUri(const std::string& uri) const;

  ValueReader& reader_;
  std::filesystem::path directory_;
  long visits_{0};  // elements read, bounded: YAML aliases can repeat a subtree many times over
  bool budget_reported_{false};
};

}  // namespace zmpkit::choreonoid
