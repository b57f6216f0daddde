// The model corpus: every robot model in ../shared/data, written by other tools in five formats,
// loads, with a total mass equal to the sum of the masses its file states (summed here from the
// file's text, independently of the loaders), and `zmpkit model info --json` lists what the loader
// ignored or repaired.

#include <filesystem>
#include <fstream>
#include <cctype>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"
#include "zmpkit/model/loader.h"

namespace zmpkit {
namespace {

struct CorpusModel {
  std::string relative;   ///< under ../shared/data
  std::string mass_regex;  ///< one capture group: a mass as the file writes it
  int expected_masses;     ///< how many masses the file states (guards the regex itself)
};

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The sum of every mass the file states, and how many there are.
std::pair<double, int> StatedMasses(const std::string& text, const std::string& pattern) {
  const std::regex mass(pattern);
  double sum = 0.0;
  int count = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), mass); it != std::sregex_iterator(); ++it) {
    sum += std::stod((*it)[1].str());
    ++count;
  }
  return {sum, count};
}

std::string Diagnostics(const CollectingSink& sink) {
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += Format(d) + "\n";
  return text;
}

class ModelCorpusTest : public ::testing::TestWithParam<CorpusModel> {};

TEST_P(ModelCorpusTest, LoadsWithTheFilesMassSum) {
  const CorpusModel& entry = GetParam();
  ZMPKIT_SHARED_DATA_OR_SKIP(path, entry.relative);
  const auto [stated_mass, stated_count] = StatedMasses(ReadText(path), entry.mass_regex);
  ASSERT_EQ(stated_count, entry.expected_masses) << "the test's mass pattern no longer matches " << path;

  CollectingSink sink;
  const std::optional<RobotModel> model = LoadRobotModel(path, {}, sink);
  ASSERT_TRUE(model.has_value()) << Diagnostics(sink);
  EXPECT_EQ(sink.error_count(), 0u) << Diagnostics(sink);
  EXPECT_EQ(CheckModelInvariants(*model), "");
  EXPECT_NEAR(model->TotalMass(), stated_mass, 1e-9 * stated_mass) << path;
  EXPECT_GT(model->nq(), 0);
}

TEST_P(ModelCorpusTest, ModelInfoJsonListsWhatWasIgnored) {
  const CorpusModel& entry = GetParam();
  ZMPKIT_SHARED_DATA_OR_SKIP(path, entry.relative);
  const ::zmpkit::testing::CliRun result = ::zmpkit::testing::RunCli("model info '" + path.string() + "' --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json info = nlohmann::json::parse(result.out);
  ASSERT_TRUE(info.contains("ignored")) << result.out;
  ASSERT_TRUE(info["ignored"].is_array());
  // Each entry says what, where, and why; the same notes reach stderr.
  for (const nlohmann::json& item : info["ignored"]) {
    EXPECT_TRUE(item.contains("message")) << item.dump();
    EXPECT_TRUE(item.contains("line")) << item.dump();
  }
  const auto [stated_mass, stated_count] = StatedMasses(ReadText(path), entry.mass_regex);
  (void)stated_count;
  EXPECT_NEAR(info["total_mass"].get<double>(), stated_mass, 1e-9 * stated_mass);
}

INSTANTIATE_TEST_SUITE_P(
    SharedData, ModelCorpusTest,
    ::testing::Values(
        CorpusModel{"openhrp3-samplerobot/sample1.wrl", R"((?:^|\n)\s*mass\s+([-0-9.eE+]+))", 30},
        CorpusModel{"jvrc1/jvrc1.urdf", R"re(<mass\s+value="([^"]+)")re", 45},
        CorpusModel{"icub-diligent/model.urdf", R"re(<mass\s+value="([^"]+)")re", 39},
        CorpusModel{"eurobench-reemc/model/reemc.lua", R"(mass\s*=\s*([-0-9.eE+]+))", 103},
        CorpusModel{"choreonoid-sr1/SR1.body", R"((?:^|\n)\s*mass:\s*([-0-9.eE+]+))", 30}),
    [](const ::testing::TestParamInfo<CorpusModel>& param) {
      std::string name = std::filesystem::path(param.param.relative).parent_path().string();
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

}  // namespace
}  // namespace zmpkit
