// The C++ side of bench/python_analyze_bench.py (issue #22: `zmpkit.analyze` from Python costs at most
// 5 % more than Analyze from C++). Two modes:
//   python_analyze_bench --export DIR            the bench trial (walking_trial.h: 60 s at 1 kHz of the
//                                                29-DOF SampleRobot) as zmpkit CSV + trial.yaml in DIR
//   python_analyze_bench --time DIR REPEATS      imports DIR once, then prints the wall and CPU times [s] of each of
//                                                REPEATS Analyze calls with default options, one a line (after one untimed)
// The script imports the same export in Python, so both sides analyse the same trial.

#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "walking_trial.h"
#include "zmpkit/analysis/analysis.h"
#include "zmpkit/io/export.h"
#include "zmpkit/io/importer.h"
#include "zmpkit/model/loader.h"

namespace {

int Fail(const zmpkit::CollectingSink& sink, const char* what) {
  std::fprintf(stderr, "python_analyze_bench: %s\n", what);
  for (const zmpkit::Diagnostic& d : sink.diagnostics()) std::fprintf(stderr, "%s\n", zmpkit::Format(d).c_str());
  return 1;
}

int Export(const std::filesystem::path& dir) {
  zmpkit::CollectingSink sink;
  const std::filesystem::path robot = std::filesystem::path(ZMPKIT_SHARED_DATA_DIR) / "openhrp3-samplerobot/sample1.wrl";
  std::optional<zmpkit::RobotModel> model = zmpkit::LoadRobotModel(robot, {}, sink);
  if (!model) return Fail(sink, "cannot load the SampleRobot (a fresh clone has no ../shared)");
  const auto shared = std::make_shared<const zmpkit::RobotModel>(std::move(*model));
  std::optional<zmpkit::Trial> trial = zmpkit::bench::MakeWalkingTrial(shared, 60.0, 1000.0);
  if (!trial) return Fail(sink, "cannot build the trial");
  if (!zmpkit::ExportTrial(*trial, dir, sink)) return Fail(sink, "cannot export the trial");
  return 0;
}

int Time(const std::filesystem::path& dir, int repeats) {
  zmpkit::CollectingSink sink;
  std::optional<zmpkit::ImportedTrial> imported = zmpkit::ImportTrial(dir, {}, sink);
  if (!imported) return Fail(sink, "cannot import the exported trial");
  // One untimed analysis first, as the Python side does: the first one pays for the process's page faults.
  for (int i = -1; i < repeats; ++i) {
    zmpkit::CollectingSink analysis_sink;
    const std::clock_t cpu_start = std::clock();
    const auto start = std::chrono::steady_clock::now();
    std::optional<zmpkit::ZmpAnalysis> analysis =
        zmpkit::Analyze(imported->trial, zmpkit::AnalysisOptions{}, analysis_sink, dir.string());
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    if (!analysis) return Fail(analysis_sink, "the analysis failed");
    if (i >= 0) std::printf("%.9f %.9f\n", elapsed.count(), cpu);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "--export" && argc == 3) return Export(argv[2]);
  if (mode == "--time" && argc == 4) return Time(argv[2], std::stoi(argv[3]));
  std::fprintf(stderr, "usage: python_analyze_bench --export DIR | --time DIR REPEATS\n");
  return 2;
}
