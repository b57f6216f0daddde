#pragma once
// MCAP's records (the MCAP specification, formats.md §6.2) as plain structs, and the parsing of one
// record's content. Byte fields are views into the buffer the record was read from: valid while
// that buffer (the file, or the decompressed chunk) is.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace zmpkit::bag::mcap {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
/// opcode (1) + content length (8)
inline constexpr std::uint64_t kRecordPrefix = 9;

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

using Bytes = std::span<const std::byte>;
using StringMap = std::map<std::string, std::string>;

struct Header { std::string profile, library; };
struct Footer { std::uint64_t summary_start{0}, summary_offset_start{0}; std::uint32_t summary_crc{0}; };
struct Schema { std::uint16_t id{0}; std::string name, encoding; Bytes data; };
struct Channel {
  std::uint16_t id{0}, schema_id{0};
  std::string topic, message_encoding;
  StringMap metadata;
};
struct Message {
  std::uint16_t channel_id{0};
  std::uint32_t sequence{0};
  std::uint64_t log_time{0}, publish_time{0};
  Bytes data;
};
struct Chunk {
  std::uint64_t message_start_time{0}, message_end_time{0}, uncompressed_size{0};
  std::uint32_t uncompressed_crc{0};
  std::string compression;
  Bytes records;  ///< compressed as `compression` says
};
struct MessageIndex {
  std::uint16_t channel_id{0};
  std::vector<std::pair<std::uint64_t, std::uint64_t>> records;  ///< (log_time, offset in the uncompressed chunk)
};
struct ChunkIndex {
  std::uint64_t message_start_time{0}, message_end_time{0}, chunk_start_offset{0}, chunk_length{0};
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length{0};
  std::string compression;
  std::uint64_t compressed_size{0}, uncompressed_size{0};
};
struct Attachment {
  std::uint64_t log_time{0}, create_time{0};
  std::string name, media_type;
  Bytes data;
  std::uint32_t crc{0};
  std::uint32_t computed_crc{0};  ///< CRC of the fields before `crc`, as read (0 when `crc` is 0)
};
struct AttachmentIndex {
  std::uint64_t offset{0}, length{0}, log_time{0}, create_time{0}, data_size{0};
  std::string name, media_type;
};
struct Statistics {
  std::uint64_t message_count{0};
  std::uint16_t schema_count{0};
  std::uint32_t channel_count{0}, attachment_count{0}, metadata_count{0}, chunk_count{0};
  std::uint64_t message_start_time{0}, message_end_time{0};
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};
struct Metadata { std::string name; StringMap metadata; };
struct MetadataIndex { std::uint64_t offset{0}, length{0}; std::string name; };
struct SummaryOffset { std::uint8_t group_opcode{0}; std::uint64_t group_start{0}, group_length{0}; };
struct DataEnd { std::uint32_t data_section_crc{0}; };
/// An opcode zmpkit does not know (0x10-0xFF: future or application records): skipped by length.
struct Unknown { std::uint8_t opcode{0}; Bytes content; };

using Record = std::variant<Header, Footer, Schema, Channel, Message, Chunk, MessageIndex, ChunkIndex, Attachment,
                            AttachmentIndex, Statistics, Metadata, MetadataIndex, SummaryOffset, DataEnd, Unknown>;

/// The record's name as the specification spells it ("Header", "ChunkIndex", ...).
const char* RecordName(std::uint8_t opcode);

/// Parses one record's content. Returns an empty string on success, else what is wrong (the field
/// that runs past the record's end, or a count too large for it). Fields after the known ones are
/// ignored, as the specification asks (records may grow).
std::string ParseRecord(std::uint8_t opcode, Bytes content, Record& record);

}  // namespace zmpkit::bag::mcap
