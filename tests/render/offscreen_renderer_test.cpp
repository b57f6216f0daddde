// The OSMesa renderer against closed forms: a unit cube where the pinhole projection puts it, the
// floor below it, a lit face's colour from Lambert's law; the sample robot's silhouette as tall as
// its projected shapes; the same pixels twice; and sizes it must refuse.
#include "zmpkit/render/offscreen_renderer.h"

#include <cmath>
#include <cstdlib>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "render/tessellate.h"
#include "render3d_test_support.h"

namespace zmpkit::render {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// A pinhole camera written out from its definition (scene3d.h), independently of the renderer's
// matrices: the camera at target + d·(cos el cos az, cos el sin az, sin el), looking at the
// target, its right level, the image's y down, square pixels, the vertical field of view fov.
struct Pinhole {
  Eigen::Vector3d eye, forward, right, up;
  double focal_px;  // (height / 2) / tan(fov / 2)
  int width, height;

  Pinhole(const Camera& c, int w, int h) : width(w), height(h) {
    eye = c.target + c.distance_m * Eigen::Vector3d(std::cos(c.elevation_rad) * std::cos(c.azimuth_rad),
                                                    std::cos(c.elevation_rad) * std::sin(c.azimuth_rad),
                                                    std::sin(c.elevation_rad));
    forward = (c.target - eye).normalized();
    right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
    up = right.cross(forward);
    focal_px = 0.5 * h / std::tan(0.5 * c.vertical_fov_rad);
  }
  // Pixel coordinates (x right, y down, 0 at the top-left corner of the image).
  Eigen::Vector2d Project(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d v = p_W - eye;
    const double depth = v.dot(forward);
    return {0.5 * width + focal_px * v.dot(right) / depth, 0.5 * height - focal_px * v.dot(up) / depth};
  }
};

struct Box2 {
  double x0{1e9}, y0{1e9}, x1{-1e9}, y1{-1e9};
  void Add(double x, double y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
  bool empty() const { return x1 < x0; }
};

const std::uint8_t* Pixel(const Image& image, int x, int y) {
  return image.rgba.data() + 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                                  static_cast<std::size_t>(x));
}

// The pixels that differ from the background by more than a few levels, as a box of pixel edges.
Box2 CoveredBox(const Image& image, const Color& background) {
  const int bg[3] = {static_cast<int>(std::lround(background.r * 255)), static_cast<int>(std::lround(background.g * 255)),
                     static_cast<int>(std::lround(background.b * 255))};
  Box2 box;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = Pixel(image, x, y);
      if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 6) {
        box.Add(x, y);
        box.Add(x + 1, y + 1);
      }
    }
  }
  return box;
}

std::unique_ptr<OffscreenRenderer3D> MakeRenderer(int width, int height) {
  std::string error;
  std::unique_ptr<OffscreenRenderer3D> renderer = OffscreenRenderer3D::Create(width, height, &error);
  EXPECT_TRUE(renderer) << error;
  return renderer;
}

// A unit cube standing on the floor at (0.3, -0.2), turned 30° about z.
Scene3D CubeScene() {
  Scene3D scene;
  Object3D cube;
  cube.mesh = std::make_shared<const Mesh3D>(BoxMesh(Eigen::Vector3d::Ones()));
  cube.X_WM = {Eigen::AngleAxisd(30.0 * kDegree, Eigen::Vector3d::UnitZ()).toRotationMatrix(), {0.3, -0.2, 0.5}};
  cube.color = {0.8, 0.4, 0.2, 1.0};
  scene.objects.push_back(cube);
  scene.floor.visible = false;
  scene.camera.target = {0.0, 0.0, 0.5};
  scene.camera.distance_m = 5.0;
  scene.camera.azimuth_rad = 20.0 * kDegree;
  scene.camera.elevation_rad = 25.0 * kDegree;
  scene.camera.vertical_fov_rad = 0.6;
  return scene;
}

