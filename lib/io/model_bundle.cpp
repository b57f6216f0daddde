// The files of a robot model and their copy beside a trial (model_bundle.h). The loaders resolve
// the references; this file only finds which files they read, by the same rules, so the copy can
// carry them: a reference it misses shows as a copy that does not load like the original.

#include "zmpkit/io/model_bundle.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;

bool IsFile(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

fs::path Absolute(const fs::path& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  return (ec ? path : absolute).lexically_normal();
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// VRML: `Inline { url "file.wrl" }` (or `url [ "a.wrl" ]`), relative to the including file, as the
// VRML loader resolves them; followed into the inlined files. Comments (`#` outside strings) are cut first.
void AddVrmlInlines(const fs::path& file, std::set<fs::path>& files) {
  const std::string text = ReadText(file);
  std::string code;
  code.reserve(text.size());
  bool in_string = false, in_comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_comment) {
      if (c == '\n' || c == '\r') in_comment = false, code += c;
      continue;
    }
    if (c == '"' && (i == 0 || text[i - 1] != '\\')) in_string = !in_string;
    if (c == '#' && !in_string) {
      in_comment = true;
      continue;
    }
    code += c;
  }
  static const std::regex kInline(R"(Inline\s*\{[^}]*?url\s*\[?\s*"([^"]+)\")");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), kInline); it != std::sregex_iterator(); ++it) {
    const fs::path inlined = Absolute(file.parent_path() / (*it)[1].str());
    if (!IsFile(inlined) || !files.insert(inlined).second) continue;
    AddVrmlInlines(inlined, files);
  }
}

// URDF: the sole files its loader looks for when none are given (urdf/sole_support.cpp).
void AddUrdfSoles(const fs::path& file, const std::string& robot_name, std::set<fs::path>& files) {
  const auto add_folder = [&files](const fs::path& folder) {
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().extension() == ".rsdf" && IsFile(it->path())) files.insert(Absolute(it->path()));
    }
  };
  add_folder(file.parent_path());
  if (!robot_name.empty()) add_folder(file.parent_path() / ".." / "rsdf" / robot_name);
}

// MJCF: `<include file>` (relative to the main file's folder) and the asset files, relative to the
// compiler's meshdir / texturedir (assetdir sets both), as MuJoCo's compiler reads them.
void AddMjcfFiles(const fs::path& file, const fs::path& model_dir, fs::path& mesh_dir, fs::path& texture_dir,
                  std::set<fs::path>& files) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.string().c_str()) != tinyxml2::XML_SUCCESS) return;
  const auto walk = [&](const auto& self, const tinyxml2::XMLElement* element) -> void {
    for (; element != nullptr; element = element->NextSiblingElement()) {
      const std::string name = element->Name();
      const char* attribute = element->Attribute("file");
      if (name == "compiler") {
        if (const char* dir = element->Attribute("assetdir")) mesh_dir = texture_dir = dir;
        if (const char* dir = element->Attribute("meshdir")) mesh_dir = dir;
        if (const char* dir = element->Attribute("texturedir")) texture_dir = dir;
      } else if (name == "include" && attribute != nullptr) {
        const fs::path included = Absolute(model_dir / attribute);
        if (IsFile(included) && files.insert(included).second) {
          AddMjcfFiles(included, model_dir, mesh_dir, texture_dir, files);
        }
      } else if (attribute != nullptr && (name == "mesh" || name == "skin" || name == "texture" || name == "hfield")) {
        const fs::path& sub = name == "texture" || name == "hfield" ? texture_dir : mesh_dir;
        const fs::path asset = fs::path(attribute).is_absolute() ? fs::path(attribute) : model_dir / sub / attribute;
        if (IsFile(asset)) files.insert(Absolute(asset));
      }
      self(self, element->FirstChildElement());
    }
  };
  walk(walk, doc.RootElement());
}

std::string XmlRootName(const fs::path& file) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.string().c_str()) != tinyxml2::XML_SUCCESS || doc.RootElement() == nullptr) return {};
  return doc.RootElement()->Name();
}

// The folder every file is in (their longest common leading path).
fs::path CommonFolder(const std::vector<fs::path>& files) {
  fs::path common = files.front().parent_path();
  for (const fs::path& file : files) {
    fs::path shared;
    auto a = common.begin(), b = file.begin();
    for (; a != common.end() && b != file.end() && *a == *b; ++a, ++b) shared /= *a;
    common = shared;
  }
  return common;
}

