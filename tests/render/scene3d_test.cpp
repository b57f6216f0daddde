// The 3-D scene as data: tessellated shapes (closed, outward, the right size), the camera's frame
// and presets, the interpolation of a trial's configuration, and the scenes of walk4-stabilized
// (poses, arrows, markers, stats), with the inputs Create must refuse.
#include "zmpkit/render/scene3d.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "render/tessellate.h"
#include "render/trial_configuration.h"
#include "render3d_test_support.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::render {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegree = std::numbers::pi / 180.0;

// Every triangle of a convex mesh about the origin faces away from it (counter-clockwise seen from
// outside), and every vertex normal points outwards and is unit.
void ExpectOutwardConvex(const Mesh3D& mesh) {
  ASSERT_EQ(mesh.positions.size(), mesh.normals.size());
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  std::size_t faces = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3f a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                          c = mesh.positions[mesh.indices[t + 2]];
    const Eigen::Vector3f n = (b - a).cross(c - a);
    if (n.norm() < 1e-9f) continue;  // the poles' degenerate triangles cover nothing
    EXPECT_GT(n.dot((a + b + c) / 3.0f), 0.0f) << "triangle " << t / 3 << " faces inwards";
    ++faces;
  }
  EXPECT_GT(faces, 0u);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    EXPECT_NEAR(mesh.normals[i].norm(), 1.0f, 1e-5f);
    if (mesh.positions[i].norm() > 1e-6f) {
      EXPECT_GE(mesh.normals[i].dot(mesh.positions[i]), -1e-6f) << "vertex " << i;
    }
  }
}

