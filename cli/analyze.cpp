// `zmpkit analyze TRIAL --out DIR [--json]`: both ZMPs, contact, phases, support polygons, flags
// and comparisons of one trial (lib/analysis), written as CSV and JSON. Every analysis setting is
// an option here; its default and meaning live in zmpkit/analysis/analysis.h and the user guide.

#include <memory>
#include <string>

#include <fmt/format.h>

#include "exit_codes.h"
#include "verbs.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/analysis/analysis_output.h"
#include "zmpkit/io/importer.h"

namespace zmpkit::cli {

std::optional<ImportedTrial> ImportForCli(const std::string& path, const std::string& format, const std::string& model);

namespace {

struct AnalyzeCommand {
  std::string path, format, model, out;
  bool json{false};
  bool strict{false};
  bool no_savitzky_golay{false}, no_lowpass{false}, no_mass_compensation{false};
  double wrench_lowpass_hz{0.0};
  AnalysisOptions options;
};

void AddAnalysisOptions(CLI::App* cmd, AnalyzeCommand& c) {
  AnalysisOptions& o = c.options;
  cmd->add_option("--lowpass-hz", o.derivatives.lowpass.cutoff_hz, "Motion smoothing: Butterworth cut-off [Hz]")
      ->capture_default_str();
  cmd->add_option("--lowpass-order", o.derivatives.lowpass.order, "Motion smoothing: Butterworth order (run twice)")
      ->capture_default_str();
  cmd->add_flag("--no-lowpass", c.no_lowpass, "No motion smoothing before differentiation");
  cmd->add_option("--sg-window", o.derivatives.savitzky_golay.window_s, "Savitzky-Golay window [s]")->capture_default_str();
  cmd->add_option("--sg-order", o.derivatives.savitzky_golay.order, "Savitzky-Golay polynomial order")->capture_default_str();
  cmd->add_flag("--no-savitzky-golay", c.no_savitzky_golay, "Central finite differences instead of Savitzky-Golay");
  cmd->add_option("--wrench-lowpass-hz", c.wrench_lowpass_hz, "Smooth the foot wrenches too, at this cut-off [Hz]");
  cmd->add_option("--contact-on", o.contact.on_threshold_N, "Contact: F_z to make contact [N]")->capture_default_str();
  cmd->add_option("--contact-off", o.contact.off_threshold_N, "Contact: F_z below which contact breaks [N]")
      ->capture_default_str();
  cmd->add_option("--min-contact", o.contact.min_on_s, "Contact: shorter contacts are dropped [s]")->capture_default_str();
  cmd->add_option("--min-gap", o.contact.min_off_s, "Contact: shorter gaps are bridged [s]")->capture_default_str();
  cmd->add_option("--max-zmp-speed", o.spikes.max_speed_mps, "A ZMP faster than this jumps [m/s]")->capture_default_str();
  cmd->add_option("--outside-sole", o.spikes.max_outside_sole_m, "A CoP this far outside its sole is flagged [m]")
      ->capture_default_str();
  cmd->add_option("--h-ref", o.h_ref_m, "Eq.6's CoM height [m] (default: the mean CoM height)");
  cmd->add_option("--plane-z", o.plane_z_m, "The ZMP plane's height [m] (default: the trial's, the floor)");
  cmd->add_flag("--no-mass-compensation", c.no_mass_compensation, "Do not add back the mass below the foot sensors");
  cmd->add_option("--sweep", o.sweep_thresholds_N, "Force thresholds of the sensitivity sweep [N]")->delimiter(',');
  cmd->add_option("--max-lag", o.max_lag_s, "Cross-correlation lag range [s]")->capture_default_str();
}

int RunAnalyze(AnalyzeCommand& c) {
  std::optional<ImportedTrial> imported = ImportForCli(c.path, c.format, c.model);
  if (!imported) return kBadInput;
  AnalysisOptions options = c.options;
  options.derivatives.lowpass.enabled = !c.no_lowpass;
  options.derivatives.savitzky_golay.enabled = !c.no_savitzky_golay;
  options.compensate_mass_below_sensor = !c.no_mass_compensation;
  if (c.wrench_lowpass_hz > 0.0) {
    options.wrench_lowpass.enabled = true;
    options.wrench_lowpass.cutoff_hz = c.wrench_lowpass_hz;
  }
  // Settings wrong for this trial's rate (a cut-off above Nyquist) are a usage error, not bad input.
  const TimeBase& time = imported->trial.time();
  if (time.size() >= 2) {
    const std::string problem = CheckAnalysisOptions(options, time.duration() / static_cast<double>(time.size() - 1));
    if (!problem.empty()) {
      fmt::print(stderr, "zmpkit analyze: error: {}\n", problem);
      return kUsage;
    }
  }
  CollectingSink sink;
  std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, options, sink, c.path);
  PrintDiagnostics(sink);
  if (!analysis) return kBadInput;
  if (!c.out.empty()) {
    CollectingSink write_sink;
    const bool written = WriteAnalysis(*analysis, c.out, write_sink);
    PrintDiagnostics(write_sink);
    if (!written) return kOutputFailed;
  }
  if (c.json) {
    fmt::print("{}\n", SummaryJson(*analysis));
  } else {
    fmt::print("{}: {} samples at {:g} Hz, {} feet\n", analysis->trial_name, analysis->t.size(), 1.0 / analysis->dt,
               analysis->feet.size());
    for (const Comparison& cmp : analysis->comparisons) {
      if (cmp.scope != "all" || cmp.planar.samples == 0) continue;
      fmt::print("  {:<22} vs {:<16} RMS {:7.2f} mm (x {:6.2f}, y {:6.2f}) over {} samples\n", cmp.a, cmp.b,
                 cmp.planar.rms * 1e3, cmp.x.rms * 1e3, cmp.y.rms * 1e3, cmp.planar.samples);
    }
    for (const SanityCheck& s : analysis->sanity) {
      fmt::print("  check {:<28} {} ({:.4g})\n", s.name, s.passed ? "ok" : "FAILED", s.value);
    }
  }
  bool sane = true;
  for (const SanityCheck& s : analysis->sanity) sane = sane && s.passed;
  return c.strict && !sane ? kQualityGateFailed : kSuccess;
}

}  // namespace

void RegisterAnalyzeVerb(CLI::App& app, VerbRunner& runner) {
  auto c = std::make_shared<AnalyzeCommand>();
  CLI::App* cmd = app.add_subcommand("analyze", "Compute both ZMPs, contact, phases, support margins and comparisons");
  cmd->add_option("TRIAL", c->path, "A trial: a folder with trial.yaml, a manifest, or a log file / base name")->required();
  cmd->add_option("--out", c->out, "Write series.csv, events.csv, intervals.csv, sweep.csv and metrics.json here");
  cmd->add_flag("--json", c->json, "Print a JSON summary on stdout");
  cmd->add_flag("--strict", c->strict, "Exit with 1 when a sanity check fails");
  cmd->add_option("--format", c->format, "Force an importer");
  cmd->add_option("--model", c->model, "A robot model, overriding the trial's");
  AddAnalysisOptions(cmd, *c);
  cmd->callback([c, &runner] { runner = [c] { return RunAnalyze(*c); }; });
}

}  // namespace zmpkit::cli
