#pragma once
// A minimal MCAP writer for the reader's tests: the content the conformance files do not cover
// (lz4 and zstd chunks next to an uncompressed twin, chunk CRCs) and damaged files made on purpose.
// It writes what the specification says, field by field; the real files written by libmcap, the Go
// writer and the conformance suite are the reader's main tests.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <lz4frame.h>
#include <zstd.h>

#include "io/bag/crc32.h"

namespace zmpkit::testing {

class McapTestWriter {
 public:
  using Buffer = std::vector<std::byte>;

  static void U8(Buffer& b, std::uint8_t v) { b.push_back(static_cast<std::byte>(v)); }
  template <typename T>
  static void Int(Buffer& b, T v) {
    const auto* p = reinterpret_cast<const std::byte*>(&v);
    b.insert(b.end(), p, p + sizeof(T));
  }
  static void Str(Buffer& b, const std::string& s) {
    Int<std::uint32_t>(b, static_cast<std::uint32_t>(s.size()));
    const auto* p = reinterpret_cast<const std::byte*>(s.data());
    b.insert(b.end(), p, p + s.size());
  }
  static void Record(Buffer& out, std::uint8_t opcode, const Buffer& content) {
    U8(out, opcode);
    Int<std::uint64_t>(out, content.size());
    out.insert(out.end(), content.begin(), content.end());
  }
  static Buffer Schema(std::uint16_t id, const std::string& name, const std::string& encoding, const std::string& data) {
    Buffer c;
    Int(c, id), Str(c, name), Str(c, encoding), Str(c, data);
    return c;
  }
  static Buffer Channel(std::uint16_t id, std::uint16_t schema_id, const std::string& topic, const std::string& encoding) {
    Buffer c;
    Int(c, id), Int(c, schema_id), Str(c, topic), Str(c, encoding);
    Int<std::uint32_t>(c, 0);  // no metadata
    return c;
  }
  static Buffer Message(std::uint16_t channel, std::uint32_t sequence, std::uint64_t log_time, const std::string& data) {
    Buffer c;
    Int(c, channel), Int(c, sequence), Int(c, log_time), Int(c, log_time);
    const auto* p = reinterpret_cast<const std::byte*>(data.data());
    c.insert(c.end(), p, p + data.size());
    return c;
  }

  /// A file: Header, one Chunk (compression "", "zstd" or "lz4") with a schema, a channel and
  /// `messages` messages on topic "/t" (data "m<i>", log time 10 i), DataEnd (with the data
  /// section's CRC), no summary, Footer.
  static Buffer File(const std::string& compression, int messages, bool chunk_crc = true) {
    Buffer records;
    Record(records, 0x03, Schema(1, "pkg/msg/T", "ros2msg", "int32 x"));
    Record(records, 0x04, Channel(1, 1, "/t", "cdr"));
    for (int i = 0; i < messages; ++i) Record(records, 0x05, Message(1, static_cast<std::uint32_t>(i), 10u * i, "m" + std::to_string(i)));
    Buffer packed = Compress(compression, records);
    Buffer chunk;
    Int<std::uint64_t>(chunk, 0), Int<std::uint64_t>(chunk, messages > 0 ? 10u * (messages - 1) : 0);
    Int<std::uint64_t>(chunk, records.size());
    Int<std::uint32_t>(chunk, chunk_crc ? bag::Crc32(records) : 0);
    Str(chunk, compression);
    Int<std::uint64_t>(chunk, packed.size());
    chunk.insert(chunk.end(), packed.begin(), packed.end());

    Buffer file = Magic();
    Buffer header;
    Str(header, "ros2"), Str(header, "zmpkit test");
    Record(file, 0x01, header);
    Record(file, 0x06, chunk);
    Buffer data_end;
    Int<std::uint32_t>(data_end, bag::Crc32(file));
    Record(file, 0x0F, data_end);
    Buffer footer;
    Int<std::uint64_t>(footer, 0), Int<std::uint64_t>(footer, 0), Int<std::uint32_t>(footer, 0);
    Record(file, 0x02, footer);
    const Buffer magic = Magic();
    file.insert(file.end(), magic.begin(), magic.end());
    return file;
  }

  static Buffer Magic() {
    const std::uint8_t magic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
    return Buffer(reinterpret_cast<const std::byte*>(magic), reinterpret_cast<const std::byte*>(magic) + 8);
  }

  static Buffer Compress(const std::string& compression, const Buffer& in) {
    if (compression == "zstd") {
      Buffer out(ZSTD_compressBound(in.size()));
      out.resize(ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 3));
      return out;
    }
    if (compression == "lz4") {
      Buffer out(LZ4F_compressFrameBound(in.size(), nullptr));
      out.resize(LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), nullptr));
      return out;
    }
    return in;
  }
};

}  // namespace zmpkit::testing