Eigen::Vector3f Extent(const Mesh3D& mesh) {
  Eigen::Vector3f lo = mesh.positions[0], hi = mesh.positions[0];
  for (const Eigen::Vector3f& p : mesh.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return hi - lo;
}

TEST(Tessellate, BoxIsClosedOutwardAndSized) {
  const Mesh3D box = BoxMesh({0.2, 0.4, 0.6});
  EXPECT_EQ(box.triangles(), 12u);
  EXPECT_EQ(box.positions.size(), 24u);
  ExpectOutwardConvex(box);
  EXPECT_TRUE(Extent(box).isApprox(Eigen::Vector3f(0.2f, 0.4f, 0.6f), 1e-6f));
}

TEST(Tessellate, RoundShapesAreOutwardAndSized) {
  const Mesh3D cylinder = CylinderMesh(0.05, 0.3);
  ExpectOutwardConvex(cylinder);
  EXPECT_NEAR(Extent(cylinder).z(), 0.3f, 1e-6f);
  EXPECT_NEAR(Extent(cylinder).x(), 0.1f, 1e-6f);  // a vertex at angle 0 and one at 180°
  const Mesh3D sphere = SphereMesh(0.5);
  ExpectOutwardConvex(sphere);
  for (const Eigen::Vector3f& p : sphere.positions) EXPECT_NEAR(p.norm(), 0.5f, 1e-6f);
  const Mesh3D capsule = CapsuleMesh(0.1, 0.4);
  ExpectOutwardConvex(capsule);
  EXPECT_NEAR(Extent(capsule).z(), 0.6f, 1e-6f);  // the length plus both caps
  const Mesh3D cone = ConeMesh(0.1, 0.3);
  float top = -1.0f;
  for (const Eigen::Vector3f& p : cone.positions) top = std::max(top, p.z());
  EXPECT_NEAR(top, 0.3f, 1e-6f);
  // Shifted to put its centre of volume (a quarter of the height up) at the origin, it is convex.
  Mesh3D centred = cone;
  for (Eigen::Vector3f& p : centred.positions) p.z() -= 0.075f;
  ExpectOutwardConvex(centred);
}

TEST(Tessellate, InlineMeshFacesAreFlatAndBadIndicesRefused) {
  Eigen::Matrix3Xd vertices(3, 3);
  vertices << 0, 1, 0, 0, 0, 1, 0, 0, 0;  // columns (0,0,0), (1,0,0), (0,1,0)
  Eigen::Matrix3Xi triangles(3, 1);
  triangles << 0, 1, 2;
  std::string why;
  const std::optional<Mesh3D> mesh = TriangleMesh(vertices, triangles, {2.0, 1.0, 1.0}, why);
  ASSERT_TRUE(mesh) << why;
  EXPECT_EQ(mesh->triangles(), 1u);
  EXPECT_TRUE(mesh->normals[0].isApprox(Eigen::Vector3f::UnitZ()));
  EXPECT_FLOAT_EQ(mesh->positions[1].x(), 2.0f);  // scaled
  triangles << 0, 1, 3;
  EXPECT_FALSE(TriangleMesh(vertices, triangles, Eigen::Vector3d::Ones(), why));
  EXPECT_NE(why.find("vertex 3"), std::string::npos) << why;

  VisualShape file;
  file.kind = VisualShape::Kind::kMesh;
  file.size = Eigen::Vector3d::Ones();
  file.mesh_path = "/robot/meshes/foot.stl";
  EXPECT_FALSE(ShapeMesh(file, why));
  VisualShape flat;
  flat.kind = VisualShape::Kind::kBox;
  flat.size = {0.1, 0.0, 0.1};
  EXPECT_FALSE(ShapeMesh(flat, why));
  flat.size = {0.1, kNaN, 0.1};
  EXPECT_FALSE(ShapeMesh(flat, why));
}

// A unit right tetrahedron's four faces as STL, binary and ASCII, read back scaled.
TEST(Tessellate, StlFilesBinaryAndAscii) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "zmpkit_render3d_stl_test";
  std::filesystem::create_directories(dir);
  const float corners[4][3][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}},
                                  {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                                  {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                  {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  {
    std::ofstream out(dir / "tetra.stl", std::ios::binary);
    out << std::string(80, ' ');  // a header
    const std::uint32_t count = 4;
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& face : corners) {
      const float normal[3] = {0, 0, 0};
      out.write(reinterpret_cast<const char*>(normal), 12);
      out.write(reinterpret_cast<const char*>(face), 36);
      out.write("\0\0", 2);
    }
  }
  {
    std::ofstream out(dir / "tetra_ascii.STL");
    out << "solid tetra\n";
    for (const auto& face : corners) {
      out << "facet normal 0 0 0\nouter loop\n";
      for (const auto& v : face) out << "vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
      out << "endloop\nendfacet\n";
    }
    out << "endsolid tetra\n";
  }
  VisualShape shape;
  shape.kind = VisualShape::Kind::kMesh;
  shape.size = {2.0, 2.0, 2.0};
  for (const char* name : {"tetra.stl", "tetra_ascii.STL"}) {
    shape.mesh_path = (dir / name).string();
    std::string why;
    const std::optional<Mesh3D> mesh = ShapeMesh(shape, why);
    ASSERT_TRUE(mesh) << name << ": " << why;
    EXPECT_EQ(mesh->triangles(), 4u) << name;
    EXPECT_TRUE(Extent(*mesh).isApprox(Eigen::Vector3f::Constant(2.0f))) << name;  // scaled
    // Every face wound outwards, as the corners above are: its normal away from the centroid.
    for (std::size_t t = 0; t < mesh->indices.size(); t += 3) {
      const Eigen::Vector3f centre = Eigen::Vector3f::Constant(0.5f);  // (0.25 · 2) each way
      EXPECT_GT(mesh->normals[mesh->indices[t]].dot(mesh->positions[mesh->indices[t]] - centre), 0.0f) << name;
    }
  }
  // A binary file cut short is neither binary nor ASCII STL: refused with the reason.
  std::filesystem::resize_file(dir / "tetra.stl", 120);
  shape.mesh_path = (dir / "tetra.stl").string();
  std::string why;
  EXPECT_FALSE(ShapeMesh(shape, why));
  EXPECT_NE(why.find("neither binary STL"), std::string::npos) << why;
  std::filesystem::remove_all(dir);
}

TEST(Camera, PoseIsRightHandedAndLooksAtTheTarget) {
  Camera camera;
  camera.target = {1.0, 2.0, 0.5};
  camera.distance_m = 3.0;
  camera.azimuth_rad = 30.0 * kDegree;
  camera.elevation_rad = 20.0 * kDegree;
  const RigidTransform X_WC = CameraPose(camera);
  EXPECT_TRUE((X_WC.R.transpose() * X_WC.R).isIdentity(1e-12));
  EXPECT_NEAR(X_WC.R.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((X_WC.p - camera.target).norm(), 3.0, 1e-12);
  // It looks along its −z at the target, its x level (no roll), its y up.
  EXPECT_TRUE((-X_WC.R.col(2)).isApprox((camera.target - X_WC.p).normalized(), 1e-12));
  EXPECT_NEAR(X_WC.R.col(0).z(), 0.0, 1e-12);
  EXPECT_GT(X_WC.R.col(1).z(), 0.0);
  EXPECT_NEAR(X_WC.p.z(), 0.5 + 3.0 * std::sin(20.0 * kDegree), 1e-12);
}

TEST(Camera, PresetsLookFromWhereTheySay) {
  const Eigen::Vector3d target(0.0, 0.0, 0.4);
  const Camera front = PresetCamera(CameraPreset::kFront, target, 0.5, 16.0 / 9.0);
  EXPECT_GT(CameraPose(front).p.x(), 1.0);  // in front of a robot facing +x
  const RigidTransform side = CameraPose(PresetCamera(CameraPreset::kSide, target, 0.5, 16.0 / 9.0));
  EXPECT_LT(side.p.y(), -1.0);                              // from its right
  EXPECT_TRUE(side.R.col(0).isApprox(Eigen::Vector3d::UnitX(), 1e-12));  // x runs left to right
  const RigidTransform top = CameraPose(PresetCamera(CameraPreset::kTop, target, 0.5, 16.0 / 9.0));
  EXPECT_TRUE(top.R.col(0).isApprox(Eigen::Vector3d::UnitX(), 1e-12));  // as the 2-D top view
  EXPECT_TRUE(top.R.col(1).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_GT(top.p.z(), 1.0);
  // The sphere of the given radius just fits the narrower field of view.
  const Camera portrait = PresetCamera(CameraPreset::kThreeQuarter, target, 0.5, 0.5);
  const double half_h = std::atan(0.5 * std::tan(0.5 * portrait.vertical_fov_rad));
  EXPECT_NEAR(portrait.distance_m * std::sin(half_h), 0.5, 1e-12);
  const Camera landscape = PresetCamera(CameraPreset::kThreeQuarter, target, 0.5, 2.0);
  EXPECT_NEAR(landscape.distance_m * std::sin(0.5 * landscape.vertical_fov_rad), 0.5, 1e-12);
  for (const CameraPreset preset :
       {CameraPreset::kFront, CameraPreset::kSide, CameraPreset::kThreeQuarter, CameraPreset::kTop}) {
    EXPECT_EQ(CameraPresetFromString(ToString(preset)), preset);
  }
  EXPECT_FALSE(CameraPresetFromString("fisheye"));
}

TEST(Interpolation, BracketsAndNeverMixesInAnUnknownValue) {
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.3};
  Bracket b = BracketTime(t, 0.15);
  EXPECT_EQ(b.k0, 1u);
  EXPECT_EQ(b.k1, 2u);
  EXPECT_NEAR(b.a, 0.5, 1e-12);
  b = BracketTime(t, 0.2);
  EXPECT_EQ(b.k0, 2u);
  EXPECT_EQ(b.a, 0.0);
  EXPECT_EQ(BracketTime(t, -1.0).k0, 0u);
  b = BracketTime(t, 7.0);
  EXPECT_EQ(b.k0, 3u);
  EXPECT_EQ(b.a, 0.0);

  Eigen::MatrixXd rows(2, 4);
  rows << 0, 1, 2, 3, 10, kNaN, 30, 40;
  const Eigen::VectorXd mid = InterpolateColumns(rows, BracketTime(t, 0.25));
  EXPECT_NEAR(mid(0), 2.5, 1e-12);
  EXPECT_NEAR(mid(1), 35.0, 1e-12);
  EXPECT_TRUE(std::isnan(InterpolateColumns(rows, BracketTime(t, 0.15))(1)));  // NaN with weight 0.5
  EXPECT_EQ(InterpolateColumns(rows, BracketTime(t, 0.2))(1), 30.0);           // NaN with weight 0
}

class WalkScene : public ::testing::Test {
 protected:
  static const RobotSceneBuilder& Builder() { return testing3d::WalkBuilder(); }
  static const ZmpAnalysis& Analysis() { return testing3d::Walk().analysis; }
};

TEST_F(WalkScene, EveryLinkOfTheSampleRobotIsDrawnFromItsShapes) {
  const RobotSceneStats& stats = Builder().stats();
  EXPECT_EQ(stats.links, Builder().model().links.size());
  EXPECT_EQ(stats.links_with_visuals, stats.links);
  EXPECT_EQ(stats.links_without_shapes, 0u);
  EXPECT_EQ(stats.skipped_mesh_files + stats.skipped_bad_shapes, 0u);
  EXPECT_GT(stats.triangles, 100u);
  // zmpbot stands about 1 m tall (0.7 m to the waist, the torso above it).
  EXPECT_GT(Builder().robot_height_m(), 0.8);
  EXPECT_LT(Builder().robot_height_m(), 1.3);
}

TEST_F(WalkScene, TheBaseFollowsTheLogBetweenSamples) {
  const Trial& trial = testing3d::Walk().trial;
  const Channel* base = trial.Find(Role::kBasePosition);
  ASSERT_NE(base, nullptr);
  const std::vector<double>& t = trial.time().t;
  const std::size_t k = t.size() / 2;
  const Eigen::Vector3d p0 = base->series.sample(k).head<3>(), p1 = base->series.sample(k + 1).head<3>();
  // Link 0 is the base: its origin is the logged position at a sample, the mean halfway.
  EXPECT_TRUE(Builder().LinkOrigins(t[k])[0].isApprox(p0, 1e-12));
  EXPECT_TRUE(Builder().LinkOrigins(0.5 * (t[k] + t[k + 1]))[0].isApprox(0.5 * (p0 + p1), 1e-12));

  // The orientation halfway is the slerp midpoint: as far from each sample's (R0ᵀ R = Rᵀ R1).
  const auto base_rotation = [&](double time) {
    const Scene3D scene = Builder().At(time, {});
    for (const Object3D& object : scene.objects) {
      if (object.kind == Object3D::Kind::kLink && object.link == 0) {
        const VisualShape& shape = Builder().model().links[0].visuals[0];
        return Eigen::Matrix3d(object.X_WM.R * shape.X_LG.R.transpose());
      }
    }
    ADD_FAILURE() << "no object of the base at t = " << time;
    return Eigen::Matrix3d::Identity().eval();
  };
  // Two neighbouring samples between which the base turns by more than rounding.
  std::size_t j = 0;
  while (j + 1 < t.size() &&
         Eigen::AngleAxisd(base_rotation(t[j]).transpose() * base_rotation(t[j + 1])).angle() < 1e-4) {
    ++j;
  }
  ASSERT_LT(j + 1, t.size()) << "the base never turns";
  const Eigen::Matrix3d R0 = base_rotation(t[j]), R1 = base_rotation(t[j + 1]);
  const Eigen::Matrix3d R = base_rotation(0.5 * (t[j] + t[j + 1]));
  EXPECT_TRUE((R0.transpose() * R).isApprox(R.transpose() * R1, 1e-9));
  EXPECT_NEAR(Eigen::AngleAxisd(R0.transpose() * R).angle(), 0.5 * Eigen::AngleAxisd(R0.transpose() * R1).angle(),
              1e-9);
}

TEST_F(WalkScene, ArrowsStandOnTheCopsAndScaleWithTheForce) {
  const ZmpAnalysis& a = Analysis();
  Scene3DOptions options;
  const double scale = Builder().ForceScale(options);
  // 1, 2 or 5 × 10^k m/N
  const double mantissa = scale / std::pow(10.0, std::floor(std::log10(scale)));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
      << scale;
  // A sample in double support: both feet carry force.
  std::size_t k = 0;
  while (k < a.t.size() && !(std::isfinite(a.feet[0].cop.exact.p(0, static_cast<Eigen::Index>(k))) &&
                             std::isfinite(a.feet[1].cop.exact.p(0, static_cast<Eigen::Index>(k))))) {
    ++k;
  }
  ASSERT_LT(k, a.t.size());
  const auto K = static_cast<Eigen::Index>(k);
  const Scene3D scene = Builder().At(a.t[k], options);
  EXPECT_EQ(scene.force_scale_m_per_N, scale);
  for (int foot = 0; foot < 2; ++foot) {
    double length = 0.0;
    int parts = 0;
    for (const Object3D& object : scene.objects) {
      if (object.kind != Object3D::Kind::kForceArrow || object.link != foot) continue;
      length += object.scale.z();
      ++parts;
      if (parts == 1) {  // the shaft, centred on its axis: it starts at the CoP on the floor
        const Eigen::Vector3d start = object.X_WM.p - 0.5 * object.scale.z() * object.X_WM.R.col(2);
        EXPECT_NEAR(start.x(), a.feet[foot].cop.exact.p(0, K), 1e-9);
        EXPECT_NEAR(start.y(), a.feet[foot].cop.exact.p(1, K), 1e-9);
        EXPECT_NEAR(start.z(), a.plane_z, 1e-9);
        const Eigen::Vector3d F = a.feet[foot].cop.F_W.col(K);
        EXPECT_TRUE(object.X_WM.R.col(2).isApprox(F.normalized(), 1e-9));
      }
    }
    EXPECT_EQ(parts, 2) << "foot " << foot;
    EXPECT_NEAR(length, a.feet[foot].cop.F_W.col(K).norm() * scale, 1e-9);
  }
  // The markers sit where the analysis puts them.
  int found = 0;
  for (const Object3D& object : scene.objects) {
    if (object.kind == Object3D::Kind::kActualZmp) {
      EXPECT_NEAR(object.X_WM.p.x(), a.actual.exact.p(0, K), 1e-12);
      EXPECT_NEAR(object.X_WM.p.y(), a.actual.exact.p(1, K), 1e-12);
      ++found;
    } else if (object.kind == Object3D::Kind::kReferenceZmp) {
      EXPECT_NEAR(object.X_WM.p.x(), a.reference.full.p(0, K), 1e-12);
      ++found;
    } else if (object.kind == Object3D::Kind::kCom) {
      EXPECT_TRUE(object.X_WM.p.isApprox(a.motion.p_WCom.col(K), 1e-12));
      ++found;
    }
  }
  EXPECT_EQ(found, 3);
  // Followed, the camera aims at the CoM's ground projection.
  EXPECT_NEAR(scene.camera.target.x(), a.motion.p_WCom(0, K), 1e-12);
  EXPECT_NEAR(scene.camera.target.y(), a.motion.p_WCom(1, K), 1e-12);
  // Switched off, they are gone.
  options.force_arrows = false;
  options.markers = false;
  for (const Object3D& object : Builder().At(a.t[k], options).objects) EXPECT_EQ(object.kind, Object3D::Kind::kLink);
}

TEST_F(WalkScene, TheStillCameraSeesTheWholeWalk) {
  Scene3DOptions options;
  options.follow = false;
  const Scene3D first = Builder().At(Builder().StartTime(), options);
  const Scene3D last = Builder().At(Builder().EndTime(), options);
  EXPECT_TRUE(first.camera.target.isApprox(last.camera.target));
  EXPECT_GT(first.camera.distance_m, Builder().At(Builder().StartTime(), {}).camera.distance_m);
}

TEST(RobotSceneBuilderInput, RefusesATrialItCannotPose) {
  const testing3d::TrialAndAnalysis& walk = testing3d::Walk();
  // The analysis of another trial (another length).
  ZmpAnalysis shorter = walk.analysis;
  shorter.t.pop_back();
  CollectingSink sink;
  EXPECT_FALSE(RobotSceneBuilder::Create(walk.trial, shorter, sink, "walk"));
  ASSERT_TRUE(sink.has_errors());
  EXPECT_NE(sink.diagnostics()[0].message.find("not the analysis of this trial"), std::string::npos);

  // The model without its joint positions.
  TrialBuilder builder("no-joints");
  builder.SetTime(walk.trial.time()).SetModel(walk.trial.model()).SetSettings(walk.trial.settings());
  for (const Channel& channel : walk.trial.channels()) {
    if (channel.key.role != Role::kJointPositions) builder.AddChannel(channel);
  }
  std::optional<Trial> no_joints = builder.Build(sink);
  ASSERT_TRUE(no_joints);
  sink.Clear();
  EXPECT_FALSE(RobotSceneBuilder::Create(*no_joints, walk.analysis, sink, "no-joints"));
  ASSERT_TRUE(sink.has_errors());
  EXPECT_NE(sink.diagnostics()[0].message.find("no joint positions"), std::string::npos);
}

}  // namespace
}  // namespace zmpkit::render
