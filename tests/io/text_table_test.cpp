// The delimited-text core shared by every text importer, and the time alignment.

#include <cmath>
#include <cstdlib>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "io/assemble.h"
#include "io/io_test_util.h"
#include "io/text_table.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {
namespace {

using testing::AllText;
using testing::FreshDir;
using testing::WriteFile;

// Each column into its own vector, grown as ReadTable asks (as ReadStream does with its blocks).
class VectorStore final : public io::RowStore {
 public:
  explicit VectorStore(std::size_t columns) : columns_(columns), targets_(columns) {}
  std::span<const io::ColumnTarget> Reserve(std::size_t rows) override {
    ++reserves_;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      columns_[c].resize(rows);
      targets_[c] = {columns_[c].data(), 1};
    }
    return targets_;
  }
  /// Column c's first `rows` values.
  std::vector<double> column(std::size_t c, std::size_t rows) const {
    return {columns_[c].begin(), columns_[c].begin() + static_cast<std::ptrdiff_t>(rows)};
  }
  int reserves() const { return reserves_; }

 private:
  std::vector<std::vector<double>> columns_;
  std::vector<io::ColumnTarget> targets_;
  int reserves_{0};
};

TEST(CsvTable, ParsesHrpsysStyleTrailingSpacesAndScientific) {
  const auto path = WriteFile(FreshDir() / "a.pos", "0.000000 1.5 -2e-3 \n0.002000 1.25e+00 3 \n");
  CollectingSink sink;
  const auto shape = io::ScanTable(path, {}, sink);
  ASSERT_TRUE(shape) << AllText(sink);
  EXPECT_EQ(shape->columns, 3u);
  EXPECT_EQ(shape->data_lines, 2u);
  VectorStore store(3);
  FileReport report;
  const io::TableRead read = io::ReadTable(path, *shape, 0, store, {}, report, sink);
  EXPECT_EQ(read.rows, 2u);
  EXPECT_EQ(read.errors, 0u);
  EXPECT_EQ(store.column(1, 2), (std::vector<double>{1.5, 1.25}));
  EXPECT_EQ(store.column(2, 2), (std::vector<double>{-2e-3, 3}));
  EXPECT_EQ(store.column(0, 2)[1], 0.002);
  EXPECT_TRUE(sink.diagnostics().empty()) << AllText(sink);
}

TEST(CsvTable, BadCellsAreMaskedAndCountedWithTheirColumn) {
  const auto path = WriteFile(FreshDir() / "a.csv", "t,a,b\n0,1,nan\n1,x,inf\n2,,1e999\n");
  CollectingSink sink;
  io::TableLayout layout;
  layout.delimiter = ',';
  layout.header = true;
  const auto shape = io::ScanTable(path, layout, sink);
  ASSERT_TRUE(shape);
  VectorStore store(3);
  const std::string labels[] = {"time", "a", "b"};
  FileReport report;
  const io::TableRead read = io::ReadTable(path, *shape, 0, store, labels, report, sink);
  EXPECT_EQ(read.rows, 3u);
  const std::vector<double> a = store.column(1, 3), b = store.column(2, 3);
  EXPECT_EQ(report.values_masked, 5u);  // nan, x, inf, empty, 1e999
  EXPECT_TRUE(std::isnan(a[1]) && std::isnan(a[2]) && std::isinf(b[1]));
  const std::string text = AllText(sink);
  EXPECT_NE(text.find(":3:3: warning: [a] \"x\" is not a number"), std::string::npos) << text;
  EXPECT_NE(text.find(":4:3: warning: [a] empty cell"), std::string::npos) << text;
  EXPECT_NE(text.find(":4:4: warning: [b] \"1e999\" is out of the range of a double"), std::string::npos) << text;
}

TEST(CsvTable, DuplicateAndBackwardStampsAreDroppedAndCounted) {
  const auto path = WriteFile(FreshDir() / "a.txt", "0 1\n1 2\n1 3\n0.5 4\n2 5\n");
  CollectingSink sink;
  const auto shape = io::ScanTable(path, {}, sink);
  ASSERT_TRUE(shape);
  VectorStore store(2);
  const std::string labels[] = {"time", "v"};
  FileReport report;
  const io::TableRead read = io::ReadTable(path, *shape, 0, store, labels, report, sink);
  const std::vector<double> v = store.column(1, read.rows);
  EXPECT_EQ(read.rows, 3u);
  EXPECT_EQ(report.rows_read, 5u);
  EXPECT_EQ(report.rows_dropped["duplicate stamp"], 1u);
  EXPECT_EQ(report.rows_dropped["stamp earlier than the one before"], 1u);
  EXPECT_EQ(report.rows_kept + report.dropped_total(), report.rows_read);
  EXPECT_EQ(v[2], 5);
  EXPECT_NE(AllText(sink).find(":3: warning: [time] time 1 s after 1 s"), std::string::npos) << AllText(sink);
}

