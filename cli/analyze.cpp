// `zmpkit analyze TRIAL --out DIR [--json]`: both ZMPs, contact, phases, support polygons, flags
// and comparisons of one trial (lib/analysis), written as CSV and JSON. The analysis settings are
// shared with the other analysing verbs (analysis_options.h); the user guide lists them.

#include <memory>
#include <string>

#include <fmt/format.h>

#include "analysis_options.h"
#include "exit_codes.h"
#include "verbs.h"
#include "zmpkit/analysis/analysis_output.h"

namespace zmpkit::cli {
namespace {

struct AnalyzeCommand {
  AnalysisCommandLine analysis;
  std::string out;
  bool json{false};
  bool strict{false};
};

void PrintSummary(const ZmpAnalysis& analysis) {
  fmt::print("{}: {} samples at {:g} Hz, {} feet\n", analysis.trial_name, analysis.t.size(), 1.0 / analysis.dt,
             analysis.feet.size());
  for (const Comparison& cmp : analysis.comparisons) {
    if (cmp.scope != "all" || cmp.planar.samples == 0) continue;
    fmt::print("  {:<22} vs {:<16} RMS {:7.2f} mm (x {:6.2f}, y {:6.2f}) over {} samples\n", cmp.a, cmp.b,
               cmp.planar.rms * 1e3, cmp.x.rms * 1e3, cmp.y.rms * 1e3, cmp.planar.samples);
  }
  for (const SanityCheck& s : analysis.sanity) {
    fmt::print("  check {:<28} {} ({:.4g})\n", s.name, s.passed ? "ok" : "FAILED", s.value);
  }
}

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
    PrintSummary(*analysis);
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
  cmd->add_flag("--strict", c->strict, "Exit with 1 when a sanity check fails");
  cmd->callback([c, &runner] { runner = [c] { return RunAnalyze(*c); }; });
}

}  // namespace zmpkit::cli
