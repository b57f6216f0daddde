// End-to-end tests of `zmpkit analyze` as a user runs it.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The value part of the summary line with this label ("  label:   value"); empty when absent.
std::string Labelled(const std::vector<std::string>& lines, const std::string& label) {
  for (const std::string& line : lines) {
    if (line.rfind("  " + label + ":", 0) == 0) return line.substr(line.find_first_not_of(' ', label.size() + 3));
  }
  return {};
}

const nlohmann::json& OverallComparison(const nlohmann::json& metrics, const std::string& a, const std::string& b) {
  for (const auto& c : metrics["comparisons"]) {
    if (c["a"] == a && c["b"] == b && c["scope"] == "all") return c;
  }
  ADD_FAILURE() << a << " vs " << b << " not in metrics.json";
  static const nlohmann::json none;
  return none;
}

// "RMS 1.23 mm, max 4.56 mm (...)" against metrics.json's planar RMS and max in metres, to the
// printed precision.
void ExpectDistanceLine(const std::string& value, const nlohmann::json& comparison) {
  double rms_mm = -1, max_mm = -1;
  ASSERT_EQ(std::sscanf(value.c_str(), "RMS %lf mm, max %lf mm", &rms_mm, &max_mm), 2) << value;
  EXPECT_NEAR(rms_mm, comparison["planar"]["rms"].get<double>() * 1e3, 0.0051) << value;
  EXPECT_NEAR(max_mm, comparison["planar"]["max_abs"].get<double>() * 1e3, 0.0051) << value;
  EXPECT_NE(value.find(std::to_string(comparison["planar"]["samples"].get<std::size_t>()) + " samples"),
            std::string::npos) << value;
}

