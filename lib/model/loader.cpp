#include "zmpkit/model/loader.h"

#include <algorithm>
#include <cctype>
#include <fstream>

#include <fmt/format.h>

namespace zmpkit {

std::string_view ToString(ModelFormat format) {
  switch (format) {
    case ModelFormat::kVrml: return "vrml";
    case ModelFormat::kUrdf: return "urdf";
    case ModelFormat::kMjcf: return "mjcf";
    case ModelFormat::kChoreonoidBody: return "choreonoid-body";
    case ModelFormat::kRbdlLua: return "rbdl-lua";
    case ModelFormat::kSdf: return "sdf";
  }
  return "vrml";
}

namespace {

std::string Lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

// The name of the first XML element that is not a declaration, comment or processing
// instruction, or "" when the head is not XML.
std::string FirstXmlElement(const std::string& head) {
  std::size_t pos = 0;
  while ((pos = head.find('<', pos)) != std::string::npos) {
    if (head.compare(pos, 4, "<!--") == 0) {
      const std::size_t end = head.find("-->", pos);
      if (end == std::string::npos) return {};
      pos = end + 3;
    } else if (head.compare(pos, 2, "<?") == 0 || head.compare(pos, 2, "<!") == 0) {
      pos = head.find('>', pos);
      if (pos == std::string::npos) return {};
    } else {
      std::size_t end = pos + 1;
      while (end < head.size() && (std::isalnum(static_cast<unsigned char>(head[end])) || head[end] == '_')) ++end;
      return head.substr(pos + 1, end - pos - 1);
    }
  }
  return {};
}

// A Choreonoid body file's head: a `format: ChoreonoidBody` line (YAML, at the top level).
bool IsChoreonoidBodyHead(const std::string& head) {
  std::size_t pos = 0;
  while ((pos = head.find("format", pos)) != std::string::npos) {
    const bool line_start = pos == 0 || head[pos - 1] == '\n';
    std::size_t at = pos + 6;
    pos = at;
    if (!line_start) continue;
    while (at < head.size() && head[at] == ' ') ++at;
    if (at >= head.size() || head[at] != ':') continue;
    ++at;
    while (at < head.size() && (head[at] == ' ' || head[at] == '"' || head[at] == '\'')) ++at;
    if (head.compare(at, 14, "ChoreonoidBody") == 0) return true;
  }
  return false;
}

}  // namespace

std::optional<ModelFormat> DetectModelFormat(const std::filesystem::path& path, DiagnosticSink& sink) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    sink.Error(path.string(), 0, 0, "cannot open the model file (does it exist, is it readable?)");
    return std::nullopt;
  }
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));

  // By content first: VRML files must start with their header line; XML by its root element.
  if (head.rfind("#VRML", 0) == 0) return ModelFormat::kVrml;
  const std::string root = FirstXmlElement(head);
  if (root == "robot") return ModelFormat::kUrdf;
  if (root == "mujoco") return ModelFormat::kMjcf;
  if (IsChoreonoidBodyHead(head)) return ModelFormat::kChoreonoidBody;
  if (root == "sdf") return ModelFormat::kSdf;

  // Then by extension, so a file with a damaged head still reaches its loader, which says what
  // is wrong with it far better than "unknown format".
  const std::string extension = Lowercase(path.extension().string());
  if (extension == ".wrl" || extension == ".vrml") return ModelFormat::kVrml;
  if (extension == ".urdf") return ModelFormat::kUrdf;
  if (extension == ".xml" || extension == ".mjcf") return ModelFormat::kMjcf;
  if (extension == ".body") return ModelFormat::kChoreonoidBody;
  if (extension == ".lua") return ModelFormat::kRbdlLua;
  if (extension == ".sdf" || extension == ".world") return ModelFormat::kSdf;

  sink.Error(path.string(), 1, 1,
             fmt::format("cannot tell the model format: expected a '#VRML V2.0' header, a <robot> "
                         "(URDF), <mujoco> (MJCF) or <sdf> (SDFormat) root element, 'format: ChoreonoidBody', "
                         "or a .wrl/.urdf/.xml/.sdf/.world/.body/.lua extension"));
  return std::nullopt;
}

std::optional<RobotModel> LoadRobotModel(const std::filesystem::path& path, const ModelLoadOptions& options,
                                         DiagnosticSink& sink) {
  const std::optional<ModelFormat> format = DetectModelFormat(path, sink);
  if (!format) return std::nullopt;
  switch (*format) {
    case ModelFormat::kVrml: return LoadVrmlModel(path, options, sink);
    case ModelFormat::kUrdf: return LoadUrdfModel(path, options, sink);
    case ModelFormat::kMjcf: return LoadMjcfModel(path, options, sink);
    case ModelFormat::kChoreonoidBody: return LoadChoreonoidBodyModel(path, options, sink);
    case ModelFormat::kRbdlLua: return LoadRbdlLuaModel(path, options, sink);
    case ModelFormat::kSdf: return LoadSdfModel(path, options, sink);
  }
  return std::nullopt;
}

}  // namespace zmpkit
