#pragma once
// Where tests find their data. Tests that need the real public files in ../shared/data call
// SharedDataOrSkip() and skip with a message when a fresh clone does not have them.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace zmpkit::testing {

/// tests/data/<relative>
std::filesystem::path TestData(const std::string& relative);
/// samples/<relative>
std::filesystem::path Samples(const std::string& relative);
/// ../shared/data/<relative>; empty when the file is not there.
std::filesystem::path SharedData(const std::string& relative);
/// The built zmpkit executable.
std::filesystem::path CliPath();

/// A sample trial's name as a test name (GoogleTest's names take no '-'): for the name generator
/// of a suite instantiated over sample trials.
inline std::string TestNameOf(const ::testing::TestParamInfo<std::string>& param) {
  std::string name = param.param;
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

}  // namespace zmpkit::testing

/// Skips the current test, with a message, when ../shared/data/<relative> is absent.
#define ZMPKIT_SHARED_DATA_OR_SKIP(var, relative)                                          \
  const std::filesystem::path var = ::zmpkit::testing::SharedData(relative);              \
  if (var.empty()) GTEST_SKIP() << "../shared/data/" << (relative)                       \
                                << " is not beside this checkout (a fresh clone has no ../shared)"
