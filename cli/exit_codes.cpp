#include "exit_codes.h"

#include <fmt/format.h>

namespace zmpkit::cli {

void PrintDiagnostics(const CollectingSink& sink) {
  for (const Diagnostic& diagnostic : sink.diagnostics()) fmt::print(stderr, "{}\n", Format(diagnostic));
}

}  // namespace zmpkit::cli
