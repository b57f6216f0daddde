// Stand-ins for links with nothing drawable: a hand-made chain against closed forms (sphere, rod
// between the joints, sole plate), and JVRC-1, whose COLLADA meshes are not beside the shared URDF,
// drawn as stand-ins with a silhouette as tall as the robot's joints.
#include "render/stand_in_shapes.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "render/tessellate.h"
#include "support/test_paths.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"
#include "zmpkit/render/image.h"
#include "zmpkit/render/offscreen_renderer.h"

namespace zmpkit::render {
namespace {

Eigen::Vector3d Lo(const StandInShape& shape) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY);
  for (const Eigen::Vector3f& p : shape.mesh.positions) lo = lo.cwiseMin(shape.X_LG * p.cast<double>());
  return lo;
}
Eigen::Vector3d Hi(const StandInShape& shape) {
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const Eigen::Vector3f& p : shape.mesh.positions) hi = hi.cwiseMax(shape.X_LG * p.cast<double>());
  return hi;
}

// A thigh (root) with a shin 0.4 m below it and a foot 0.3 m below that, the foot's sole 0.05 m below its origin.
RobotModel Leg() {
  RobotModel model;
  model.name = "leg";
  Link thigh, shin, foot;
  thigh.name = "thigh";
  thigh.joint.type = JointType::kFixed;
  shin.name = "shin";
  shin.parent = 0;
  shin.joint.type = JointType::kFixed;
  shin.joint.X_PJ = RigidTransform::FromTranslation({0.0, 0.0, -0.4});
  foot.name = "foot";
  foot.parent = 1;
  foot.joint.type = JointType::kFixed;
  foot.joint.X_PJ = RigidTransform::FromTranslation({0.0, 0.0, -0.3});
  model.links = {thigh, shin, foot};
  Sole sole;
  sole.name = "sole";
  sole.link = 2;
  sole.X_LF = RigidTransform::FromTranslation({0.02, 0.0, -0.05});
  sole.polygon_F = {{-0.1, -0.04}, {0.12, -0.04}, {0.12, 0.05}, {-0.1, 0.05}};
  model.soles = {sole};
  return model;
}

TEST(StandInShapes, ASphereOnTheJointARodToTheChildAndAPlateOnTheSole) {
  const RobotModel leg = Leg();
  // The origins span 0.7 m: the radius is 2 % of it.
  const double r = StandInRadius(leg);
  EXPECT_NEAR(r, 0.014, 1e-12);

  const std::vector<StandInShape> shin = StandInShapes(leg, 1, r);
  ASSERT_EQ(shin.size(), 2u);  // the joint's sphere, the rod to the foot
  EXPECT_TRUE(Lo(shin[0]).isApprox(Eigen::Vector3d::Constant(-r), 1e-3));
  EXPECT_TRUE(Hi(shin[0]).isApprox(Eigen::Vector3d::Constant(r), 1e-3));
  // The rod runs from the shin's origin to the foot's joint, 0.3 m down, half the sphere's radius thick.
  EXPECT_NEAR(Lo(shin[1]).z(), -0.3, 1e-6);
  EXPECT_NEAR(Hi(shin[1]).z(), 0.0, 1e-6);
  EXPECT_NEAR(Hi(shin[1]).x(), 0.5 * r, 1e-6);

  const std::vector<StandInShape> foot = StandInShapes(leg, 2, r);
  ASSERT_EQ(foot.size(), 3u);  // the sphere, the sole's plate and the rod down to it (a leaf: no other rod)
  const Eigen::Vector3d plate_lo = Lo(foot[1]), plate_hi = Hi(foot[1]);
  // The sole's rectangle in the link frame, from the sole plane up into the foot.
  EXPECT_TRUE(plate_lo.isApprox(Eigen::Vector3d(-0.08, -0.04, -0.05), 1e-6)) << plate_lo.transpose();
  EXPECT_TRUE(plate_hi.isApprox(Eigen::Vector3d(0.14, 0.05, -0.05 + 0.6 * r), 1e-6)) << plate_hi.transpose();
  // The rod's axis (the mesh's z, ±half its length) runs from the foot's origin to the plate's top
  // above the plate's centre (0.03, 0.005).
  float half = 0.0f;
  for (const Eigen::Vector3f& p : foot[2].mesh.positions) half = std::max(half, p.z());
  const Eigen::Vector3d end_a = foot[2].X_LG * Eigen::Vector3d(0, 0, -half), end_b = foot[2].X_LG * Eigen::Vector3d(0, 0, half);
  const Eigen::Vector3d plate_top(0.03, 0.005, -0.05 + 0.6 * r);
  EXPECT_LT(std::min(end_a.norm(), end_b.norm()), 1e-6);
  EXPECT_LT(std::min((end_a - plate_top).norm(), (end_b - plate_top).norm()), 1e-6);
}

