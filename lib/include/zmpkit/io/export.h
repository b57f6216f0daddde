#pragma once
/// @file
/// zmpkit's own trial format: one CSV of every channel on the trial's time base plus a YAML
/// manifest (`trial.yaml`) that says what each column is (docs/formats.md). Doubles are written
/// in their shortest round-trip form, so importing the export reproduces the trial bit for bit.

#include <filesystem>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/trial.h"

namespace zmpkit {

/// Writes `<out_dir>/trial.yaml` and `<out_dir>/trial.csv`, creating `out_dir` if needed.
/// Returns false after an error to `sink` when a file cannot be written.
bool ExportTrial(const Trial& trial, const std::filesystem::path& out_dir, DiagnosticSink& sink);

}  // namespace zmpkit