TEST(CsvTable, TruncatedLastLineIsDroppedWrongCountIsAnError) {
  const auto dir = FreshDir();
  CollectingSink sink;
  {
    const auto path = WriteFile(dir / "trunc.txt", "0 1 2\n1 1 2\n2 1");
    const auto shape = io::ScanTable(path, {}, sink);
    VectorStore store(1);
    FileReport report;
    const io::TableRead read = io::ReadTable(path, *shape, 0, store, {}, report, sink);
    EXPECT_EQ(read.rows, 2u);
    EXPECT_EQ(read.errors, 0u);
    EXPECT_EQ(report.rows_dropped["truncated last line"], 1u);
    EXPECT_NE(AllText(sink).find("trunc.txt:3: warning: 2 cells, expected 3 (the last line has no newline"), std::string::npos);
  }
  sink.Clear();
  {
    const auto path = WriteFile(dir / "count.txt", "0 1 2\n1 1\n2 1 2\n");
    const auto shape = io::ScanTable(path, {}, sink);
    VectorStore store(1);
    FileReport report;
    const io::TableRead read = io::ReadTable(path, *shape, 0, store, {}, report, sink);
    EXPECT_EQ(read.errors, 1u);
    EXPECT_EQ(report.rows_dropped["wrong column count"], 1u);
    EXPECT_NE(AllText(sink).find("count.txt:2: error: 2 cells, expected 3; row dropped"), std::string::npos) << AllText(sink);
  }
}

TEST(CsvTable, OnePassGrowsTheTargetsWhenTheEstimateFallsShort) {
  // Long rows in the sampled head (64 KiB), short ones after it: the sample overestimates the row
  // length, so the first reservation is too small and ReadTable must grow it, keeping what it wrote.
  constexpr std::size_t kLong = 3000, kRows = 43000;
  std::string text;
  for (std::size_t r = 0; r < kLong; ++r) text += fmt::format("{} 1.00000000000000000000\n", r);
  for (std::size_t r = kLong; r < kRows; ++r) text += fmt::format("{} 2\n", r);
  const auto path = WriteFile(FreshDir() / "grow.txt", text);
  CollectingSink sink;
  const auto shape = io::ScanTable(path, {}, sink);
  ASSERT_TRUE(shape) << AllText(sink);
  VectorStore store(2);
  FileReport report;
  const io::TableRead read = io::ReadTable(path, *shape, 0, store, {}, report, sink);
  EXPECT_EQ(read.rows, kRows);
  EXPECT_EQ(report.rows_read, kRows);
  EXPECT_GT(store.reserves(), 1);
  const std::vector<double> t = store.column(0, kRows), v = store.column(1, kRows);
  for (std::size_t r = 0; r < kRows; ++r) {
    ASSERT_EQ(t[r], static_cast<double>(r));
    ASSERT_EQ(v[r], r < kLong ? 1.0 : 2.0);
  }
  EXPECT_TRUE(sink.diagnostics().empty()) << AllText(sink);
}

