#pragma once
/// @file
/// Content hashes for incremental reports: a trial whose input bytes, settings and zmpkit version
/// hash as before is not recomputed. FNV-1a, 64 bits: a change detector, not a defence against
/// someone forging inputs.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace zmpkit::reports {

class ContentHash {
 public:
  void Add(std::string_view bytes);
  /// Adds the length first, so ("ab", "c") and ("a", "bc") differ.
  void AddField(std::string_view bytes);
  std::uint64_t value() const { return state_; }
  /// 16 lower-case hex digits.
  std::string Hex() const;

 private:
  std::uint64_t state_{0xcbf29ce484222325ULL};
};

/// The hex hash of a file's bytes; nullopt when it cannot be read.
std::optional<std::string> HashFile(const std::filesystem::path& path);

}  // namespace zmpkit::reports
