#pragma once
/// @file
/// VRML Shape nodes to zmpkit VisualShapes. Internal to the VRML loader.

#include <optional>

#include "model/vrml/fields.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::vrml {

/// The visual of `shape` (a Shape node) placed at X_LT in its link. nullopt when the shape has
/// no geometry zmpkit draws (no geometry, Text, ...; noted) or is malformed (an error through
/// `reader`).
///
/// Box, Sphere and Cylinder map to the VisualShape kinds. VRML cylinders (and cones) stand along
/// their local y axis while ours stand along z, so a cylinder's X_LG is X_LT * Rx(-90°): the shape
/// frame's z is the VRML y. Cones and IndexedFaceSets become inline triangle meshes (polygons
/// are fan-triangulated; `ccw FALSE` faces are flipped so every triangle is counter-clockwise).
/// The rgba is Material's diffuseColor with alpha = 1 - transparency.
std::optional<VisualShape> ShapeFromNode(const Document& doc, const Node& shape,
                                         const RigidTransform& X_LT, FieldReader& reader);

}  // namespace zmpkit::vrml