TEST(CsvTable, NumbersAreCorrectlyRoundedOnTheFastPathAndOffIt) {
  // The plain-decimal fast path (up to 19 digits, no exponent) and fast_float (the rest) must both
  // give the double strtod gives (glibc's is correctly rounded), digit for digit.
  std::mt19937_64 rng(7);
  std::vector<std::string> cells;
  for (int i = 0; i < 20000; ++i) {
    const int digits = 1 + static_cast<int>(rng() % 22);
    const int point = static_cast<int>(rng() % (digits + 1));
    std::string cell = rng() % 2 ? "-" : "";
    for (int d = 0; d < digits; ++d) {
      if (d == point && d > 0) cell += '.';
      cell += static_cast<char>('0' + rng() % 10);
    }
    if (i % 7 == 0) cell += fmt::format("e{}", static_cast<int>(rng() % 40) - 20);
    cells.push_back(cell);
  }
  for (const char* edge : {"9007199254740993", "9007199254740992.5", "0.1", "-0", "0.0000000000000000001",
                           "1234567890123456789", "12345678901234567890", ".5", "-.25", "5.", "0.30000000000000004"}) {
    cells.emplace_back(edge);
  }
  std::string text;
  for (std::size_t i = 0; i < cells.size(); ++i) text += fmt::format("{} {}\n", i, cells[i]);
  const auto path = WriteFile(FreshDir() / "numbers.txt", text);
  CollectingSink sink;
  const auto shape = io::ScanTable(path, {}, sink);
  ASSERT_TRUE(shape) << AllText(sink);
  VectorStore store(2);
  FileReport report;
  const io::TableRead read = io::ReadTable(path, *shape, 0, store, {}, report, sink);
  ASSERT_EQ(read.rows, cells.size()) << AllText(sink);
  const std::vector<double> v = store.column(1, cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double expected = std::strtod(cells[i].c_str(), nullptr);
    ASSERT_EQ(std::signbit(v[i]), std::signbit(expected)) << cells[i];
    ASSERT_EQ(v[i], expected) << cells[i];
  }
}

TEST(CsvTable, GapsAreFoundAndReported) {
  FileReport report;
  report.path = "x";
  CollectingSink sink;
  const std::vector<double> t{0, 0.01, 0.02, 0.05, 0.06};
  const std::vector<int> lines{1, 2, 3, 4, 5};
  io::AnalyzeStamps(t, lines, 1.5, report, sink);
  ASSERT_EQ(report.gaps.size(), 1u);
  EXPECT_EQ(report.gaps[0].t_before, 0.02);
  EXPECT_EQ(report.gaps[0].line, 4);
  EXPECT_NEAR(report.rate_hz, 100, 1e-9);
  EXPECT_NE(AllText(sink).find("x:4: warning: gap of 0.03 s"), std::string::npos) << AllText(sink);
}

TEST(TimeAlignment, LinearHoldAndGapsNeverBridged) {
  Series src({"v"}, 5);
  const std::vector<double> t_src{0, 1, 2, 5, 6};  // 2 -> 5 is a gap
  for (std::size_t k = 0; k < 5; ++k) src.Set(0, k, static_cast<double>(k));
  const std::vector<double> t_dst{-1, 0.5, 1, 3, 5.5, 7};
  std::size_t masked = 0;
  const Series linear = io::Resample(t_src, src, t_dst, io::Interpolation::kLinear, 1.5, masked);
  EXPECT_EQ(masked, 3u);  // before, in the gap, after
  EXPECT_FALSE(linear.valid(0, 0));
  EXPECT_EQ(linear.value(0, 1), 0.5);
  EXPECT_EQ(linear.value(0, 2), 1);
  EXPECT_FALSE(linear.valid(0, 3));
  EXPECT_EQ(linear.value(0, 4), 3.5);
  const Series hold = io::Resample(t_src, src, t_dst, io::Interpolation::kHold, 1.5, masked);
  EXPECT_EQ(hold.value(0, 1), 0);
  EXPECT_EQ(hold.value(0, 4), 3);
}

TEST(ImporterRegistry, DetectsByContentThenNameAndForces) {
  const auto dir = FreshDir();
  const auto log = WriteFile(dir / "walk.dat", "% time JA0 JA1 zmpX zmpY zmpZ\n0 0 0 0 0 0\n0.005 0 0 0 0 0\n");
  CollectingSink sink;
  const Importer* importer = BuiltinImporters().Detect(log, sink);
  ASSERT_TRUE(importer) << AllText(sink);
  EXPECT_EQ(importer->name(), "openhrp_log");
  const auto pos = WriteFile(dir / "walk.pos", "0 0.1 \n0.002 0.2 \n");
  importer = BuiltinImporters().Detect(pos, sink);
  ASSERT_TRUE(importer) << AllText(sink);
  EXPECT_EQ(importer->name(), "hrpsys_seqplay");
  ImportOptions options;
  options.format = "no_such_format";
  EXPECT_FALSE(ImportTrial(pos, options, sink));
  EXPECT_NE(AllText(sink).find("unknown format 'no_such_format'"), std::string::npos);
}

}  // namespace
}  // namespace zmpkit
