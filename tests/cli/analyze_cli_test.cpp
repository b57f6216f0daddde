// End-to-end tests of `zmpkit analyze` as a user runs it.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace zmpkit {
namespace {

using testing::CliRun;
using testing::RunCli;

std::string TempDir(const std::string& name) { return testing::FreshTempDir("analyze_cli_" + name); }

std::string FirstLine(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(AnalyzeCli, WritesEverySeriesEventIntervalAndTheMetricsWithTheirSettings) {
  const std::string dir = TempDir("walk");
  const std::string trial = testing::Samples("trials/walk4-stabilized").string();
  const CliRun run = RunCli("analyze " + trial + " --out " + dir + "/out --json --contact-on 40 --contact-off 20");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* file : {"series.csv", "events.csv", "intervals.csv", "sweep.csv", "metrics.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/out/" + file)) << file;
  }
  const std::string header = FirstLine(dir + "/out/series.csv");
  for (const char* column : {"t [s]", "zmp_eq4.x [m]", "zmp_full.y [m]", "zmp_actual.x [m]", "cop_exact:lfsensor.x [m]",
                             "fz:rfsensor [N]", "contact:lfsensor [1]", "phase", "margin:zmp_actual [m]", "true_cop.x [m]"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column << " not in " << header;
  }
  EXPECT_EQ(FirstLine(dir + "/out/events.csv"), "time [s],sample,foot,event");
  std::ifstream metrics_file(dir + "/out/metrics.json");
  const auto metrics = nlohmann::json::parse(metrics_file);
  // The settings travel with the numbers, the ones given on the command line included.
  EXPECT_EQ(metrics["settings"]["contact"]["on_threshold_N"], 40.0);
  EXPECT_EQ(metrics["settings"]["contact"]["off_threshold_N"], 20.0);
  EXPECT_EQ(metrics["settings"]["motion_lowpass"]["cutoff_hz"], 25.0);  // the default
  EXPECT_TRUE(metrics["settings"]["savitzky_golay"]["window_samples"].is_number_integer());
  EXPECT_GT(metrics["phases"]["steps"].size(), 3u);
  EXPECT_FALSE(metrics["threshold_sweep"]["lfsensor"].empty());
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary["trial"], "walk4-stabilized");
  EXPECT_FALSE(summary["comparisons"].empty());
}

TEST(AnalyzeCli, BadInputUsageAndOutputErrorsHaveTheirExitCodes) {
  const std::string trial = testing::Samples("trials/sway").string();
  const CliRun missing = RunCli("analyze /nonexistent/trial.yaml");
  EXPECT_EQ(missing.exit_code, 3) << missing.err;
  const CliRun above_nyquist = RunCli("analyze " + trial + " --lowpass-hz 70");
  EXPECT_EQ(above_nyquist.exit_code, 2) << above_nyquist.err;
  EXPECT_NE(above_nyquist.err.find("70"), std::string::npos) << above_nyquist.err;
  const std::string dir = TempDir("unwritable");
  std::ofstream(dir + "/file") << "x";
  const CliRun unwritable = RunCli("analyze " + trial + " --out " + dir + "/file/sub");
  EXPECT_EQ(unwritable.exit_code, 4) << unwritable.err;
  EXPECT_NE(unwritable.err.find(dir + "/file/sub"), std::string::npos) << unwritable.err;
  const CliRun unknown = RunCli("analyze " + trial + " --no-such-option");
  EXPECT_EQ(unknown.exit_code, 2);
}

}  // namespace
}  // namespace zmpkit
