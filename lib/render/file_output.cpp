#include "render/file_output.h"

#include <cerrno>
#include <cstdio>
#include <system_error>

namespace zmpkit::render {

namespace {

std::string ErrnoMessage() { return std::error_code(errno, std::generic_category()).message(); }

}  // namespace

std::string WriteFileBytes(const std::filesystem::path& path, std::string_view bytes) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return ErrnoMessage();
  const std::size_t written = bytes.empty() ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), file);
  std::string error = written == bytes.size() ? std::string() : ErrnoMessage();
  if (std::fclose(file) != 0 && error.empty()) error = ErrnoMessage();
  if (!error.empty()) {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
  return error;
}

}  // namespace zmpkit::render
