#include "zmpkit/model/sole_sources.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "zmpkit/model/mesh_file.h"
#include "zmpkit/model/sole_geometry.h"

namespace zmpkit {
namespace {

bool IsAncestor(const RobotModel& model, int ancestor, int link) {
  for (int i = model.links[static_cast<std::size_t>(link)].parent; i >= 0; i = model.links[static_cast<std::size_t>(i)].parent) {
    if (i == ancestor) return true;
  }
  return false;
}

// The lowest aligned box among `shapes`, with the shapes seen from the frame F: the rectangle of
// its bottom face in F's xy plane.
std::vector<Eigen::Vector2d> BoxPolygonInFrame(std::span<const VisualShape> shapes, const RigidTransform& X_FL) {
  std::vector<VisualShape> in_F(shapes.begin(), shapes.end());
  for (VisualShape& shape : in_F) shape.X_LG = X_FL * shape.X_LG;
  const std::optional<Sole> box = SoleFromLowestBox(-1, in_F, "");
  if (!box) return {};
  std::vector<Eigen::Vector2d> polygon = box->polygon_F;
  for (Eigen::Vector2d& v : polygon) v += box->X_LF.p.head<2>();
  return polygon;
}

// Every vertex of the readable mesh files among `shapes`, scaled and placed in the frame F.
std::vector<Eigen::Vector3d> MeshPointsInFrame(std::span<const VisualShape> shapes, const RigidTransform& X_FL,
                                               std::vector<std::string>& why) {
  std::vector<Eigen::Vector3d> points;
  for (const VisualShape& shape : shapes) {
    if (shape.kind != VisualShape::Kind::kMesh || shape.mesh_path.empty()) continue;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(shape.mesh_path, ec)) {
      why.push_back(fmt::format("{} is not a file", shape.mesh_path));
      continue;
    }
    std::string reason;
    const std::optional<std::vector<Eigen::Vector3d>> corners = ReadMeshFileCorners(shape.mesh_path, reason);
    if (!corners) {
      why.push_back(reason);
      continue;
    }
    const RigidTransform X_FG = X_FL * shape.X_LG;
    for (const Eigen::Vector3d& p_G : *corners) points.push_back(X_FG * p_G.cwiseProduct(shape.size));
  }
  return points;
}

// The footprint of `points`: those within kFootprintBand of the lowest along z, their bounding
// rectangle (lo, hi) in xy, and the lowest z. nullopt when they span no area.
struct Footprint {
  Eigen::Vector2d lo, hi;
  double z{0.0};
};
std::optional<Footprint> FootprintOf(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return std::nullopt;
  double z_min = points.front().z();
  for (const Eigen::Vector3d& p : points) z_min = std::min(z_min, p.z());
  Footprint footprint{Eigen::Vector2d::Constant(INFINITY), Eigen::Vector2d::Constant(-INFINITY), z_min};
  for (const Eigen::Vector3d& p : points) {
    if (p.z() > z_min + kFootprintBand) continue;
    footprint.lo = footprint.lo.cwiseMin(p.head<2>());
    footprint.hi = footprint.hi.cwiseMax(p.head<2>());
  }
  const Eigen::Vector2d extent = footprint.hi - footprint.lo;
  if (!(extent.x() > 1e-6 && extent.y() > 1e-6)) return std::nullopt;
  return footprint;
}

std::vector<Eigen::Vector2d> Rectangle(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}};
}

}  // namespace

bool IsSoleFrameName(std::string_view name) {
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.ends_with("sole");
}

bool LegHasSole(const RobotModel& model, int link) {
  return std::any_of(model.soles.begin(), model.soles.end(), [&](const Sole& sole) {
    return sole.link == link || IsAncestor(model, sole.link, link) || IsAncestor(model, link, sole.link);
  });
}

