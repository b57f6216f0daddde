// End-to-end tests of trials that move: a sample trial copied away from its robot says where it
// looked for the model and takes --model; the samples folder copied whole keeps working; a trial
// exported --with-model analyses wherever its folder goes.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace zmpkit {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::RunCli;

std::string TempDir(const std::string& name) { return testing::FreshTempDir("travel_cli_" + name); }

// One trial's own files (manifest and CSV), copied into `to`, without the robot beside it.
void CopyTrialFiles(const std::string& trial, const fs::path& to) {
  fs::create_directories(to);
  for (const char* file : {"trial.yaml", "trial.csv"}) fs::copy_file(testing::Samples("trials/" + trial) / file, to / file);
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The summary's lines up to the last (which names where the outputs went).
std::string SummaryWithoutLastLine(const std::string& out) {
  const std::size_t last = out.rfind('\n', out.size() - 2);
  return out.substr(0, last == std::string::npos ? 0 : last);
}

TEST(TrialTravelCli, ACopiedTrialSaysWhereItLookedForTheModelAndTakesModel) {
  const fs::path dir = TempDir("copied");
  CopyTrialFiles("walk4-stabilized", dir / "here");
  const CliRun run = RunCli("analyze " + (dir / "here").string());
  EXPECT_EQ(run.exit_code, 3) << run.err;
  // The manifest's line, the path as written, the place it looked, and the way out.
  EXPECT_NE(run.err.find((dir / "here/trial.yaml").string() + ":5:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("robot model \"../../robot/zmpbot.wrl\" not found"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("looked at " + (dir.parent_path() / "robot/zmpbot.wrl").string()), std::string::npos) << run.err;
  EXPECT_NE(run.err.find((dir / "here").string()), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--model"), std::string::npos) << run.err;

  const std::string model = testing::Samples("robot/zmpbot.wrl").string();
  const CliRun overridden = RunCli("analyze " + (dir / "here").string() + " --model " + model);
  EXPECT_EQ(overridden.exit_code, 0) << overridden.err;
  const CliRun original = RunCli("analyze " + testing::Samples("trials/walk4-stabilized").string());
  ASSERT_EQ(original.exit_code, 0) << original.err;
  EXPECT_EQ(SummaryWithoutLastLine(overridden.out), SummaryWithoutLastLine(original.out));
  // Every verb that reads a trial takes --model the same way.
  EXPECT_EQ(RunCli("info " + (dir / "here").string() + " --model " + model).exit_code, 0);
  EXPECT_EQ(RunCli("info " + (dir / "here").string()).exit_code, 3);
}

TEST(TrialTravelCli, TheSamplesFolderCopiedWholeStillAnalyses) {
  const fs::path dir = TempDir("samples");
  fs::copy(testing::Samples(""), dir / "samples", fs::copy_options::recursive);
  for (const char* trial : {"walk4-stabilized", "sway"}) {
    const CliRun run = RunCli("analyze " + (dir / "samples/trials" / trial).string());
    EXPECT_EQ(run.exit_code, 0) << trial << ": " << run.err;
  }
}

TEST(TrialTravelCli, ATrialExportedWithItsModelAnalysesWhereverItsFolderGoes) {
  const fs::path dir = TempDir("export");
  const std::string trial = testing::Samples("trials/walk4-stabilized").string();
  const CliRun exported = RunCli("export " + trial + " --out " + (dir / "exported").string() + " --with-model");
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "exported/model/robot/zmpbot.wrl"));
  // The manifest names the copy, relative to itself.
  EXPECT_NE(ReadFile(dir / "exported/trial.yaml").find("robot: model/robot/zmpbot.wrl\n"), std::string::npos);
  // Moved somewhere the sample robot is not relative to it, it still analyses, to the same numbers.
  fs::create_directories(dir / "far/away");
  fs::rename(dir / "exported", dir / "far/away/moved");
  const CliRun moved = RunCli("analyze " + (dir / "far/away/moved").string());
  ASSERT_EQ(moved.exit_code, 0) << moved.err;
  const CliRun original = RunCli("analyze " + trial);
  ASSERT_EQ(original.exit_code, 0) << original.err;
  EXPECT_EQ(SummaryWithoutLastLine(moved.out).substr(moved.out.find('\n')),
            SummaryWithoutLastLine(original.out).substr(original.out.find('\n')));

  // Without --with-model the manifest points back at the robot where it was: a move breaks it.
  const CliRun plain = RunCli("export " + trial + " --out " + (dir / "plain").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_FALSE(fs::exists(dir / "plain/model"));
}

TEST(TrialTravelCli, WithModelNeedsAModel) {
  const fs::path dir = TempDir("no_model");
  std::ofstream(dir / "w.pos") << "0.0 0.1\n0.002 0.2\n0.004 0.3\n";
  const CliRun run = RunCli("export " + (dir / "w.pos").string() + " --out " + (dir / "out").string() + " --with-model");
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.err.find("no robot model to copy"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace zmpkit
