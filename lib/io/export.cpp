// zmpkit's export: trial.csv (every channel on the time base, doubles in shortest round-trip form,
// masked values as "nan") and trial.yaml (the manifest that maps each column back to its channel).

#include "zmpkit/io/export.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "io/manifest.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {

namespace {

void EmitPose(YAML::Emitter& out, const RigidTransform& X) {
  out << YAML::Key << "translation" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) out << io::ExactText(X.p[i]);
  out << YAML::EndSeq << YAML::Key << "rotation" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 9; ++i) out << io::ExactText(X.R(i / 3, i % 3));
  out << YAML::EndSeq;
}

std::string LinkName(const RobotModel& model, int link) {
  return link >= 0 && static_cast<std::size_t>(link) < model.links.size() ? model.links[static_cast<std::size_t>(link)].name : "";
}

bool WriteCsv(const Trial& trial, const std::filesystem::path& path, DiagnosticSink& sink) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) {
    sink.Error(path.string(), 0, 0, fmt::format("cannot write: {}", std::strerror(errno)));
    return false;
  }
  const bool stamps = !trial.time().stamp_ns.empty();
  fmt::memory_buffer buffer;
  fmt::format_to(std::back_inserter(buffer), "t{}", stamps ? ",stamp_ns" : "");
  for (const Channel& channel : trial.channels()) {
    const std::string label = fmt::format("{}{}{}", ToString(channel.key.role), channel.key.qualifier.empty() ? "" : ":",
                                          channel.key.qualifier);
    for (const std::string& component : channel.series.component_names()) {
      fmt::format_to(std::back_inserter(buffer), ",{}.{}", label, component);
    }
  }
  buffer.push_back('\n');
  bool ok = true;
  for (std::size_t k = 0; k < trial.size() && ok; ++k) {
    fmt::format_to(std::back_inserter(buffer), "{}", trial.time().t[k]);
    if (stamps) fmt::format_to(std::back_inserter(buffer), ",{}", trial.time().stamp_ns[k]);
    for (const Channel& channel : trial.channels()) {
      for (std::size_t c = 0; c < channel.series.components(); ++c) {
        fmt::format_to(std::back_inserter(buffer), ",{}", channel.series.value(c, k));
      }
    }
    buffer.push_back('\n');
    if (buffer.size() > (1u << 20)) {
      ok = std::fwrite(buffer.data(), 1, buffer.size(), file) == buffer.size();
      buffer.clear();
    }
  }
  ok = ok && std::fwrite(buffer.data(), 1, buffer.size(), file) == buffer.size();
  ok = (std::fclose(file) == 0) && ok;
  if (!ok) sink.Error(path.string(), 0, 0, "write failed (disk full?)");
  return ok;
}

/// The model's path as the manifest names it: relative to the manifest's folder (which the
/// reader resolves it against) when the two share a root folder, so a trial and its robot move
/// together with the checkout; else absolute. Forward slashes on every platform.
std::string ManifestRobotPath(const std::filesystem::path& model_path, const std::filesystem::path& out_dir) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(model_path, ec);
  if (ec) return model_path.generic_string();
  const std::filesystem::path model = std::filesystem::weakly_canonical(absolute, ec);
  if (ec) return absolute.generic_string();
  const std::filesystem::path dir = std::filesystem::weakly_canonical(std::filesystem::absolute(out_dir, ec), ec);
  if (ec) return model.generic_string();
  // A common root: the same root and at least the same first folder under it (/work/...), not
  // just "/" (a model under /usr/share stays absolute for a trial under /home).
  auto m = model.begin(), d = dir.begin();
  int common = 0;
  for (; m != model.end() && d != dir.end() && *m == *d; ++m, ++d) ++common;
  const int root_parts = (model.has_root_name() ? 1 : 0) + (model.has_root_directory() ? 1 : 0);
  if (common <= root_parts) return model.generic_string();
  const std::filesystem::path relative = model.lexically_relative(dir);
  return relative.empty() ? model.generic_string() : relative.generic_string();
}

}  // namespace

