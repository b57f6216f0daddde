#pragma once
// Decompression of a bag chunk whose uncompressed size the container states (MCAP chunks: "" for
// none, "zstd", "lz4" as LZ4 frames). The output is exactly that size or the call fails with why.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace zmpkit::bag {

/// True for the compressions DecompressChunk knows.
bool IsKnownCompression(std::string_view compression);

/// Decompresses `compressed` into `out` (resized to `uncompressed_size`, its storage reused from
/// call to call). Returns an empty string on success, else what went wrong (an unknown
/// compression, a corrupt stream, a size other than the stated one).
std::string DecompressChunk(std::string_view compression, std::span<const std::byte> compressed,
                            std::size_t uncompressed_size, std::vector<std::byte>& out);

}  // namespace zmpkit::bag
