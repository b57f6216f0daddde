#pragma once
// Internal: finding soles for the URDF and MJCF loaders. rsdf sidecar files (the mc_rtc /
// jvrc_description format) name planar surfaces on links; failing those, a named sole frame
// (sole_sources.h), then a foot link's lowest axis-aligned box (SoleFromLowestBox), then the
// footprint of its meshes gives the sole.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/model/loader.h"
#include "zmpkit/model/robot_model.h"
#include "zmpkit/model/sole_sources.h"

namespace zmpkit::model_internal {

/// One <planar_surface name link> of an rsdf file: its frame in the link and its polygon.
struct PlanarSurface {
  std::string name;
  std::string link;
  RigidTransform X_LF;
  std::vector<Eigen::Vector2d> points_F;
  std::string file;  ///< as reported in diagnostics
  int line{0};
};

/// Reads every <planar_surface> of an rsdf file (other surface kinds are skipped). Returns false
/// after an error when the file is unreadable or a surface is malformed; surfaces read before
/// the problem are kept.
bool ReadRsdfFile(const std::filesystem::path& file, std::vector<PlanarSurface>& surfaces,
                  DiagnosticSink& sink);

/// `*.rsdf` beside `model_path` and in `<model dir>/../rsdf/<robot_name>/`, each list sorted by
/// file name.
std::vector<std::filesystem::path> FindRsdfFiles(const std::filesystem::path& model_path,
                                                 const std::string& robot_name);

/// True for names that look like a foot: containing "foot", "ankle" or "sole", any case.
bool LooksLikeFoot(std::string_view name);

/// The links whose soles are wanted: `options.foot_links` when given (unknown names are warned
/// about), else the foot-looking links with no foot-looking descendant (the ends of the legs).
std::vector<int> FindFootLinks(const RobotModel& model, const ModelLoadOptions& options,
                               const std::string& path_text, DiagnosticSink& sink);

/// Soles from rsdf surfaces: per link, the surface named exactly "LeftFoot" or "RightFoot",
/// else the first one read. Only surfaces on foot links count (on `options.foot_links` when
/// given, else surfaces or links whose names look like feet); surfaces on links the model lacks
/// are warned about. Appends to model.soles.
void AddSolesFromSurfaces(const std::vector<PlanarSurface>& surfaces, const ModelLoadOptions& options,
                          RobotModel& model, DiagnosticSink& sink);

/// For every foot link (FindFootLinks) whose leg has no sole yet (no sole on the link, its
/// ancestors or descendants): the lowest box of its collision shapes, else of its visual shapes,
/// else the footprint of its meshes (SoleFromMeshFootprint), trying the link and then its
/// foot-looking ancestors. A warning names feet left without a sole, unless a sole in
/// options.supplied_soles is on their leg.
void AddSolesFromBoxes(const ModelLoadOptions& options, const std::string& path_text,
                       RobotModel& model, DiagnosticSink& sink);

/// The frames a URDF names: every link without <inertial>, <visual> or <collision> hung on fixed
/// joints, placed in the first link up its chain that has any (or moves), with the line of its
/// joint. For AddSolesFromNamedFrames (sole_sources.h).
std::vector<NamedFrame> FramesOfMasslessLinks(const RobotModel& model);

}  // namespace zmpkit::model_internal
