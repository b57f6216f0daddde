#include "render/stand_in_shapes.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "render/tessellate.h"
#include "zmpkit/model/kinematics.h"

namespace zmpkit::render {
namespace {

constexpr double kRadiusShare = 0.02;     // of the link origins' extent: 3 cm for a 1.5 m robot
constexpr double kMinRadius = 0.004;      // a model of one link, or all origins at one point
constexpr double kRodShare = 0.5;         // a rod's radius, of a joint's
constexpr double kPlateShare = 0.6;       // a sole plate's thickness, of a joint's radius
constexpr int kStandInSlices = 16;        // stand-ins are small on screen: coarser than the model's shapes

// The rotation taking z to the unit vector `d`.
Eigen::Matrix3d AlongZ(const Eigen::Vector3d& d) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
}

}  // namespace

double StandInRadius(const RobotModel& model) {
  KinematicsData data = MakeKinematicsData(model);
  CalcForwardKinematics(model, DefaultBasePose(model), std::vector<double>(static_cast<std::size_t>(model.nq()), 0.0), data);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const RigidTransform& X_WL : data.X_WL) {
    lo = lo.cwiseMin(X_WL.p);
    hi = hi.cwiseMax(X_WL.p);
  }
  const double extent = data.X_WL.empty() ? 0.0 : (hi - lo).maxCoeff();
  return std::max(kMinRadius, kRadiusShare * extent);
}

std::vector<StandInShape> StandInShapes(const RobotModel& model, std::size_t link, double radius) {
  std::vector<StandInShape> shapes;
  shapes.push_back({RigidTransform::Identity(), SphereMesh(radius, kStandInSlices, kStandInSlices / 2)});
  // A rod from the link's origin to p_LE (in the link's frame).
  auto add_rod = [&](const Eigen::Vector3d& p_LE) {
    const double length = p_LE.norm();
    if (!(length > radius)) return;  // inside the joint's sphere: nothing to bridge
    shapes.push_back({{AlongZ(p_LE / length), 0.5 * p_LE}, CylinderMesh(kRodShare * radius, length, kStandInSlices)});
  };
  for (const Link& child : model.links) {
    if (child.parent == static_cast<int>(link)) add_rod(child.joint.X_PJ.p);  // the child's joint
  }
  for (const Sole& sole : model.soles) {
    if (sole.link != static_cast<int>(link) || sole.polygon_F.size() < 3) continue;
    Eigen::Vector2d lo = sole.polygon_F.front(), hi = lo;
    for (const Eigen::Vector2d& v : sole.polygon_F) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const double thickness = kPlateShare * radius;
    // The plate lies on the sole plane, on the foot's side of it (the sole frame's +z).
    const Eigen::Vector3d centre_F(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0.5 * thickness);
    shapes.push_back({sole.X_LF * RigidTransform::FromTranslation(centre_F),
                      BoxMesh({hi.x() - lo.x(), hi.y() - lo.y(), thickness})});
    add_rod(sole.X_LF * Eigen::Vector3d(centre_F.x(), centre_F.y(), thickness));  // down to the plate's top
  }
  return shapes;
}

}  // namespace zmpkit::render
