#pragma once
// The model's joints against the log's joint positions, by name, once per import: the report
// lists the model joints the log lacks and the logged names no joint has; the missing joints are
// held at a manifest's `fixed_joints:` value or, under `--missing-joints zero`, at 0, each named
// in a warning. Without either they stay missing (the analysis then refuses, naming them).

#include <string>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/io/importer.h"

namespace zmpkit::io {

void ResolveJoints(ImportedTrial& imported, const ImportOptions& options, const std::string& path, DiagnosticSink& sink);

}  // namespace zmpkit::io
