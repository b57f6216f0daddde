// Damaged and unusual MCAP files made by the test: cut short, CRCs that do not match, an unknown
// compression, lengths and counts no file can hold. Each must give a clear error naming the byte
// offset (and never crash or allocate what the file claims); lz4 and zstd chunks must give the
// same messages as their uncompressed twin.

#include <algorithm>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/bag/chunk_decompress.h"
#include "io/bag/crc32.h"
#include "io/bag/mcap_bag.h"
#include "io/bag/mcap_reader.h"
#include "io/bag/mcap_test_writer.h"
#include "support/diagnostics_text.h"
#include "support/test_paths.h"

namespace zmpkit::bag {
namespace {

using testing::McapTestWriter;
using Buffer = std::vector<std::byte>;

Buffer ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Buffer bytes(chars.size());
  std::memcpy(bytes.data(), chars.data(), chars.size());
  return bytes;
}

std::size_t Find(const Buffer& bytes, const std::string& text, std::size_t from = 0) {
  const auto* p = reinterpret_cast<const std::byte*>(text.data());
  const auto it = std::search(bytes.begin() + static_cast<std::ptrdiff_t>(from), bytes.end(), p, p + text.size());
  return it == bytes.end() ? std::string::npos : static_cast<std::size_t>(it - bytes.begin());
}

struct Read {
  bool opened{false}, ok{false};
  std::vector<std::string> data;
  CollectingSink sink;
};

std::unique_ptr<Read> ReadAll(Buffer bytes, mcap::ReadOptions options = {}) {
  auto read = std::make_unique<Read>();
  auto file = mcap::McapFile::FromBytes(std::move(bytes), "test.mcap", options, read->sink);
  if (!file) return read;
  read->opened = true;
  auto bag = McapBag(std::move(file), {options, McapBagOptions::Strategy::kScan});
  read->ok = bag->ReadMessages(
      [&](const BagMessage& m) {
        read->data.emplace_back(reinterpret_cast<const char*>(m.data.data()), m.data.size());
        return true;
      },
      read->sink);
  return read;
}

std::vector<std::string> Expected(int n) {
  std::vector<std::string> data;
  for (int i = 0; i < n; ++i) data.push_back("m" + std::to_string(i));
  return data;
}

TEST(McapDamaged, Crc32IsZlibs) {
  // The check value of CRC-32/ISO-HDLC (zlib's crc32): "123456789" -> 0xCBF43926, in pieces too.
  const std::string text = "123456789";
  const auto* p = reinterpret_cast<const std::byte*>(text.data());
  EXPECT_EQ(Crc32({p, 9}), 0xCBF43926u);
  EXPECT_EQ(Crc32({p + 4, 5}, Crc32({p, 4})), 0xCBF43926u);
  EXPECT_EQ(Crc32({}), 0u);
}

TEST(McapDamaged, Lz4AndZstdChunksGiveTheMessagesOfTheUncompressedTwin) {
  for (const char* compression : {"", "zstd", "lz4"}) {
    SCOPED_TRACE(compression);
    auto read = ReadAll(McapTestWriter::File(compression, 200));
    EXPECT_TRUE(read->ok) << testing::AllDiagnostics(read->sink);
    EXPECT_EQ(read->sink.diagnostics().size(), 0u) << testing::AllDiagnostics(read->sink);
    EXPECT_EQ(read->data, Expected(200));
  }
}

TEST(McapDamaged, NotAnMcapFileSaysSo) {
  const std::string text = "time,q0\n0,1\n";
  auto read = ReadAll(Buffer(reinterpret_cast<const std::byte*>(text.data()), reinterpret_cast<const std::byte*>(text.data()) + text.size()));
  EXPECT_FALSE(read->opened);
  EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kError, "not an MCAP file")) << testing::AllDiagnostics(read->sink);
  EXPECT_EQ(read->sink.diagnostics().at(0).path, "test.mcap");
}

