#include "io/finish.h"

#include <algorithm>

#include <fmt/format.h>

#include "zmpkit/model/loader.h"

namespace zmpkit::io {

std::shared_ptr<RobotModel> LoadModel(const std::filesystem::path& path, DiagnosticSink& sink, bool& failed) {
  failed = false;
  if (path.empty()) return nullptr;
  std::optional<RobotModel> model = LoadRobotModel(path, ModelLoadOptions{}, sink);
  if (!model) {
    failed = true;
    return nullptr;
  }
  return std::make_shared<RobotModel>(std::move(*model));
}

std::shared_ptr<const RobotModel> ResolveModel(const ImportOptions& options, DiagnosticSink& sink, bool& failed) {
  failed = false;
  if (options.loaded_model) return options.loaded_model;
  return LoadModel(options.model, sink, failed);
}

std::vector<std::string> Numbered(const std::string& prefix, std::size_t n) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i) names.push_back(fmt::format("{}{}", prefix, i));
  return names;
}

std::vector<std::string> JointNames(const RobotModel* model, std::size_t n, const std::string& path,
                                    DiagnosticSink& sink) {
  if (model) {
    if (static_cast<std::size_t>(model->nq()) == n) return model->CoordinateNames();
    sink.Warning(path, 0, 0, fmt::format("{} joint columns, but the model '{}' has {} joints; joints named q0..q{}",
                                         n, model->name, model->nq(), n ? n - 1 : 0));
  }
  return Numbered("q", n);
}

std::vector<std::string> ForceSensorNames(const RobotModel* model) {
  std::vector<const Sensor*> sensors;
  if (model) {
    for (const Sensor& sensor : model->sensors) {
      if (sensor.type == Sensor::Type::kForceTorque) sensors.push_back(&sensor);
    }
  }
  std::stable_sort(sensors.begin(), sensors.end(), [](const Sensor* a, const Sensor* b) { return a->id < b->id; });
  std::vector<std::string> names;
  for (const Sensor* sensor : sensors) names.push_back(sensor->name);
  return names;
}

std::optional<ImportedTrial> FinishTrial(const std::string& name, Assembled assembled,
                                         std::shared_ptr<const RobotModel> model, const TrialSettings& settings,
                                         ImportReport report, const std::string& path, DiagnosticSink& sink) {
  TrialBuilder builder(name);
  builder.SetTime(std::move(assembled.time));
  for (Channel& channel : assembled.channels) builder.AddChannel(std::move(channel));
  builder.SetModel(std::move(model));
  builder.SetSettings(settings);
  std::optional<Trial> trial = builder.Build(sink, path);
  if (!trial) return std::nullopt;
  return ImportedTrial{std::move(*trial), std::move(report)};
}

}  // namespace zmpkit::io
