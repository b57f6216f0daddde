// COLLADA: the .dae half of mesh_file.h.
#include "zmpkit/model/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <tinyxml2.h>


namespace zmpkit {
namespace {

using tinyxml2::XMLElement;

// Nodes may instantiate nodes; a file that makes a cycle of them is refused at this depth.
constexpr int kMaxNodeDepth = 64;

std::string_view Text(const XMLElement* element) {
  const char* text = element->GetText();
  return text != nullptr ? std::string_view(text) : std::string_view();
}

std::string_view Attribute(const XMLElement* element, const char* name) {
  const char* value = element->Attribute(name);
  return value != nullptr ? std::string_view(value) : std::string_view();
}

bool IsSpace(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; }

// The whitespace-separated numbers of `text` appended to `out`; false at the first word that is not one.
template <typename Number>
bool ParseNumbers(std::string_view text, std::vector<Number>& out) {
  const char* p = text.data();
  const char* end = p + text.size();
  while (true) {
    while (p != end && IsSpace(*p)) ++p;
    if (p == end) return true;
    if (*p == '+') ++p;  // from_chars takes no leading plus; COLLADA writers rarely emit one
    Number value{};
    const auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc() || (next != end && !IsSpace(*next))) return false;
    out.push_back(value);
    p = next;
  }
}

// Reads one COLLADA document into triangle corners, in the file's units. Errors keep the element's line.
class ColladaReader {
 public:
  ColladaReader(const std::filesystem::path& path, const XMLElement* root) : path_(path.string()) {
    IndexIds(root);
  }

  // The triangles of the scene (or of every geometry when there is no scene) as corner triples.
  bool Read(const XMLElement* root, std::vector<Eigen::Vector3d>& corners) {
    const XMLElement* scene = VisualScene(root);
    if (scene != nullptr) {
      for (const XMLElement* node = scene->FirstChildElement("node"); node; node = node->NextSiblingElement("node")) {
        if (!AddNode(node, Eigen::Affine3d::Identity(), 0, corners)) return false;
      }
      return true;
    }
    const XMLElement* library = root->FirstChildElement("library_geometries");
    if (library == nullptr) return Fail(root, "no <library_geometries>: the file holds no mesh");
    for (const XMLElement* geometry = library->FirstChildElement("geometry"); geometry;
         geometry = geometry->NextSiblingElement("geometry")) {
      if (!AddGeometry(geometry, Eigen::Affine3d::Identity(), corners)) return false;
    }
    return true;
  }

  const std::string& error() const { return error_; }

 private:
  bool Fail(const XMLElement* element, std::string_view message) {
    error_ = fmt::format("{}:{}: {}", path_, element != nullptr ? element->GetLineNum() : 0, message);
    return false;
  }

  void IndexIds(const XMLElement* element) {
    for (; element != nullptr; element = element->NextSiblingElement()) {
      if (const char* id = element->Attribute("id")) ids_.emplace(id, element);
      IndexIds(element->FirstChildElement());
    }
  }

  // The element a "#id" URL names, or nullptr (with the error) when it names none.
  const XMLElement* Resolve(const XMLElement* at, std::string_view url, std::string_view what) {
    if (!url.starts_with('#')) {
      Fail(at, fmt::format("the {} '{}' is not a '#id' in this file (other files are not read)", what, url));
      return nullptr;
    }
    const auto it = ids_.find(std::string(url.substr(1)));
    if (it == ids_.end()) {
      Fail(at, fmt::format("the {} '{}' names no element of this file", what, url));
      return nullptr;
    }
    return it->second;
  }

  // <scene><instance_visual_scene url>, else the first <visual_scene>, else none.
  const XMLElement* VisualScene(const XMLElement* root) {
    if (const XMLElement* scene = root->FirstChildElement("scene")) {
      if (const XMLElement* instance = scene->FirstChildElement("instance_visual_scene")) {
        return Resolve(instance, Attribute(instance, "url"), "visual scene");
      }
    }
    const XMLElement* library = root->FirstChildElement("library_visual_scenes");
    return library != nullptr ? library->FirstChildElement("visual_scene") : nullptr;
  }

  // The node's own transform: its transform elements in document order, each applied after the ones before.
  bool NodeTransform(const XMLElement* node, Eigen::Affine3d& X) {
    for (const XMLElement* element = node->FirstChildElement(); element; element = element->NextSiblingElement()) {
      const std::string_view name = element->Name();
      const std::size_t expected = name == "matrix" ? 16 : name == "rotate" ? 4 : name == "translate" || name == "scale" ? 3 : 0;
      if (expected == 0) {
        if (name == "lookat" || name == "skew") return Fail(element, fmt::format("a <{}> transform is not read", name));
        continue;
      }
      std::vector<double> v;
      if (!ParseNumbers(Text(element), v) || v.size() != expected) {
        return Fail(element, fmt::format("<{}> needs {} numbers", name, expected));
      }
      if (name == "matrix") {
        Eigen::Matrix4d m;
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) m(r, c) = v[static_cast<std::size_t>(4 * r + c)];  // row-major
        X = X * Eigen::Affine3d(m);
      } else if (name == "translate") {
        X = X * Eigen::Translation3d(v[0], v[1], v[2]);
      } else if (name == "scale") {
        X = X * Eigen::Scaling(v[0], v[1], v[2]);
      } else {
        const Eigen::Vector3d axis(v[0], v[1], v[2]);
        if (!(axis.norm() > 0.0)) return Fail(element, "<rotate> about a zero axis");
        X = X * Eigen::AngleAxisd(v[3] * std::numbers::pi / 180.0, axis.normalized());  // degrees
      }
    }
    return true;
  }

