// `zmpkit info` on the rosbag2 sample MCAP bags, end to end: each topic's type, count and rate as
// the bags' metadata gives them, decodability, and the JSON form.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace zmpkit {
namespace {

TEST(BagInfoCli, TalkerListsEveryTopicWithCountAndRate) {
  ZMPKIT_SHARED_DATA_OR_SKIP(file, "rosbag2-samples/mcap/talker/talker.mcap");
  const auto run = testing::RunCli("info " + file.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("20 messages, 3 topics"), std::string::npos) << run.out;
  // metadata.yaml: /topic 10 messages, one every 0.5 s -> 9 intervals over 4.531 s = 1.986 Hz.
  EXPECT_NE(run.out.find("/topic [std_msgs/msg/String]: 10 messages, 1.986 Hz"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("/rosout [rcl_interfaces/msg/Log]: 10 messages"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("/parameter_events [rcl_interfaces/msg/ParameterEvent]: 0 messages, no rate"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("not mapped"), std::string::npos) << run.out;
}

TEST(BagInfoCli, JsonOfTheCdrTestBag) {
  ZMPKIT_SHARED_DATA_OR_SKIP(file, "rosbag2-samples/mcap/cdr_test/cdr_test_0.mcap");
  const auto run = testing::RunCli("info --json " + file.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["messages"], 7);
  ASSERT_EQ(json["topics"].size(), 2u);
  const auto& arrays = json["topics"][0];
  EXPECT_EQ(arrays["topic"], "/array_topic");
  EXPECT_EQ(arrays["messages"], 4);
  EXPECT_EQ(arrays["decodes"], true);
  // test_msgs/Arrays: 13 builtin arrays of 3 + 3 BasicTypes x 13 + 3 Defaults x 13 + 13 default arrays of 3 + alignment_check
  EXPECT_EQ(arrays["numeric_fields"], 13 * 3 + 3 * 13 + 3 * 13 + 13 * 3 + 1);
  EXPECT_TRUE(arrays["mapped_to"].is_null());
  const auto& basic = json["topics"][1];
  EXPECT_EQ(basic["topic"], "/test_topic");
  EXPECT_EQ(basic["numeric_fields"], 13);
}

TEST(BagInfoCli, MultiFileBagFolderAndADamagedFile) {
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "rosbag2-samples/mcap/wbag");
  const auto run = testing::RunCli("info " + folder.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("5 files"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("6074 messages, 8 topics"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("AAA [std_msgs/msg/String]: 804 messages"), std::string::npos) << run.out;
  // The conformance file's schema encoding "c" is not ROS: listed, with why it does not decode.
  ZMPKIT_SHARED_DATA_OR_SKIP(ten, "mcap-conformance/TenMessages/TenMessages.mcap");
  const auto other = testing::RunCli("info " + ten.string());
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_NE(other.out.find("2 out of log-time order"), std::string::npos) << other.out;
  EXPECT_NE(other.out.find("does not decode: definitions in \"c\" are not decoded"), std::string::npos) << other.out;
}

}  // namespace
}  // namespace zmpkit
