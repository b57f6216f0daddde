// RobotSceneBuilder (scene3d.h): the model's shapes tessellated once, the configuration and the
// analysis's series kept, and a scene per time from them.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "render/figure_styles.h"
#include "render/stand_in_shapes.h"
#include "render/tessellate.h"
#include "render/trial_configuration.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Marker sizes as shares of the robot's height, so a 0.7 m and a 1.6 m robot look alike.
constexpr double kActualZmpRadius = 0.028;
constexpr double kActualZmpThickness = 0.004;
constexpr double kReferenceZmpRadius = 0.018;
constexpr double kReferenceZmpThickness = 0.008;  // above the actual ZMP's disc where they meet
constexpr double kComRadius = 0.025;
constexpr double kComRodRadius = 0.004;
constexpr double kComFootRadius = 0.012;
constexpr double kComFootThickness = 0.002;
constexpr double kArrowShaftRadius = 0.008;
constexpr double kArrowHeadRadius = 0.02;
constexpr double kArrowHeadLength = 0.05;
// The view fits a sphere of this share of the robot's height about the target.
constexpr double kFitRadius = 0.62;
// The default force scale makes the robot's weight this share of its height long.
constexpr double kWeightArrowShare = 0.5;

// Stand-ins (stand_in_shapes.h) in a neutral blue-grey, apart from any model colour.
constexpr Color kStandInColor{0.55, 0.60, 0.68, 1.0};

Color FromRgba(const Eigen::Vector4d& rgba) { return {rgba(0), rgba(1), rgba(2), rgba(3)}; }

// The nearest of 1, 2 and 5 × 10^k to `value` (> 0), in ratio.
double RoundScale(double value) {
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  double best = decade;
  for (const double step : {1.0, 2.0, 5.0, 10.0}) {
    if (std::abs(std::log(step * decade / value)) < std::abs(std::log(best / value))) best = step * decade;
  }
  return best;
}

Eigen::Vector3d Column3(const SeriesRows& rows, const Bracket& bracket) {
  if (rows.rows() < 3 || rows.cols() == 0) return Eigen::Vector3d::Constant(kNaN);
  return InterpolateColumns(rows, bracket).head<3>();
}

Eigen::Vector2d Column2(const SeriesRows& rows, const Bracket& bracket) {
  if (rows.rows() < 2 || rows.cols() == 0) return Eigen::Vector2d::Constant(kNaN);
  return InterpolateColumns(rows, bracket).head<2>();
}

}  // namespace

struct RobotSceneBuilder::Impl {
  struct Shape {
    int link{-1};
    RigidTransform X_LG;
    std::shared_ptr<const Mesh3D> mesh;
    Color color;
  };
  struct Foot {
    SeriesRows cop;  // 2 x n, exact CoP, NaN out of contact
    SeriesRows F_W;  // 3 x n
  };

  std::vector<double> t;
  ConfigurationSeries configuration;
  std::vector<Shape> shapes;
  SeriesRows com;         // 3 x n
  SeriesRows zmp_actual;  // 2 x n
  SeriesRows zmp_full;    // 2 x n
  std::vector<Foot> feet;
  double plane_z{0.0};
  double weight_N{0.0};
  std::size_t first_valid{0};  // == t.size() when no sample is valid
  Eigen::Vector2d path_min{Eigen::Vector2d::Constant(kNaN)}, path_max{Eigen::Vector2d::Constant(kNaN)};
  std::shared_ptr<const Mesh3D> unit_cylinder, unit_cone, unit_sphere;

  // Forward kinematics at t; false when the configuration is unknown there.
  bool Kinematics(const RobotModel& model, const Bracket& bracket, KinematicsData& data) const {
    RigidTransform X_WB = DefaultBasePose(model);
    std::vector<double> q;
    if (!ConfigurationAt(configuration, bracket, X_WB, q)) return false;
    CalcForwardKinematics(model, X_WB, q, data);
    return true;
  }
};

