// zstd (libzstd) and LZ4 frames (liblz4's lz4frame): the two compressions MCAP writers use.

#include "io/bag/chunk_decompress.h"

#include <cstring>
#include <memory>

#include <fmt/format.h>
#include <lz4frame.h>
#define ZSTD_STATIC_LINKING_ONLY  // ZSTD_decompressBound (exported by Debian's libzstd 1.5)
#include <zstd.h>
#include <zstd_errors.h>

namespace zmpkit::bag {

bool IsKnownCompression(std::string_view compression) {
  return compression.empty() || compression == "zstd" || compression == "lz4";
}

namespace {

std::string Zstd(std::span<const std::byte> in, std::vector<std::byte>& out) {
  // A context per thread, reused: creating one per chunk costs more than small chunks take.
  thread_local std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> context(ZSTD_createDCtx(), &ZSTD_freeDCtx);
  if (!context) return "zstd: out of memory for a decompression context";
  const std::size_t written = ZSTD_decompressDCtx(context.get(), out.data(), out.size(), in.data(), in.size());
  if (ZSTD_getErrorCode(written) == ZSTD_error_dstSize_tooSmall) return fmt::format("zstd: more than the stated {} bytes", out.size());
  if (ZSTD_isError(written)) return fmt::format("zstd: {}", ZSTD_getErrorName(written));
  if (written != out.size()) return fmt::format("zstd: {} bytes decompressed, the chunk says {}", written, out.size());
  return {};
}

std::string Lz4(std::span<const std::byte> in, std::vector<std::byte>& out) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) return "lz4: no decompression context";
  std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> context(raw, &LZ4F_freeDecompressionContext);
  std::size_t in_pos = 0, out_pos = 0;
  while (in_pos < in.size()) {
    std::size_t in_size = in.size() - in_pos;
    std::size_t out_size = out.size() - out_pos;
    const std::size_t hint = LZ4F_decompress(context.get(), out.data() + out_pos, &out_size, in.data() + in_pos, &in_size, nullptr);
    if (LZ4F_isError(hint)) return fmt::format("lz4: {}", LZ4F_getErrorName(hint));
    in_pos += in_size;
    out_pos += out_size;
    if (hint == 0) break;  // end of the frame
    if (in_size == 0 && out_size == 0) return fmt::format("lz4: more than the stated {} bytes, or a truncated frame", out.size());
  }
  if (out_pos != out.size()) return fmt::format("lz4: {} bytes decompressed, the chunk says {}", out_pos, out.size());
  return {};
}

}  // namespace

std::string DecompressChunk(std::string_view compression, std::span<const std::byte> compressed,
                            std::size_t uncompressed_size, std::vector<std::byte>& out) {
  if (!IsKnownCompression(compression)) {
    return fmt::format("unknown compression \"{}\" (zmpkit reads \"\", \"zstd\" and \"lz4\")", compression);
  }
  // A stated size no stream of this length can expand to is refused before anything is allocated.
  const unsigned long long bound = compression == "zstd" ? ZSTD_decompressBound(compressed.data(), compressed.size())
                                   : compression == "lz4" ? 255ull * compressed.size() + 65536ull
                                                          : compressed.size();
  if (compression == "zstd" && bound == ZSTD_CONTENTSIZE_ERROR) return "zstd: not a zstd stream (bad frame header)";
  if (uncompressed_size > bound) {
    return fmt::format("the chunk says its records are {} bytes, more than {} bytes of {} can hold ({} at most)",
                       uncompressed_size, compressed.size(), compression.empty() ? "uncompressed data" : compression, bound);
  }
  out.resize(uncompressed_size);
  if (compression.empty()) {
    if (compressed.size() != uncompressed_size) {
      return fmt::format("an uncompressed chunk of {} bytes says its records are {}", compressed.size(), uncompressed_size);
    }
    if (uncompressed_size > 0) std::memcpy(out.data(), compressed.data(), uncompressed_size);
    return {};
  }
  return compression == "zstd" ? Zstd(compressed, out) : Lz4(compressed, out);
}

}  // namespace zmpkit::bag
