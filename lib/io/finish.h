#pragma once
// The steps every importer ends with: load the robot model it was given, name joints and force
// sensors from it, and build the frozen Trial.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/assemble.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::io {

/// Loads `path` (nullptr and no error when `path` is empty; nullptr after errors when it fails).
std::shared_ptr<RobotModel> LoadModel(const std::filesystem::path& path, DiagnosticSink& sink, bool& failed);
/// options.loaded_model, else the model at options.model (as LoadModel).
std::shared_ptr<const RobotModel> ResolveModel(const ImportOptions& options, DiagnosticSink& sink, bool& failed);

/// Joint names for `n` columns: the model's, in q order, when it has exactly `n` joints; else
/// "q0".."q<n-1>" (with a warning when a model was given but does not match).
std::vector<std::string> JointNames(const RobotModel* model, std::size_t n, const std::string& path,
                                    DiagnosticSink& sink);

/// Force/torque sensor names in sensor-id order (the order hrpsys writes them in).
std::vector<std::string> ForceSensorNames(const RobotModel* model);

/// Builds the trial; nullopt after errors.
std::optional<ImportedTrial> FinishTrial(const std::string& name, Assembled assembled,
                                         std::shared_ptr<const RobotModel> model, const TrialSettings& settings,
                                         ImportReport report, const std::string& path, DiagnosticSink& sink);

/// Vector of names "prefix0", "prefix1", ...
std::vector<std::string> Numbered(const std::string& prefix, std::size_t n);

}  // namespace zmpkit::io
