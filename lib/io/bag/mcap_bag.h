#pragma once
// An MCAP file as a bag (bag.h): channels become topics, with their schemas' names and texts.

#include <memory>

#include "io/bag/bag.h"
#include "io/bag/mcap_reader.h"

namespace zmpkit::bag {

struct McapBagOptions {
  mcap::ReadOptions read;
  /// How messages are found. kScan walks the whole data section (works for every file, with or
  /// without an index); kChunkIndex goes from chunk to chunk by the summary's chunk indexes (an
  /// error when the file has none). Both deliver the same messages in file order.
  enum class Strategy { kScan, kChunkIndex };
  Strategy strategy{Strategy::kScan};
};

/// Opens `path` as a bag; nullptr after an error to `sink`.
std::unique_ptr<BagReader> OpenMcapBag(const std::filesystem::path& path, const McapBagOptions& options, DiagnosticSink& sink);
/// The same over an MCAP file already opened (tests, fuzzers).
std::unique_ptr<BagReader> McapBag(std::unique_ptr<mcap::McapFile> file, const McapBagOptions& options);

}  // namespace zmpkit::bag