  bool AddNode(const XMLElement* node, Eigen::Affine3d X, int depth, std::vector<Eigen::Vector3d>& corners) {
    if (depth > kMaxNodeDepth) return Fail(node, fmt::format("nodes nested deeper than {} (a cycle of <instance_node>?)", kMaxNodeDepth));
    if (!NodeTransform(node, X)) return false;
    for (const XMLElement* child = node->FirstChildElement(); child; child = child->NextSiblingElement()) {
      const std::string_view name = child->Name();
      if (name == "instance_geometry") {
        const XMLElement* geometry = Resolve(child, Attribute(child, "url"), "geometry");
        if (geometry == nullptr || !AddGeometry(geometry, X, corners)) return false;
      } else if (name == "instance_node") {
        const XMLElement* target = Resolve(child, Attribute(child, "url"), "node");
        if (target == nullptr || !AddNode(target, X, depth + 1, corners)) return false;
      } else if (name == "node") {
        if (!AddNode(child, X, depth + 1, corners)) return false;
      }
    }
    return true;
  }

  // The positions of a <mesh>: its <vertices>' POSITION input, a <source> of floats with a stride of
  // at least 3 (x, y, z first).
  bool Positions(const XMLElement* mesh, std::vector<Eigen::Vector3d>& positions) {
    const XMLElement* vertices = mesh->FirstChildElement("vertices");
    if (vertices == nullptr) return Fail(mesh, "a <mesh> without <vertices>");
    const XMLElement* input = vertices->FirstChildElement("input");
    while (input != nullptr && Attribute(input, "semantic") != "POSITION") input = input->NextSiblingElement("input");
    if (input == nullptr) return Fail(vertices, "<vertices> without a POSITION input");
    const XMLElement* source = Resolve(input, Attribute(input, "source"), "position source");
    if (source == nullptr) return false;
    const XMLElement* array = source->FirstChildElement("float_array");
    if (array == nullptr) return Fail(source, "the position <source> has no <float_array>");
    std::vector<double> values;
    if (!ParseNumbers(Text(array), values)) return Fail(array, "a <float_array> word that is not a number");
    std::size_t stride = 3, offset = 0;
    const XMLElement* technique = source->FirstChildElement("technique_common");
    if (const XMLElement* accessor = technique != nullptr ? technique->FirstChildElement("accessor") : nullptr) {
      stride = accessor->UnsignedAttribute("stride", 1);
      offset = accessor->UnsignedAttribute("offset", 0);
      const std::size_t count = accessor->UnsignedAttribute("count", 0);
      if (stride < 3) return Fail(accessor, fmt::format("a position accessor of stride {} (x, y, z need 3)", stride));
      if (count > 0 && offset + stride * (count - 1) + 3 > values.size()) {
        return Fail(accessor, fmt::format("the accessor reads {} points of stride {} from {} numbers", count, stride,
                                          values.size()));
      }
      values.resize(std::min(values.size(), offset + stride * count));
    }
    for (std::size_t i = offset; i + 3 <= values.size(); i += stride) positions.emplace_back(values[i], values[i + 1], values[i + 2]);
    return true;
  }

  // One primitive's inputs: how many indices each vertex of it takes, and which of them is the position.
  bool Layout(const XMLElement* primitive, std::size_t& stride, std::size_t& vertex_offset) {
    stride = 0;
    bool found = false;
    for (const XMLElement* input = primitive->FirstChildElement("input"); input; input = input->NextSiblingElement("input")) {
      const std::size_t offset = input->UnsignedAttribute("offset", 0);
      stride = std::max(stride, offset + 1);
      if (Attribute(input, "semantic") == "VERTEX") {
        vertex_offset = offset;
        found = true;
      }
    }
    return found ? true : Fail(primitive, fmt::format("a <{}> without a VERTEX input", primitive->Name()));
  }

  // The polygon whose vertices are `p[first, first + n)` (in units of `stride`) fanned into triangles.
  bool AddPolygon(const XMLElement* at, const std::vector<long>& p, std::size_t first, std::size_t n,
                  std::size_t stride, std::size_t vertex_offset, const std::vector<Eigen::Vector3d>& positions,
                  const Eigen::Affine3d& X, std::vector<Eigen::Vector3d>& corners) {
    auto corner = [&](std::size_t k, Eigen::Vector3d& out) {
      const long index = p[(first + k) * stride + vertex_offset];
      if (index < 0 || static_cast<std::size_t>(index) >= positions.size()) {
        return Fail(at, fmt::format("index {} of {} positions", index, positions.size()));
      }
      out = X * positions[static_cast<std::size_t>(index)];
      return true;
    };
    Eigen::Vector3d a, b, c;
    if (n < 3) return true;  // a point or a line covers nothing
    if (!corner(0, a) || !corner(1, b)) return false;
    for (std::size_t k = 2; k < n; ++k) {
      if (!corner(k, c)) return false;
      corners.insert(corners.end(), {a, b, c});
      b = c;
    }
    return true;
  }

