#include "io/eurobench/robot_config.h"

#include <cmath>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace zmpkit::io::eurobench {

namespace {

int Line(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

class Reader {
 public:
  Reader(const std::filesystem::path& path, DiagnosticSink& sink) : path_(path.string()), sink_(sink) {}

  bool ok() const { return ok_; }

  void Error(const YAML::Node& node, const std::string& message) {
    sink_.Error(path_, Line(node), node.Mark().column >= 0 ? node.Mark().column + 1 : 0, message);
    ok_ = false;
  }

  std::optional<std::string> Text(const YAML::Node& root, const char* key, bool required) {
    const YAML::Node node = root[key];
    if (!node) {
      if (required) {
        sink_.Error(path_, 0, 0, fmt::format("no '{}': the Eurobench robot.yaml names it", key));
        ok_ = false;
      }
      return std::nullopt;
    }
    if (!node.IsScalar()) {
      Error(node, fmt::format("'{}' is not a text value", key));
      return std::nullopt;
    }
    return node.Scalar();
  }

  std::optional<double> Number(const YAML::Node& node, const std::string& what) {
    if (!node.IsScalar()) {
      Error(node, fmt::format("{} is not a number", what));
      return std::nullopt;
    }
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      Error(node, fmt::format("{} is \"{}\"; expected a finite number", what, node.Scalar()));
      return std::nullopt;
    }
    return value;
  }

  std::optional<Eigen::Vector3d> Vector(const YAML::Node& node, const std::string& what) {
    if (!node.IsSequence() || node.size() != 3) {
      Error(node, fmt::format("{} is not a list of three numbers [x, y, z]", what));
      return std::nullopt;
    }
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i) {
      const std::optional<double> x = Number(node[i], fmt::format("{}[{}]", what, i));
      if (!x) return std::nullopt;
      v[static_cast<Eigen::Index>(i)] = *x;
    }
    return v;
  }

  std::vector<Eigen::Vector3d> Corners(const YAML::Node& root, const char* key, int& line) {
    const YAML::Node node = root[key];
    if (!node) {
      sink_.Error(path_, 0, 0, fmt::format("no '{}': the sole's corners in the foot's link frame", key));
      ok_ = false;
      return {};
    }
    line = Line(node);
    if (!node.IsSequence() || node.size() < 3) {
      Error(node, fmt::format("'{}' is not a list of at least three corners [x, y, z]", key));
      return {};
    }
    std::vector<Eigen::Vector3d> corners;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::optional<Eigen::Vector3d> c = Vector(node[i], fmt::format("{}[{}]", key, i));
      if (!c) return {};
      corners.push_back(*c);
    }
    return corners;
  }

 private:
  std::string path_;
  DiagnosticSink& sink_;
  bool ok_{true};
};

}  // namespace

std::optional<RobotConfig> ReadRobotConfig(const std::filesystem::path& path, DiagnosticSink& sink) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    sink.Error(path.string(), 0, 0, "cannot read the file");
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    sink.Error(path.string(), e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0,
               fmt::format("not YAML: {}", e.msg));
    return std::nullopt;
  }
  if (!root.IsMap()) {
    sink.Error(path.string(), 1, 0, "not a Eurobench robot.yaml: expected a map of keys (robotmodel, foot_l, ...)");
    return std::nullopt;
  }
  Reader reader(path, sink);
  RobotConfig config;
  config.path = path;
  config.robot_name = reader.Text(root, "robotname", false).value_or("");
  if (const std::optional<std::string> model = reader.Text(root, "robotmodel", true)) {
    config.model_file = *model;
    config.model_line = Line(root["robotmodel"]);
  }
  config.model_path = reader.Text(root, "modelpath", false).value_or("");
  if (const YAML::Node base = root["base_link"]) {
    if (!base.IsSequence() || base.size() != 6) {
      reader.Error(base, "'base_link' is not a list of the six base columns (tx, ty, tz, rz, ry, rx)");
    } else {
      for (std::size_t i = 0; i < 6; ++i) {
        if (!base[i].IsScalar()) {
          reader.Error(base[i], fmt::format("base_link[{}] is not a column name", i));
          continue;
        }
        config.base_columns[i] = base[i].Scalar();
      }
      config.has_base_columns = true;
    }
  }
  if (const std::optional<std::string> foot = reader.Text(root, "foot_l", true)) {
    config.foot_l = *foot, config.foot_l_line = Line(root["foot_l"]);
  }
  if (const std::optional<std::string> foot = reader.Text(root, "foot_r", true)) {
    config.foot_r = *foot, config.foot_r_line = Line(root["foot_r"]);
  }
  if (const YAML::Node sole = root["sole_pos"]) {
    if (const std::optional<Eigen::Vector3d> p = reader.Vector(sole, "sole_pos")) config.sole_pos = *p;
  } else {
    sink.Error(path.string(), 0, 0, "no 'sole_pos': the point of the foot's link at which ftl/ftr's wrench is given");
    return std::nullopt;
  }
  config.sole_shape_l = reader.Corners(root, "sole_shape_l", config.sole_l_line);
  config.sole_shape_r = reader.Corners(root, "sole_shape_r", config.sole_r_line);
  if (const YAML::Node g = root["gravity"]) {
    config.gravity = reader.Vector(g, "gravity");
    config.gravity_line = Line(g);
  }
  if (const YAML::Node m = root["mass"]) {
    config.mass = reader.Number(m, "mass");
    config.mass_line = Line(m);
  }
  if (!reader.ok()) return std::nullopt;
  return config;
}

}  // namespace zmpkit::io::eurobench
