#pragma once
// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib computes it): MCAP's checksum of
// the data section, the summary, each chunk's records and each attachment.

#include <cstddef>
#include <cstdint>
#include <span>

namespace zmpkit::bag {

/// Continues a CRC over more bytes: Crc32(b, Crc32(a)) == Crc32(a + b). Start with 0.
std::uint32_t Crc32(std::span<const std::byte> bytes, std::uint32_t crc = 0);

}  // namespace zmpkit::bag
