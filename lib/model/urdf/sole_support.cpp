#include "model/urdf/sole_support.h"

#include <algorithm>
#include <map>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "model/urdf/xml_support.h"
#include "zmpkit/model/sole_geometry.h"

namespace zmpkit::model_internal {

bool ReadRsdfFile(const std::filesystem::path& file, std::vector<PlanarSurface>& surfaces,
                  DiagnosticSink& sink) {
  const std::string path_text = file.string();
  const auto text = ReadTextFile(file, path_text, sink);
  if (!text) return false;
  tinyxml2::XMLDocument doc;
  if (!ParseXml(*text, path_text, "an rsdf <robot> document of <planar_surface> elements", doc, sink)) {
    return false;
  }
  XmlReport report(path_text, sink);
  const tinyxml2::XMLElement* root = doc.RootElement();
  for (const tinyxml2::XMLElement* element = root->FirstChildElement("planar_surface");
       element != nullptr; element = element->NextSiblingElement("planar_surface")) {
    PlanarSurface surface;
    surface.file = path_text;
    surface.line = element->GetLineNum();
    const char* name = element->Attribute("name");
    const char* link = element->Attribute("link");
    if (name == nullptr || link == nullptr) {
      report.Error(element, "", "<planar_surface> needs both a 'name' and a 'link' attribute");
      continue;
    }
    surface.name = name;
    surface.link = link;
    const auto X_LF = ReadOrigin(element->FirstChildElement("origin"), surface.name, report);
    if (!X_LF) continue;
    surface.X_LF = *X_LF;
    const tinyxml2::XMLElement* points = element->FirstChildElement("points");
    bool points_ok = true;
    if (points != nullptr) {
      for (const tinyxml2::XMLElement* point = points->FirstChildElement("point"); point != nullptr;
           point = point->NextSiblingElement("point")) {
        const auto xy = report.Numbers(point, "xy", 2, surface.name, "two numbers x y [m]", true);
        if (!xy) {
          points_ok = false;
          break;
        }
        surface.points_F.emplace_back((*xy)[0], (*xy)[1]);
      }
    }
    if (!points_ok) continue;
    if (surface.points_F.size() < 3) {
      report.Error(element, surface.name,
                   fmt::format("planar surface '{}' has {} <point> elements; expected at least 3",
                               surface.name, surface.points_F.size()));
      continue;
    }
    surfaces.push_back(std::move(surface));
  }
  return report.errors() == 0;
}

std::vector<std::filesystem::path> FindRsdfFiles(const std::filesystem::path& model_path,
                                                 const std::string& robot_name) {
  std::vector<std::filesystem::path> files;
  const auto list = [&files](const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) return;
    std::vector<std::filesystem::path> found;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().extension() == ".rsdf" && it->is_regular_file(ec)) found.push_back(it->path());
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  };
  const std::filesystem::path dir = model_path.parent_path().empty() ? "." : model_path.parent_path();
  list(dir);
  if (!robot_name.empty()) list(dir / ".." / "rsdf" / robot_name);
  return files;
}

bool LooksLikeFoot(std::string_view name) {
  const std::string lower = ToLower(name);
  return lower.find("foot") != std::string::npos || lower.find("ankle") != std::string::npos ||
         lower.find("sole") != std::string::npos;
}

namespace {

bool IsAncestor(const RobotModel& model, int ancestor, int link) {
  for (int i = model.links[link].parent; i >= 0; i = model.links[i].parent) {
    if (i == ancestor) return true;
  }
  return false;
}

// A sole the caller will supply lands on this foot's leg.
bool SuppliedOnLeg(const RobotModel& model, const ModelLoadOptions& options, int foot) {
  return std::any_of(options.supplied_soles.begin(), options.supplied_soles.end(), [&](const SuppliedSole& s) {
    const int link = model.FindLink(s.link);
    return link >= 0 && (link == foot || IsAncestor(model, link, foot) || IsAncestor(model, foot, link));
  });
}

}  // namespace

std::vector<int> FindFootLinks(const RobotModel& model, const ModelLoadOptions& options,
                               const std::string& path_text, DiagnosticSink& sink) {
  std::vector<int> feet;
  if (!options.foot_links.empty()) {
    for (const std::string& name : options.foot_links) {
      const int link = model.FindLink(name);
      if (link < 0) {
        sink.Warning(path_text, 0, 0,
                     fmt::format("foot link '{}' (from the load options) is not a link of the model", name));
      } else if (std::find(feet.begin(), feet.end(), link) == feet.end()) {
        feet.push_back(link);
      }
    }
    return feet;
  }
  std::vector<int> candidates;
  for (int i = 0; i < static_cast<int>(model.links.size()); ++i) {
    if (LooksLikeFoot(model.links[i].name)) candidates.push_back(i);
  }
  for (const int c : candidates) {
    const bool has_foot_descendant = std::any_of(candidates.begin(), candidates.end(),
                                                 [&](int d) { return d != c && IsAncestor(model, c, d); });
    if (!has_foot_descendant) feet.push_back(c);
  }
  return feet;
}

