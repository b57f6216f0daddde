#include "io/missing_joints.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/manifest.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::io {

void ResolveJoints(ImportedTrial& imported, const ImportOptions& options, const std::string& path, DiagnosticSink& sink) {
  ImportReport& report = imported.report;
  if (report.joints_checked) return;
  report.joints_checked = true;
  const Trial& trial = imported.trial;
  if (!trial.model()) return;
  const RobotModel& model = *trial.model();
  const std::vector<std::string> joints = model.CoordinateNames();
  const Channel* q = trial.Find(Role::kJointPositions);
  const std::vector<std::string> logged = q ? q->series.component_names() : std::vector<std::string>{};
  for (const std::string& name : joints) {
    if (std::find(logged.begin(), logged.end(), name) == logged.end()) report.missing_joints.push_back(name);
  }
  for (const std::string& name : logged) {
    if (std::find(joints.begin(), joints.end(), name) == joints.end()) report.unmatched_joints.push_back(name);
  }
  for (const auto& [name, value] : options.fixed_joints) {
    if (std::find(joints.begin(), joints.end(), name) == joints.end()) {
      sink.Warning(path, 0, 0, fmt::format("fixed_joints names \"{}\", which the model '{}' does not have: not used", name, model.name));
    } else if (std::find(logged.begin(), logged.end(), name) != logged.end()) {
      sink.Warning(path, 0, 0, fmt::format("fixed_joints holds \"{}\", but the log has it: the logged values are used", name));
    }
  }
  if (!report.unmatched_joints.empty()) {
    sink.Warning(path, 0, 0, fmt::format("{} logged joint position{} match no joint of the model '{}' (not used): {}",
                                         report.unmatched_joints.size(), report.unmatched_joints.size() == 1 ? "" : "s",
                                         model.name, fmt::join(report.unmatched_joints, ", ")));
  }
  // The missing joints to hold, and at what.
  std::vector<std::pair<std::string, double>> held;
  for (const std::string& name : report.missing_joints) {
    if (const auto it = options.fixed_joints.find(name); it != options.fixed_joints.end()) {
      held.emplace_back(name, it->second);
    } else if (options.missing_joints == ImportOptions::MissingJoints::kZero) {
      held.emplace_back(name, 0.0);
    }
  }
  if (held.empty()) return;
  for (const auto& [name, value] : held) report.held_joints.push_back(fmt::format("{} = {}", name, ExactText(value)));
  sink.Warning(path, 0, 0, fmt::format("{} of the model's joints are not in the log and are held fixed: {}", held.size(),
                                       fmt::join(report.held_joints, ", ")));

  // The trial again, its joint positions with the held joints appended as constant components.
  const std::size_t n = trial.size();
  const auto N = static_cast<Eigen::Index>(n);
  std::vector<std::string> names = logged;
  Eigen::MatrixXd values(static_cast<Eigen::Index>(logged.size() + held.size()), N);
  if (q) values.topRows(static_cast<Eigen::Index>(logged.size())) = q->series.values();
  for (std::size_t h = 0; h < held.size(); ++h) {
    names.push_back(held[h].first);
    values.row(static_cast<Eigen::Index>(logged.size() + h)).setConstant(held[h].second);
  }
  Channel positions{{Role::kJointPositions, ""}, q ? q->frame : std::string(),
                    (q ? q->source + "; " : std::string()) + "held: " + fmt::format("{}", fmt::join(report.held_joints, ", ")),
                    Series::FromValues(std::move(names), std::move(values))};
  TrialBuilder builder(trial.name());
  builder.SetTime(trial.time());
  bool placed = false;
  for (const Channel& channel : trial.channels()) {
    if (channel.key.role == Role::kJointPositions && channel.key.qualifier.empty()) {
      builder.AddChannel(std::move(positions));
      placed = true;
    } else {
      builder.AddChannel(channel);
    }
  }
  if (!placed) builder.AddChannel(std::move(positions));
  builder.SetModel(trial.model());
  builder.SetSettings(trial.settings());
  std::optional<Trial> rebuilt = builder.Build(sink, path);
  if (rebuilt) imported.trial = std::move(*rebuilt);
}

}  // namespace zmpkit::io