std::size_t MeshFilesFound(const RobotModel& model) {
  std::size_t found = 0;
  for (const Link& link : model.links) {
    for (const auto* shapes : {&link.visuals, &link.collisions}) {
      for (const VisualShape& shape : *shapes) found += !shape.mesh_path.empty() && IsFile(shape.mesh_path) ? 1 : 0;
    }
  }
  return found;
}

}  // namespace

std::vector<fs::path> ModelFiles(const RobotModel& model) {
  const fs::path file = Absolute(model.source_path);
  std::set<fs::path> files;
  for (const Link& link : model.links) {
    for (const auto* shapes : {&link.visuals, &link.collisions}) {
      for (const VisualShape& shape : *shapes) {
        if (!shape.mesh_path.empty() && IsFile(shape.mesh_path)) files.insert(Absolute(shape.mesh_path));
      }
    }
  }
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension == ".wrl") {
    AddVrmlInlines(file, files);
  } else if (const std::string root = XmlRootName(file); root == "robot") {
    AddUrdfSoles(file, model.name, files);
  } else if (root == "mujoco") {
    fs::path mesh_dir, texture_dir;
    AddMjcfFiles(file, file.parent_path(), mesh_dir, texture_dir, files);
  }
  files.erase(file);
  std::vector<fs::path> out{file};
  out.insert(out.end(), files.begin(), files.end());
  return out;
}

std::optional<fs::path> BundleModel(const RobotModel& model, const fs::path& dir, DiagnosticSink& sink) {
  if (model.source_path.empty() || !IsFile(model.source_path)) {
    sink.Error(model.source_path, 0, 0, "the trial's robot model file is not there to copy");
    return std::nullopt;
  }
  const std::vector<fs::path> files = ModelFiles(model);
  const fs::path common = CommonFolder(files);
  const fs::path bundle = dir / "model" / (common.has_filename() ? common.filename() : fs::path("robot"));
  for (const fs::path& file : files) {
    const fs::path target = bundle / file.lexically_relative(common);
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (!ec) fs::copy_file(file, target, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      sink.Error(target.string(), 0, 0, fmt::format("cannot copy the model's file {} here: {}", file.string(), ec.message()));
      return std::nullopt;
    }
  }
  const fs::path copied = bundle / files.front().lexically_relative(common);
  // The copy must load as the same model as its original file: a reference the scan above missed
  // would load differently. File against file: the trial's model may hold more than its file
  // (soles and sensors a trial's manifest or robot.yaml added), which the exported manifest carries.
  CollectingSink check;
  const std::optional<RobotModel> reloaded = LoadRobotModel(copied, ModelLoadOptions{}, check);
  CollectingSink original_check;
  const std::optional<RobotModel> original_file = LoadRobotModel(model.source_path, ModelLoadOptions{}, original_check);
  const RobotModel& original = original_file ? *original_file : model;
  std::string difference;
  if (!reloaded) {
    difference = "it does not load";
  } else if (reloaded->links.size() != original.links.size() ||
             std::abs(reloaded->TotalMass() - original.TotalMass()) > 1e-9) {
    difference = fmt::format("it has {} links and {} kg, the original {} links and {} kg", reloaded->links.size(),
                             reloaded->TotalMass(), original.links.size(), original.TotalMass());
  } else if (reloaded->soles.size() != original.soles.size()) {
    difference = fmt::format("it has {} soles, the original {}", reloaded->soles.size(), original.soles.size());
  } else if (MeshFilesFound(*reloaded) != MeshFilesFound(original)) {
    difference = fmt::format("it finds {} mesh files, the original {}", MeshFilesFound(*reloaded), MeshFilesFound(original));
  }
  if (!difference.empty()) {
    for (const Diagnostic& d : check.diagnostics()) {
      if (d.severity == Severity::kError) sink.Report(d);
    }
    sink.Error(copied.string(), 0, 0,
               fmt::format("the copy of the model {} is not the same model: {} (a file it refers to was not found "
                           "to copy)", model.source_path, difference));
    return std::nullopt;
  }
  sink.Note(copied.string(), 0, 0,
            fmt::format("copied the robot model and {} file{} it refers to from {}", files.size() - 1,
                        files.size() == 2 ? "" : "s", common.string()));
  return copied;
}

}  // namespace zmpkit
