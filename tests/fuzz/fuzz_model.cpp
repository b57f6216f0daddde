// libFuzzer target for one model format, chosen by extension (ZMPKIT_FUZZ_MODEL_EXT, set per
// target by CMake, e.g. ".lua"): the input is written as `model<ext>` in a fresh directory and
// loaded with LoadRobotModel, which picks the loader by content and extension. Any crash,
// sanitizer report, hang or leak is a bug; diagnostics are the expected outcome. For RBDL Lua
// models this drives arbitrary Lua through the loader's sandbox.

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
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path file = dir / ("model" ZMPKIT_FUZZ_MODEL_EXT);
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (!out) return 0;
  std::fwrite(data, 1, size, out);
  std::fclose(out);
  zmpkit::CountingSink sink;
  (void)zmpkit::LoadRobotModel(file, {}, sink);
  return 0;
}
