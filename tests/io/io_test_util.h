#pragma once
// Helpers for the importer tests: small inline files in a fresh temporary folder.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::testing {

/// A fresh, empty folder for the current test.
inline std::filesystem::path FreshDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "zmpkit_io" / (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

/// Every diagnostic, formatted, one per line (for failure messages and substring checks).
inline std::string AllText(const CollectingSink& sink) {
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += Format(d) + "\n";
  return text;
}

}  // namespace zmpkit::testing
