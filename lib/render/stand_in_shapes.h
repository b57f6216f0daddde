#pragma once
// Stand-in shapes for a link whose own shapes cannot be drawn (lib/render only): its mesh files are
// absent or unreadable, or it has none. A robot whose meshes are missing (a URDF copied without its
// package's meshes/ folder, as JVRC-1's often is) still shows its posture: a sphere on each joint,
// a rod from each link's origin to each child's joint, and a thin plate on each sole with a rod down
// to it.

#include <cstddef>
#include <vector>

#include "zmpkit/core/frames.h"
#include "zmpkit/model/robot_model.h"
#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {

struct StandInShape {
  RigidTransform X_LG;  ///< the shape in its link's frame
  Mesh3D mesh;
};

/// The stand-ins' joint radius [m]: a share of the extent of the model's link origins at q = 0,
/// so a small and a tall robot look alike (rods are thinner).
double StandInRadius(const RobotModel& model);

/// The stand-in shapes of `model.links[link]`, sized by `radius`.
std::vector<StandInShape> StandInShapes(const RobotModel& model, std::size_t link, double radius);

}  // namespace zmpkit::render