TEST(OffscreenRenderer, ACubeCoversWhereThePinholeProjectsIt) {
  constexpr int kWidth = 640, kHeight = 480;
  auto renderer = MakeRenderer(kWidth, kHeight);
  ASSERT_TRUE(renderer);
  const Scene3D scene = CubeScene();
  Image image;
  ASSERT_TRUE(renderer->Render(scene, &image)) << renderer->last_error();
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.rgba.size(), std::size_t{kWidth} * kHeight * 4);

  const Pinhole pinhole(scene.camera, kWidth, kHeight);
  Box2 expected;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p_M(corner & 1 ? 0.5 : -0.5, corner & 2 ? 0.5 : -0.5, corner & 4 ? 0.5 : -0.5);
    const Eigen::Vector2d px = pinhole.Project(scene.objects[0].X_WM * p_M);
    expected.Add(px.x(), px.y());
  }
  const Box2 covered = CoveredBox(image, scene.background);
  ASSERT_FALSE(covered.empty());
  EXPECT_NEAR(covered.x0, expected.x0, 2.0);
  EXPECT_NEAR(covered.x1, expected.x1, 2.0);
  EXPECT_NEAR(covered.y0, expected.y0, 2.0);  // the image's first row is the top one
  EXPECT_NEAR(covered.y1, expected.y1, 2.0);
  // The image is opaque.
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255);
}

TEST(OffscreenRenderer, TheFloorIsBelowAndTheBackgroundAbove) {
  constexpr int kWidth = 320, kHeight = 240;
  auto renderer = MakeRenderer(kWidth, kHeight);
  ASSERT_TRUE(renderer);
  Scene3D scene = CubeScene();
  scene.objects.clear();
  scene.floor.visible = true;
  scene.floor.z = 0.0;
  scene.floor.center = {0.0, 0.0};
  // Looking down 10° with a 34° field of view: the horizon is in view, the sky above it.
  scene.camera.elevation_rad = 10.0 * kDegree;
  Image image;
  ASSERT_TRUE(renderer->Render(scene, &image)) << renderer->last_error();
  const Color& bg = scene.background;
  const std::uint8_t* top = Pixel(image, kWidth / 2, 0);
  EXPECT_NEAR(top[0], bg.r * 255, 1.5);
  EXPECT_NEAR(top[1], bg.g * 255, 1.5);
  EXPECT_NEAR(top[2], bg.b * 255, 1.5);
  // Below the horizon, mostly the floor's lit fill (the grid lines take a few pixels of a row).
  const Eigen::Vector3d up_C = CameraPose(scene.camera).R.transpose().col(2);
  const double shade = scene.light.ambient + scene.light.diffuse * up_C.dot(scene.light.to_light_C.normalized());
  int fill = 0;
  for (int x = 0; x < kWidth; ++x) {
    const std::uint8_t* p = Pixel(image, x, kHeight - 1);
    if (std::abs(p[0] - scene.floor.fill.r * shade * 255) < 2.5 && std::abs(p[2] - scene.floor.fill.b * shade * 255) < 2.5) {
      ++fill;
    }
  }
  EXPECT_GT(fill, kWidth / 2);
  // The floor begins at the horizon: the row the pinhole puts a level ray in, the image of a point
  // on the floor far away straight ahead.
  const Pinhole pinhole(scene.camera, kWidth, kHeight);
  const Eigen::Vector3d ahead = pinhole.forward.cwiseProduct(Eigen::Vector3d(1, 1, 0)).normalized();
  const double horizon_row = pinhole.Project(pinhole.eye + 1e6 * ahead - Eigen::Vector3d(0, 0, pinhole.eye.z())).y();
  ASSERT_GT(horizon_row, 10.0);
  int first_floor_row = -1;
  for (int y = 0; y < kHeight && first_floor_row < 0; ++y) {
    const std::uint8_t* p = Pixel(image, kWidth / 2, y);
    if (std::abs(p[0] - bg.r * 255) + std::abs(p[1] - bg.g * 255) + std::abs(p[2] - bg.b * 255) > 6) first_floor_row = y;
  }
  EXPECT_NEAR(first_floor_row, horizon_row, 1.5);
  // Seen from below, there is no floor: only the background.
  scene.camera.elevation_rad = -30.0 * kDegree;
  ASSERT_TRUE(renderer->Render(scene, &image));
  const std::uint8_t* bottom = Pixel(image, kWidth / 2, kHeight - 1);
  EXPECT_NEAR(bottom[0], bg.r * 255, 1.5);
}

