// `zmpkit simulate --steps 4 --stabilizer on --seed 1 --out DIR`: the sample simulator
// (samples/sim) walks zmpbot in MuJoCo and writes the trial as an hrpsys DataLogger log, a
// zmpkit CSV + manifest, and metrics.json. Progress and the metrics go to stderr.

#include <filesystem>
#include <fstream>
#include <memory>
#include <system_error>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "exit_codes.h"
#include "sim/hrpsys_log.h"
#include "sim/metrics.h"
#include "sim/simulator.h"
#include "sim/trial_output.h"
#include "verbs.h"
#include "zmpkit/io/export.h"
#include "zmpkit/model/loader.h"

namespace zmpkit::cli {

namespace {

struct SimulateOptions {
  sim::SimOptions sim;
  std::string out;
  std::string name;
  std::string log_base{"walk"};
  std::string stabilizer{"off"};
  std::string first_swing{"right"};
  bool no_bias{false};
  std::vector<double> torso_com_offset;
  std::vector<double> push_force;
};

nlohmann::json MetricsJson(const sim::SimResult& result, const sim::TrialMetrics& m) {
  return {{"fell", result.fell},
          {"end_time", result.end_time},
          {"total_mass", result.total_mass},
          {"min_base_height", m.min_base_height},
          {"advance_left", m.advance[0]},
          {"advance_right", m.advance[1]},
          {"rms_zmp_error", m.rms_zmp},
          {"rms_zmp_error_x", m.rms_zmp_x},
          {"rms_zmp_error_y", m.rms_zmp_y},
          {"quiet_sensor_fz", m.quiet_sensor_fz},
          {"quiet_fz_ratio", m.quiet_fz_ratio},
          {"min_planned_contact_fz", m.min_planned_contact_fz},
          {"ik_unreachable_samples", result.ik_unreachable}};
}

int RunSimulate(SimulateOptions options) {
  sim::SimOptions& o = options.sim;
  o.stabilizer = options.stabilizer == "on";
  o.walk.first_swing = options.first_swing == "left" ? sim::Side::kLeft : sim::Side::kRight;
  if (options.no_bias) {
    for (auto& b : o.sensor_noise.force_bias) b.setZero();
    for (auto& b : o.sensor_noise.moment_bias) b.setZero();
  }
  if (!options.torso_com_offset.empty()) {
    o.mismatch.torso_com_offset = {options.torso_com_offset[0], options.torso_com_offset[1], options.torso_com_offset[2]};
  }
  if (!options.push_force.empty()) o.push.force_W = {options.push_force[0], options.push_force[1], options.push_force[2]};
  const std::filesystem::path out = options.out;
  const std::string name = options.name.empty() ? out.filename().string() : options.name;

  CollectingSink sink;
  const auto progress = [](double t, double duration) {
    fmt::print(stderr, "\rsimulating: {:5.2f} / {:.2f} s", t, duration);
  };
  std::optional<sim::SimResult> result = sim::RunSimulation(o, sink, progress);
  fmt::print(stderr, "\n");
  if (!result) {
    PrintDiagnostics(sink);
    // Bad plan parameters name the option; a robot file problem names the file.
    for (const Diagnostic& d : sink.diagnostics()) {
      if (d.path.rfind("--", 0) == 0) return kUsage;
    }
    return kBadInput;
  }

  // The model travels with the trial so the manifest names the sensors and soles. The bundled
  // robot is named by its source of truth, the VRML zmpbot.wrl next to the simulated MJCF twin
  // (same links, joints, sensors and soles); a robot given by --robot is named as given.
  std::string robot = o.robot_path.empty() ? sim::DefaultRobotPath() : o.robot_path;
  if (o.robot_path.empty()) {
    const std::filesystem::path vrml = std::filesystem::path(robot).replace_extension(".wrl");
    std::error_code ec;
    if (std::filesystem::is_regular_file(vrml, ec)) robot = vrml.lexically_normal().string();
  }
  std::shared_ptr<const RobotModel> model;
  {
    CollectingSink model_sink;
    if (auto loaded = LoadRobotModel(robot, ModelLoadOptions{}, model_sink)) {
      model = std::make_shared<const RobotModel>(std::move(*loaded));
    } else {
      sink.Warning(robot, 0, 0, "zmpkit cannot load the robot model; the manifest will not describe it");
    }
  }
  if (sim::WriteHrpsysLog(*result, out, options.log_base, sink).empty()) {
    PrintDiagnostics(sink);
    return kOutputFailed;
  }
  std::optional<Trial> trial = sim::MakeTrial(*result, name, model, sink);
  if (!trial) {
    PrintDiagnostics(sink);
    return kInternalError;
  }
  if (!ExportTrial(*trial, out, sink)) {
    PrintDiagnostics(sink);
    return kOutputFailed;
  }
  const sim::TrialMetrics metrics = sim::ComputeMetrics(*result);
  const nlohmann::json json = MetricsJson(*result, metrics);
  {
    std::ofstream file(out / "metrics.json", std::ios::binary);
    file << json.dump(2) << "\n";
    if (!file) {
      sink.Error((out / "metrics.json").string(), 0, 0, "cannot write");
      PrintDiagnostics(sink);
      return kOutputFailed;
    }
  }
  PrintDiagnostics(sink);
  fmt::print(stderr, "{}: {} samples, {}; min base height {:.4f} m; feet advanced {:.4f} m (left), {:.4f} m (right)\n",
             name, result->log.size(), result->fell ? "FELL" : "did not fall", metrics.min_base_height,
             metrics.advance[0], metrics.advance[1]);
  fmt::print(stderr, "RMS(true CoP - planned ZMP) = {:.2f} mm (x {:.2f}, y {:.2f}); quiet-stance sensor Fz = {:.2f} N = {:.2f} % of m*g\n",
             1e3 * metrics.rms_zmp, 1e3 * metrics.rms_zmp_x, 1e3 * metrics.rms_zmp_y, metrics.quiet_sensor_fz,
             100 * metrics.quiet_fz_ratio);
  return result->fell ? kQualityGateFailed : kSuccess;
}

}  // namespace

void RegisterSimulateVerb(CLI::App& app, VerbRunner& runner) {
  auto options = std::make_shared<SimulateOptions>();
  sim::SimOptions& o = options->sim;
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Walk the sample robot zmpbot in MuJoCo (samples/sim) and write the trial: an hrpsys DataLogger log,\n"
      "trial.csv + trial.yaml, and metrics.json. Deterministic for a seed. Exit code 1 if the robot fell.");
  cmd->add_option("--out", options->out, "Output folder (created)")->required();
  cmd->add_option("--name", options->name, "Trial name (default: the output folder's name)");
  cmd->add_option("--log-base", options->log_base, "Base name of the hrpsys log files")->capture_default_str();
  cmd->add_option("--robot", o.robot_path, "MJCF of zmpbot (default: the bundled samples/robot/zmpbot.xml)");
  cmd->add_option("--steps", o.walk.steps, "Footsteps (0: stand, or sway)")->capture_default_str();
  cmd->add_option("--step-length", o.walk.step_length, "Each footstep ahead of the previous one [m]")->capture_default_str();
  cmd->add_option("--step-width", o.walk.step_width, "Lateral distance between the ankles [m]")->capture_default_str();
  cmd->add_option("--step-duration", o.walk.step_duration, "One step, double + single support [s]")->capture_default_str();
  cmd->add_option("--double-support-ratio", o.walk.double_support_ratio, "Share of a step in double support")
      ->capture_default_str();
  cmd->add_option("--step-height", o.walk.step_height, "Swing-foot apex [m]")->capture_default_str();
  cmd->add_option("--initial-stance", o.walk.initial_stance, "Standing before the first step [s]")->capture_default_str();
  cmd->add_option("--final-stance", o.walk.final_stance, "Standing after the last step [s]")->capture_default_str();
  cmd->add_option("--first-swing", options->first_swing, "The foot that moves first")
      ->check(CLI::IsMember({"left", "right"}))->capture_default_str();
  cmd->add_option("--sway-amplitude", o.walk.sway_amplitude, "With --steps 0: lateral ZMP sway [m]")->capture_default_str();
  cmd->add_option("--sway-period", o.walk.sway_period, "[s]")->capture_default_str();
  cmd->add_option("--sway-duration", o.walk.sway_duration, "[s]")->capture_default_str();
  cmd->add_option("--com-height", o.com_height, "Planned CoM height (the cart-table's h) [m]")->capture_default_str();
  cmd->add_option("--preview", o.preview_horizon, "Preview horizon [s]")->capture_default_str();
  cmd->add_option("--multibody-passes", o.multibody_passes, "Second-stage preview passes (0: cart-table only)")
      ->capture_default_str();
  cmd->add_option("--stabilizer", options->stabilizer, "ZMP stabilizer (the paper's hip feedback)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd->add_option("--stabilizer-gain", o.stabilizer_params.accel_gain, "Base acceleration per ZMP error [1/s^2]")
      ->capture_default_str();
  cmd->add_option("--stabilizer-cutoff", o.stabilizer_params.filter_cutoff, "Low-pass of the measured ZMP [Hz]")
      ->capture_default_str();
  cmd->add_option("--stabilizer-damping", o.stabilizer_params.damping, "Damping of the base offset [1/s]")
      ->capture_default_str();
  cmd->add_option("--ankle-damping", o.stabilizer_params.ankle_damping,
                  "Ankle damping control: D of the foot's yield to the floor moment [N.m.s/rad] (0: off)")
      ->capture_default_str();
  cmd->add_option("--ankle-time-constant", o.stabilizer_params.ankle_time_constant,
                  "Return of the ankle offsets to the pattern [s]")->capture_default_str();
  cmd->add_option("--force-damping", o.stabilizer_params.force_damping,
                  "Foot force difference control in double support [N.s/m] (0: off)")->capture_default_str();
  cmd->add_option("--force-time-constant", o.stabilizer_params.force_time_constant,
                  "Return of the legs' length difference to the pattern [s]")->capture_default_str();
  cmd->add_option("--seed", o.seed, "Seed of the sensor noise")->capture_default_str();
  cmd->add_option("--force-noise", o.sensor_noise.force_sigma, "F/T force noise, per axis [N]")->capture_default_str();
  cmd->add_option("--moment-noise", o.sensor_noise.moment_sigma, "F/T moment noise, per axis [N.m]")->capture_default_str();
  cmd->add_flag("--no-bias", options->no_bias, "F/T sensors without their constant offsets");
  cmd->add_option("--encoder-bits", o.encoder_bits, "Encoder resolution, bits per revolution (0: exact)")
      ->capture_default_str();
  cmd->add_option("--torso-com-offset", options->torso_com_offset,
                  "True torso CoM minus the planner's, X Y Z [m] (default 0.03 0.01 0)")->expected(3);
  cmd->add_option("--servo-kp", o.servo.kp, "Servo position gain [N.m/rad]")->capture_default_str();
  cmd->add_option("--servo-kd", o.servo.kd, "Servo velocity gain [N.m.s/rad]")->capture_default_str();
  cmd->add_option("--push-time", o.push.time, "Start of a push on the base [s]");
  cmd->add_option("--push-duration", o.push.duration, "Duration of the push [s] (0: none)");
  cmd->add_option("--push-force", options->push_force, "Push force in world, FX FY FZ [N]")->expected(3);
  cmd->add_option("--contact-timeconst", o.contact_timeconst, "Sole-floor contact time constant [s]")->capture_default_str();
  cmd->add_option("--log-rate", o.log_rate, "Logging rate [Hz], a divisor of 1000")->capture_default_str();
  cmd->callback([options, &runner] { runner = [options] { return RunSimulate(*options); }; });
}

}  // namespace zmpkit::cli