std::optional<RobotSceneBuilder> RobotSceneBuilder::Create(const Trial& trial, const ZmpAnalysis& analysis,
                                                           DiagnosticSink& sink, const std::string& path) {
  if (!trial.model()) {
    sink.Error(path, 0, 0, "the trial names no robot model; the 3-D view draws the model's shapes (give it with --model)");
    return std::nullopt;
  }
  if (trial.size() == 0) {
    sink.Error(path, 0, 0, "the trial has no samples to draw");
    return std::nullopt;
  }
  const std::size_t n = trial.size();
  if (analysis.t.size() != n || static_cast<std::size_t>(analysis.motion.p_WCom.cols()) != n) {
    sink.Error(path, 0, 0, fmt::format("the analysis has {} samples but the trial {}: not the analysis of this trial",
                                       analysis.t.size(), n));
    return std::nullopt;
  }
  const RobotModel& model = *trial.model();
  std::optional<ConfigurationSeries> configuration = ReadConfiguration(trial, model, sink, path);
  if (!configuration) return std::nullopt;

  RobotSceneBuilder builder;
  auto impl = std::make_shared<Impl>();
  builder.model_ = trial.model();
  impl->t = trial.time().t;
  impl->configuration = std::move(*configuration);
  impl->com = analysis.motion.p_WCom;
  impl->zmp_actual = analysis.actual.exact.p;
  impl->zmp_full = analysis.reference.full.p;
  for (const FootAnalysis& foot : analysis.feet) impl->feet.push_back({foot.cop.exact.p, foot.cop.F_W});
  impl->plane_z = analysis.plane_z;
  impl->weight_N = model.TotalMass() * analysis.gravity;
  impl->unit_cylinder = std::make_shared<const Mesh3D>(CylinderMesh(1.0, 1.0));
  impl->unit_cone = std::make_shared<const Mesh3D>(ConeMesh(1.0, 1.0));
  impl->unit_sphere = std::make_shared<const Mesh3D>(SphereMesh(1.0));

  // Shapes: the visuals of each link; its collision shapes when it has no visual or none of its
  // visuals could be drawn (mesh files absent); stand-ins when neither gives anything to draw.
  RobotSceneStats& stats = builder.stats_;
  stats.links = model.links.size();
  std::vector<std::string> skipped;
  auto add_shapes = [&](std::size_t i, const std::vector<VisualShape>& shapes) {
    std::size_t drawn = 0;
    for (const VisualShape& shape : shapes) {
      std::string why;
      std::optional<Mesh3D> mesh = ShapeMesh(shape, why);
      if (!mesh) {
        if (shape.kind == VisualShape::Kind::kMesh && shape.mesh_vertices.cols() == 0 && !shape.mesh_path.empty()) {
          ++stats.skipped_mesh_files;  // neither STL nor COLLADA, absent or unreadable
        } else {
          ++stats.skipped_bad_shapes;
        }
        skipped.push_back(fmt::format("{}: {}", model.links[i].name, why));
        continue;
      }
      stats.triangles += mesh->triangles();
      ++stats.shapes;
      ++drawn;
      impl->shapes.push_back(
          {static_cast<int>(i), shape.X_LG, std::make_shared<const Mesh3D>(std::move(*mesh)), FromRgba(shape.rgba)});
    }
    return drawn;
  };
  const double stand_in_radius = StandInRadius(model);
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Link& link = model.links[i];
    if (link.visuals.empty() && link.collisions.empty()) ++stats.links_without_shapes;
    if (add_shapes(i, link.visuals) > 0) {
      ++stats.links_with_visuals;
    } else if (add_shapes(i, link.collisions) > 0) {
      ++stats.links_from_collisions;
    } else {
      ++stats.links_as_stand_ins;
      for (StandInShape& shape : StandInShapes(model, i, stand_in_radius)) {
        stats.triangles += shape.mesh.triangles();
        impl->shapes.push_back({static_cast<int>(i), shape.X_LG, std::make_shared<const Mesh3D>(std::move(shape.mesh)),
                                kStandInColor});
      }
    }
  }
  if (!skipped.empty()) {
    sink.Note(path, 0, 0, fmt::format("3-D view: {} shape(s) not drawn ({} mesh file(s) not read): {}", skipped.size(),
                                      stats.skipped_mesh_files, fmt::join(skipped, "; ")));
  }
  if (stats.links_as_stand_ins > 0) {
    sink.Note(path, 0, 0,
              fmt::format("3-D view: {} of {} links have no shape that could be drawn ({} have none at all): "
                          "drawn as stand-ins (a sphere on the joint, rods to the child joints, plates on the soles)",
                          stats.links_as_stand_ins, stats.links, stats.links_without_shapes));
  }

  // The first valid sample, and the CoM's ground path over the valid ones.
  const std::vector<std::uint8_t>& valid = impl->configuration.valid;
  impl->first_valid = static_cast<std::size_t>(std::find(valid.begin(), valid.end(), 1) - valid.begin());
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d c = impl->com.col(static_cast<Eigen::Index>(k)).head<2>();
    if (!c.allFinite()) continue;
    impl->path_min = impl->path_min.allFinite() ? impl->path_min.cwiseMin(c) : c;
    impl->path_max = impl->path_max.allFinite() ? impl->path_max.cwiseMax(c) : c;
  }

  // The robot's height: its shapes' extent along z in the first valid sample.
  KinematicsData data = MakeKinematicsData(model);
  const bool known = impl->first_valid < n && impl->Kinematics(model, {impl->first_valid, impl->first_valid, 0.0}, data);
  if (!known) CalcForwardKinematics(model, DefaultBasePose(model), std::vector<double>(static_cast<std::size_t>(model.nq()), 0.0), data);
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  for (const Impl::Shape& shape : impl->shapes) {
    const RigidTransform X_WG = data.X_WL[static_cast<std::size_t>(shape.link)] * shape.X_LG;
    for (const Eigen::Vector3f& p : shape.mesh->positions) {
      const double z = (X_WG * p.cast<double>()).z();
      z_min = std::min(z_min, z);
      z_max = std::max(z_max, z);
    }
  }
  builder.robot_height_m_ = std::isfinite(z_max - z_min) ? std::max(0.1, z_max - std::min(z_min, impl->plane_z)) : 1.0;
  builder.impl_ = std::move(impl);
  return builder;
}

