// End-to-end tests of `zmpkit info` and `zmpkit export` as a user runs them.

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

std::string TempDir(const std::string& name) { return testing::FreshTempDir("io_cli_" + name); }

TEST(IoCli, InfoSummarizesEachFileAndJsonParses) {
  const std::string dir = TempDir("info");
  std::ofstream(dir + "/w.pos") << "0.0 0.1 \n0.002 0.2 \n0.002 0.3 \n0.004 nan \n";
  const CliRun text = RunCli("info " + dir + "/w.pos");
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("rows read 4, kept 3, dropped 1"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("dropped duplicate stamp: 1"), std::string::npos) << text.out;
  EXPECT_NE(text.err.find("w.pos:3: warning"), std::string::npos) << text.err;
  // Per channel, as the JSON has it: 1 of the 3 kept values is NaN.
  EXPECT_NE(text.out.find("  joint_positions: 1 component, 1 of 3 values masked"), std::string::npos) << text.out;
  const CliRun json = RunCli("info " + dir + "/w.pos --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["format"], "hrpsys_seqplay");
  EXPECT_EQ(j["files"][0]["rows_kept"], 3);
  EXPECT_EQ(j["files"][0]["values_masked"], 1);
  EXPECT_EQ(j["files"][0]["rows_dropped"]["duplicate stamp"], 1);
  ASSERT_EQ(j["channels"].size(), 1u);
  EXPECT_EQ(j["channels"][0]["masked"], 1);
}

TEST(IoCli, BadInputExitsThreeAndNamesTheLine) {
  const std::string dir = TempDir("bad");
  std::ofstream(dir + "/w.pos") << "0.0 0.1 0.2 \n0.002 0.2 \n";
  const CliRun run = RunCli("info " + dir + "/w.pos");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_NE(run.err.find("w.pos:2: error: 2 cells, expected 3"), std::string::npos) << run.err;
  EXPECT_EQ(RunCli("info /nonexistent/trial").exit_code, 3);
  EXPECT_EQ(RunCli("info " + dir + "/w.pos --format nope").exit_code, 3);
}

TEST(IoCli, ExportThenInfoGivesTheSameTrial) {
  ZMPKIT_SHARED_DATA_OR_SKIP(pos, "hrpsys-samplerobot-walk/samplerobot-gopos000.pos");
  const std::string out = TempDir("export");
  const CliRun exported = RunCli("export " + pos.string() + " --out " + out);
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  const auto a = nlohmann::json::parse(RunCli("info " + pos.string() + " --json").out);
  const CliRun again = RunCli("info " + out + " --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const auto b = nlohmann::json::parse(again.out);
  EXPECT_EQ(b["format"], "zmpkit_csv");
  EXPECT_EQ(a["samples"], b["samples"]);
  EXPECT_EQ(a["channels"], b["channels"]);
  EXPECT_EQ(RunCli("export " + pos.string() + " --out /proc/zmpkit_cannot_write").exit_code, 4);
}

TEST(IoCli, InfoShowsWhatTheTrialResolved) {
  const std::string trial = testing::Samples("trials/walk4-stabilized").string();
  const CliRun text = RunCli("info " + trial);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("resolved with the model 'zmpbot'"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  foot lfsensor (left, from the sensor name 'lfsensor'): sensor on link LLEG_ANKLE_R, "
                          "p [0.0000, 0.0000, -0.0600] m, rpy [0.0000, 0.0000, 0.0000] rad; sole left; wrench frame lfsensor"),
            std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  sole right on link RLEG_ANKLE_R: p [0.0200, 0.0000, -0.1000] m"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("  ZMP plane z = 0.0000 m; soles at q = 0 (default base pose): left "), std::string::npos) << text.out;
  const CliRun json = RunCli("info " + trial + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j["resolved"]["feet"].size(), 2u);
  EXPECT_EQ(j["resolved"]["feet"][1]["sensor"], "rfsensor");
  EXPECT_EQ(j["resolved"]["feet"][1]["side"], "right");
  EXPECT_EQ(j["resolved"]["feet"][1]["side_guessed"], false);
  EXPECT_EQ(j["resolved"]["soles"][0]["polygon_m"].size(), 4u);
  EXPECT_TRUE(j["missing_joints"].empty());
}

TEST(IoCli, MissingJointsAreListedAndHeldWithTheOption) {
  const std::string dir = TempDir("missing");
  std::ofstream(dir + "/a.csv") << "t,LLEG_HIP_Y,EXTRA\n0,0,1\n0.01,0,1\n";
  std::ofstream(dir + "/trial.yaml") << "zmpkit_trial: 1\nrobot: " << testing::Samples("robot/zmpbot.wrl").string()
                                     << "\nsettings: {fixed_base: true}\nfiles:\n  - path: a.csv\n    time: t\n"
                                        "    channels:\n      - {role: joint_positions, columns: 2-3}\n";
  const CliRun listed = RunCli("info " + dir);
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_NE(listed.out.find("model joints not in the log (11): LLEG_HIP_R, "), std::string::npos) << listed.out;
  EXPECT_NE(listed.out.find("logged joints the model does not have (1): EXTRA"), std::string::npos) << listed.out;
  EXPECT_EQ(RunCli("analyze " + dir).exit_code, 3);
  const CliRun held = RunCli("info " + dir + " --missing-joints zero");
  ASSERT_EQ(held.exit_code, 0) << held.err;
  EXPECT_NE(held.err.find("11 of the model's joints are not in the log and are held fixed: LLEG_HIP_R = 0"),
            std::string::npos) << held.err;
  EXPECT_NE(RunCli("info " + dir + " --missing-joints maybe").exit_code, 0);
}

}  // namespace
}  // namespace zmpkit
