// zmpkit info, analyze, export and figures on a real Eurobench trial folder, as a user runs them:
// the folder named, nothing else (robot.yaml found beside the trial).

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace zmpkit {
namespace {

using testing::CliRun;
using testing::RunCli;

TEST(EurobenchCli, InfoAnalyzeExportFiguresOnTheFolder) {
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "eurobench-reemc/12_fall_mid");
  const CliRun info = RunCli("info " + folder.string());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("(format eurobench)"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("foot ftl (left"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("wrench frame world_at_sensor"), std::string::npos) << info.out;
  // robot.yaml supplies the soles: the Lua model's own lack of them is no news to the user.
  EXPECT_EQ(info.err.find("the model has no soles"), std::string::npos) << info.err;

  const std::string out = testing::FreshTempDir("eurobench_cli");
  const CliRun analyze = RunCli("analyze " + folder.string() + " --out " + out + "/analysis --json");
  ASSERT_EQ(analyze.exit_code, 0) << analyze.err;
  const nlohmann::json summary = nlohmann::json::parse(analyze.out);
  EXPECT_FALSE(summary.empty());
  EXPECT_TRUE(std::filesystem::exists(out + "/analysis/metrics.json"));

  // zmpkit's export carries robot.yaml's feet and soles in its manifest (ExportedWithItsModel... reads it back).
  const CliRun exported = RunCli("export " + folder.string() + " --out " + out + "/export");
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  std::ifstream in(out + "/export/trial.yaml");
  const std::string manifest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(manifest.find("name: ftl"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("name: sole_r"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("world_at_sensor"), std::string::npos) << manifest;

  const CliRun figures = RunCli("figures " + folder.string() + " --out " + out + "/figures --formats svg --fig1-time 1");
  EXPECT_EQ(figures.exit_code, 0) << figures.err;
}

// The exported folder travels: with --with-model it holds the Lua model, and its manifest the feet and
// soles robot.yaml gave and the logged rates; analysed from there it gives the folder's numbers. (The
// bundle's check compares the copied file with the original file, not with the trial's model, which
// robot.yaml's soles were added to.)
TEST(EurobenchCli, ExportedWithItsModelAnalysesAsTheFolder) {
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "eurobench-reemc/12_fall_mid");
  const std::string out = testing::FreshTempDir("eurobench_cli_travel");
  const CliRun exported = RunCli("export " + folder.string() + " --with-model --out " + out + "/export");
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/export/model/model/reemc.lua")) << exported.out;

  const CliRun original = RunCli("analyze " + folder.string() + " --out " + out + "/a");
  const CliRun travelled = RunCli("analyze " + out + "/export --out " + out + "/b");
  ASSERT_EQ(original.exit_code, 0) << original.err;
  ASSERT_EQ(travelled.exit_code, 0) << travelled.err;
  const auto metrics = [](const std::string& dir) {
    std::ifstream in(dir + "/metrics.json");
    return nlohmann::json::parse(in);
  };
  const nlohmann::json a = metrics(out + "/a"), b = metrics(out + "/b");
  // The CSV carries every value to the round trip (shortest doubles): the margins are the folder's.
  ASSERT_TRUE(a.contains("margins")) << a.dump().substr(0, 400);
  EXPECT_EQ(a["margins"].dump(), b["margins"].dump());
}

TEST(EurobenchCli, AMissingFtFileExitsThreeNamingIt) {
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "eurobench-reemc/16_1");
  const std::string dir = testing::FreshTempDir("eurobench_cli_missing");
  for (const char* file : {"pos.csv", "ftl.csv"}) {
    std::filesystem::create_symlink(std::filesystem::absolute(folder / file), std::filesystem::path(dir) / file);
  }
  const CliRun run = RunCli("info " + dir + " --format eurobench");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_NE(run.err.find("ftr.csv: error: missing"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace zmpkit
