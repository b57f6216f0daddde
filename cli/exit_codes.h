#pragma once
// The CLI's exit codes, documented in docs/user-guide.md ("Exit codes"). Scripts and lab CI rely
// on them: change one only together with that page.

#include <string>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::cli {

enum ExitCode : int {
  kSuccess = 0,
  kQualityGateFailed = 1,  ///< it ran, but a quality gate failed
  kUsage = 2,              ///< bad command line
  kBadInput = 3,           ///< an input could not be read or is invalid
  kOutputFailed = 4,       ///< an output could not be written
  kNoDisplay = 5,          ///< `zmpkit view`: no X display for the window (the headless --out needs none)
  kTrialsAndGateFailed = 6,  ///< `zmpkit report`: some trials failed (3) and a gate failed on others (1)
  kNotBuilt = 7,           ///< the verb's part is not in this build (graphics or simulator: cli/not_built.h)
  kInternalError = 70,     ///< a bug in zmpkit (EX_SOFTWARE)
};

/// Writes every diagnostic to stderr, one per line, in `path:line:column: severity: message` form.
void PrintDiagnostics(const CollectingSink& sink);

}  // namespace zmpkit::cli