TEST(McapDamaged, EveryTruncationIsAnErrorOrWithAllowTruncatedTheWholeRecordsBeforeTheCut) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "mcap-conformance/TenMessages/TenMessages.mcap");
  const Buffer whole = ReadBytes(path);
  // The fifth message's record (sequence 4) starts where its opcode is; messages are 34-byte records.
  for (std::size_t cut = 0; cut < whole.size(); ++cut) {
    SCOPED_TRACE(cut);
    const Buffer part(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(cut));
    auto strict = ReadAll(part);
    EXPECT_FALSE(strict->opened && strict->ok && strict->sink.diagnostics().empty());
    EXPECT_TRUE(strict->sink.has_errors());
    mcap::ReadOptions lenient;
    lenient.allow_truncated = true;
    auto read = ReadAll(part, lenient);
    if (cut < 8 + 9) {  // no magic or no whole header: nothing to read
      EXPECT_TRUE(read->sink.has_errors()) << testing::AllDiagnostics(read->sink);
      continue;
    }
    if (!read->opened) {
      // Only a header cut inside may fail; anything later reads the whole records before the cut.
      EXPECT_LT(cut, 8u + 9 + 8 + 1) << testing::AllDiagnostics(read->sink);
      continue;
    }
    EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kWarning, "cut short")) << testing::AllDiagnostics(read->sink);
    EXPECT_LE(read->data.size(), 10u);
    for (const std::string& data : read->data) EXPECT_EQ(data, "\x01\x02\x03");
  }
  // Cut just after the last message record, before DataEnd: all ten messages, a warning.
  const std::size_t data_end = whole.size() - 8 - 29 - 13;
  mcap::ReadOptions lenient;
  lenient.allow_truncated = true;
  auto read = ReadAll(Buffer(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(data_end)), lenient);
  EXPECT_TRUE(read->ok) << testing::AllDiagnostics(read->sink);
  EXPECT_EQ(read->data.size(), 10u) << testing::AllDiagnostics(read->sink);
}

TEST(McapDamaged, AFlippedMessageByteFailsTheDataSectionCrcAtDataEnd) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "mcap-conformance/OneMessage/OneMessage.mcap");
  Buffer bytes = ReadBytes(path);
  const std::size_t data = Find(bytes, "\x01\x02\x03");
  ASSERT_NE(data, std::string::npos);
  bytes[data + 1] = std::byte{0x7F};
  const std::size_t data_end = bytes.size() - 8 - 29 - 13;  // DataEnd's 13 bytes precede the footer
  ASSERT_EQ(bytes[data_end], std::byte{0x0F});
  auto read = ReadAll(bytes);
  EXPECT_FALSE(read->ok);
  const Diagnostic* error = testing::FindDiagnostic(read->sink, Severity::kError, "data section's CRC-32");
  ASSERT_NE(error, nullptr) << testing::AllDiagnostics(read->sink);
  EXPECT_NE(error->message.find("byte " + std::to_string(data_end) + ":"), std::string::npos) << error->message;
  // With the checks off the changed byte is read as it is.
  mcap::ReadOptions unchecked;
  unchecked.verify_crcs = false;
  auto lax = ReadAll(bytes, unchecked);
  EXPECT_TRUE(lax->ok) << testing::AllDiagnostics(lax->sink);
  ASSERT_EQ(lax->data.size(), 1u);
  EXPECT_EQ(lax->data[0], "\x01\x7F\x03");
}

TEST(McapDamaged, AFlippedByteInAChunkFailsTheChunkCrcNamingTheChunk) {
  Buffer bytes = McapTestWriter::File("", 5);
  const std::size_t at = Find(bytes, "m3");
  ASSERT_NE(at, std::string::npos);
  bytes[at + 1] = std::byte{'9'};
  const std::size_t chunk = 8 + 9 + 4 + 4 + 4 + 11;  // magic, the Header record (profile "ros2", library "zmpkit test")
  ASSERT_EQ(bytes[chunk], std::byte{0x06});
  auto read = ReadAll(bytes);
  EXPECT_FALSE(read->ok);
  const Diagnostic* error = testing::FindDiagnostic(read->sink, Severity::kError, "records' CRC-32");
  ASSERT_NE(error, nullptr) << testing::AllDiagnostics(read->sink);
  EXPECT_NE(error->message.find("byte " + std::to_string(chunk) + ": Chunk record"), std::string::npos) << error->message;
  EXPECT_TRUE(read->data.empty()) << "a damaged chunk delivers none of its messages";
}

TEST(McapDamaged, AFlippedAttachmentByteFailsItsCrc) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "mcap-conformance/OneAttachment/OneAttachment.mcap");
  Buffer bytes = ReadBytes(path);
  const std::size_t data = Find(bytes, "\x01\x02\x03");
  ASSERT_NE(data, std::string::npos);
  bytes[data] = std::byte{0x55};
  auto read = ReadAll(bytes);
  EXPECT_FALSE(read->ok);
  EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kError, "Attachment record \"myFile\": its CRC-32"))
      << testing::AllDiagnostics(read->sink);
}

