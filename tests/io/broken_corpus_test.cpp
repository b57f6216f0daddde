// The corpus of broken inputs in tests/data/io/broken/: each input beside a `.expected` file whose
// lines must each appear among the formatted diagnostics. Every input must be reported, never
// crash (the sanitizer build runs this too), and whatever is imported must account for every row.

#include <fstream>

#include <gtest/gtest.h>

#include "io/io_test_util.h"
#include "support/test_paths.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

using testing::AllText;

std::vector<std::string> ExpectedLines(const std::filesystem::path& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

TEST(BrokenCorpus, EachInputGivesItsExpectedDiagnostics) {
  const std::filesystem::path dir = testing::TestData("io/broken");
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::filesystem::path input = entry.path();
    if (input.extension() == ".expected") continue;
    std::filesystem::path expected = input;
    expected += ".expected";
    if (!std::filesystem::exists(expected)) expected = std::filesystem::path(input).replace_extension(".expected");
    ASSERT_TRUE(std::filesystem::exists(expected)) << "no .expected beside " << input;
    SCOPED_TRACE(input.filename().string());
    CollectingSink sink;
    const auto imported = ImportTrial(input, {}, sink);
    const std::string text = AllText(sink);
    bool expects_error = false;
    for (const std::string& line : ExpectedLines(expected)) {
      EXPECT_NE(text.find(line), std::string::npos) << "expected: " << line << "\ngot:\n" << text;
      expects_error = expects_error || line.find(": error: ") != std::string::npos;
    }
    EXPECT_EQ(!imported, expects_error) << text;
    if (imported) {
      for (const FileReport& f : imported->report.files) EXPECT_EQ(f.rows_kept + f.dropped_total(), f.rows_read) << f.path;
    }
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(BrokenCorpus, UnreadablePaths) {
  CollectingSink sink;
  EXPECT_FALSE(ImportTrial("/nonexistent/zmpkit/walk.pos", {}, sink));
  EXPECT_NE(AllText(sink).find("/nonexistent/zmpkit/walk.pos: error: no such file or directory"), std::string::npos) << AllText(sink);
  sink.Clear();
  const auto dir = testing::FreshDir();
  std::filesystem::create_directories(dir / "walk.pos");  // a folder where a file is expected
  ImportOptions options;
  options.format = "hrpsys_seqplay";
  EXPECT_FALSE(ImportTrial(dir / "walk.pos", options, sink));
  EXPECT_TRUE(sink.has_errors());
}

}  // namespace
}  // namespace zmpkit
