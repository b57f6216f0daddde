// One MCAP record's content into its struct. Every length is checked against the record's own
// content before it is used, so a count can never ask for more than the record holds.

#include "io/bag/mcap_records.h"

#include <fmt/format.h>

#include "io/bag/byte_cursor.h"
#include "io/bag/crc32.h"

namespace zmpkit::bag::mcap {

const char* RecordName(std::uint8_t opcode) {
  static const char* const kNames[] = {"invalid opcode 0", "Header", "Footer", "Schema", "Channel", "Message",
                                       "Chunk", "MessageIndex", "ChunkIndex", "Attachment", "AttachmentIndex",
                                       "Statistics", "Metadata", "MetadataIndex", "SummaryOffset", "DataEnd"};
  return opcode < std::size(kNames) ? kNames[opcode] : "unknown record";
}

namespace {

// Reads fields in order; the first that does not fit names itself in `error`.
class Fields {
 public:
  explicit Fields(Bytes content) : cursor_(content) {}
  const std::string& error() const { return error_; }

  template <typename T>
  Fields& Int(const char* name, T& value) {
    if (!error_.empty()) return *this;
    bool ok = false;
    if constexpr (sizeof(T) == 1) ok = cursor_.U8(value);
    if constexpr (sizeof(T) == 2) ok = cursor_.U16(value);
    if constexpr (sizeof(T) == 4) ok = cursor_.U32(value);
    if constexpr (sizeof(T) == 8) ok = cursor_.U64(value);
    if (!ok) Fail(name, sizeof(T));
    return *this;
  }
  Fields& Str(const char* name, std::string& value) {
    if (error_.empty() && !cursor_.String(value)) FailPrefixed(name, 4);
    return *this;
  }
  Fields& Bytes32(const char* name, Bytes& value) {
    if (error_.empty() && !cursor_.PrefixedBytes32(value)) FailPrefixed(name, 4);
    return *this;
  }
  Fields& Bytes64(const char* name, Bytes& value) {
    if (error_.empty() && !cursor_.PrefixedBytes64(value)) FailPrefixed(name, 8);
    return *this;
  }
  /// The rest of the record (Message data).
  Fields& Rest(Bytes& value) {
    if (error_.empty()) cursor_.Bytes(cursor_.remaining(), value);
    return *this;
  }
  Fields& StringMap(const char* name, mcap::StringMap& map) {
    Bytes bytes;
    if (!Bytes32(name, bytes).error_.empty()) return *this;
    ByteCursor entries(bytes);
    while (!entries.at_end()) {
      std::string key, value;
      if (!entries.String(key) || !entries.String(value)) {
        error_ = fmt::format("{}: an entry runs past the map's {} bytes", name, bytes.size());
        return *this;
      }
      map[std::move(key)] = std::move(value);
    }
    return *this;
  }
  Fields& IdMap(const char* name, std::map<std::uint16_t, std::uint64_t>& map) {
    Bytes bytes;
    if (!Bytes32(name, bytes).error_.empty()) return *this;
    if (bytes.size() % 10 != 0) {
      error_ = fmt::format("{}: {} bytes is not a whole number of (uint16, uint64) entries", name, bytes.size());
      return *this;
    }
    ByteCursor entries(bytes);
    while (!entries.at_end()) {
      std::uint16_t key = 0;
      std::uint64_t value = 0;
      entries.U16(key), entries.U64(value);
      map[key] = value;
    }
    return *this;
  }
  Fields& TimeOffsets(const char* name, std::vector<std::pair<std::uint64_t, std::uint64_t>>& records) {
    Bytes bytes;
    if (!Bytes32(name, bytes).error_.empty()) return *this;
    if (bytes.size() % 16 != 0) {
      error_ = fmt::format("{}: {} bytes is not a whole number of (timestamp, offset) entries", name, bytes.size());
      return *this;
    }
    records.resize(bytes.size() / 16);  // bounded by the record's own length, checked above
    ByteCursor entries(bytes);
    for (auto& [time, offset] : records) entries.U64(time), entries.U64(offset);
    return *this;
  }
  std::size_t offset() const { return cursor_.offset(); }

 private:
  void Fail(const char* name, std::size_t size) {
    error_ = fmt::format("field {} ({} bytes) runs past the record's end ({} bytes left)", name, size, cursor_.remaining());
  }
  void FailPrefixed(const char* name, std::size_t prefix) {
    error_ = cursor_.remaining() < prefix
                 ? fmt::format("field {}: its {}-byte length runs past the record's end", name, prefix)
                 : fmt::format("field {}: its length runs past the record's end ({} bytes left)", name, cursor_.remaining() - prefix);
  }

