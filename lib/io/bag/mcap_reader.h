#pragma once
// zmpkit's own MCAP reader, record level: the file's framing (magic at both ends, the footer, the
// summary and its CRC), then every record in file order with chunks opened (decompressed, their CRC
// checked). Every length is checked against the file (or the chunk) before it is used; every
// problem is an error naming the file and the byte offset of the record.
// The message level (topics and messages, for the importers) is mcap_bag.h.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/bag/file_bytes.h"
#include "io/bag/mcap_records.h"
#include "zmpkit/core/diagnostics.h"

namespace zmpkit::bag::mcap {

struct ReadOptions {
  /// Checks the data section's, the summary's, each chunk's and each attachment's CRC (where the
  /// writer stored one, i.e. not 0). A mismatch is an error.
  bool verify_crcs{true};
  /// A file cut short (no footer and trailing magic: a recorder that died) is read as far as its
  /// records are whole, with a warning naming where it ends; otherwise it is an error.
  bool allow_truncated{false};
};

/// Where a record was found.
struct RecordAt {
  std::uint8_t opcode{0};
  std::uint64_t offset{0};  ///< byte offset in the file of the record, or of its chunk
  /// For a record inside a chunk: its offset in the chunk's uncompressed records (what a
  /// MessageIndex points at); -1 for a record outside chunks.
  std::int64_t offset_in_chunk{-1};
  bool in_summary{false};  ///< after DataEnd (summary, summary offsets, footer)
  const Record* record{nullptr};
};

/// The summary section's records, read when the footer points at one (and its CRC matches).
struct Summary {
  bool present{false};
  std::vector<Schema> schemas;  ///< data views into the file
  std::vector<Channel> channels;
  std::vector<ChunkIndex> chunk_indexes;
  std::vector<AttachmentIndex> attachment_indexes;
  std::vector<MetadataIndex> metadata_indexes;
  std::optional<Statistics> statistics;
};

class McapFile {
 public:
  /// Maps the file and checks its framing and summary. nullptr after an error to `sink`.
  static std::unique_ptr<McapFile> Open(const std::filesystem::path& path, const ReadOptions& options, DiagnosticSink& sink);
  /// The same over bytes in memory; `name` stands for the path in diagnostics.
  static std::unique_ptr<McapFile> FromBytes(std::vector<std::byte> bytes, std::string name, const ReadOptions& options,
                                             DiagnosticSink& sink);

  /// Calls `visit` for every record in file order: a Chunk record, then the records it holds, then
  /// what follows the chunk; after DataEnd the summary's records and the Footer. `visit` returns
  /// false to stop early. Returns false after an error (reported to `sink`; records before it were
  /// visited). Views in a record are valid during the call only.
  bool ForEachRecord(const std::function<bool(const RecordAt&)>& visit, DiagnosticSink& sink) const;

  /// Visits the records of the chunk at `chunk_offset` (which must be a Chunk record of
  /// `chunk_length` bytes, opcode and length included; 0: not checked), as ForEachRecord would.
  /// For readers that go by the chunk index.
  bool ForEachRecordInChunk(std::uint64_t chunk_offset, std::uint64_t chunk_length,
                            const std::function<bool(const RecordAt&)>& visit, DiagnosticSink& sink) const;

  const Header& header() const { return header_; }
  const std::optional<Footer>& footer() const { return footer_; }
  const Summary& summary() const { return summary_; }
  const std::string& name() const { return name_; }
  std::uint64_t size() const { return file_->bytes().size(); }

 private:
  McapFile() = default;
  static std::unique_ptr<McapFile> Check(std::unique_ptr<FileBytes> file, std::string name, const ReadOptions& options,
                                         DiagnosticSink& sink);
  bool ReadSummary(DiagnosticSink& sink);
  // Reads the record at `offset` of `bytes` (which end at `end`): the opcode, length and content.
  bool ReadRecordAt(std::span<const std::byte> bytes, std::uint64_t offset, std::uint64_t end, std::uint8_t& opcode,
                    Bytes& content, Record& record, const std::string& where, DiagnosticSink& sink) const;
  bool VisitChunk(const Chunk& chunk, std::uint64_t chunk_offset, const std::function<bool(const RecordAt&)>& visit,
                  bool& stop, DiagnosticSink& sink) const;
  void Error(DiagnosticSink& sink, std::uint64_t offset, const std::string& message) const;

  std::unique_ptr<FileBytes> file_;
  std::string name_;
  ReadOptions options_;
  Header header_;
  std::optional<Footer> footer_;
  std::uint64_t footer_offset_{0};  ///< where the footer record starts; the end of the records
  Summary summary_;
  mutable std::vector<std::byte> chunk_buffer_;  // decompressed chunk records, reused chunk to chunk
};

}  // namespace zmpkit::bag::mcap
