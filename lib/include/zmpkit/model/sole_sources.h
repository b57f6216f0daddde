#pragma once
/// @file
/// Soles for models that draw no sole box: from the frames a model file names (a URDF's massless
/// `l_sole` link, an MJCF site, ...) and from the foot's shapes (an aligned box, else the footprint
/// of its meshes). Any loader calls AddSolesFromSources after its own sole sources (rsdf files)
/// have had their turn.
///
/// A sole's frame comes from a named frame whose name ends in "sole" (l_sole, r_sole, LeftSole,
/// l_foot_sole; not r_sole_skin_0), else from the shape that gives its polygon (the bottom of the
/// lowest box, the lowest point of the mesh footprint, axes those of the link). Its polygon comes
/// from the first of, on the frame's link: a box of its collisions, a box of its visuals, the
/// footprint of its collision meshes, of its visual meshes (STL or COLLADA files that exist; the
/// vertices within kFootprintBand of the lowest one along the frame's -z, their bounding rectangle
/// in the frame's xy plane). A named frame without any keeps an empty polygon (a trial manifest's
/// `soles:` can give it) and a warning says what to add.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {

/// How far above a mesh's lowest vertex (along the sole frame's z) vertices still count as the
/// sole's footprint [m].
inline constexpr double kFootprintBand = 0.001;

/// A frame that a model file names, fixed to a link.
struct NamedFrame {
  std::string name;
  int link{-1};         ///< the link (of the RobotModel) it is fixed to
  RigidTransform X_LF;  ///< the frame in that link
  int line{0};          ///< where the file defines it, for diagnostics (0: unknown)
};

/// Whether a frame's name says it is a sole frame: its lower-case form ends in "sole".
bool IsSoleFrameName(std::string_view name);

/// The polygon a sole with frame X_LF gets from `link`'s shapes (box, then mesh footprint; see
/// the file comment), with `origin` saying which. Empty when no shape gives one; `why` then
/// collects the mesh files that could not be read.
std::vector<Eigen::Vector2d> SolePolygonFromShapes(const Link& link, const RigidTransform& X_LF, std::string& origin,
                                                   std::vector<std::string>& why);

/// A sole from the footprint of `link`'s meshes (collisions, then visuals) when no frame is named:
/// the frame at the centre of the footprint's rectangle at the lowest vertex, axes those of the
/// link. nullopt when no mesh file of the link can be read.
std::optional<Sole> SoleFromMeshFootprint(int link_index, const Link& link, std::vector<std::string>& why);

/// What the caller will supply after loading (a trial manifest's `soles:`): no warning is given
/// for a foot they cover.
struct SuppliedSole {
  std::string name;
  std::string link;
  bool has_polygon{false};
};

/// Adds to model.soles a sole for each named sole frame (IsSoleFrameName) on a leg that has no sole
/// yet, with its polygon from SolePolygonFromShapes. One sole per leg: the first such frame in
/// `frames` order. `path_text` and the frames' lines place the diagnostics; a frame left without a
/// polygon is warned about unless a `supplied` sole of the same name has one.
void AddSolesFromNamedFrames(std::span<const NamedFrame> frames, RobotModel& model, const std::string& path_text,
                             std::span<const SuppliedSole> supplied, DiagnosticSink& sink);

/// Whether `link` is on a leg (the link itself, an ancestor or a descendant) that has a sole.
bool LegHasSole(const RobotModel& model, int link);

}  // namespace zmpkit
