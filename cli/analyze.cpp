// `zmpkit analyze TRIAL [--out DIR] [--verbose] [--json]`: both ZMPs, contact, phases, support
// polygons, flags and comparisons of one trial (lib/analysis), written as CSV and JSON. It prints the
// numbers that matter first (analysis_summary.h), every comparison only when asked. The analysis
// settings are shared with the other analysing verbs (analysis_options.h); the user guide lists them.

#include <memory>
#include <string>

#include <fmt/format.h>

#include "analysis_options.h"
#include "analysis_summary.h"
#include "exit_codes.h"
#include "verbs.h"
#include "zmpkit/analysis/analysis_output.h"

namespace zmpkit::cli {
namespace {

struct AnalyzeCommand {
  AnalysisCommandLine analysis;
  std::string out;
  bool json{false};
  bool verbose{false};
  bool strict{false};
};

int RunAnalyze(const AnalyzeCommand& c) {
  int exit_code = kSuccess;
  std::optional<ZmpAnalysis> analysis = ImportAndAnalyze(c.analysis, "analyze", exit_code);
  if (!analysis) return exit_code;
  if (!c.out.empty()) {
    CollectingSink write_sink;
    const bool written = WriteAnalysis(*analysis, c.out, write_sink);
    PrintDiagnostics(write_sink);
    if (!written) return kOutputFailed;
  }
  if (c.json) {
    fmt::print("{}\n", SummaryJson(*analysis));
  } else {
    fmt::print("{}", SummaryBlock(*analysis));
    if (c.verbose) fmt::print("{}", ComparisonTable(*analysis));
    const std::string where = c.out.empty() ? "metrics.json with --out DIR" : c.out + "/metrics.json";
    fmt::print("{}every number: {}\n", c.verbose ? "" : "every comparison and check: --verbose; ", where);
  }
  bool sane = true;
  for (const SanityCheck& s : analysis->sanity) sane = sane && s.passed;
  return c.strict && !sane ? kQualityGateFailed : kSuccess;
}

}  // namespace

void RegisterAnalyzeVerb(CLI::App& app, VerbRunner& runner) {
  auto c = std::make_shared<AnalyzeCommand>();
  CLI::App* cmd = app.add_subcommand("analyze", "Compute both ZMPs, contact, phases, support margins and comparisons");
  AddAnalysisOptions(cmd, c->analysis);
  cmd->add_option("--out", c->out, "Write series.csv, events.csv, intervals.csv, sweep.csv and metrics.json here");
  cmd->add_flag("--json", c->json, "Print a JSON summary on stdout");
  cmd->add_flag("-v,--verbose", c->verbose, "After the summary, print every comparison and check");
  cmd->add_flag("--strict", c->strict, "Exit with 1 when a sanity check fails");
  cmd->callback([c, &runner] { runner = [c] { return RunAnalyze(*c); }; });
}

}  // namespace zmpkit::cli
