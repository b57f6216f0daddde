// The MCAP specification's conformance files (../shared/data/mcap-conformance): every file's
// records, streamed in file order with chunks opened, must be exactly the records its .json lists
// (the conformance suite's expected output), and every variant of one input must give the same
// messages, by a scan and (where the file has one) by the chunk index.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/bag/mcap_bag.h"
#include "io/bag/mcap_reader.h"
#include "support/diagnostics_text.h"
#include "support/test_paths.h"

namespace zmpkit::bag {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The conformance JSON's spelling: integers as decimal strings, bytes as lists of them, maps as
// objects, fields sorted by name.
json Num(std::uint64_t v) { return std::to_string(v); }
json ByteList(mcap::Bytes bytes) {
  json list = json::array();
  for (std::byte b : bytes) list.push_back(std::to_string(static_cast<unsigned>(b)));
  return list;
}
json IdMap(const std::map<std::uint16_t, std::uint64_t>& map) {
  json object = json::object();
  for (const auto& [k, v] : map) object[std::to_string(k)] = std::to_string(v);
  return object;
}
json StrMap(const mcap::StringMap& map) {
  json object = json::object();
  for (const auto& [k, v] : map) object[k] = v;
  return object;
}

json Fields(std::vector<std::pair<std::string, json>> fields) {
  std::sort(fields.begin(), fields.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  json list = json::array();
  for (auto& [name, value] : fields) list.push_back(json::array({name, value}));
  return list;
}

json ToJson(const mcap::Record& record) {
  using namespace mcap;
  return std::visit(
      [](const auto& r) -> json {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, Header>) return {{"type", "Header"}, {"fields", Fields({{"library", r.library}, {"profile", r.profile}})}};
        if constexpr (std::is_same_v<T, Footer>)
          return {{"type", "Footer"}, {"fields", Fields({{"summary_crc", Num(r.summary_crc)}, {"summary_offset_start", Num(r.summary_offset_start)}, {"summary_start", Num(r.summary_start)}})}};
        if constexpr (std::is_same_v<T, Schema>)
          return {{"type", "Schema"}, {"fields", Fields({{"data", ByteList(r.data)}, {"encoding", r.encoding}, {"id", Num(r.id)}, {"name", r.name}})}};
        if constexpr (std::is_same_v<T, Channel>)
          return {{"type", "Channel"}, {"fields", Fields({{"id", Num(r.id)}, {"message_encoding", r.message_encoding}, {"metadata", StrMap(r.metadata)}, {"schema_id", Num(r.schema_id)}, {"topic", r.topic}})}};
        if constexpr (std::is_same_v<T, Message>)
          return {{"type", "Message"}, {"fields", Fields({{"channel_id", Num(r.channel_id)}, {"data", ByteList(r.data)}, {"log_time", Num(r.log_time)}, {"publish_time", Num(r.publish_time)}, {"sequence", Num(r.sequence)}})}};
        if constexpr (std::is_same_v<T, ChunkIndex>)
          return {{"type", "ChunkIndex"}, {"fields", Fields({{"chunk_length", Num(r.chunk_length)}, {"chunk_start_offset", Num(r.chunk_start_offset)}, {"compressed_size", Num(r.compressed_size)}, {"compression", r.compression}, {"message_end_time", Num(r.message_end_time)}, {"message_index_length", Num(r.message_index_length)}, {"message_index_offsets", IdMap(r.message_index_offsets)}, {"message_start_time", Num(r.message_start_time)}, {"uncompressed_size", Num(r.uncompressed_size)}})}};
        if constexpr (std::is_same_v<T, Attachment>)
          return {{"type", "Attachment"}, {"fields", Fields({{"create_time", Num(r.create_time)}, {"data", ByteList(r.data)}, {"log_time", Num(r.log_time)}, {"media_type", r.media_type}, {"name", r.name}})}};
        if constexpr (std::is_same_v<T, AttachmentIndex>)
          return {{"type", "AttachmentIndex"}, {"fields", Fields({{"create_time", Num(r.create_time)}, {"data_size", Num(r.data_size)}, {"length", Num(r.length)}, {"log_time", Num(r.log_time)}, {"media_type", r.media_type}, {"name", r.name}, {"offset", Num(r.offset)}})}};
        if constexpr (std::is_same_v<T, Statistics>)
          return {{"type", "Statistics"}, {"fields", Fields({{"attachment_count", Num(r.attachment_count)}, {"channel_count", Num(r.channel_count)}, {"channel_message_counts", IdMap(r.channel_message_counts)}, {"chunk_count", Num(r.chunk_count)}, {"message_count", Num(r.message_count)}, {"message_end_time", Num(r.message_end_time)}, {"message_start_time", Num(r.message_start_time)}, {"metadata_count", Num(r.metadata_count)}, {"schema_count", Num(r.schema_count)}})}};
        if constexpr (std::is_same_v<T, Metadata>) return {{"type", "Metadata"}, {"fields", Fields({{"metadata", StrMap(r.metadata)}, {"name", r.name}})}};
        if constexpr (std::is_same_v<T, MetadataIndex>)
          return {{"type", "MetadataIndex"}, {"fields", Fields({{"length", Num(r.length)}, {"name", r.name}, {"offset", Num(r.offset)}})}};
        if constexpr (std::is_same_v<T, SummaryOffset>)
          return {{"type", "SummaryOffset"}, {"fields", Fields({{"group_length", Num(r.group_length)}, {"group_opcode", Num(r.group_opcode)}, {"group_start", Num(r.group_start)}})}};
        if constexpr (std::is_same_v<T, DataEnd>) return {{"type", "DataEnd"}, {"fields", Fields({{"data_section_crc", Num(r.data_section_crc)}})}};
        return {{"type", "other"}};  // Chunk, MessageIndex, Unknown: not in the expected output
      },
      record);
}

std::vector<fs::path> ConformanceFiles(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() == ".mcap") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(McapConformance, EveryFileStreamsTheRecordsItsJsonLists) {
  ZMPKIT_SHARED_DATA_OR_SKIP(root, "mcap-conformance");
  const std::vector<fs::path> files = ConformanceFiles(root);
  ASSERT_EQ(files.size(), 15u) << "the folder's README lists 15 files";
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    std::ifstream in(fs::path(file).replace_extension(".json"));
    const json expected = json::parse(in)["records"];
    CollectingSink sink;
    auto mcap = mcap::McapFile::Open(file, {}, sink);
    ASSERT_TRUE(mcap) << testing::AllDiagnostics(sink);
    json actual = json::array();
    ASSERT_TRUE(mcap->ForEachRecord(
        [&](const mcap::RecordAt& at) {
          const auto op = static_cast<mcap::Opcode>(at.opcode);
          if (op != mcap::Opcode::kChunk && op != mcap::Opcode::kMessageIndex) actual.push_back(ToJson(*at.record));
          return true;
        },
        sink))
        << testing::AllDiagnostics(sink);
    EXPECT_EQ(sink.diagnostics().size(), 0u) << testing::AllDiagnostics(sink);
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(actual[i], expected[i]) << "record " << i;
  }
}