double RobotSceneBuilder::FirstValidTime() const {
  return impl_->first_valid < impl_->t.size() ? impl_->t[impl_->first_valid] : kNaN;
}
double RobotSceneBuilder::StartTime() const { return impl_->t.front(); }
double RobotSceneBuilder::EndTime() const { return impl_->t.back(); }

double RobotSceneBuilder::ForceScale(const Scene3DOptions& options) const {
  if (std::isfinite(options.force_scale_m_per_N) && options.force_scale_m_per_N > 0.0) {
    return options.force_scale_m_per_N;
  }
  if (!(impl_->weight_N > 0.0)) return 1e-3;
  return RoundScale(kWeightArrowShare * robot_height_m_ / impl_->weight_N);
}

std::vector<Eigen::Vector3d> RobotSceneBuilder::LinkOrigins(double t) const {
  const Impl& m = *impl_;
  if (std::isnan(t)) t = FirstValidTime();
  std::vector<Eigen::Vector3d> origins(model_->links.size(), Eigen::Vector3d::Constant(kNaN));
  if (std::isnan(t)) return origins;
  KinematicsData data = MakeKinematicsData(*model_);
  if (!m.Kinematics(*model_, BracketTime(m.t, t), data)) return origins;
  for (std::size_t i = 0; i < origins.size(); ++i) origins[i] = data.X_WL[i].p;
  return origins;
}