TEST(AnalyzeCli, PrintsTheNumbersThatMatterFirstEachOnALabelledLineAsMetricsJsonHasThem) {
  const std::string dir = TempDir("summary");
  const std::string trial = testing::Samples("trials/walk4-stabilized").string();
  const CliRun run = RunCli("analyze " + trial + " --out " + dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream metrics_file(dir + "/metrics.json");
  const auto metrics = nlohmann::json::parse(metrics_file);
  const std::vector<std::string> lines = Lines(run.out);
  ASSERT_GE(lines.size(), 7u) << run.out;
  EXPECT_EQ(lines[0].rfind("walk4-stabilized: ", 0), 0u) << lines[0];
  // The five labelled lines, in this order, right after the trial's line.
  const std::vector<std::string> labels = {"actual ZMP vs truth", "reference ZMP vs actual", "outside support polygon",
                                           "masked", "checks failed"};
  for (std::size_t i = 0; i < labels.size(); ++i) EXPECT_EQ(lines[i + 1].rfind("  " + labels[i] + ":", 0), 0u) << lines[i + 1];

  ExpectDistanceLine(Labelled(lines, "actual ZMP vs truth"), OverallComparison(metrics, "zmp_actual", "true_cop"));
  ExpectDistanceLine(Labelled(lines, "reference ZMP vs actual"), OverallComparison(metrics, "zmp_full", "zmp_actual"));

  double outside_s = -1, duration_s = -1, least_mm = 0;
  const std::string support = Labelled(lines, "outside support polygon");
  ASSERT_EQ(std::sscanf(support.c_str(), "%lf s of %lf s; least margin %lf mm", &outside_s, &duration_s, &least_mm), 3)
      << support;
  EXPECT_NEAR(outside_s, metrics["margins"]["zmp_actual"]["outside_time_s"].get<double>(), 0.00051);
  EXPECT_NEAR(duration_s, metrics["duration_s"].get<double>(), 0.00051);
  EXPECT_NEAR(least_mm, metrics["margins"]["zmp_actual"]["min_margin_m"].get<double>() * 1e3, 0.051);

  const std::string masked = Labelled(lines, "masked");
  double actual_s = -1, actual_percent = -1, full_s = -1, full_percent = -1;
  ASSERT_EQ(std::sscanf(masked.c_str(), "zmp_actual %lf s (%lf %%), zmp_full %lf s (%lf %%) undefined", &actual_s,
                        &actual_percent, &full_s, &full_percent), 4) << masked;
  const double dt = metrics["settings"]["dt_s"].get<double>();
  const double samples = metrics["samples"].get<double>();
  const auto& undefined = metrics["counts"]["undefined_samples_per_series"];
  EXPECT_NEAR(actual_s, undefined["zmp_actual"].get<double>() * dt, 0.00051);
  EXPECT_NEAR(full_s, undefined["zmp_full"].get<double>() * dt, 0.00051);
  EXPECT_NEAR(actual_percent, 100.0 * undefined["zmp_actual"].get<double>() / samples, 0.051);

  std::string failed;
  for (const auto& check : metrics["sanity"]) {
    if (!check["passed"].get<bool>()) failed += (failed.empty() ? "" : ", ") + check["name"].get<std::string>();
  }
  const std::string checks = Labelled(lines, "checks failed");
  if (failed.empty()) {
    EXPECT_EQ(checks, "none (" + std::to_string(metrics["sanity"].size()) + " passed)");
  } else {
    EXPECT_EQ(checks.rfind(failed.substr(0, failed.find(',')), 0), 0u) << checks;
  }
  // The full table only with --verbose; the last line says where everything is.
  EXPECT_EQ(run.out.find("check vertical_force_balance"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("zmp_eq5"), std::string::npos) << run.out;
  EXPECT_NE(lines.back().find("--verbose"), std::string::npos) << lines.back();
  EXPECT_NE(lines.back().find(dir + "/metrics.json"), std::string::npos) << lines.back();

  // Without --out the same block comes first.
  const CliRun bare = RunCli("analyze " + trial);
  ASSERT_EQ(bare.exit_code, 0) << bare.err;
  const std::vector<std::string> bare_lines = Lines(bare.out);
  ASSERT_EQ(bare_lines.size(), lines.size());
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) EXPECT_EQ(bare_lines[i], lines[i]);
}

TEST(AnalyzeCli, VerboseAddsEveryComparisonAndCheckAfterTheSummary) {
  const std::string trial = testing::Samples("trials/walk4-stabilized").string();
  const CliRun run = RunCli("analyze " + trial + " --verbose");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::size_t summary_end = run.out.find("  checks failed:");
  ASSERT_NE(summary_end, std::string::npos) << run.out;
  for (const char* row : {"zmp_eq4                vs zmp_actual       RMS", "zmp_eq5                vs zmp_actual",
                          "zmp_eq6                vs true_cop", "check vertical_force_balance"}) {
    const std::size_t at = run.out.find(row);
    EXPECT_NE(at, std::string::npos) << row << " not in\n" << run.out;
    EXPECT_GT(at, summary_end) << row;
  }
  EXPECT_EQ(run.out.find("--verbose"), std::string::npos) << run.out;  // no hint to ask for what is shown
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
  for (const char* height : {"tall", "-0.3", "0", "0.5m"}) {
    const CliRun bad_height = RunCli("analyze " + trial + " --dcm-height " + height);
    EXPECT_EQ(bad_height.exit_code, 2) << height << ": " << bad_height.err;
    EXPECT_NE(bad_height.err.find("--dcm-height"), std::string::npos) << bad_height.err;
  }
}

TEST(AnalyzeCli, TheCapturePointsHeightAndTheXcomsLengthTravelWithTheNumbers) {
  const std::string trial = testing::Samples("trials/walk4-stabilized").string();
  const std::string dir = TempDir("balance");
  ASSERT_EQ(RunCli("analyze " + trial + " --out " + dir + "/auto").exit_code, 0);
  const CliRun given = RunCli("analyze " + trial + " --out " + dir + "/given --dcm-height 0.5 --xcom-length 0.8");
  ASSERT_EQ(given.exit_code, 0) << given.err;
  const std::string header = FirstLine(dir + "/auto/series.csv");
  for (const char* column : {"dcm.x [m]", "dcm_raw.y [m]", "xcom.x [m]", "cmp.y [m]", "cmp_actual.x [m]", "margin:dcm [m]",
                             "margin:xcom [m]", "margin:cmp_actual [m]", "com_vel.z [m/s]", "dcm_omega [1/s]",
                             "dcm_time_to_boundary [s]"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column << " not in " << header;
  }
  std::ifstream auto_file(dir + "/auto/metrics.json"), given_file(dir + "/given/metrics.json");
  const auto automatic = nlohmann::json::parse(auto_file), constant = nlohmann::json::parse(given_file);
  EXPECT_EQ(automatic["settings"]["balance"]["dcm_height"], "auto");
  EXPECT_EQ(constant["settings"]["balance"]["dcm_height"], 0.5);
  EXPECT_EQ(constant["settings"]["balance"]["dcm_height_source"], "given");
  EXPECT_EQ(constant["settings"]["balance"]["xcom_length_m"], 0.8);
  EXPECT_GT(automatic["settings"]["balance"]["xcom_length_m"].get<double>(), 0.5);  // zmpbot's CoM, ~0.54 m
  EXPECT_EQ(automatic["balance"]["steps"].size(), automatic["phases"]["steps"].size());
  EXPECT_TRUE(automatic["balance"]["margins"]["dcm"]["single_left"]["min_margin_m"].is_number());
  EXPECT_TRUE(automatic["margins"]["xcom"]["min_margin_m"].is_number());
  EXPECT_EQ(automatic["counts"]["undefined_samples_per_series"]["dcm"], 0);
}

}  // namespace
}  // namespace zmpkit
