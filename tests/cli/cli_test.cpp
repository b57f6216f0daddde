// End-to-end tests of the zmpkit command line: exit codes, help, and `model info` on the bundled
// sample robot, as a user runs them.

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

const std::string kSampleRobot = testing::Samples("robot/zmpbot.wrl").string();

TEST(CliTest, HelpListsTheVerbsAndExitCodes) {
  const CliRun run = RunCli("--help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("model"), std::string::npos);
  EXPECT_NE(run.out.find("Exit codes"), std::string::npos);
  const CliRun info = RunCli("model info --help");
  EXPECT_EQ(info.exit_code, 0);
  EXPECT_NE(info.out.find("--json"), std::string::npos);
  EXPECT_NE(info.out.find("FILE"), std::string::npos);
}

TEST(CliTest, NoArgumentsListsEveryVerbOnALineAndTheExitCodes) {
  const CliRun run = RunCli("");
  EXPECT_EQ(run.exit_code, 2);  // no verb given: a usage error, as documented
  EXPECT_EQ(run.out.find("A subcommand is required"), std::string::npos) << run.out;
  for (const char* verb : {"model info", "info", "export", "simulate", "analyze", "figures", "video", "view", "report"}) {
    // "  VERB  description" on one line of its own.
    const std::string start = std::string("\n  ") + verb + "  ";
    const std::size_t at = run.out.find(start);
    ASSERT_NE(at, std::string::npos) << verb << " not listed in\n" << run.out;
    const std::size_t end = run.out.find('\n', at + 1);
    const std::string line = run.out.substr(at + 1, end - at - 1);
    EXPECT_NE(line.find_first_not_of(' ', 2 + std::string(verb).size()), std::string::npos) << "no description: " << line;
  }
  EXPECT_EQ(run.out.find("\n  model  "), std::string::npos) << "the group is listed by its verbs";
  const std::size_t codes = run.out.find("Exit codes:\n");
  ASSERT_NE(codes, std::string::npos) << run.out;
  for (const char* code : {"  0   success", "  1   ", "  2   usage error", "  3   ", "  4   ", "  5   ", "  6   ",
                           "  70  internal error"}) {
    EXPECT_NE(run.out.find(code, codes), std::string::npos) << code;
  }
}

TEST(CliTest, VersionPrints) {
  const CliRun run = RunCli("--version");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("zmpkit "), std::string::npos);
}

TEST(CliTest, UsageErrorsExitWithTwo) {
  EXPECT_EQ(RunCli("").exit_code, 2);
  EXPECT_EQ(RunCli("frobnicate").exit_code, 2);
  EXPECT_EQ(RunCli("model").exit_code, 2);
  EXPECT_EQ(RunCli("model info").exit_code, 2);
  EXPECT_EQ(RunCli("model info a b").exit_code, 2);
}

TEST(CliTest, UnreadableModelExitsWithThreeAndSaysWhy) {
  const CliRun run = RunCli("model info /nonexistent/robot.wrl");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_NE(run.err.find("/nonexistent/robot.wrl: error: cannot open"), std::string::npos) << run.err;
}

TEST(CliTest, UnknownFormatExitsWithThree) {
  const std::string path = ::testing::TempDir() + "zmpkit_not_a_model.bin";
  std::ofstream(path) << "\x01\x02 garbage";
  const CliRun run = RunCli(path);
  EXPECT_EQ(run.exit_code, 2);  // a path alone is not a verb
  const CliRun info = RunCli("model info " + path);
  EXPECT_EQ(info.exit_code, 3);
  EXPECT_NE(info.err.find(path + ":1:1: error: cannot tell the model format"), std::string::npos) << info.err;
}

TEST(CliTest, ModelInfoDescribesTheSampleRobot) {
  const CliRun run = RunCli("model info " + kSampleRobot);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("total mass"), std::string::npos);
  EXPECT_NE(run.out.find("lfsensor"), std::string::npos);
  EXPECT_NE(run.out.find("soles (2"), std::string::npos);
}

TEST(CliTest, ModelInfoReadsChoreonoidSr1Body) {
  ZMPKIT_SHARED_DATA_OR_SKIP(body, "choreonoid-sr1/SR1.body");
  const CliRun run = RunCli("model info --json " + body.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info["format"], "choreonoid-body");
  EXPECT_EQ(info["dof"], 29);
  EXPECT_NEAR(info["total_mass"].get<double>(), 130.8, 1e-9);
  EXPECT_EQ(info["soles"].size(), 2u);
  EXPECT_EQ(info["joints"][0]["name"], "RLEG_HIP_R");  // jointId 0
}

TEST(CliTest, ModelInfoJsonIsConsistent) {
  const CliRun run = RunCli("model info --json " + kSampleRobot);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info["format"], "vrml");
  EXPECT_EQ(info["dof"], 12);
  EXPECT_EQ(info["joints"].size(), 12u);
  EXPECT_TRUE(info["floating_base"].get<bool>());
  double mass = 0;
  for (const auto& link : info["links"]) mass += link["mass"].get<double>();
  EXPECT_NEAR(info["total_mass"].get<double>(), mass, 1e-9);
  for (std::size_t i = 0; i < info["joints"].size(); ++i) EXPECT_EQ(info["joints"][i]["index"], i);
  EXPECT_EQ(info["sensors"].size(), 2u);
  ASSERT_EQ(info["soles"].size(), 2u);
  EXPECT_EQ(info["soles"][0]["polygon"].size(), 4u);
  // The CoM at the zero configuration stands over the feet, between them.
  EXPECT_NEAR(info["com_at_zero_configuration"][1].get<double>(), 0.0, 1e-3);
}

}  // namespace
}  // namespace zmpkit