  bool AddGeometry(const XMLElement* geometry, const Eigen::Affine3d& X, std::vector<Eigen::Vector3d>& corners) {
    const XMLElement* mesh = geometry->FirstChildElement("mesh");
    if (mesh == nullptr) return true;  // a spline or another kind of geometry: not a mesh, nothing to draw
    std::vector<Eigen::Vector3d> positions;
    if (!Positions(mesh, positions)) return false;
    for (const XMLElement* primitive = mesh->FirstChildElement(); primitive; primitive = primitive->NextSiblingElement()) {
      const std::string_view name = primitive->Name();
      if (name != "triangles" && name != "polylist" && name != "polygons") continue;  // lines, strips: no faces read
      std::size_t stride = 1, vertex_offset = 0;
      if (!Layout(primitive, stride, vertex_offset)) return false;
      const std::size_t count = primitive->UnsignedAttribute("count", 0);
      if (name == "polygons") {
        for (const XMLElement* element = primitive->FirstChildElement("p"); element; element = element->NextSiblingElement("p")) {
          std::vector<long> p;
          if (!ParseNumbers(Text(element), p)) return Fail(element, "a <p> word that is not an integer");
          if (p.size() % stride != 0) return Fail(element, fmt::format("{} indices, not whole vertices of {}", p.size(), stride));
          if (!AddPolygon(element, p, 0, p.size() / stride, stride, vertex_offset, positions, X, corners)) return false;
        }
        continue;
      }
      const XMLElement* element = primitive->FirstChildElement("p");
      if (element == nullptr) {
        if (count == 0) continue;
        return Fail(primitive, fmt::format("a <{}> of count {} without <p>", name, count));
      }
      std::vector<long> p;
      if (!ParseNumbers(Text(element), p)) return Fail(element, "a <p> word that is not an integer");
      std::vector<long> sides(count, 3);
      if (name == "polylist") {
        const XMLElement* vcount = primitive->FirstChildElement("vcount");
        sides.clear();
        if (vcount == nullptr || !ParseNumbers(Text(vcount), sides) || sides.size() != count) {
          return Fail(vcount != nullptr ? vcount : primitive, fmt::format("a <polylist> of count {} needs {} <vcount> integers", count, count));
        }
      }
      std::size_t needed = 0;
      for (const long n : sides) {
        if (n < 0) return Fail(primitive, "a negative vertex count");
        needed += static_cast<std::size_t>(n);
      }
      if (p.size() != needed * stride) {
        return Fail(element, fmt::format("<p> has {} indices; {} of count {} needs {} ({} vertices of {} inputs)",
                                         p.size(), name, count, needed * stride, needed, stride));
      }
      std::size_t first = 0;
      for (const long n : sides) {
        if (!AddPolygon(element, p, first, static_cast<std::size_t>(n), stride, vertex_offset, positions, X, corners)) return false;
        first += static_cast<std::size_t>(n);
      }
    }
    return true;
  }

  std::string path_;
  std::unordered_map<std::string, const XMLElement*> ids_;
  std::string error_;
};

}  // namespace

std::optional<std::vector<Eigen::Vector3d>> ReadColladaCorners(const std::filesystem::path& path, std::string& why) {
  tinyxml2::XMLDocument document;
  if (document.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    why = document.ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND || document.ErrorID() == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED
              ? fmt::format("cannot read the mesh file {}", path.string())
              : fmt::format("{}:{}: not XML: {}", path.string(), document.ErrorLineNum(), document.ErrorName());
    return std::nullopt;
  }
  const XMLElement* root = document.RootElement();
  if (root == nullptr || std::string_view(root->Name()) != "COLLADA") {
    why = fmt::format("{}:{}: the root element is <{}>, not <COLLADA>", path.string(), root ? root->GetLineNum() : 1,
                      root ? root->Name() : "");
    return std::nullopt;
  }
  double meter = 1.0;  // the length of the file's unit in metres
  if (const XMLElement* asset = root->FirstChildElement("asset")) {
    if (const XMLElement* unit = asset->FirstChildElement("unit")) {
      meter = unit->DoubleAttribute("meter", 1.0);
      if (!(std::isfinite(meter) && meter > 0.0)) {
        why = fmt::format("{}:{}: <unit meter=\"{}\"> is not a positive length", path.string(), unit->GetLineNum(),
                          Attribute(unit, "meter"));
        return std::nullopt;
      }
    }
  }
  ColladaReader reader(path, root);
  std::vector<Eigen::Vector3d> corners;
  if (!reader.Read(root, corners)) {
    why = reader.error();
    return std::nullopt;
  }
  for (Eigen::Vector3d& corner : corners) corner *= meter;
  return corners;
}

}  // namespace zmpkit
