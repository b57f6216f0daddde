// MCAP channels and messages as a bag's topics and messages. Schemas and channels may come from the
// summary (known up front) and again in the data section: the repeats must agree, as the
// specification requires, or the user is told.

#include "io/bag/mcap_bag.h"

#include <algorithm>
#include <unordered_map>

#include <fmt/format.h>

namespace zmpkit::bag {

namespace {

struct OwnedSchema {
  std::string name, encoding, data;
  bool operator==(const OwnedSchema&) const = default;
};

OwnedSchema Own(const mcap::Schema& schema) {
  return {schema.name, schema.encoding, std::string(reinterpret_cast<const char*>(schema.data.data()), schema.data.size())};
}

class McapBagReader final : public BagReader {
 public:
  McapBagReader(std::unique_ptr<mcap::McapFile> file, const McapBagOptions& options)
      : file_(std::move(file)), options_(options) {
    CountingSink ignored;  // the summary's own records were checked when the file was opened
    for (const mcap::Schema& schema : file_->summary().schemas) AddSchema(schema, 0, ignored);
    for (const mcap::Channel& channel : file_->summary().channels) AddChannel(channel, 0, ignored);
    if (const auto& statistics = file_->summary().statistics) {
      for (const auto& [channel, count] : statistics->channel_message_counts) {
        const auto found = channel_topic_.find(channel);
        if (found == channel_topic_.end()) continue;
        auto& indexed = topics_[found->second].indexed_message_count;
        indexed = indexed.value_or(0) + count;
      }
    }
  }

  const std::string& path() const override { return file_->name(); }
  const std::vector<BagTopic>& topics() const override { return topics_; }

  bool ReadMessages(const std::function<bool(const BagMessage&)>& on_message, DiagnosticSink& sink) override {
    std::unordered_map<std::uint16_t, std::uint64_t> counts;
    bool stopped = false;
    const auto visit = [&](const mcap::RecordAt& at) {
      if (at.in_summary) return true;  // the summary's copies were taken when the bag was opened
      if (const auto* schema = std::get_if<mcap::Schema>(at.record)) return AddSchema(*schema, at.offset, sink);
      if (const auto* channel = std::get_if<mcap::Channel>(at.record)) return AddChannel(*channel, at.offset, sink);
      const auto* message = std::get_if<mcap::Message>(at.record);
      if (!message) return true;
      const auto topic = channel_topic_.find(message->channel_id);
      if (topic == channel_topic_.end()) {
        failed_ = true;
        sink.Error(path(), 0, 0, fmt::format("byte {}: a Message on channel {}, which no Channel record before it defines",
                                             at.offset, message->channel_id));
        return false;
      }
      ++counts[message->channel_id];
      if (!on_message(BagMessage{topic->second, message->log_time, message->publish_time, message->sequence, message->data,
                                 at.offset})) {
        stopped = true;
        return false;
      }
      return true;
    };
    failed_ = false;
    bool ok = true;
    if (options_.strategy == McapBagOptions::Strategy::kScan) {
      ok = file_->ForEachRecord(visit, sink);
    } else {
      std::vector<mcap::ChunkIndex> indexes = file_->summary().chunk_indexes;
      if (indexes.empty()) {
        sink.Error(path(), 0, 0, "the file has no chunk index to read by (read it with a scan instead)");
        return false;
      }
      std::sort(indexes.begin(), indexes.end(),
                [](const auto& a, const auto& b) { return a.chunk_start_offset < b.chunk_start_offset; });
      for (const mcap::ChunkIndex& index : indexes) {
        if (!file_->ForEachRecordInChunk(index.chunk_start_offset, index.chunk_length, visit, sink)) {
          ok = false;
          break;
        }
        if (stopped || failed_) break;
      }
    }
    if (!ok || failed_) return false;
    if (!stopped) CheckCounts(counts, sink);
    return true;
  }

