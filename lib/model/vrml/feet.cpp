#include "model/vrml/feet.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "zmpkit/model/sole_geometry.h"

namespace zmpkit::vrml {

namespace {

std::string Lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool Contains(std::string_view haystack, std::string_view needle) {
  return haystack.find(needle) != std::string_view::npos;
}

// "left", "right" or "" from a name: LLEG_ANKLE_R, L_FOOT, LeftFoot, l_ankle, ...
std::string SideFromName(std::string_view name) {
  const std::string lower = Lower(name);
  if (lower.starts_with("left") || Contains(lower, "_left") || Contains(lower, "left_")) return "left";
  if (lower.starts_with("right") || Contains(lower, "_right") || Contains(lower, "right_")) return "right";
  // A single L/R before the limb name or an underscore: LLEG, LARM, L_..., l_...
  if (name.size() >= 2) {
    const char first = static_cast<char>(std::tolower(static_cast<unsigned char>(name[0])));
    const std::string rest = Lower(name.substr(1));
    const bool limb = rest.starts_with("leg") || rest.starts_with("_") || rest.starts_with("foot") ||
                      rest.starts_with("ankle") || rest.starts_with("ank");
    if (limb && first == 'l') return "left";
    if (limb && first == 'r') return "right";
  }
  return "";
}

// Link poses at q = 0 (links are parents first).
std::vector<RigidTransform> ZeroPoses(const RobotModel& model) {
  std::vector<RigidTransform> X_WL(model.links.size());
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const Link& link = model.links[i];
    const RigidTransform X_PL = link.joint.X_PJ * link.joint.X_JL;
    X_WL[i] = link.parent < 0 ? X_PL : X_WL[static_cast<std::size_t>(link.parent)] * X_PL;
  }
  return X_WL;
}

std::vector<int> FootLinks(const RobotModel& model, const ModelLoadOptions& options,
                           DiagnosticSink& sink, bool& ok) {
  std::vector<int> feet;
  auto add = [&](int link) {
    if (link >= 0 && std::find(feet.begin(), feet.end(), link) == feet.end()) feet.push_back(link);
  };
  if (!options.foot_links.empty()) {
    for (const std::string& name : options.foot_links) {
      int link = model.FindLink(name);
      if (link < 0) link = model.FindJoint(name);
      if (link < 0) {
        sink.Error(model.source_path, 0, 0,
                   fmt::format("foot link '{}' (from the load options) is not a link of model '{}'",
                               name, model.name));
        ok = false;
        continue;
      }
      add(link);
    }
    return feet;
  }
  for (const Sensor& sensor : model.sensors) {
    if (sensor.type != Sensor::Type::kForceTorque) continue;
    const std::string name = Lower(sensor.name);
    if (name.ends_with("fsensor") || Contains(name, "foot") || Contains(name, "ankle")) add(sensor.link);
  }
  if (!feet.empty()) return feet;
  std::vector<bool> has_child(model.links.size(), false);
  for (const Link& link : model.links) {
    if (link.parent >= 0) has_child[static_cast<std::size_t>(link.parent)] = true;
  }
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const std::string name = Lower(model.links[i].name);
    if (!has_child[i] && (Contains(name, "leg") || Contains(name, "ankle") || Contains(name, "foot"))) {
      add(static_cast<int>(i));
    }
  }
  return feet;
}

// Which of the link's box shapes the sole came from: the one whose bottom centre is the sole
// frame's origin.
std::size_t SourceBox(const Link& link, const Sole& sole) {
  std::size_t best = 0;
  double best_distance = INFINITY;
  for (std::size_t i = 0; i < link.visuals.size(); ++i) {
    const VisualShape& shape = link.visuals[i];
    if (shape.kind != VisualShape::Kind::kBox) continue;
    const Eigen::Vector3d half_L = shape.X_LG.R.cwiseAbs() * (shape.size / 2.0);
    const Eigen::Vector3d bottom = shape.X_LG.p - Eigen::Vector3d(0, 0, half_L.z());
    const double distance = (bottom - sole.X_LF.p).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

}  // namespace

bool DeriveSoles(RobotModel& model, const std::vector<std::vector<ShapeSource>>& sources,
                 const ModelLoadOptions& options, DiagnosticSink& sink) {
  bool ok = true;
  const std::vector<int> feet = FootLinks(model, options, sink, ok);
  if (!ok) return false;
  const std::vector<RigidTransform> X_WL = ZeroPoses(model);
  for (const int foot : feet) {
    const auto i = static_cast<std::size_t>(foot);
    const Link& link = model.links[i];
    std::string side = SideFromName(link.name);
    if (side.empty()) {
      const double y = X_WL[i].p.y();
      side = y > 1e-9 ? "left" : y < -1e-9 ? "right" : link.name;
    }
    const bool taken = std::any_of(model.soles.begin(), model.soles.end(),
                                   [&](const Sole& s) { return s.name == side; });
    if (taken) {
      sink.Warning(model.source_path, link.joint.source_line, 0,
                   fmt::format("foot link '{}' looks like the {} foot too; its sole is named '{}'",
                               link.name, side, link.name));
      side = link.name;
    }
    std::optional<Sole> sole = SoleFromLowestBox(foot, link.visuals, side);
    if (!sole) {
      sink.Warning(model.source_path, link.joint.source_line, 0,
                   fmt::format("foot link '{}' has no box aligned with its frame, so no sole is "
                               "derived for it (the ZMP checks need one per foot)",
                               link.name));
      continue;
    }
    const std::size_t box = SourceBox(link, *sole);
    if (i < sources.size() && box < sources[i].size()) {
      sole->origin = fmt::format("lowest box of link {} ({}:{})", link.name, sources[i][box].path,
                                 sources[i][box].line);
    } else {
      sole->origin = fmt::format("lowest box of link {}", link.name);
    }
    model.soles.push_back(std::move(*sole));
  }
  return true;
}

}  // namespace zmpkit::vrml
