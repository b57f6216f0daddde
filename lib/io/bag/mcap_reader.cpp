// The MCAP framing and the record walk. Offsets in diagnostics are bytes from the start of the file
// (for a record inside a chunk: the chunk's offset, and the record's offset in its uncompressed
// records), so a user can look at the place with any hex viewer.

#include "io/bag/mcap_reader.h"

#include <cstring>

#include <fmt/format.h>

#include "io/bag/byte_cursor.h"
#include "io/bag/chunk_decompress.h"
#include "io/bag/crc32.h"

namespace zmpkit::bag::mcap {

namespace {

constexpr std::uint64_t kMagicSize = sizeof(kMagic);
constexpr std::uint64_t kFooterContent = 8 + 8 + 4;
constexpr std::uint64_t kFooterRecord = kRecordPrefix + kFooterContent;

bool HasMagicAt(std::span<const std::byte> bytes, std::uint64_t offset) {
  return offset + kMagicSize <= bytes.size() && std::memcmp(bytes.data() + offset, kMagic, kMagicSize) == 0;
}

}  // namespace

void McapFile::Error(DiagnosticSink& sink, std::uint64_t offset, const std::string& message) const {
  sink.Error(name_, 0, 0, fmt::format("byte {}: {}", offset, message));
}

std::unique_ptr<McapFile> McapFile::Open(const std::filesystem::path& path, const ReadOptions& options, DiagnosticSink& sink) {
  std::string error;
  std::unique_ptr<FileBytes> file = FileBytes::Map(path, error);
  if (!file) {
    sink.Error(path.string(), 0, 0, fmt::format("cannot read the file: {}", error));
    return nullptr;
  }
  return Check(std::move(file), path.string(), options, sink);
}

std::unique_ptr<McapFile> McapFile::FromBytes(std::vector<std::byte> bytes, std::string name, const ReadOptions& options,
                                              DiagnosticSink& sink) {
  return Check(FileBytes::Own(std::move(bytes)), std::move(name), options, sink);
}

bool McapFile::ReadRecordAt(std::span<const std::byte> bytes, std::uint64_t offset, std::uint64_t end, std::uint8_t& opcode,
                            Bytes& content, Record& record, const std::string& where, DiagnosticSink& sink) const {
  ByteCursor cursor(bytes.subspan(0, end).subspan(offset));
  const char* const within = bytes.data() == file_->bytes().data() ? "the file's records" : "the chunk's records";
  std::uint64_t length = 0;
  if (!cursor.U8(opcode) || !cursor.U64(length)) {
    sink.Error(name_, 0, 0, fmt::format("{}: a record's opcode and length (9 bytes) run past the end of {} ({} bytes left)",
                                        where, within, end - offset));
    return false;
  }
  if (length > cursor.remaining()) {
    sink.Error(name_, 0, 0, fmt::format("{}: {} record of {} bytes runs past the end of {} ({} bytes left)", where,
                                        RecordName(opcode), length, within, cursor.remaining()));
    return false;
  }
  cursor.Bytes(length, content);
  const std::string problem = ParseRecord(opcode, content, record);
  if (!problem.empty()) {
    sink.Error(name_, 0, 0, fmt::format("{}: {} record: {}", where, RecordName(opcode), problem));
    return false;
  }
  return true;
}

std::unique_ptr<McapFile> McapFile::Check(std::unique_ptr<FileBytes> file, std::string name, const ReadOptions& options,
                                          DiagnosticSink& sink) {
  std::unique_ptr<McapFile> mcap(new McapFile());
  mcap->file_ = std::move(file);
  mcap->name_ = std::move(name);
  mcap->options_ = options;
  const std::span<const std::byte> bytes = mcap->file_->bytes();
  if (!HasMagicAt(bytes, 0)) {
    sink.Error(mcap->name_, 0, 0, "not an MCAP file: it does not start with MCAP's magic (89 'MCAP0' 0D 0A)");
    return nullptr;
  }
  // The footer and the trailing magic; without them the file was cut short.
  const std::uint64_t size = bytes.size();
  bool whole = size >= kMagicSize + kFooterRecord + kMagicSize && HasMagicAt(bytes, size - kMagicSize);
  if (whole) {
    const std::uint64_t at = size - kMagicSize - kFooterRecord;
    std::uint8_t opcode = 0;
    Bytes content;
    Record record;
    CountingSink quiet;  // a file whose end is not a footer is reported as truncated below
    whole = mcap->ReadRecordAt(bytes, at, size - kMagicSize, opcode, content, record, "footer", quiet) &&
            opcode == static_cast<std::uint8_t>(Opcode::kFooter) && content.size() == kFooterContent;
    if (whole) {
      mcap->footer_ = std::get<Footer>(record);
      mcap->footer_offset_ = at;
    }
  }
  if (!whole) {
    const std::string what = fmt::format(
        "the file ({} bytes) does not end with a Footer record and MCAP's magic: it was cut short (a recorder that "
        "stopped before closing it) or is damaged", size);
    if (!options.allow_truncated) {
      sink.Error(mcap->name_, 0, 0, what);
      return nullptr;
    }
    sink.Warning(mcap->name_, 0, 0, what + "; its records are read as far as they are whole");
    mcap->footer_offset_ = size;
  }
  // The header comes first.
  std::uint8_t opcode = 0;
  Bytes content;
  Record record;
  if (!mcap->ReadRecordAt(bytes, kMagicSize, mcap->footer_offset_, opcode, content, record, "byte 8", sink)) return nullptr;
  if (opcode != static_cast<std::uint8_t>(Opcode::kHeader)) {
    mcap->Error(sink, kMagicSize, fmt::format("the first record is a {}, MCAP files start with a Header", RecordName(opcode)));
    return nullptr;
  }
  mcap->header_ = std::get<Header>(record);
  if (mcap->footer_ && !mcap->ReadSummary(sink)) return nullptr;
  return mcap;
}

bool McapFile::ReadSummary(DiagnosticSink& sink) {
  const Footer& footer = *footer_;
  const std::span<const std::byte> bytes = file_->bytes();
  const auto inside = [&](std::uint64_t offset) { return offset >= kMagicSize && offset <= footer_offset_; };
  if ((footer.summary_start != 0 && !inside(footer.summary_start)) ||
      (footer.summary_offset_start != 0 && !inside(footer.summary_offset_start)) ||
      (footer.summary_start != 0 && footer.summary_offset_start != 0 && footer.summary_offset_start < footer.summary_start)) {
    Error(sink, footer_offset_, fmt::format("Footer record: summary_start {} and summary_offset_start {} are not within the "
                                            "file's records (bytes 8 to {})", footer.summary_start, footer.summary_offset_start,
                                            footer_offset_));
    return false;
  }
  if (options_.verify_crcs && footer.summary_crc != 0) {
    // From the summary (or, without one, the footer record itself) through summary_offset_start.
    const std::uint64_t from = footer.summary_start != 0 ? footer.summary_start : footer_offset_;
    const std::uint64_t to = footer_offset_ + kRecordPrefix + 16;
    const std::uint32_t crc = Crc32(bytes.subspan(from, to - from));
    if (crc != footer.summary_crc) {
      Error(sink, from, fmt::format("the summary's CRC-32 is {:#010x}, the Footer says {:#010x}: the summary section is "
                                    "damaged", crc, footer.summary_crc));
      return false;
    }
  }
  if (footer.summary_start == 0) return true;
  summary_.present = true;
  const std::uint64_t end = footer.summary_offset_start != 0 ? footer.summary_offset_start : footer_offset_;
  for (std::uint64_t at = footer.summary_start; at < end;) {
    std::uint8_t opcode = 0;
    Bytes content;
    Record record;
    if (!ReadRecordAt(bytes, at, end, opcode, content, record, fmt::format("byte {} (summary)", at), sink)) return false;
    std::visit(
        [&](auto& r) {
          using T = std::decay_t<decltype(r)>;
          if constexpr (std::is_same_v<T, Schema>) summary_.schemas.push_back(r);
          if constexpr (std::is_same_v<T, Channel>) summary_.channels.push_back(r);
          if constexpr (std::is_same_v<T, ChunkIndex>) summary_.chunk_indexes.push_back(r);
          if constexpr (std::is_same_v<T, AttachmentIndex>) summary_.attachment_indexes.push_back(r);
          if constexpr (std::is_same_v<T, MetadataIndex>) summary_.metadata_indexes.push_back(r);
          if constexpr (std::is_same_v<T, Statistics>) summary_.statistics = r;
        },
        record);
    at += kRecordPrefix + content.size();
  }
  return true;
}

bool McapFile::VisitChunk(const Chunk& chunk, std::uint64_t chunk_offset, const std::function<bool(const RecordAt&)>& visit,
                          bool& stop, DiagnosticSink& sink) const {
  Bytes records = chunk.records;
  if (!chunk.compression.empty()) {
    const std::string problem = DecompressChunk(chunk.compression, chunk.records, chunk.uncompressed_size, chunk_buffer_);
    if (!problem.empty()) {
      Error(sink, chunk_offset, "Chunk record: " + problem);
      return false;
    }
    records = chunk_buffer_;
  } else if (chunk.records.size() != chunk.uncompressed_size) {
    Error(sink, chunk_offset, fmt::format("Chunk record: uncompressed records of {} bytes, the chunk says {}",
                                          chunk.records.size(), chunk.uncompressed_size));
    return false;
  }
  if (options_.verify_crcs && chunk.uncompressed_crc != 0) {
    const std::uint32_t crc = Crc32(records);
    if (crc != chunk.uncompressed_crc) {
      Error(sink, chunk_offset, fmt::format("Chunk record: its records' CRC-32 is {:#010x}, the chunk says {:#010x}: the "
                                            "chunk is damaged", crc, chunk.uncompressed_crc));
      return false;
    }
  }
  for (std::uint64_t at = 0; at < records.size();) {
    std::uint8_t opcode = 0;
    Bytes content;
    Record record;
    const std::string where = fmt::format("byte {} (chunk), offset {} of its records", chunk_offset, at);
    if (!ReadRecordAt(records, at, records.size(), opcode, content, record, where, sink)) return false;
    const auto op = static_cast<Opcode>(opcode);
    if (op != Opcode::kSchema && op != Opcode::kChannel && op != Opcode::kMessage && !std::holds_alternative<Unknown>(record)) {
      sink.Error(name_, 0, 0, fmt::format("{}: a {} record inside a chunk (chunks hold Schema, Channel and Message records)",
                                          where, RecordName(opcode)));
      return false;
    }
    if (!visit(RecordAt{opcode, chunk_offset, static_cast<std::int64_t>(at), false, &record})) {
      stop = true;
      return true;
    }
    at += kRecordPrefix + content.size();
  }
  return true;
}

bool McapFile::ForEachRecord(const std::function<bool(const RecordAt&)>& visit, DiagnosticSink& sink) const {
  const std::span<const std::byte> bytes = file_->bytes();
  const std::uint64_t end = footer_ ? footer_offset_ + kFooterRecord : footer_offset_;
  bool in_summary = false;
  for (std::uint64_t at = kMagicSize; at < end;) {
    std::uint8_t opcode = 0;
    Bytes content;
    Record record;
    if (!footer_ && at + kRecordPrefix <= end) {
      // A truncated file: the last record may be cut; that ends the reading, with a warning.
      std::uint64_t length = 0;
      std::memcpy(&length, bytes.data() + at + 1, 8);
      if (length > end - at - kRecordPrefix) {
        sink.Warning(name_, 0, 0, fmt::format("byte {}: the file ends inside a {} record of {} bytes; read up to there", at,
                                              RecordName(static_cast<std::uint8_t>(bytes[at])), length));
        return true;
      }
    } else if (!footer_) {
      sink.Warning(name_, 0, 0, fmt::format("byte {}: the file ends inside a record's opcode and length; read up to there", at));
      return true;
    }
    // Records before the footer end where the footer starts: none may reach into it.
    const std::uint64_t limit = footer_ && at < footer_offset_ ? footer_offset_ : end;
    if (!ReadRecordAt(bytes, at, limit, opcode, content, record, fmt::format("byte {}", at), sink)) return false;
    const auto op = static_cast<Opcode>(opcode);
    if (op == Opcode::kFooter && at != footer_offset_) {
      Error(sink, at, fmt::format("a Footer record before the end of the file (the file's Footer is at byte {})", footer_offset_));
      return false;
    }
    if (op == Opcode::kDataEnd && options_.verify_crcs) {
      const std::uint32_t stated = std::get<DataEnd>(record).data_section_crc;
      const std::uint32_t crc = stated != 0 ? Crc32(bytes.first(at)) : 0;
      if (crc != stated) {
        Error(sink, at, fmt::format("DataEnd record: the data section's CRC-32 is {:#010x}, the record says {:#010x}: the "
                                    "data section is damaged", crc, stated));
        return false;
      }
    }
    if (op == Opcode::kAttachment && options_.verify_crcs) {
      const Attachment& attachment = std::get<Attachment>(record);
      if (attachment.crc != 0 && attachment.crc != attachment.computed_crc) {
        Error(sink, at, fmt::format("Attachment record \"{}\": its CRC-32 is {:#010x}, the record says {:#010x}: the "
                                    "attachment is damaged", attachment.name, attachment.computed_crc, attachment.crc));
        return false;
      }
    }
    if (!visit(RecordAt{opcode, at, -1, in_summary, &record})) return true;
    if (op == Opcode::kChunk) {
      if (in_summary) {
        Error(sink, at, "a Chunk record after DataEnd (chunks belong to the data section)");
        return false;
      }
      bool stop = false;
      if (!VisitChunk(std::get<Chunk>(record), at, visit, stop, sink)) return false;
      if (stop) return true;
    }
    if (op == Opcode::kDataEnd) in_summary = true;
    at += kRecordPrefix + content.size();
  }
  return true;
}

bool McapFile::ForEachRecordInChunk(std::uint64_t chunk_offset, std::uint64_t chunk_length,
                                    const std::function<bool(const RecordAt&)>& visit, DiagnosticSink& sink) const {
  std::uint8_t opcode = 0;
  Bytes content;
  Record record;
  if (chunk_offset < kMagicSize || chunk_offset >= footer_offset_) {
    Error(sink, chunk_offset, fmt::format("a chunk index points outside the data section (bytes 8 to {})", footer_offset_));
    return false;
  }
  if (!ReadRecordAt(file_->bytes(), chunk_offset, footer_offset_, opcode, content, record, fmt::format("byte {}", chunk_offset),
                    sink)) {
    return false;
  }
  if (opcode != static_cast<std::uint8_t>(Opcode::kChunk)) {
    Error(sink, chunk_offset, fmt::format("a chunk index points at a {} record, not a Chunk", RecordName(opcode)));
    return false;
  }
  if (chunk_length != 0 && chunk_length != kRecordPrefix + content.size()) {
    Error(sink, chunk_offset, fmt::format("the chunk index says the Chunk record is {} bytes, it is {}", chunk_length,
                                          kRecordPrefix + content.size()));
    return false;
  }
  bool stop = false;
  return VisitChunk(std::get<Chunk>(record), chunk_offset, visit, stop, sink);
}

}  // namespace zmpkit::bag::mcap