 private:
  bool AddSchema(const mcap::Schema& schema, std::uint64_t offset, DiagnosticSink& sink) {
    if (schema.id == 0) return true;  // invalid by the specification; readers ignore it
    OwnedSchema owned = Own(schema);
    const auto [it, added] = schemas_.emplace(schema.id, owned);
    if (!added && !(it->second == owned)) {
      sink.Warning(path(), 0, 0, fmt::format("byte {}: Schema {} (\"{}\") differs from an earlier Schema record with the same "
                                             "id (\"{}\"); the first one is kept", offset, schema.id, schema.name, it->second.name));
    }
    return true;
  }

  bool AddChannel(const mcap::Channel& channel, std::uint64_t offset, DiagnosticSink& sink) {
    if (channel_topic_.count(channel.id)) return true;  // a repeat (chunk or summary copy)
    BagTopic topic;
    topic.name = channel.topic;
    topic.message_encoding = channel.message_encoding;
    topic.metadata = channel.metadata;
    if (channel.schema_id != 0) {
      const auto schema = schemas_.find(channel.schema_id);
      if (schema == schemas_.end()) {
        failed_ = true;
        sink.Error(path(), 0, 0, fmt::format("byte {}: Channel {} (\"{}\") names schema {}, which no Schema record before it "
                                             "defines", offset, channel.id, channel.topic, channel.schema_id));
        return false;
      }
      topic.type = schema->second.name;
      topic.schema_encoding = schema->second.encoding;
      topic.definition = schema->second.data;
    }
    // Channels of one topic and type (a writer may open several) are one topic of the bag.
    for (std::size_t i = 0; i < topics_.size(); ++i) {
      const BagTopic& known = topics_[i];
      if (known.name == topic.name && known.type == topic.type && known.definition == topic.definition &&
          known.message_encoding == topic.message_encoding) {
        channel_topic_[channel.id] = i;
        return true;
      }
    }
    channel_topic_[channel.id] = topics_.size();
    topics_.push_back(std::move(topic));
    return true;
  }

  // The Statistics record's counts against what was read: a difference is a damaged or
  // inconsistent file the user should know of.
  void CheckCounts(const std::unordered_map<std::uint16_t, std::uint64_t>& counts, DiagnosticSink& sink) const {
    const auto& statistics = file_->summary().statistics;
    if (!statistics) return;
    std::uint64_t total = 0;
    for (const auto& [channel, count] : counts) total += count;
    if (total != statistics->message_count) {
      sink.Warning(path(), 0, 0, fmt::format("{} messages read, the Statistics record says {}{}", total,
                                             statistics->message_count,
                                             options_.strategy == McapBagOptions::Strategy::kChunkIndex
                                                 ? " (messages outside chunks are not in the chunk index: read with a scan)"
                                                 : ""));
    }
    for (const auto& [channel, stated] : statistics->channel_message_counts) {
      const auto found = counts.find(channel);
      const std::uint64_t read = found == counts.end() ? 0 : found->second;
      if (read != stated) {
        sink.Warning(path(), 0, 0, fmt::format("channel {}: {} messages read, the Statistics record says {}", channel, read, stated));
      }
    }
  }

  std::unique_ptr<mcap::McapFile> file_;
  McapBagOptions options_;
  std::vector<BagTopic> topics_;
  std::unordered_map<std::uint16_t, OwnedSchema> schemas_;
  std::unordered_map<std::uint16_t, std::size_t> channel_topic_;
  bool failed_{false};
};

}  // namespace

std::unique_ptr<BagReader> McapBag(std::unique_ptr<mcap::McapFile> file, const McapBagOptions& options) {
  return std::make_unique<McapBagReader>(std::move(file), options);
}

std::unique_ptr<BagReader> OpenMcapBag(const std::filesystem::path& path, const McapBagOptions& options, DiagnosticSink& sink) {
  std::unique_ptr<mcap::McapFile> file = mcap::McapFile::Open(path, options.read, sink);
  if (!file) return nullptr;
  return McapBag(std::move(file), options);
}

}  // namespace zmpkit::bag
