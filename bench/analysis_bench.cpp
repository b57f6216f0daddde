// The whole analysis of one trial: kinematics over the log, every ZMP (Eq.4 raw and smoothed, the
// full multi-body form, Eq.5, Eq.6, per-foot and net actual ZMPs), filters, contact, phases,
// support polygons, margins, flags, the threshold sweep and every comparison. Target (issue #5):
// a 60 s, 1 kHz trial of the 29-DOF SampleRobot in ≤ 0.1 s on one core. Run:
//   build/release/bench/analysis_bench --benchmark_counters_tabular=true
// BenchTrialMotion times the first stage alone (ComputeTrialMotion), to read its share in the same run.
// The SampleRobot comes from ../shared/data beside the checkout; without it the case is skipped.

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include <benchmark/benchmark.h>

#include "zmpkit/analysis/analysis.h"
#include "zmpkit/analysis/motion.h"
#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace {

using zmpkit::Channel;
using zmpkit::Role;

Channel MakeChannel(Role role, std::string qualifier, std::vector<std::string> names, Eigen::MatrixXd values) {
  Channel c;
  c.key = {role, std::move(qualifier)};
  c.series = zmpkit::Series::FromValues(std::move(names), std::move(values));
  return c;
}

// A walking-like trial: every joint swings, the base moves forward, the feet take turns carrying
// the robot (each foot's load goes to zero for 0.4 s of every 1 s cycle, so contact, phases and
// flags all have work), with sensor noise.
std::optional<zmpkit::Trial> MakeTrial(const std::shared_ptr<const zmpkit::RobotModel>& model, double seconds,
                                       double rate_hz) {
  const auto n = static_cast<Eigen::Index>(seconds * rate_hz);
  const Eigen::Index nq = model->nq();
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  zmpkit::TimeBase time;
  Eigen::MatrixXd q(nq, n), p(3, n), rpy(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    time.t.push_back(t);
    for (Eigen::Index j = 0; j < nq; ++j) q(j, k) = 0.2 * std::sin(2 * std::numbers::pi * (0.5 + 0.05 * j) * t + j);
    p.col(k) = Eigen::Vector3d(0.2 * t, 0.03 * std::sin(std::numbers::pi * t), 0.7 + 0.01 * std::sin(2 * std::numbers::pi * t));
    rpy.col(k) = Eigen::Vector3d(0.02 * std::sin(std::numbers::pi * t), 0.01, 0.05 * std::sin(0.5 * t));
  }
  zmpkit::TrialBuilder builder("bench");
  builder.SetTime(std::move(time)).SetModel(model);
  builder.AddChannel(MakeChannel(Role::kJointPositions, "", model->CoordinateNames(), q));
  builder.AddChannel(MakeChannel(Role::kBasePosition, "", {"x", "y", "z"}, p));
  builder.AddChannel(MakeChannel(Role::kBaseRpy, "", {"roll", "pitch", "yaw"}, rpy));
  const double weight = model->TotalMass() * 9.80665;
  int foot = 0;
  for (const zmpkit::Sensor& sensor : model->sensors) {
    if (sensor.type != zmpkit::Sensor::Type::kForceTorque) continue;
    Eigen::MatrixXd force(3, n), moment(3, n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const double phase = std::fmod(static_cast<double>(k) / rate_hz + 0.5 * foot, 1.0);
      const double load = phase < 0.4 ? 0.0 : weight * std::sin(std::numbers::pi * (phase - 0.4) / 0.6);
      force.col(k) = Eigen::Vector3d(0.05 * load + noise(rng), noise(rng), load + noise(rng));
      moment.col(k) = Eigen::Vector3d(0.01 * load + 0.05 * noise(rng), -0.02 * load + 0.05 * noise(rng), 0.05 * noise(rng));
    }
    builder.AddChannel(MakeChannel(Role::kFootForce, sensor.name, {"x", "y", "z"}, force));
    builder.AddChannel(MakeChannel(Role::kFootMoment, sensor.name, {"x", "y", "z"}, moment));
    ++foot;
  }
  zmpkit::CollectingSink sink;
  return builder.Build(sink);
}

