// libFuzzer target for one text importer (ZMPKIT_FUZZ_FORMAT, set per target by CMake): the
// input is written to files in a fresh directory and imported with that format forced. Any
// crash, sanitizer report or InternalError is a bug; diagnostics are the expected outcome.
//
// An input is either one file (written as ZMPKIT_FUZZ_FILE) or, when it starts with "=== ",
// several: each "=== <name>\n" line starts a file of that name (letters, digits and "._()-"
// only), so a manifest can come with its CSV and a .pos with its .zmp and .waist. The first file
// is the one imported. The seeds in tests/fuzz/seeds/ use both forms.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "zmpkit/io/importer.h"

namespace {

bool SafeName(std::string_view name) {
  if (name.empty() || name.size() > 64 || name.front() == '.') return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '(' || c == ')' || c == '-';
    if (!ok) return false;
  }
  return true;
}

// (name, contents) of each file the input describes.
std::vector<std::pair<std::string, std::string_view>> Files(std::string_view input) {
  std::vector<std::pair<std::string, std::string_view>> files;
  constexpr std::string_view kMark = "=== ";
  if (!input.starts_with(kMark)) {
    files.emplace_back(ZMPKIT_FUZZ_FILE, input);
    return files;
  }
  std::size_t at = 0;
  while (at < input.size()) {
    const std::size_t name_end = input.find('\n', at);
    if (name_end == std::string_view::npos) break;
    const std::string name(input.substr(at + kMark.size(), name_end - at - kMark.size()));
    std::size_t next = input.find("\n=== ", name_end);
    const std::size_t body_end = next == std::string_view::npos ? input.size() : next + 1;
    if (SafeName(name)) files.emplace_back(name, input.substr(name_end + 1, body_end - name_end - 1));
    at = body_end;
  }
  if (files.empty()) files.emplace_back(ZMPKIT_FUZZ_FILE, input);
  return files;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("zmpkit_fuzz_" ZMPKIT_FUZZ_FORMAT "_" + std::to_string(getpid()));
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir, ec);
  const auto files = Files(std::string_view(reinterpret_cast<const char*>(data), size));
  for (const auto& [name, contents] : files) {
    std::FILE* file = std::fopen((dir / name).c_str(), "wb");
    if (!file) return 0;
    std::fwrite(contents.data(), 1, contents.size(), file);
    std::fclose(file);
  }
  zmpkit::CountingSink sink;
  zmpkit::ImportOptions options;
  options.format = ZMPKIT_FUZZ_FORMAT;
  (void)zmpkit::ImportTrial(dir / files.front().first, options, sink);
  return 0;
}