void AddSolesFromSurfaces(const std::vector<PlanarSurface>& surfaces, const ModelLoadOptions& options,
                          RobotModel& model, DiagnosticSink& sink) {
  std::map<int, const PlanarSurface*> chosen;
  for (const PlanarSurface& surface : surfaces) {
    const int link = model.FindLink(surface.link);
    if (link < 0) {
      sink.Report({Severity::kWarning, surface.file, surface.line, 0, surface.name,
                   fmt::format("planar surface '{}' is on link '{}', which the model does not have; "
                               "ignored",
                               surface.name, surface.link)});
      continue;
    }
    const bool on_foot =
        options.foot_links.empty()
            ? (LooksLikeFoot(surface.name) || LooksLikeFoot(surface.link))
            : std::find(options.foot_links.begin(), options.foot_links.end(), surface.link) !=
                  options.foot_links.end();
    if (!on_foot) continue;
    const auto preferred = [](const PlanarSurface& s) { return s.name == "LeftFoot" || s.name == "RightFoot"; };
    auto [it, inserted] = chosen.emplace(link, &surface);
    if (!inserted && !preferred(*it->second) && preferred(surface)) it->second = &surface;
  }
  for (const auto& [link, surface] : chosen) {  // std::map: in link order
    Sole sole;
    sole.name = surface->name;
    sole.link = link;
    sole.X_LF = surface->X_LF;
    sole.polygon_F = surface->points_F;
    SortCounterClockwise(sole.polygon_F);
    sole.origin = fmt::format("rsdf {} at {}:{}", surface->name,
                              std::filesystem::path(surface->file).filename().string(), surface->line);
    model.soles.push_back(std::move(sole));
  }
}

void AddSolesFromBoxes(const ModelLoadOptions& options, const std::string& path_text,
                       RobotModel& model, DiagnosticSink& sink) {
  const std::vector<int> feet = FindFootLinks(model, options, path_text, sink);
  for (const int foot : feet) {
    if (LegHasSole(model, foot)) continue;
    std::optional<Sole> sole;
    // The foot link first, then up its chain while the names still look like a foot (a massless
    // `l_sole` frame below the `l_foot` link that carries the geometry).
    for (int link = foot; link >= 0; link = model.links[link].parent) {
      const Link& l = model.links[link];
      if (link != foot && (!options.foot_links.empty() || !LooksLikeFoot(l.name))) break;
      if ((sole = SoleFromLowestBox(link, l.collisions, l.name))) {
        if (sole->origin.empty()) sole->origin = fmt::format("lowest collision box of link {}", l.name);
        break;
      }
      if ((sole = SoleFromLowestBox(link, l.visuals, l.name))) {
        if (sole->origin.empty()) sole->origin = fmt::format("lowest visual box of link {}", l.name);
        break;
      }
    }
    std::vector<std::string> why;
    for (int link = foot; !sole && link >= 0; link = model.links[link].parent) {
      const Link& l = model.links[link];
      if (link != foot && (!options.foot_links.empty() || !LooksLikeFoot(l.name))) break;
      sole = SoleFromMeshFootprint(link, l, why);
    }
    if (sole) {
      model.soles.push_back(std::move(*sole));
    } else if (!SuppliedOnLeg(model, options, foot)) {
      sink.Report({Severity::kWarning, path_text, model.links[foot].joint.source_line, 0,
                   model.links[foot].name,
                   fmt::format("no sole for foot link '{}': no rsdf planar surface names it, no sole frame is "
                               "fixed to it, and it has no box aligned with its frame and no readable mesh{}; give "
                               "one in an rsdf file (--sole-file) or the trial manifest's soles:",
                               model.links[foot].name,
                               why.empty() ? std::string() : fmt::format(" ({})", fmt::join(why, "; ")))});
    }
  }
  // Soles a trial supplies (a manifest's soles:, a Eurobench robot.yaml) make the note untrue.
  if (feet.empty() && model.soles.empty() && options.supplied_soles.empty()) {
    sink.Note(path_text, 0, 0, "no link looks like a foot (no name holds 'foot', 'ankle' or 'sole'): "
                               "the model has no soles");
  }
}

}  // namespace zmpkit::model_internal

namespace zmpkit::model_internal {

std::vector<NamedFrame> FramesOfMasslessLinks(const RobotModel& model) {
  std::vector<NamedFrame> frames;
  const auto is_frame = [&](int i) {
    const Link& l = model.links[static_cast<std::size_t>(i)];
    return l.parent >= 0 && l.mass == 0.0 && l.visuals.empty() && l.collisions.empty() &&
           l.joint.type == JointType::kFixed;
  };
  for (int i = 0; i < static_cast<int>(model.links.size()); ++i) {
    if (!is_frame(i)) continue;
    NamedFrame frame;
    frame.name = model.links[static_cast<std::size_t>(i)].name;
    frame.line = model.links[static_cast<std::size_t>(i)].joint.source_line;
    int link = i;
    RigidTransform X_LF;  // the frame in `link`
    while (is_frame(link)) {
      const Link& l = model.links[static_cast<std::size_t>(link)];
      X_LF = l.joint.X_PJ * X_LF;
      link = l.parent;
    }
    frame.link = link;
    frame.X_LF = X_LF;
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace zmpkit::model_internal