// The bench trial for the model at `path`: 60 s at 1 kHz; nullopt (and the state told why) when the
// model or the trial cannot be made.
std::optional<zmpkit::Trial> BenchTrial(benchmark::State& state, const std::filesystem::path& path) {
  zmpkit::CollectingSink sink;
  std::optional<zmpkit::RobotModel> model = zmpkit::LoadRobotModel(path, {}, sink);
  if (!model) {
    state.SkipWithError(("cannot load " + path.string() + " (a fresh clone has no ../shared)").c_str());
    return std::nullopt;
  }
  const auto shared = std::make_shared<const zmpkit::RobotModel>(std::move(*model));
  std::optional<zmpkit::Trial> trial = MakeTrial(shared, 60.0, 1000.0);
  if (!trial) state.SkipWithError("cannot build the trial");
  return trial;
}

void BenchAnalyzeWith(benchmark::State& state, const std::filesystem::path& path, const zmpkit::AnalysisOptions& options) {
  const std::optional<zmpkit::Trial> trial = BenchTrial(state, path);
  if (!trial) return;
  std::size_t flags = 0;
  for (auto _ : state) {
    zmpkit::CollectingSink analysis_sink;
    std::optional<zmpkit::ZmpAnalysis> analysis = zmpkit::Analyze(*trial, options, analysis_sink, "bench");
    if (!analysis) {
      state.SkipWithError("the analysis failed");
      return;
    }
    flags = analysis->flags.size();
    benchmark::DoNotOptimize(analysis->comparisons.data());
  }
  state.counters["samples"] = static_cast<double>(trial->size());
  state.counters["dof"] = static_cast<double>(trial->model()->nq());
  state.counters["flags"] = static_cast<double>(flags);
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * trial->size()), benchmark::Counter::kIsRate);
}

void BenchAnalyze(benchmark::State& state, const std::filesystem::path& path) {
  BenchAnalyzeWith(state, path, zmpkit::AnalysisOptions{});
}

// --lowpass-hz auto: the cut-offs by residual analysis (joints, base position, base angles) before the analysis.
void BenchAnalyzeLowpassAuto(benchmark::State& state, const std::filesystem::path& path) {
  zmpkit::AnalysisOptions options;
  options.derivatives.lowpass_auto = options.derivatives.base_lowpass_auto = true;
  options.derivatives.lowpass_scales_with_rate = false;
  BenchAnalyzeWith(state, path, options);
}

// The first stage of the analysis alone (the joints' and base's rates, the kinematics over the log,
// the momenta, the feet's poses), to read its share of BenchAnalyze in the same run.
void BenchTrialMotion(benchmark::State& state, const std::filesystem::path& path) {
  const std::optional<zmpkit::Trial> trial = BenchTrial(state, path);
  if (!trial) return;
  zmpkit::CollectingSink sink;
  const zmpkit::AnalysisOptions options;
  const zmpkit::Differentiator differentiator(options.derivatives, trial->time().t[1] - trial->time().t[0]);
  for (auto _ : state) {
    std::optional<zmpkit::TrialMotion> motion = zmpkit::ComputeTrialMotion(*trial, differentiator, sink, "bench");
    if (!motion) {
      state.SkipWithError("the motion failed");
      return;
    }
    benchmark::DoNotOptimize(motion->p_WCom.data());
  }
  state.counters["samples"] = static_cast<double>(trial->size());
}

}  // namespace

BENCHMARK_CAPTURE(BenchTrialMotion, SampleRobot29Dof_60s_1kHz,
                  std::filesystem::path(ZMPKIT_SHARED_DATA_DIR) / "openhrp3-samplerobot/sample1.wrl")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK_CAPTURE(BenchAnalyze, SampleRobot29Dof_60s_1kHz,
                  std::filesystem::path(ZMPKIT_SHARED_DATA_DIR) / "openhrp3-samplerobot/sample1.wrl")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK_CAPTURE(BenchAnalyzeLowpassAuto, SampleRobot29Dof_60s_1kHz,
                  std::filesystem::path(ZMPKIT_SHARED_DATA_DIR) / "openhrp3-samplerobot/sample1.wrl")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK_MAIN();
