#include "analysis_options.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "exit_codes.h"
#include "zmpkit/analysis/analysis_switches.h"
#include "zmpkit/io/importer.h"

namespace zmpkit::cli {

void AddMissingJointsOption(CLI::App* command, std::string& policy);  // info.cpp

namespace {

// A cut-off given on the command line: a positive number of hertz (auto is read before).
double CutoffValue(const char* option, const std::string& value) {
  std::size_t used = 0;
  double hz = 0.0;
  try {
    hz = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !(hz > 0.0) || !std::isfinite(hz)) {
    throw CLI::ValidationError(option, "'" + value + "' is neither 'auto' nor a positive cut-off in Hz");
  }
  return hz;
}

}  // namespace

AnalysisOptions AnalysisCommandLine::Resolved() const {
  AnalysisSwitches switches;
  switches.no_lowpass = no_lowpass;
  switches.lowpass_given = lowpass_given;
  switches.base_lowpass_hz = base_lowpass_hz;
  switches.no_base_lowpass = no_base_lowpass;
  switches.lowpass_auto = lowpass_auto;
  switches.base_lowpass_auto = base_lowpass_auto;
  switches.no_savitzky_golay = no_savitzky_golay;
  switches.no_mass_compensation = no_mass_compensation;
  switches.wrench_lowpass_hz = wrench_lowpass_hz;
  return ResolveAnalysisOptions(options, switches);
}

void AddAnalysisOptions(CLI::App* cmd, AnalysisCommandLine& c) {
  AnalysisOptions& o = c.options;
  cmd->add_option("TRIAL", c.path, "A trial: a folder with trial.yaml, a manifest, or a log file / base name")->required();
  cmd->add_option("--format", c.format, "Force an importer");
  cmd->add_option("--model", c.model, "A robot model, overriding the trial's");
  AddMissingJointsOption(cmd, c.missing_joints);
  AddTimeBaseOptions(cmd, c.time_base);
  cmd->add_option_function<std::string>(
         "--lowpass-hz",
         [&c, &o](const std::string& value) {
           if (value == "auto") {
             c.lowpass_auto = true;
             return;
           }
           o.derivatives.lowpass.cutoff_hz = CutoffValue("--lowpass-hz", value);
           c.lowpass_given = true;
         },
         "Motion smoothing: Butterworth cut-off [Hz] or auto (Winter's residual analysis of the joint angles) "
         "(default: 25 Hz, at most half of Nyquist)")
      ->default_str("25");
  cmd->add_option_function<std::string>(
         "--base-lowpass-hz",
         [&c](const std::string& value) {
           if (value == "auto") {
             c.base_lowpass_auto = true;
             return;
           }
           c.base_lowpass_hz = CutoffValue("--base-lowpass-hz", value);
         },
         "The base pose's own smoothing: Butterworth cut-off [Hz] or auto (residual analysis of the base pose) "
         "(default: the motion's; auto when --lowpass-hz is)");
  cmd->add_flag("--no-base-lowpass", c.no_base_lowpass, "No smoothing of the base pose before its rates");
  cmd->add_option("--lowpass-order", o.derivatives.lowpass.order, "Motion smoothing: Butterworth order (run twice)")
      ->capture_default_str();
  cmd->add_flag("--no-lowpass", c.no_lowpass, "No motion smoothing before differentiation");
  cmd->add_option("--sg-window", o.derivatives.savitzky_golay.window_s, "Savitzky-Golay window [s]")->capture_default_str();
  cmd->add_option("--sg-order", o.derivatives.savitzky_golay.order, "Savitzky-Golay polynomial order")->capture_default_str();
  cmd->add_option_function<std::string>(
         "--derivatives",
         [&o](const std::string& value) {
           if (value == "auto") o.derivatives.source = DerivativeSource::kAuto;
           else if (value == "logged") o.derivatives.source = DerivativeSource::kLogged;
           else if (value == "differentiate") o.derivatives.source = DerivativeSource::kDifferentiate;
           else throw CLI::ValidationError("--derivatives", "'" + value + "' is none of auto, logged, differentiate");
         },
         "Velocities: auto (the logged joint, base and base-IMU rates where the trial has them), logged (the same, "
         "warning for each it lacks) or differentiate (the positions, whatever is logged)")
      ->default_str("auto");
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
  cmd->add_option_function<std::string>(
         "--dcm-height",
         [&o](const std::string& value) {
           if (value == "auto") {
             o.balance.dcm_height_m = std::numeric_limits<double>::quiet_NaN();
             return;
           }
           std::size_t used = 0;
           double height = 0.0;
           try {
             height = std::stod(value, &used);
           } catch (const std::exception&) {
             used = 0;
           }
           if (used != value.size() || !(height > 0.0) || !std::isfinite(height)) {
             throw CLI::ValidationError("--dcm-height", "'" + value + "' is neither 'auto' nor a positive height in metres");
           }
           o.balance.dcm_height_m = height;
         },
         "The capture point's height in ω = √(g/h): auto (the instantaneous CoM height above the ZMP plane) or a "
         "constant h_ref [m]")
      ->default_str("auto");
  cmd->add_option("--xcom-length", o.balance.xcom_length_m,
                  "Hof's pendulum length l of the XCoM, ω0 = √(g/l) [m] (default: the mean CoM height)");
  cmd->add_option("--plane-z", o.plane_z_m, "The ZMP plane's height [m] (default: the trial's, the floor)");
  cmd->add_flag("--no-mass-compensation", c.no_mass_compensation, "Do not add back the mass below the foot sensors");
  cmd->add_option("--sweep", o.sweep_thresholds_N, "Force thresholds of the sensitivity sweep [N]")->delimiter(',');
  cmd->add_option("--max-lag", o.max_lag_s, "Cross-correlation lag range [s]")->capture_default_str();
  cmd->add_option("--max-logged-link-rms", o.max_logged_link_rms_m,
                  "Largest RMS distance of a logged link origin from the model's kinematics that passes its check [m]")
      ->capture_default_str();
}

std::optional<AnalyzedTrial> ImportAndAnalyzeTrial(const AnalysisCommandLine& line, std::string_view verb,
                                                   int& exit_code) {
  std::optional<ImportedTrial> imported =
      ImportForCli(line.path, line.format, line.model, line.missing_joints, line.time_base);
  if (!imported) {
    exit_code = kBadInput;
    return std::nullopt;
  }
  const AnalysisOptions options = line.Resolved();
  // Settings wrong for this trial's rate (a cut-off above Nyquist) are a usage error, not bad input.
  const TimeBase& time = imported->trial.time();
  if (time.size() >= 2) {
    const std::string problem = CheckAnalysisOptions(options, time.duration() / static_cast<double>(time.size() - 1));
    if (!problem.empty()) {
      fmt::print(stderr, "zmpkit {}: error: {}\n", verb, problem);
      exit_code = kUsage;
      return std::nullopt;
    }
  }
  CollectingSink sink;
  std::optional<ZmpAnalysis> analysis = Analyze(imported->trial, options, sink, line.path);
  PrintDiagnostics(sink);
  if (!analysis) {
    exit_code = kBadInput;
    return std::nullopt;
  }
  return AnalyzedTrial{std::move(*imported), std::move(*analysis)};
}

std::optional<ZmpAnalysis> ImportAndAnalyze(const AnalysisCommandLine& line, std::string_view verb, int& exit_code) {
  std::optional<AnalyzedTrial> analyzed = ImportAndAnalyzeTrial(line, verb, exit_code);
  if (!analyzed) return std::nullopt;
  return std::move(analyzed->analysis);
}

}  // namespace zmpkit::cli
