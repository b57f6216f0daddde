#pragma once
/// @file
/// The robot in 3-D at one instant, as pure data: what to draw, decided once, drawn by any 3-D
/// renderer (offscreen_renderer.h draws it with OSMesa). Nothing here knows about GL or pixels.
///
/// A Scene3D holds triangle meshes placed in world (the robot's links, the force arrows, the ZMP
/// and CoM markers), the floor (a grid at the ZMP plane), one directional light and a camera.
/// Meshes are tessellated once per trial and shared between frames (shared_ptr), so a scene per
/// video frame costs only poses.
///
/// RobotSceneBuilder makes the scenes of one trial: built once from the Trial (the model, the
/// logged base pose and joint positions) and its ZmpAnalysis (feet, CoPs, forces, ZMPs, CoM),
/// then asked for the scene at any time t.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/core/trial.h"
#include "zmpkit/render/scene.h"

namespace zmpkit::render {

/// A triangle mesh in its own frame M [m]. Vertices carry their normals (flat faces repeat a
/// corner once per face, so a box's faces stay sharp).
struct Mesh3D {
  std::vector<Eigen::Vector3f> positions;  ///< per vertex, in M [m]
  std::vector<Eigen::Vector3f> normals;    ///< per vertex, unit, pointing out of the solid
  std::vector<std::uint32_t> indices;      ///< 3 per triangle, counter-clockwise seen from outside
  /// The surface is closed and wound consistently, so its back faces are never seen: a renderer
  /// may skip them. False for meshes from files or inline data, which may be open.
  bool closed{false};
  std::size_t triangles() const { return indices.size() / 3; }
};

/// One mesh placed in world.
struct Object3D {
  enum class Kind {
    kLink,           ///< a shape of a robot link
    kForceArrow,     ///< part of a ground-reaction-force arrow (shaft or head)
    kActualZmp,      ///< the actual net ZMP (from the feet), a disc on the floor
    kReferenceZmp,   ///< the full multibody reference ZMP (from the motion), a disc on the floor
    kCom,            ///< the whole-body CoM, a sphere
    kComProjection,  ///< the CoM's vertical projection: the rod down to the floor and its foot
  };
  Kind kind{Kind::kLink};
  int link{-1};  ///< kLink: index into RobotModel::links; kForceArrow: index into ZmpAnalysis::feet
  std::shared_ptr<const Mesh3D> mesh;
  /// The mesh frame in world. The mesh is first scaled by `scale` along its own axes (unit
  /// markers and arrows stretched to size), then placed: p_W = X_WM * (scale ∘ p_M).
  RigidTransform X_WM;
  Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
  Color color;  ///< sRGB; alpha < 1 is drawn blended after the opaque objects
  /// Where something else hides it, drawn faintly over that (at kShowThroughAlpha): a force arrow
  /// inside the stance leg, a ZMP disc under the sole, the CoM inside the body stay visible.
  bool show_through{false};
};

/// The opacity of the hidden part of a show_through object.
inline constexpr double kShowThroughAlpha = 0.45;

/// The floor: the plane z to the horizon, with grid lines around `center` (under the camera's
/// target) that fade out with the distance from it.
struct Floor3D {
  bool visible{true};
  double z{0.0};                                  ///< the ZMP plane's height in world [m]
  Eigen::Vector2d center{Eigen::Vector2d::Zero()};  ///< [m]
  double half_size_m{4.0};                        ///< the grid lines reach no further from center
  double spacing_m{0.1};                          ///< between grid lines
  int major_every{5};                             ///< every n-th line is a major line (0.5 m)
  Color fill{0.86, 0.87, 0.88, 1.0};
  Color minor_line{0.74, 0.75, 0.77, 1.0};
  Color major_line{0.55, 0.56, 0.58, 1.0};
};

/// A directional light fixed to the camera, plus ambient light. A surface of colour c and unit
/// normal n is drawn c · (ambient + diffuse · max(0, n · to_light)) per channel, on the 0..1 sRGB
/// values (no gamma, no specular).
struct Light3D {
  /// Unit vector towards the light, in the camera frame C (x right, y up, z towards the viewer):
  /// over the camera's left shoulder by default.
  Eigen::Vector3d to_light_C{Eigen::Vector3d(-0.35, 0.6, 0.72).normalized()};
  double ambient{0.45};
  double diffuse{0.55};
};

/// A perspective camera looking at `target` from `distance` along the direction given by
/// `azimuth` (from +x towards +y, about world z) and `elevation` (above the horizontal):
///   p_WCamera = target + distance · (cos el · cos az, cos el · sin az, sin el).
/// The image's up is the direction of increasing elevation, (−sin el cos az, −sin el sin az,
/// cos el), so a top view (el = 90°) is well defined: its up is −(cos az, sin az, 0).
struct Camera {
  Eigen::Vector3d target{Eigen::Vector3d::Zero()};  ///< [m], world
  double distance_m{3.0};
  double azimuth_rad{0.0};
  double elevation_rad{0.0};
  double vertical_fov_rad{0.6};     ///< full vertical field of view (about 34°)
  double near_m{std::numeric_limits<double>::quiet_NaN()};  ///< NaN: distance / 50
  double far_m{std::numeric_limits<double>::quiet_NaN()};   ///< NaN: 20 · distance + 10 m
};

/// The camera frame C in world: origin at the camera, x right, y up, z pointing back from the
/// target to the camera (OpenGL's convention: the camera looks along −z).
RigidTransform CameraPose(const Camera& camera);
/// The near and far clip distances the camera resolves to (its own, or the defaults above).
double CameraNear(const Camera& camera);
double CameraFar(const Camera& camera);

enum class CameraPreset {
  kFront,         ///< from +x (the robot's front), 10° above the horizontal
  kSide,          ///< from −y (the robot's right), 5° above: x runs left to right, the sagittal plane
  kThreeQuarter,  ///< from the front right (azimuth −50°), 20° above
  kTop,           ///< from straight above, x to the right and y up, as the 2-D top view
};

std::string_view ToString(CameraPreset preset);  ///< "front", "side", "three-quarter", "top"
std::optional<CameraPreset> CameraPresetFromString(std::string_view name);

/// The preset's camera looking at `target`, as far away as it takes for a sphere of `radius_m`
/// about the target to fit the view (in both directions, for an image `aspect` = width / height).
Camera PresetCamera(CameraPreset preset, const Eigen::Vector3d& target, double radius_m, double aspect);

/// Everything drawn at one instant.
struct Scene3D {
  double t{std::numeric_limits<double>::quiet_NaN()};  ///< the time shown [s]
  /// False when the base pose or a joint position is unknown at t (masked samples): the robot is
  /// then left out (never drawn in a made-up pose); markers and arrows of known values still are.
  bool robot_known{false};
  std::vector<Object3D> objects;
  Floor3D floor;
  Light3D light;
  Camera camera;
  Color background{0.965, 0.97, 0.975, 1.0};
  /// The arrows' scale [m per N]: an arrow of length L shows a force of L / force_scale newtons.
  double force_scale_m_per_N{std::numeric_limits<double>::quiet_NaN()};
};

struct Scene3DOptions {
  CameraPreset preset{CameraPreset::kThreeQuarter};
  /// Keep the camera's target on the CoM's ground projection at t (at `target_height_m` above
  /// the floor), so the robot stays in view as it walks. Otherwise the target stays above the
  /// middle of the whole trial's CoM path and the camera is far enough to see all of it.
  bool follow{true};
  /// The target's height above the floor [m]; NaN: half the robot's height.
  double target_height_m{std::numeric_limits<double>::quiet_NaN()};
  /// Used as given when set (preset, follow and aspect are then ignored).
  std::optional<Camera> camera;
  /// Width / height of the image the scene is for: the preset's distance fits the view to it.
  double aspect{16.0 / 9.0};
  bool floor{true};
  bool force_arrows{true};
  /// [m per N]; NaN: the round value (1, 2 or 5 × 10^k) nearest to making the robot's weight
  /// half its height long.
  double force_scale_m_per_N{std::numeric_limits<double>::quiet_NaN()};
  bool markers{true};  ///< the ZMP discs, the CoM and its projection
};

/// What Create made of the model's shapes.
struct RobotSceneStats {
  std::size_t links{0};                  ///< in the model
  std::size_t links_with_visuals{0};
  /// No visual shape, or none that could be drawn (mesh files absent): their collision shapes are drawn.
  std::size_t links_from_collisions{0};
  /// Neither gave a shape to draw: stand-ins are drawn (a sphere on the joint, rods to the child
  /// joints, plates on the soles), so a robot whose mesh files are missing still shows its posture.
  std::size_t links_as_stand_ins{0};
  std::size_t links_without_shapes{0};   ///< of those, the links with no visual or collision shape at all
  std::size_t shapes{0};                 ///< tessellated and drawn
  std::size_t triangles{0};              ///< of the robot's meshes
  std::size_t skipped_mesh_files{0};     ///< kMesh with only a file (mesh_path) neither STL nor COLLADA, or unreadable
  std::size_t skipped_bad_shapes{0};     ///< a size not positive and finite, an index out of range
};

/// The scenes of one trial.
///
/// Interpolation at t between the samples k and k+1 around it (t_k ≤ t ≤ t_k+1, a = (t − t_k) /
/// (t_k+1 − t_k)): joint positions, the base position, the CoM, the CoPs, the forces and the ZMPs
/// linearly, the base orientation by slerp between the two samples' quaternions (the shorter way
/// round). A value needed with a weight above zero that is unknown (NaN, masked) makes the
/// interpolated value unknown: its object is left out. t before the first sample or after the last
/// shows that sample. The robot's pose is forward kinematics of the interpolated configuration.
class RobotSceneBuilder {
 public:
  /// Tessellates the model's shapes and reads the configuration series. nullopt after an error to
  /// `sink` (about `path`): no model, the analysis not of this trial (another length), a joint of
  /// the model not logged, no base pose for a floating base. What was skipped goes as a note.
  static std::optional<RobotSceneBuilder> Create(const Trial& trial, const ZmpAnalysis& analysis,
                                                 DiagnosticSink& sink, const std::string& path);

  /// The scene at time t [s] (t NaN: the first valid sample).
  Scene3D At(double t, const Scene3DOptions& options) const;

  const RobotSceneStats& stats() const { return stats_; }
  /// The model the scenes show (its link order is the order of LinkOrigins and of Object3D::link).
  const RobotModel& model() const { return *model_; }
  /// The time of the first sample whose configuration is fully known; NaN when there is none.
  double FirstValidTime() const;
  double StartTime() const;
  double EndTime() const;
  /// The robot's height [m]: its shapes' extent along z in the first valid sample (or the model's
  /// default pose when none), at least 0.1 m.
  double robot_height_m() const { return robot_height_m_; }
  /// The force scale the options resolve to [m per N].
  double ForceScale(const Scene3DOptions& options) const;

  /// Every link's origin in world at t, in model link order; NaN rows when the configuration is
  /// unknown there.
  std::vector<Eigen::Vector3d> LinkOrigins(double t) const;

  struct Impl;

 private:
  RobotSceneBuilder() = default;
  std::shared_ptr<const Impl> impl_;
  std::shared_ptr<const RobotModel> model_;
  RobotSceneStats stats_;
  double robot_height_m_{1.0};
};

}  // namespace zmpkit::render