std::vector<Eigen::Vector2d> SolePolygonFromShapes(const Link& link, const RigidTransform& X_LF, std::string& origin,
                                                   std::vector<std::string>& why) {
  const RigidTransform X_FL = X_LF.inverse();
  for (const bool collisions : {true, false}) {
    std::vector<Eigen::Vector2d> polygon = BoxPolygonInFrame(collisions ? link.collisions : link.visuals, X_FL);
    if (!polygon.empty()) {
      origin = fmt::format("the lowest {} box of link {}", collisions ? "collision" : "visual", link.name);
      return polygon;
    }
  }
  for (const bool collisions : {true, false}) {
    const std::vector<Eigen::Vector3d> points = MeshPointsInFrame(collisions ? link.collisions : link.visuals, X_FL, why);
    if (const std::optional<Footprint> footprint = FootprintOf(points)) {
      origin = fmt::format("the footprint of link {}'s {} meshes", link.name, collisions ? "collision" : "visual");
      return Rectangle(footprint->lo, footprint->hi);
    }
  }
  return {};
}

std::optional<Sole> SoleFromMeshFootprint(int link_index, const Link& link, std::vector<std::string>& why) {
  for (const bool collisions : {true, false}) {
    const std::vector<Eigen::Vector3d> points =
        MeshPointsInFrame(collisions ? link.collisions : link.visuals, RigidTransform::Identity(), why);
    const std::optional<Footprint> footprint = FootprintOf(points);
    if (!footprint) continue;
    const Eigen::Vector2d centre = 0.5 * (footprint->lo + footprint->hi);
    Sole sole;
    sole.name = link.name;
    sole.link = link_index;
    sole.X_LF = RigidTransform::FromTranslation({centre.x(), centre.y(), footprint->z});
    sole.polygon_F = Rectangle(footprint->lo - centre, footprint->hi - centre);
    sole.origin = fmt::format("the footprint of link {}'s {} meshes", link.name, collisions ? "collision" : "visual");
    return sole;
  }
  return std::nullopt;
}

void AddSolesFromNamedFrames(std::span<const NamedFrame> frames, RobotModel& model, const std::string& path_text,
                             std::span<const SuppliedSole> supplied, DiagnosticSink& sink) {
  for (const NamedFrame& frame : frames) {
    if (!IsSoleFrameName(frame.name) || frame.link < 0 || LegHasSole(model, frame.link)) continue;
    const Link& link = model.links[static_cast<std::size_t>(frame.link)];
    Sole sole;
    sole.name = frame.name;
    sole.link = frame.link;
    sole.X_LF = frame.X_LF;
    std::string polygon_origin;
    std::vector<std::string> why;
    sole.polygon_F = SolePolygonFromShapes(link, frame.X_LF, polygon_origin, why);
    const std::string at = frame.line > 0 ? fmt::format(" at line {}", frame.line) : std::string();
    if (!sole.polygon_F.empty()) {
      sole.origin = fmt::format("frame {}{}; polygon from {}", frame.name, at, polygon_origin);
    } else {
      sole.origin = fmt::format("frame {}{}; no polygon", frame.name, at);
      const bool given = std::any_of(supplied.begin(), supplied.end(), [&](const SuppliedSole& s) {
        return s.name == frame.name && s.has_polygon;
      });
      if (!given) {
        const std::string detail = why.empty() ? std::string() : fmt::format(" ({})", fmt::join(why, "; "));
        sink.Report({Severity::kWarning, path_text, frame.line, 0, frame.name,
                     fmt::format("sole frame '{}' on link '{}' has no polygon: the link has no box and no readable STL "
                                 "or COLLADA mesh{}; give it in an rsdf file (--sole-file) or in the trial manifest "
                                 "(soles: - {{name: {}, link: {}, polygon: [[x, y], ...]}})",
                                 frame.name, link.name, detail, frame.name, link.name)});
      }
    }
    model.soles.push_back(std::move(sole));
  }
}

}  // namespace zmpkit
