#pragma once
// Delimited numeric text, the common ground of every text log zmpkit reads (hrpsys files,
// OpenHRP logs, GrxUI CSV, generic CSV): a scan of the file's head learns the shape (delimiter,
// header, columns, a row-length sample), then one pass over the file writes each cell straight
// to where its channel keeps it, growing the targets when the estimated row count falls short. Bad cells become NaN (masked later), bad rows
// are dropped, and every one is counted in the FileReport and reported with path:line:column.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/io/import_report.h"

namespace zmpkit::io {

inline constexpr char kWhitespace = '\0';  ///< delimiter: runs of spaces and tabs

struct TableLayout {
  char delimiter{kWhitespace};
  bool auto_delimiter{false};  ///< guess among ',', ';', '\t', '|' and whitespace from the first row
  std::size_t skip_lines{0};   ///< preamble lines before the header or the data
  bool header{false};          ///< a row of column names follows the preamble
  std::string comment;         ///< lines starting with this are skipped (empty: none)
};

struct TableShape {
  TableLayout layout;              ///< with the delimiter resolved
  std::vector<std::string> names;  ///< header names; empty without a header
  int header_line{0};
  std::size_t columns{0};          ///< from the header, else from the first data row
  std::size_t data_lines{0};       ///< data lines seen by the scan (the head of the file; >= 1)
  std::size_t data_bytes{0};       ///< their bytes, newlines included: the row-length sample
  std::size_t lines{0};            ///< lines the scan read (the whole file when it has no data row)
};

/// Learns the shape of a table from its head: it reads up to the first data row and at least
/// 64 KiB (checked for binary bytes), never the whole file unless it has no data row. nullopt
/// (with an error) when the file cannot be read, is empty, is not text or has no data row.
std::optional<TableShape> ScanTable(const std::filesystem::path& path, const TableLayout& layout,
                                    DiagnosticSink& sink);

/// Where a column goes: row r's value is written to base[r * stride]; base == nullptr skips it.
struct ColumnTarget {
  double* base{nullptr};
  std::size_t stride{1};
};

/// Owns the storage ReadTable writes to. Reserve is called once before the first row with an
/// estimate of the row count and again (rarely) when it falls short; it must keep rows already
/// written and return one target per column (fewer: the rest are skipped).
class RowStore {
 public:
  virtual ~RowStore() = default;
  virtual std::span<const ColumnTarget> Reserve(std::size_t rows) = 0;
};

inline constexpr std::size_t kNoTimeColumn = std::numeric_limits<std::size_t>::max();

struct TableRead {
  std::size_t rows{0};     ///< rows kept, written at 0..rows-1 of every target
  std::size_t errors{0};   ///< errors reported (a wrong column count): the import should fail
  std::vector<int> lines;  ///< the line of each kept row
};

/// Parses the data rows of `shape`. The time column (if any) must be finite and strictly
/// increasing: rows with a missing, repeated or earlier stamp are dropped and counted.
/// `labels[c]` names column c in diagnostics. Fills report.{lines,rows_read,rows_kept,
/// rows_dropped,values_masked,columns}.
TableRead ReadTable(const std::filesystem::path& path, const TableShape& shape, std::size_t time_column,
                    RowStore& store, std::span<const std::string> labels, FileReport& report,
                    DiagnosticSink& sink);

/// The first estimate ReadTable reserves for a file of `file_bytes`: the sampled row length
/// extrapolated (+2 %), never more than a hard bound (every kept row has `columns` cells, so at
/// least `columns` bytes).
std::size_t EstimateRows(const TableShape& shape, std::uintmax_t file_bytes);

/// Fills report.{t_first,t_last,rate_hz,gaps} from the kept stamps and warns about each gap.
void AnalyzeStamps(std::span<const double> t, std::span<const int> lines, double gap_factor,
                   FileReport& report, DiagnosticSink& sink);

/// Splits one line the way ReadTable does (for headers and probes).
std::vector<std::string_view> SplitLine(std::string_view line, char delimiter);

/// Parses one numeric cell; NaN for empty, "nan", "inf" or text (`is_number` says which).
double ParseCell(std::string_view cell, bool& is_number);

}  // namespace zmpkit::io
