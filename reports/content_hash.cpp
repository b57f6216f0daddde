#include "zmpkit/reports/content_hash.h"

#include <array>
#include <fstream>

#include <fmt/format.h>

namespace zmpkit::reports {

void ContentHash::Add(std::string_view bytes) {
  for (unsigned char c : bytes) {
    state_ ^= c;
    state_ *= 0x100000001b3ULL;
  }
}

void ContentHash::AddField(std::string_view bytes) {
  Add(fmt::format("{}:", bytes.size()));
  Add(bytes);
}

std::string ContentHash::Hex() const { return fmt::format("{:016x}", state_); }

std::optional<std::string> HashFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  ContentHash hash;
  std::array<char, 1 << 16> buffer;
  while (in) {
    in.read(buffer.data(), buffer.size());
    hash.Add(std::string_view(buffer.data(), static_cast<std::size_t>(in.gcount())));
  }
  if (in.bad()) return std::nullopt;
  return hash.Hex();
}

}  // namespace zmpkit::reports