// JVRC-1's URDF names 70 COLLADA meshes in its package's meshes/ folder, which the shared data does
// not carry: every link is drawn as stand-ins, and the picture is the robot's posture at q = 0.
TEST(StandInShapes, Jvrc1WithoutItsMeshesShowsItsPosture) {
  ZMPKIT_SHARED_DATA_OR_SKIP(urdf, "jvrc1/jvrc1.urdf");
  CollectingSink sink;
  const std::optional<RobotModel> model = LoadUrdfModel(urdf, {}, sink);
  ASSERT_TRUE(model);
  std::size_t meshes = 0;
  for (const Link& link : model->links) {
    for (const VisualShape& shape : link.visuals) {
      std::string why;
      EXPECT_FALSE(ShapeMesh(shape, why)) << shape.mesh_path;
      EXPECT_NE(why.find("cannot read the mesh file"), std::string::npos) << why;  // read as COLLADA, absent
      ++meshes;
    }
  }
  EXPECT_GE(meshes, 30u);

  // The stand-ins placed by forward kinematics at q = 0, seen from the front.
  KinematicsData data = MakeKinematicsData(*model);
  CalcForwardKinematics(*model, DefaultBasePose(*model), std::vector<double>(static_cast<std::size_t>(model->nq()), 0.0),
                        data);
  const double r = StandInRadius(*model);
  Scene3D scene;
  scene.floor.visible = false;
  double z_lo = INFINITY, z_hi = -INFINITY;
  for (std::size_t i = 0; i < model->links.size(); ++i) {
    for (StandInShape& shape : StandInShapes(*model, i, r)) {
      Object3D object;
      object.X_WM = data.X_WL[i] * shape.X_LG;
      for (const Eigen::Vector3f& p : shape.mesh.positions) {
        const double z = (object.X_WM * p.cast<double>()).z();
        z_lo = std::min(z_lo, z);
        z_hi = std::max(z_hi, z);
      }
      object.mesh = std::make_shared<const Mesh3D>(std::move(shape.mesh));
      object.color = {0.55, 0.60, 0.68, 1.0};
      scene.objects.push_back(std::move(object));
    }
  }
  EXPECT_GT(z_hi - z_lo, 1.3);  // JVRC-1 stands about 1.6 m tall (its joints span a little less)
  EXPECT_LT(z_hi - z_lo, 1.9);
  scene.robot_known = true;
  scene.camera.target = {0.0, 0.0, 0.5 * (z_lo + z_hi)};
  scene.camera.distance_m = 12.0;
  scene.camera.vertical_fov_rad = 0.16;  // nearly orthographic: the height in pixels is focal · h / d
  constexpr int kWidth = 480, kHeight = 640;
  std::string error;
  std::unique_ptr<OffscreenRenderer3D> renderer = OffscreenRenderer3D::Create(kWidth, kHeight, &error);
  ASSERT_TRUE(renderer) << error;
  Image image;
  ASSERT_TRUE(renderer->Render(scene, &image)) << renderer->last_error();
  EXPECT_TRUE(WritePng(image, std::filesystem::path(ZMPKIT_TEST_PICTURE_DIR) / "jvrc1_stand_ins.png"));  // to look at
  int top = kHeight, bottom = -1;
  const int bg[3] = {static_cast<int>(std::lround(scene.background.r * 255)),
                     static_cast<int>(std::lround(scene.background.g * 255)),
                     static_cast<int>(std::lround(scene.background.b * 255))};
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = image.rgba.data() + 4 * (static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x));
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 6) {
        top = std::min(top, y);
        bottom = std::max(bottom, y + 1);
      }
    }
  }
  const double focal_px = 0.5 * kHeight / std::tan(0.5 * scene.camera.vertical_fov_rad);
  const double height_px = (z_hi - z_lo) * focal_px / scene.camera.distance_m;
  EXPECT_NEAR(bottom - top, height_px, 0.03 * height_px);
}

}  // namespace
}  // namespace zmpkit::render
