// `zmpkit info` and `zmpkit analyze` on MATLAB v7.3 files as a user runs them: a YARP logger file
// without a manifest, the real iCub walk and CoM sinusoid through their manifests with default
// options (the summary says the feet's CoP is assumed), and a broken file as bad input.

#include <fstream>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace zmpkit {
namespace {

TEST(MatCli, InfoReadsAYarpLoggerFileWithoutAManifest) {
  const std::string path = testing::TestData("matlab/yarp_logger.mat").string();
  const testing::CliRun run = testing::RunCli("info '" + path + "'");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("(format matlab_v73)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("YARP robot logger layout: 4 signals, 3 joints named by /robot_logger_device/description_list"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("joint_positions: 3 components"), std::string::npos) << run.out;
}

TEST(MatCli, AnalyzeTheIcubWalkWithDefaultOptions) {
  ZMPKIT_SHARED_DATA_OR_SKIP(mat, "icub-diligent/walking.mat");
  const std::string manifest = testing::TestData("matlab/icub_walking.yaml").string();
  const std::string out = testing::FreshTempDir("mat_walk");
  const testing::CliRun run = testing::RunCli("analyze '" + manifest + "' --out '" + out + "'");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("1193 samples at 99.4524 Hz over 11.986 s, 2 feet"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("least margin 31.9 mm (zmp_actual"), std::string::npos) << run.out;
  // The per-foot CoP is a convention here, and the user is told on stderr.
  EXPECT_NE(run.err.find("warning: foot l_sole_fz: 'lfForceZ' logs only the normal force; its CoP is assumed"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("note: time base: 1188 samples"), std::string::npos) << run.err;
  // metrics.json says it too, foot by foot.
  std::ifstream metrics(out + "/metrics.json");
  const std::string json((std::istreambuf_iterator<char>(metrics)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"moment_source\": \"walking.mat: lfForceZ (1188x1, samples_in_rows) (normal force only; assumed: zero "
                      "moment, the CoP at the origin of l_sole_fz)\""),
            std::string::npos)
      << json.substr(0, 2000);
}

TEST(MatCli, AnalyzeTheIcubComSinusoidWithDefaultOptions) {
  ZMPKIT_SHARED_DATA_OR_SKIP(mat, "icub-diligent/com-sinusoid.mat");
  const std::string manifest = testing::TestData("matlab/icub_com_sinusoid.yaml").string();
  const testing::CliRun run = testing::RunCli("analyze '" + manifest + "'");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("2025 samples at 100.532 Hz over 20.133 s, 2 feet"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("outside support polygon:  0.000 s"), std::string::npos) << run.out;
}

TEST(MatCli, ABrokenFileIsBadInput) {
  const testing::CliRun cut = testing::RunCli("info '" + testing::TestData("matlab/yarp_time_back.mat").string() + "'");
  EXPECT_EQ(cut.exit_code, 3) << cut.err;
  EXPECT_NE(cut.err.find("time sample 4 (0.015) is not after sample 3 (0.02)"), std::string::npos) << cut.err;
}

}  // namespace
}  // namespace zmpkit
