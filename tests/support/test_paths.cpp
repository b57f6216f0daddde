#include "support/test_paths.h"

namespace zmpkit::testing {

std::filesystem::path TestData(const std::string& relative) {
  return std::filesystem::path(ZMPKIT_TEST_DATA_DIR) / relative;
}
std::filesystem::path Samples(const std::string& relative) {
  return std::filesystem::path(ZMPKIT_SAMPLES_DIR) / relative;
}
std::filesystem::path SharedData(const std::string& relative) {
  std::filesystem::path path = std::filesystem::path(ZMPKIT_SHARED_DATA_DIR) / relative;
  std::error_code ec;
  return std::filesystem::exists(path, ec) ? path : std::filesystem::path{};
}
std::filesystem::path CliPath() { return ZMPKIT_CLI_PATH; }

}  // namespace zmpkit::testing
