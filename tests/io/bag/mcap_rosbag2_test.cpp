// The MCAP files rosbag2 itself wrote (../shared/data/rosbag2-samples/mcap): libmcap's uncompressed
// chunk (cdr_test), the Go writer's zstd chunks (talker, the 5-file wbag). Topics, types,
// encodings, message counts and the time span must be what each bag's own metadata.yaml says.

#include <algorithm>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "io/bag/mcap_bag.h"
#include "support/diagnostics_text.h"
#include "support/test_paths.h"

namespace zmpkit::bag {
namespace {

namespace fs = std::filesystem;

struct TopicFacts {
  std::string type, encoding;
  std::uint64_t count{0};
};

struct BagFacts {
  std::map<std::string, TopicFacts> topics;
  std::uint64_t messages{0}, start{~0ull}, end{0};
};

// What the bag's metadata.yaml says (rosbag2_bagfile_information).
BagFacts FromMetadata(const fs::path& folder) {
  const YAML::Node info = YAML::LoadFile((folder / "metadata.yaml").string())["rosbag2_bagfile_information"];
  BagFacts facts;
  for (const YAML::Node& entry : info["topics_with_message_count"]) {
    const YAML::Node topic = entry["topic_metadata"];
    facts.topics[topic["name"].as<std::string>()] = {topic["type"].as<std::string>(),
                                                     topic["serialization_format"].as<std::string>(),
                                                     entry["message_count"].as<std::uint64_t>()};
  }
  facts.messages = info["message_count"].as<std::uint64_t>();
  facts.start = info["starting_time"]["nanoseconds_since_epoch"].as<std::uint64_t>();
  facts.end = facts.start + info["duration"]["nanoseconds"].as<std::uint64_t>();
  return facts;
}

// What zmpkit reads from the bag's .mcap files.
BagFacts FromFiles(const fs::path& folder, McapBagOptions::Strategy strategy, CollectingSink& sink) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".mcap") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  BagFacts facts;
  facts.topics.clear();
  for (const fs::path& file : files) {
    McapBagOptions options;
    options.strategy = strategy;
    auto bag = OpenMcapBag(file, options, sink);
    if (!bag) return facts;
    std::map<std::string, std::uint64_t> counted;
    const bool ok = bag->ReadMessages(
        [&](const BagMessage& m) {
          const BagTopic& topic = bag->topics()[m.topic];
          TopicFacts& t = facts.topics[topic.name];
          t.type = topic.type, t.encoding = topic.message_encoding;
          ++t.count, ++facts.messages, ++counted[topic.name];
          EXPECT_EQ(m.log_time_ns, m.publish_time_ns);  // rosbag2 writes both the same (the folder's README)
          facts.start = std::min(facts.start, m.log_time_ns);
          facts.end = std::max(facts.end, m.log_time_ns);
          return true;
        },
        sink);
    EXPECT_TRUE(ok) << testing::AllDiagnostics(sink);
    for (const BagTopic& topic : bag->topics()) {
      EXPECT_EQ(topic.schema_encoding, "ros2msg") << topic.name;
      EXPECT_FALSE(topic.definition.empty()) << topic.name;
      if (topic.indexed_message_count) {
        EXPECT_EQ(*topic.indexed_message_count, counted[topic.name]) << file << " " << topic.name;
      }
    }
  }
  return facts;
}

void ExpectSameTopics(const BagFacts& read, const BagFacts& metadata) {
  EXPECT_EQ(read.messages, metadata.messages);
  for (const auto& [name, facts] : metadata.topics) {
    if (facts.count == 0) continue;  // talker's /parameter_events: a channel without messages
    ASSERT_TRUE(read.topics.count(name)) << name;
    EXPECT_EQ(read.topics.at(name).type, facts.type) << name;
    EXPECT_EQ(read.topics.at(name).encoding, facts.encoding) << name;
    EXPECT_EQ(read.topics.at(name).count, facts.count) << name;
  }
}

TEST(McapRosbag2, CdrTestBagMatchesItsMetadata) {
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "rosbag2-samples/mcap/cdr_test");
  const BagFacts metadata = FromMetadata(folder);
  for (auto strategy : {McapBagOptions::Strategy::kScan, McapBagOptions::Strategy::kChunkIndex}) {
    CollectingSink sink;
    const BagFacts read = FromFiles(folder, strategy, sink);
    EXPECT_EQ(sink.diagnostics().size(), 0u) << testing::AllDiagnostics(sink);
    ExpectSameTopics(read, metadata);
    EXPECT_EQ(read.start, metadata.start);
    EXPECT_EQ(read.end, metadata.end);
  }
}

TEST(McapRosbag2, TalkerBagWithZstdChunksMatchesItsMetadata) {
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "rosbag2-samples/mcap/talker");
  CollectingSink sink;
  auto bag = OpenMcapBag(folder / "talker.mcap", {}, sink);
  ASSERT_TRUE(bag) << testing::AllDiagnostics(sink);
  EXPECT_EQ(bag->topics().size(), 3u) << "the summary lists /topic, /rosout and /parameter_events up front";
  const BagFacts metadata = FromMetadata(folder);
  const BagFacts read = FromFiles(folder, McapBagOptions::Strategy::kScan, sink);
  EXPECT_EQ(sink.diagnostics().size(), 0u) << testing::AllDiagnostics(sink);
  ExpectSameTopics(read, metadata);
  EXPECT_EQ(read.start, metadata.start);
  EXPECT_EQ(read.end, metadata.end);
}

TEST(McapRosbag2, FiveFileWbagMatchesItsMetadataCounts) {
  ZMPKIT_SHARED_DATA_OR_SKIP(folder, "rosbag2-samples/mcap/wbag");
  // The metadata's times match no file (the folder's README), so only topics and counts are compared.
  for (auto strategy : {McapBagOptions::Strategy::kScan, McapBagOptions::Strategy::kChunkIndex}) {
    CollectingSink sink;
    const BagFacts read = FromFiles(folder, strategy, sink);
    EXPECT_EQ(sink.diagnostics().size(), 0u) << testing::AllDiagnostics(sink);
    ExpectSameTopics(read, FromMetadata(folder));
    EXPECT_EQ(read.messages, 6074u);
    EXPECT_EQ(read.start, 1000u);
    EXPECT_EQ(read.end, 2998u);
  }
}

}  // namespace
}  // namespace zmpkit::bag
