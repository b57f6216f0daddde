#pragma once
// A whole file's bytes, memory-mapped read-only (no copy: the bag readers hand out views into it,
// and pages not touched, such as attachments skipped, are never read from disk), or bytes a
// caller owns (tests and fuzzers build files in memory).

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace zmpkit::bag {

class FileBytes {
 public:
  /// Maps `path`. On failure returns nullptr and sets `error` (the OS's reason).
  static std::unique_ptr<FileBytes> Map(const std::filesystem::path& path, std::string& error);
  static std::unique_ptr<FileBytes> Own(std::vector<std::byte> bytes);
  ~FileBytes();
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;

  std::span<const std::byte> bytes() const { return {data_, size_}; }

 private:
  FileBytes() = default;
  const std::byte* data_{nullptr};
  std::size_t size_{0};
  bool mapped_{false};
  std::vector<std::byte> owned_;
};

}  // namespace zmpkit::bag
