#pragma once
/// @file
/// A robot model copied beside a trial, with every file it is read from, so an exported trial
/// analyses on another machine or in another folder (`zmpkit export --with-model`).

#include <filesystem>
#include <optional>
#include <vector>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit {

/// The files the model was read from, absolute, the model file first: its mesh files, and what
/// the file names itself: VRML `Inline` urls (recursively), the `*.rsdf` soles a URDF loader finds
/// (beside it and in `../rsdf/<robot>/`), MJCF `include`, mesh, skin, texture and height-field files.
/// Files named but absent are left out (loading the copy reports them).
std::vector<std::filesystem::path> ModelFiles(const RobotModel& model);

/// Copies ModelFiles(model) under `dir/model/`, keeping their layout relative to one another (the
/// folder they share keeps its name, so a URDF's `package://NAME/` still resolves), then loads the
/// copy and checks it is the same model (links, mass, mesh files found). Returns the copied model
/// file; nullopt after an error to `sink` (a file not copied, a copy that loads differently).
std::optional<std::filesystem::path> BundleModel(const RobotModel& model, const std::filesystem::path& dir,
                                                 DiagnosticSink& sink);

}  // namespace zmpkit
