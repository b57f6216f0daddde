// The camera of a 3-D scene (scene3d.h): its frame from target, distance and angles, and presets.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

}  // namespace

RigidTransform CameraPose(const Camera& camera) {
  const double ca = std::cos(camera.azimuth_rad), sa = std::sin(camera.azimuth_rad);
  const double ce = std::cos(camera.elevation_rad), se = std::sin(camera.elevation_rad);
  const Eigen::Vector3d back(ce * ca, ce * sa, se);    // from the target to the camera: C's z
  const Eigen::Vector3d up(-se * ca, -se * sa, ce);    // d(back)/d(elevation): C's y
  RigidTransform X_WC;
  X_WC.R.col(0) = up.cross(back);                      // x = y × z: to the right
  X_WC.R.col(1) = up;
  X_WC.R.col(2) = back;
  X_WC.p = camera.target + camera.distance_m * back;
  return X_WC;
}

double CameraNear(const Camera& camera) {
  return std::isfinite(camera.near_m) && camera.near_m > 0.0 ? camera.near_m : camera.distance_m / 50.0;
}

double CameraFar(const Camera& camera) {
  return std::isfinite(camera.far_m) && camera.far_m > CameraNear(camera) ? camera.far_m
                                                                          : 20.0 * camera.distance_m + 10.0;
}

std::string_view ToString(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::kFront:
      return "front";
    case CameraPreset::kSide:
      return "side";
    case CameraPreset::kThreeQuarter:
      return "three-quarter";
    case CameraPreset::kTop:
      return "top";
  }
  return "";
}

std::optional<CameraPreset> CameraPresetFromString(std::string_view name) {
  for (const CameraPreset preset :
       {CameraPreset::kFront, CameraPreset::kSide, CameraPreset::kThreeQuarter, CameraPreset::kTop}) {
    if (name == ToString(preset)) return preset;
  }
  return std::nullopt;
}

Camera PresetCamera(CameraPreset preset, const Eigen::Vector3d& target, double radius_m, double aspect) {
  Camera camera;
  camera.target = target;
  switch (preset) {
    case CameraPreset::kFront:
      camera.azimuth_rad = 0.0;
      camera.elevation_rad = 10.0 * kDegree;
      break;
    case CameraPreset::kSide:
      camera.azimuth_rad = -90.0 * kDegree;
      camera.elevation_rad = 5.0 * kDegree;
      break;
    case CameraPreset::kThreeQuarter:
      camera.azimuth_rad = -50.0 * kDegree;
      camera.elevation_rad = 20.0 * kDegree;
      break;
    case CameraPreset::kTop:
      camera.azimuth_rad = -90.0 * kDegree;
      camera.elevation_rad = 90.0 * kDegree;
      break;
  }
  // The narrower of the two fields of view must hold the sphere: its silhouette's half angle is
  // asin(radius / distance).
  const double half_v = 0.5 * camera.vertical_fov_rad;
  const double safe_aspect = std::isfinite(aspect) && aspect > 0.0 ? aspect : 1.0;
  const double half_h = std::atan(safe_aspect * std::tan(half_v));
  camera.distance_m = std::max(radius_m, 1e-3) / std::sin(std::min(half_v, half_h));
  return camera;
}

}  // namespace zmpkit::render
