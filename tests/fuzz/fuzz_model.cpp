// libFuzzer target for one robot-model reader (set per target by CMake): the input is written to
// a file named ZMPKIT_FUZZ_FILE in a fresh directory and loaded with LoadRobotModel, which picks
// the reader by content and name. Any crash, sanitizer report or exception is a bug;
// diagnostics are the expected outcome.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "zmpkit/model/loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("zmpkit_fuzz_model_" + std::to_string(getpid()));
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path path = dir / ZMPKIT_FUZZ_FILE;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return 0;
  std::fwrite(data, 1, size, file);
  std::fclose(file);
  zmpkit::CountingSink sink;
  (void)zmpkit::LoadRobotModel(path, {}, sink);
  return 0;
}