TEST(McapDamaged, AFlippedSummaryByteFailsTheSummaryCrcWhenOpened) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "mcap-conformance/TenMessages/TenMessages-ch-chx-mx-rch-rsh-st-sum.mcap");
  Buffer bytes = ReadBytes(path);
  // The summary starts at byte 683 (the Footer's summary_start in the .json); its first record is
  // the Schema, whose name "Example" is flipped.
  const std::size_t name = Find(bytes, "Example", 683);
  ASSERT_NE(name, std::string::npos);
  bytes[name] = std::byte{'e'};
  auto read = ReadAll(bytes);
  EXPECT_FALSE(read->opened);
  EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kError, "byte 683: the summary's CRC-32")) << testing::AllDiagnostics(read->sink);
}

TEST(McapDamaged, AnUnknownCompressionIsAnErrorNamingIt) {
  // The writer stores a "bz2" chunk's records as they are: only the name matters here.
  const Buffer bytes = McapTestWriter::File("bz2", 2);
  auto read = ReadAll(bytes);
  EXPECT_FALSE(read->ok);
  EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kError, "unknown compression \"bz2\"")) << testing::AllDiagnostics(read->sink);
}

TEST(McapDamaged, CorruptCompressedStreamsAreErrors) {
  for (const char* compression : {"zstd", "lz4"}) {
    SCOPED_TRACE(compression);
    Buffer bytes = McapTestWriter::File(compression, 50);
    // Damage the middle of the compressed records (after the chunk's fixed fields).
    const std::size_t chunk = 8 + 9 + 4 + 4 + 4 + 11;
    const std::size_t records = chunk + 9 + 8 + 8 + 8 + 4 + 4 + std::strlen(compression) + 8;
    for (std::size_t i = records + 4; i < records + 40; ++i) bytes[i] ^= std::byte{0x5A};
    auto read = ReadAll(bytes);
    EXPECT_FALSE(read->ok);
    EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kError, "byte " + std::to_string(chunk) + ": Chunk record"))
        << testing::AllDiagnostics(read->sink);
  }
}

TEST(McapDamaged, AbsurdLengthsAndSizesAreRefusedBeforeAllocating) {
  {  // a record length of 2^63
    Buffer bytes = McapTestWriter::File("", 1);
    const std::uint64_t huge = 1ull << 63;
    std::memcpy(bytes.data() + 8 + 9 + 4 + 4 + 4 + 11 + 1, &huge, 8);  // the chunk record's length
    auto read = ReadAll(bytes);
    EXPECT_FALSE(read->ok);
    EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kError, "Chunk record of 9223372036854775808 bytes runs past the end of the file's records"))
        << testing::AllDiagnostics(read->sink);
  }
  for (const char* compression : {"zstd", "lz4"}) {  // a chunk claiming 1 TiB of records
    Buffer bytes = McapTestWriter::File(compression, 3);
    const std::uint64_t huge = 1ull << 40;
    std::memcpy(bytes.data() + 8 + 9 + 4 + 4 + 4 + 11 + 9 + 16, &huge, 8);  // uncompressed_size
    auto read = ReadAll(bytes);
    EXPECT_FALSE(read->ok);
    EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kError, "the chunk says its records are 1099511627776 bytes, more than"))
        << testing::AllDiagnostics(read->sink);
  }
  {  // a string length beyond its record (the Header's profile)
    Buffer bytes = McapTestWriter::File("", 1);
    const std::uint32_t huge = 0xFFFFFFF0u;
    std::memcpy(bytes.data() + 8 + 9, &huge, 4);
    auto read = ReadAll(bytes);
    EXPECT_FALSE(read->opened);
    EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kError, "Header record: field profile: its length runs past the record's end"))
        << testing::AllDiagnostics(read->sink);
  }
}