bool ExportTrial(const Trial& trial, const std::filesystem::path& out_dir, DiagnosticSink& sink) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    sink.Error(out_dir.string(), 0, 0, fmt::format("cannot create the folder: {}", ec.message()));
    return false;
  }
  if (!WriteCsv(trial, out_dir / "trial.csv", sink)) return false;

  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "zmpkit_trial" << YAML::Value << 1;
  out << YAML::Key << "name" << YAML::Value << trial.name();
  out << YAML::Key << "format" << YAML::Value << "zmpkit_csv";
  if (const auto& model = trial.model()) {
    out << YAML::Key << "robot" << YAML::Value << ManifestRobotPath(model->source_path, out_dir);
    out << YAML::Key << "sensors" << YAML::Value << YAML::BeginSeq;
    for (const Sensor& sensor : model->sensors) {
      out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << sensor.name << YAML::Key << "link" << YAML::Value
          << LinkName(*model, sensor.link);
      EmitPose(out, sensor.X_LS);
      if (!sensor.side.empty()) out << YAML::Key << "side" << YAML::Value << sensor.side;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::Key << "soles" << YAML::Value << YAML::BeginSeq;
    for (const Sole& sole : model->soles) {
      out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << sole.name << YAML::Key << "link" << YAML::Value
          << LinkName(*model, sole.link);
      EmitPose(out, sole.X_LF);
      out << YAML::Key << "polygon" << YAML::Value << YAML::BeginSeq;
      for (const Eigen::Vector2d& v : sole.polygon_F) {
        out << YAML::Flow << YAML::BeginSeq << io::ExactText(v.x()) << io::ExactText(v.y()) << YAML::EndSeq;
      }
      out << YAML::EndSeq;
      if (!sole.side.empty()) out << YAML::Key << "side" << YAML::Value << sole.side;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  const TrialSettings& s = trial.settings();
  out << YAML::Key << "settings" << YAML::Value << YAML::BeginMap << YAML::Key << "gravity" << YAML::Value
      << io::ExactText(s.gravity) << YAML::Key << "zmp_plane_height" << YAML::Value << io::ExactText(s.zmp_plane_height)
      << YAML::Key << "fixed_base" << YAML::Value << (s.fixed_base ? "true" : "false") << YAML::EndMap;
  out << YAML::Key << "files" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  out << YAML::Key << "path" << YAML::Value << "trial.csv" << YAML::Key << "delimiter" << YAML::Value << ","
      << YAML::Key << "header" << YAML::Value << "true" << YAML::Key << "time" << YAML::Value << YAML::BeginMap
      << YAML::Key << "column" << YAML::Value << "t" << YAML::Key << "unit" << YAML::Value << "s" << YAML::EndMap;
  if (!trial.time().stamp_ns.empty()) out << YAML::Key << "stamp_ns" << YAML::Value << "stamp_ns";
  out << YAML::Key << "channels" << YAML::Value << YAML::BeginSeq;
  for (const Channel& channel : trial.channels()) {
    const std::string label = fmt::format("{}{}{}", ToString(channel.key.role), channel.key.qualifier.empty() ? "" : ":",
                                          channel.key.qualifier);
    out << YAML::BeginMap << YAML::Key << "role" << YAML::Value << std::string(ToString(channel.key.role));
    if (!channel.key.qualifier.empty()) out << YAML::Key << "qualifier" << YAML::Value << channel.key.qualifier;
    if (!channel.frame.empty()) out << YAML::Key << "frame" << YAML::Value << channel.frame;
    if (!channel.source.empty()) out << YAML::Key << "source" << YAML::Value << channel.source;
    out << YAML::Key << "columns" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const std::string& component : channel.series.component_names()) out << label + "." + component;
    out << YAML::EndSeq << YAML::Key << "components" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const std::string& component : channel.series.component_names()) out << component;
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap << YAML::EndSeq << YAML::EndMap;

  const std::filesystem::path manifest = out_dir / io::kManifestName;
  std::FILE* file = std::fopen(manifest.c_str(), "wb");
  if (!file) {
    sink.Error(manifest.string(), 0, 0, fmt::format("cannot write: {}", std::strerror(errno)));
    return false;
  }
  const std::string text = std::string("# zmpkit trial manifest (docs/formats.md)\n") + out.c_str() + "\n";
  bool ok = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  ok = (std::fclose(file) == 0) && ok;
  if (!ok) sink.Error(manifest.string(), 0, 0, "write failed");
  return ok;
}

}  // namespace zmpkit
