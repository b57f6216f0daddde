// Forward kinematics + whole-body CoM throughput. Target (issue #2): ≥ 1,000,000 configurations/s
// on one core for the 29-DOF OpenHRP SampleRobot. Run:
//   build/bench/kinematics_bench --benchmark_counters_tabular=true
// The SampleRobot comes from ../shared/data beside the checkout; without it that case is skipped.

#include <filesystem>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "zmpkit/model/kinematics.h"
#include "zmpkit/model/loader.h"

namespace {

void BenchForwardKinematicsAndCom(benchmark::State& state, const std::filesystem::path& path) {
  zmpkit::CollectingSink sink;
  const std::optional<zmpkit::RobotModel> model = zmpkit::LoadRobotModel(path, {}, sink);
  if (!model) {
    state.SkipWithError(("cannot load " + path.string() + " (a fresh clone has no ../shared)").c_str());
    return;
  }
  // Random configurations generated up front, so the loop measures kinematics and not the RNG.
  constexpr std::size_t kConfigurations = 4096;
  const std::size_t nq = static_cast<std::size_t>(model->nq());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  std::vector<double> q(kConfigurations * nq);
  for (double& value : q) value = angle(rng);
  std::vector<zmpkit::RigidTransform> bases(kConfigurations);
  for (zmpkit::RigidTransform& X_WB : bases) {
    X_WB.R = zmpkit::RpyToRotation(angle(rng) * 0.2, angle(rng) * 0.2, angle(rng));
    X_WB.p = {angle(rng), angle(rng), 0.7 + 0.05 * angle(rng)};
  }

  zmpkit::KinematicsData data = zmpkit::MakeKinematicsData(*model);
  std::size_t k = 0;
  for (auto _ : state) {
    zmpkit::CalcForwardKinematics(*model, bases[k], std::span<const double>(q.data() + k * nq, nq), data);
    benchmark::DoNotOptimize(data.p_WCom);
    k = (k + 1) % kConfigurations;
  }
  state.counters["configs/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["dof"] = static_cast<double>(nq);
  state.counters["links"] = static_cast<double>(model->links.size());
}

}  // namespace

BENCHMARK_CAPTURE(BenchForwardKinematicsAndCom, SampleRobot29Dof,
                  std::filesystem::path(ZMPKIT_SHARED_DATA_DIR) / "openhrp3-samplerobot/sample1.wrl");
BENCHMARK_CAPTURE(BenchForwardKinematicsAndCom, ZmpBot12Dof,
                  std::filesystem::path(ZMPKIT_SAMPLES_DIR) / "robot/zmpbot.wrl");

BENCHMARK_MAIN();