Scene3D RobotSceneBuilder::At(double t, const Scene3DOptions& options) const {
  const Impl& m = *impl_;
  const double H = robot_height_m_;
  Scene3D scene;
  if (std::isnan(t)) t = std::isnan(FirstValidTime()) ? StartTime() : FirstValidTime();
  scene.t = t;
  const Bracket bracket = BracketTime(m.t, t);
  const double z0 = m.plane_z;

  KinematicsData data = MakeKinematicsData(*model_);
  scene.robot_known = m.Kinematics(*model_, bracket, data);
  if (scene.robot_known) {
    for (const Impl::Shape& shape : m.shapes) {
      Object3D object;
      object.kind = Object3D::Kind::kLink;
      object.link = shape.link;
      object.mesh = shape.mesh;
      object.X_WM = data.X_WL[static_cast<std::size_t>(shape.link)] * shape.X_LG;
      object.color = shape.color;
      scene.objects.push_back(std::move(object));
    }
  }

  // A unit mesh scaled to size, placed with its origin at p and its z along R's z.
  const auto add = [&](Object3D::Kind kind, int index, const std::shared_ptr<const Mesh3D>& mesh,
                       const Eigen::Matrix3d& R, const Eigen::Vector3d& p, const Eigen::Vector3d& scale, Color color) {
    // Arrows and markers show through what hides them (scene3d.h).
    scene.objects.push_back({kind, index, mesh, RigidTransform{R, p}, scale, color, true});
  };
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // A flat disc lying on the floor (the unit cylinder is centred on its origin).
  const auto disc = [&](Object3D::Kind kind, const Eigen::Vector2d& xy, double radius, double thickness, Color color) {
    if (!xy.allFinite()) return;
    add(kind, -1, m.unit_cylinder, I, {xy.x(), xy.y(), z0 + 0.5 * thickness}, {radius, radius, thickness}, color);
  };

  scene.force_scale_m_per_N = ForceScale(options);
  if (options.force_arrows) {
    for (std::size_t f = 0; f < m.feet.size(); ++f) {
      const Eigen::Vector2d cop = Column2(m.feet[f].cop, bracket);
      const Eigen::Vector3d F = Column3(m.feet[f].F_W, bracket);
      const double length = F.norm() * scene.force_scale_m_per_N;
      if (!cop.allFinite() || !F.allFinite() || !(length > 0.0)) continue;  // out of contact, or unknown
      const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), F).toRotationMatrix();
      const Eigen::Vector3d base(cop.x(), cop.y(), z0);
      const double head = std::min(kArrowHeadLength * H, 0.5 * length);
      const double shaft = length - head;
      const Color color = f == 0 ? okabe_ito::kSkyBlue : f == 1 ? okabe_ito::kOrange : PaletteStyle(f).color;
      const int foot = static_cast<int>(f);
      add(Object3D::Kind::kForceArrow, foot, m.unit_cylinder, R, base + R.col(2) * (0.5 * shaft),
          {kArrowShaftRadius * H, kArrowShaftRadius * H, shaft}, color);
      add(Object3D::Kind::kForceArrow, foot, m.unit_cone, R, base + R.col(2) * shaft,
          {kArrowHeadRadius * H, kArrowHeadRadius * H, head}, color);
    }
  }

  const Eigen::Vector3d com = Column3(m.com, bracket);
  if (options.markers) {
    disc(Object3D::Kind::kActualZmp, Column2(m.zmp_actual, bracket), kActualZmpRadius * H, kActualZmpThickness * H,
         {0.08, 0.08, 0.08, 1.0});
    disc(Object3D::Kind::kReferenceZmp, Column2(m.zmp_full, bracket), kReferenceZmpRadius * H,
         kReferenceZmpThickness * H, okabe_ito::kBlue);
    if (com.allFinite()) {
      const Color purple = okabe_ito::kReddishPurple;
      add(Object3D::Kind::kCom, -1, m.unit_sphere, I, com, Eigen::Vector3d::Constant(kComRadius * H), purple);
      const double rod = com.z() - z0;
      if (rod > 0.0) {
        add(Object3D::Kind::kComProjection, -1, m.unit_cylinder, I, {com.x(), com.y(), z0 + 0.5 * rod},
            {kComRodRadius * H, kComRodRadius * H, rod}, purple);
      }
      disc(Object3D::Kind::kComProjection, com.head<2>(), kComFootRadius * H, kComFootThickness * H, purple);
    }
  }

  // The camera: on the CoM's ground projection now, or over the middle of its whole path.
  const double target_height = std::isfinite(options.target_height_m) ? options.target_height_m : 0.5 * H;
  if (options.camera) {
    scene.camera = *options.camera;
  } else {
    Eigen::Vector2d center = Eigen::Vector2d::Zero();
    double radius = kFitRadius * H;
    if (options.follow) {
      Eigen::Vector2d c = com.head<2>();
      // Where the CoM is unknown now, where it was first known: the camera never jumps to the origin.
      if (!c.allFinite() && m.first_valid < m.t.size()) {
        c = m.com.col(static_cast<Eigen::Index>(m.first_valid)).head<2>();
      }
      if (c.allFinite()) center = c;
    } else if (m.path_min.allFinite()) {
      center = 0.5 * (m.path_min + m.path_max);
      radius = std::max(radius, 0.5 * (m.path_max - m.path_min).norm() + 0.4 * H);
    }
    scene.camera = PresetCamera(options.preset, {center.x(), center.y(), z0 + target_height}, radius, options.aspect);
  }

  scene.floor.visible = options.floor;
  scene.floor.z = z0;
  scene.floor.center = scene.camera.target.head<2>();
  scene.floor.half_size_m = std::max(4.0, 3.0 * scene.camera.distance_m);
  return scene;
}

}  // namespace zmpkit::render