TEST(OffscreenRenderer, ALitFaceHasLambertsColour) {
  constexpr int kWidth = 200, kHeight = 200;
  auto renderer = MakeRenderer(kWidth, kHeight);
  ASSERT_TRUE(renderer);
  Scene3D scene = CubeScene();
  Object3D& cube = scene.objects[0];
  // Turned 45° and stretched (normals must survive a non-uniform scale), seen level from +x:
  // two faces, each 45° from the view.
  cube.X_WM = {Eigen::AngleAxisd(45.0 * kDegree, Eigen::Vector3d::UnitZ()).toRotationMatrix(), {0.0, 0.0, 0.5}};
  cube.scale = {0.6, 0.6, 1.5};
  scene.camera.target = {0.0, 0.0, 0.5};
  scene.camera.azimuth_rad = 0.0;
  scene.camera.elevation_rad = 0.0;
  scene.camera.distance_m = 4.0;
  // The light straight from the camera: cos 45° on both faces.
  scene.light.to_light_C = Eigen::Vector3d::UnitZ();
  scene.light.ambient = 0.2;
  scene.light.diffuse = 0.8;
  Image image;
  ASSERT_TRUE(renderer->Render(scene, &image)) << renderer->last_error();
  const double shade = 0.2 + 0.8 * std::cos(45.0 * kDegree);
  for (const int x : {kWidth / 2 - 12, kWidth / 2 + 12}) {  // left and right face
    const std::uint8_t* p = Pixel(image, x, kHeight / 2);
    EXPECT_NEAR(p[0], 0.8 * shade * 255, 2.0) << "x " << x;
    EXPECT_NEAR(p[1], 0.4 * shade * 255, 2.0) << "x " << x;
    EXPECT_NEAR(p[2], 0.2 * shade * 255, 2.0) << "x " << x;
  }
  // Lit from the camera's right: the right face (normal (sin 45°, 0, cos 45°) in the camera frame)
  // still at cos 45°, the left face (normal (−sin 45°, 0, cos 45°)) turned away, ambient only.
  scene.light.to_light_C = Eigen::Vector3d::UnitX();
  ASSERT_TRUE(renderer->Render(scene, &image));
  const std::uint8_t* left = Pixel(image, kWidth / 2 - 12, kHeight / 2);
  EXPECT_NEAR(left[0], 0.8 * 0.2 * 255, 2.0);
  const std::uint8_t* right = Pixel(image, kWidth / 2 + 12, kHeight / 2);
  EXPECT_NEAR(right[0], 0.8 * shade * 255, 2.0);
}