  ByteCursor cursor_;
  std::string error_;
};

}  // namespace

std::string ParseRecord(std::uint8_t opcode, Bytes content, Record& record) {
  Fields f(content);
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::kHeader: {
      Header& r = record.emplace<Header>();
      f.Str("profile", r.profile).Str("library", r.library);
      break;
    }
    case Opcode::kFooter: {
      Footer& r = record.emplace<Footer>();
      f.Int("summary_start", r.summary_start).Int("summary_offset_start", r.summary_offset_start).Int("summary_crc", r.summary_crc);
      break;
    }
    case Opcode::kSchema: {
      Schema& r = record.emplace<Schema>();
      f.Int("id", r.id).Str("name", r.name).Str("encoding", r.encoding).Bytes32("data", r.data);
      break;
    }
    case Opcode::kChannel: {
      Channel& r = record.emplace<Channel>();
      f.Int("id", r.id).Int("schema_id", r.schema_id).Str("topic", r.topic).Str("message_encoding", r.message_encoding)
          .StringMap("metadata", r.metadata);
      break;
    }
    case Opcode::kMessage: {
      Message& r = record.emplace<Message>();
      f.Int("channel_id", r.channel_id).Int("sequence", r.sequence).Int("log_time", r.log_time)
          .Int("publish_time", r.publish_time).Rest(r.data);
      break;
    }
    case Opcode::kChunk: {
      Chunk& r = record.emplace<Chunk>();
      f.Int("message_start_time", r.message_start_time).Int("message_end_time", r.message_end_time)
          .Int("uncompressed_size", r.uncompressed_size).Int("uncompressed_crc", r.uncompressed_crc)
          .Str("compression", r.compression).Bytes64("records", r.records);
      break;
    }
    case Opcode::kMessageIndex: {
      MessageIndex& r = record.emplace<MessageIndex>();
      f.Int("channel_id", r.channel_id).TimeOffsets("records", r.records);
      break;
    }
    case Opcode::kChunkIndex: {
      ChunkIndex& r = record.emplace<ChunkIndex>();
      f.Int("message_start_time", r.message_start_time).Int("message_end_time", r.message_end_time)
          .Int("chunk_start_offset", r.chunk_start_offset).Int("chunk_length", r.chunk_length)
          .IdMap("message_index_offsets", r.message_index_offsets).Int("message_index_length", r.message_index_length)
          .Str("compression", r.compression).Int("compressed_size", r.compressed_size)
          .Int("uncompressed_size", r.uncompressed_size);
      break;
    }
    case Opcode::kAttachment: {
      Attachment& r = record.emplace<Attachment>();
      f.Int("log_time", r.log_time).Int("create_time", r.create_time).Str("name", r.name)
          .Str("media_type", r.media_type).Bytes64("data", r.data);
      const std::size_t crc_at = f.offset();
      f.Int("crc", r.crc);
      if (f.error().empty() && r.crc != 0) r.computed_crc = Crc32(content.first(crc_at));
      break;
    }
    case Opcode::kAttachmentIndex: {
      AttachmentIndex& r = record.emplace<AttachmentIndex>();
      f.Int("offset", r.offset).Int("length", r.length).Int("log_time", r.log_time).Int("create_time", r.create_time)
          .Int("data_size", r.data_size).Str("name", r.name).Str("media_type", r.media_type);
      break;
    }
    case Opcode::kStatistics: {
      Statistics& r = record.emplace<Statistics>();
      f.Int("message_count", r.message_count).Int("schema_count", r.schema_count).Int("channel_count", r.channel_count)
          .Int("attachment_count", r.attachment_count).Int("metadata_count", r.metadata_count)
          .Int("chunk_count", r.chunk_count).Int("message_start_time", r.message_start_time)
          .Int("message_end_time", r.message_end_time).IdMap("channel_message_counts", r.channel_message_counts);
      break;
    }
    case Opcode::kMetadata: {
      Metadata& r = record.emplace<Metadata>();
      f.Str("name", r.name).StringMap("metadata", r.metadata);
      break;
    }
    case Opcode::kMetadataIndex: {
      MetadataIndex& r = record.emplace<MetadataIndex>();
      f.Int("offset", r.offset).Int("length", r.length).Str("name", r.name);
      break;
    }
    case Opcode::kSummaryOffset: {
      SummaryOffset& r = record.emplace<SummaryOffset>();
      f.Int("group_opcode", r.group_opcode).Int("group_start", r.group_start).Int("group_length", r.group_length);
      break;
    }
    case Opcode::kDataEnd: {
      DataEnd& r = record.emplace<DataEnd>();
      f.Int("data_section_crc", r.data_section_crc);
      break;
    }
    default:
      if (opcode == 0) return "opcode 0 is not a valid record (a corrupt or misaligned file)";
      record.emplace<Unknown>(Unknown{opcode, content});
      return {};
  }
  return f.error();
}

}  // namespace zmpkit::bag::mcap