struct Seen {
  std::string topic;
  std::uint32_t sequence;
  std::uint64_t log_time, publish_time;
  std::vector<std::byte> data;
  bool operator==(const Seen&) const = default;
};

std::vector<Seen> Messages(const fs::path& file, McapBagOptions::Strategy strategy, CollectingSink& sink) {
  McapBagOptions options;
  options.strategy = strategy;
  std::vector<Seen> seen;
  auto bag = OpenMcapBag(file, options, sink);
  if (!bag) return seen;
  bag->ReadMessages(
      [&](const BagMessage& m) {
        seen.push_back({bag->topics()[m.topic].name, m.sequence, m.log_time_ns, m.publish_time_ns,
                        std::vector<std::byte>(m.data.begin(), m.data.end())});
        return true;
      },
      sink);
  return seen;
}

TEST(McapConformance, VariantsOfOneInputGiveTheSameMessagesByScanAndByIndex) {
  ZMPKIT_SHARED_DATA_OR_SKIP(root, "mcap-conformance");
  int compared = 0;
  for (const char* input : {"NoData", "OneMessage", "OneAttachment", "OneMetadata", "TenMessages"}) {
    const fs::path plain = root / input / (std::string(input) + ".mcap");
    CollectingSink sink;
    const std::vector<Seen> reference = Messages(plain, McapBagOptions::Strategy::kScan, sink);
    ASSERT_FALSE(sink.has_errors()) << testing::AllDiagnostics(sink);
    if (std::string(input) == "TenMessages") {
      // inputs.ts: log times 0 2 1 3 3 5 4 7 8 9, sequence 0..9, data 01 02 03, on "example"
      ASSERT_EQ(reference.size(), 10u);
      const std::uint64_t times[] = {0, 2, 1, 3, 3, 5, 4, 7, 8, 9};
      for (std::size_t i = 0; i < 10; ++i) {
        EXPECT_EQ(reference[i].log_time, times[i]);
        EXPECT_EQ(reference[i].sequence, i);
        EXPECT_EQ(reference[i].topic, "example");
        EXPECT_EQ(reference[i].data, (std::vector<std::byte>{std::byte{1}, std::byte{2}, std::byte{3}}));
      }
    }
    for (const fs::path& file : ConformanceFiles(root / input)) {
      SCOPED_TRACE(file.filename().string());
      CollectingSink variant_sink;
      EXPECT_EQ(Messages(file, McapBagOptions::Strategy::kScan, variant_sink), reference);
      EXPECT_EQ(variant_sink.diagnostics().size(), 0u) << testing::AllDiagnostics(variant_sink);
      ++compared;
      if (file.filename().string().find("chx") != std::string::npos) {
        CollectingSink index_sink;
        EXPECT_EQ(Messages(file, McapBagOptions::Strategy::kChunkIndex, index_sink), reference);
        EXPECT_EQ(index_sink.diagnostics().size(), 0u) << testing::AllDiagnostics(index_sink);
      }
    }
  }
  EXPECT_EQ(compared, 15);
}

TEST(McapConformance, SummaryGivesTopicsAndCountsBeforeAnyMessageIsRead) {
  ZMPKIT_SHARED_DATA_OR_SKIP(file, "mcap-conformance/TenMessages/TenMessages-ch-chx-mx-rch-rsh-st-sum.mcap");
  CollectingSink sink;
  auto bag = OpenMcapBag(file, {}, sink);
  ASSERT_TRUE(bag) << testing::AllDiagnostics(sink);
  ASSERT_EQ(bag->topics().size(), 1u);
  EXPECT_EQ(bag->topics()[0].name, "example");
  EXPECT_EQ(bag->topics()[0].type, "Example");
  EXPECT_EQ(bag->topics()[0].schema_encoding, "c");
  EXPECT_EQ(bag->topics()[0].definition, "\x04\x05\x06");
  EXPECT_EQ(bag->topics()[0].message_encoding, "a");
  EXPECT_EQ(bag->topics()[0].metadata.at("foo"), "bar");
  EXPECT_EQ(bag->topics()[0].indexed_message_count, 10u);
}

}  // namespace
}  // namespace zmpkit::bag