TEST(OffscreenRenderer, TheSampleRobotIsAsTallAsItsShapesProjected) {
  constexpr int kWidth = 640, kHeight = 720;
  auto renderer = MakeRenderer(kWidth, kHeight);
  ASSERT_TRUE(renderer);
  const RobotSceneBuilder& builder = testing3d::WalkBuilder();
  Scene3DOptions options;
  options.preset = CameraPreset::kSide;
  options.aspect = static_cast<double>(kWidth) / kHeight;
  options.floor = false;
  options.markers = false;
  options.force_arrows = false;
  const double t = 0.5 * (builder.StartTime() + builder.EndTime());
  const Scene3D scene = builder.At(t, options);
  ASSERT_TRUE(scene.robot_known);
  Image image;
  ASSERT_TRUE(renderer->Render(scene, &image)) << renderer->last_error();

  // Every vertex of every shape through the pinhole.
  const Pinhole pinhole(scene.camera, kWidth, kHeight);
  Box2 expected;
  double z_lo = 1e9, z_hi = -1e9;
  for (const Object3D& object : scene.objects) {
    for (const Eigen::Vector3f& p : object.mesh->positions) {
      const Eigen::Vector3d p_W = object.X_WM * p.cast<double>().cwiseProduct(object.scale);
      const Eigen::Vector2d px = pinhole.Project(p_W);
      expected.Add(px.x(), px.y());
      z_lo = std::min(z_lo, p_W.z());
      z_hi = std::max(z_hi, p_W.z());
    }
  }
  const Box2 covered = CoveredBox(image, scene.background);
  ASSERT_FALSE(covered.empty());
  EXPECT_NEAR(covered.y0, expected.y0, 2.0);
  EXPECT_NEAR(covered.y1, expected.y1, 2.0);
  EXPECT_NEAR(covered.x0, expected.x0, 2.0);
  EXPECT_NEAR(covered.x1, expected.x1, 2.0);
  // The robot fills a good part of the view (the preset fits it), without touching the edges.
  EXPECT_GT(covered.y1 - covered.y0, 0.5 * kHeight);
  EXPECT_GT(covered.y0, 0.0);
  EXPECT_LT(covered.y1, kHeight);

  // Seen level from 10 m (the body's depth of ±0.15 m then changes its scale by ±1.5 %), the
  // silhouette is the robot's height times focal length over distance, within 3 %.
  Camera far;
  far.target = scene.camera.target;
  far.distance_m = 10.0;
  far.azimuth_rad = -90.0 * kDegree;
  far.elevation_rad = 0.0;
  far.vertical_fov_rad = 0.14;
  options.camera = far;
  Image far_image;
  const Scene3D far_scene = builder.At(t, options);
  ASSERT_TRUE(renderer->Render(far_scene, &far_image)) << renderer->last_error();
  const Box2 far_covered = CoveredBox(far_image, far_scene.background);
  const double height_px = (z_hi - z_lo) * Pinhole(far, kWidth, kHeight).focal_px / far.distance_m;
  EXPECT_GT(height_px, 0.5 * kHeight);
  EXPECT_NEAR(far_covered.y1 - far_covered.y0, height_px, 0.03 * height_px);
}

TEST(OffscreenRenderer, TheSamePixelsTwiceAndFromTwoRenderers) {
  auto a = MakeRenderer(320, 180);
  auto b = MakeRenderer(320, 180);
  ASSERT_TRUE(a && b);
  const RobotSceneBuilder& builder = testing3d::WalkBuilder();
  Scene3DOptions options;
  const Scene3D scene = builder.At(0.5 * (builder.StartTime() + builder.EndTime()), options);
  Image first, second, other;
  ASSERT_TRUE(a->Render(scene, &first));
  ASSERT_TRUE(b->Render(scene, &other));  // another context in between
  ASSERT_TRUE(a->Render(scene, &second));
  EXPECT_EQ(first.rgba, second.rgba);
  EXPECT_EQ(first.rgba, other.rgba);
  // The mesh buffers were made once and are kept for the next frame.
  EXPECT_GT(a->cached_meshes(), 0u);
  EXPECT_LE(a->cached_meshes(), builder.stats().shapes + 3);  // the robot's shapes + 3 unit meshes
}

TEST(OffscreenRenderer, RefusesSizesItCannotDraw) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{0, 10}, {10, 0}, {-5, 10}, {10, -1}, {100000, 100},
                                                             {100, 1 << 20}}) {
    std::string error;
    EXPECT_EQ(OffscreenRenderer3D::Create(w, h, &error), nullptr) << w << " x " << h;
    EXPECT_NE(error.find("pixels"), std::string::npos) << error;
  }
  EXPECT_EQ(OffscreenRenderer3D::Create(0, 0, nullptr), nullptr);  // no error wanted: no crash either
  auto renderer = MakeRenderer(8, 8);
  ASSERT_TRUE(renderer);
  EXPECT_FALSE(renderer->Render(Scene3D{}, nullptr));
  EXPECT_FALSE(renderer->last_error().empty());
  // A one-pixel image is fine.
  Image image;
  auto tiny = MakeRenderer(1, 1);
  ASSERT_TRUE(tiny);
  EXPECT_TRUE(tiny->Render(CubeScene(), &image));
  EXPECT_EQ(image.rgba.size(), 4u);
}

}  // namespace
}  // namespace zmpkit::render