TEST(McapDamaged, AChunkIndexPointingAtTheWrongPlaceIsAnError) {
  ZMPKIT_SHARED_DATA_OR_SKIP(path, "mcap-conformance/TenMessages/TenMessages-ch-chx-mx.mcap");
  const Buffer whole = ReadBytes(path);
  CollectingSink sink;
  auto file = mcap::McapFile::FromBytes(whole, "test.mcap", {}, sink);
  ASSERT_TRUE(file) << testing::AllDiagnostics(sink);
  // The .json: the chunk starts at byte 25 and is 470 bytes long.
  EXPECT_FALSE(file->ForEachRecordInChunk(25, 471, [](const mcap::RecordAt&) { return true; }, sink));
  EXPECT_TRUE(testing::HasDiagnostic(sink, Severity::kError, "byte 25: the chunk index says the Chunk record is 471 bytes, it is 470"))
      << testing::AllDiagnostics(sink);
  sink.Clear();
  EXPECT_FALSE(file->ForEachRecordInChunk(8, 0, [](const mcap::RecordAt&) { return true; }, sink));
  EXPECT_TRUE(testing::HasDiagnostic(sink, Severity::kError, "byte 8: a chunk index points at a Header record, not a Chunk"))
      << testing::AllDiagnostics(sink);
  sink.Clear();
  int records = 0;
  EXPECT_TRUE(file->ForEachRecordInChunk(25, 470, [&](const mcap::RecordAt&) { return ++records, true; }, sink));
  EXPECT_EQ(records, 12) << "a Schema, a Channel and ten Messages";
}

TEST(McapDamaged, ARecordReachingIntoTheFooterIsAnError) {
  Buffer bytes = McapTestWriter::File("", 1);
  // DataEnd (13 bytes) sits just before the footer (29) and the magic (8): make it 1 byte longer.
  const std::size_t data_end = bytes.size() - 8 - 29 - 13;
  ASSERT_EQ(bytes[data_end], std::byte{0x0F});
  const std::uint64_t longer = 5;
  std::memcpy(bytes.data() + data_end + 1, &longer, 8);
  auto read = ReadAll(bytes);
  EXPECT_FALSE(read->ok);
  EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kError, "byte " + std::to_string(data_end) +
                                                                       ": DataEnd record of 5 bytes runs past the end of the file's records"))
      << testing::AllDiagnostics(read->sink);
}

TEST(McapDamaged, AMessageOnAnUndefinedChannelIsAnError) {
  Buffer file = McapTestWriter::Magic();
  McapTestWriter::Buffer header;
  McapTestWriter::Str(header, ""), McapTestWriter::Str(header, "");
  McapTestWriter::Record(file, 0x01, header);
  const std::size_t message = file.size();
  McapTestWriter::Record(file, 0x05, McapTestWriter::Message(7, 0, 0, "x"));
  McapTestWriter::Buffer data_end, footer;
  McapTestWriter::Int<std::uint32_t>(data_end, 0);
  McapTestWriter::Record(file, 0x0F, data_end);
  McapTestWriter::Int<std::uint64_t>(footer, 0), McapTestWriter::Int<std::uint64_t>(footer, 0), McapTestWriter::Int<std::uint32_t>(footer, 0);
  McapTestWriter::Record(file, 0x02, footer);
  const Buffer magic = McapTestWriter::Magic();
  file.insert(file.end(), magic.begin(), magic.end());
  auto read = ReadAll(file);
  EXPECT_FALSE(read->ok);
  EXPECT_TRUE(testing::HasDiagnostic(read->sink, Severity::kError,
                                     "byte " + std::to_string(message) + ": a Message on channel 7, which no Channel record"))
      << testing::AllDiagnostics(read->sink);
}

TEST(McapDamaged, DecompressChunkChecksTheStatedSize) {
  const std::string text(1000, 'a');
  const Buffer in(reinterpret_cast<const std::byte*>(text.data()), reinterpret_cast<const std::byte*>(text.data()) + text.size());
  for (const char* compression : {"zstd", "lz4"}) {
    SCOPED_TRACE(compression);
    const Buffer packed = McapTestWriter::Compress(compression, in);
    Buffer out;
    EXPECT_EQ(DecompressChunk(compression, packed, 1000, out), "");
    EXPECT_EQ(out, in);
    const std::string more = DecompressChunk(compression, packed, 999, out);
    EXPECT_NE(more.find("more than the stated 999 bytes"), std::string::npos) << more;
    EXPECT_NE(DecompressChunk(compression, packed, 1001, out), "") << "less than stated";
  }
  Buffer out;
  EXPECT_NE(DecompressChunk("", in, 999, out), "");
}

}  // namespace
}  // namespace zmpkit::bag
