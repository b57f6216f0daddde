#include "io/text_table.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>

#include <fast_float/fast_float.h>
#include <fmt/format.h>

#include "io/line_reader.h"

namespace zmpkit::io {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A broken file can hold millions of bad cells: name the first few of each kind, count the rest.
constexpr std::size_t kShownPerKind = 10;
// Bytes at the head of a file checked for binary data (and sampled for the row length).
constexpr std::size_t kBinaryCheck = 65536;

bool IsBlank(std::string_view line) {
  return std::all_of(line.begin(), line.end(), [](char c) { return c == ' ' || c == '\t'; });
}

std::string Quoted(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out;
  for (char c : text.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u >= 0x7f) ? fmt::format("\\x{:02x}", u) : std::string(1, c);
  }
  if (text.size() > kMax) out += "...";
  return "\"" + out + "\"";
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Counts diagnostics per kind and forwards only the first few of each.
class Limiter {
 public:
  Limiter(DiagnosticSink& sink, std::string path) : sink_(sink), path_(std::move(path)) {}
  void Report(Severity severity, const std::string& kind, int line, int column, std::string channel,
              std::string message) {
    if (++counts_[kind] > kShownPerKind) return;
    sink_.Report({severity, path_, line, column, std::move(channel), std::move(message)});
  }
  void Flush() {
    for (const auto& [kind, count] : counts_) {
      if (count > kShownPerKind) {
        sink_.Note(path_, 0, 0, fmt::format("{} more of: {} (not shown; counted in the import summary)",
                                            count - kShownPerKind, kind));
      }
    }
  }

 private:
  DiagnosticSink& sink_;
  std::string path_;
  std::map<std::string, std::size_t> counts_;
};

char GuessDelimiter(std::string_view line) {
  char best = kWhitespace;
  std::size_t best_count = 0;
  for (char c : {',', ';', '\t', '|'}) {
    const auto n = static_cast<std::size_t>(std::count(line.begin(), line.end(), c));
    if (n > best_count) best = c, best_count = n;
  }
  return best;
}

bool LooksBinary(std::string_view bytes) {
  std::size_t odd = 0;
  for (char c : bytes) {
    const auto u = static_cast<unsigned char>(c);
    if (u == 0) return true;
    if (u < 0x20 && c != '\n' && c != '\r' && c != '\t') ++odd;
  }
  return odd * 20 > bytes.size();  // more than 5 % control bytes
}

// Appends the decimal digits at p to m (wrapping past 19 digits: the caller rejects that) and
// returns how many there were. Eight bytes at a time while they fit before e: the first non-digit
// byte is found with SWAR tests (exact for every byte up to it), and the digits before it are
// converted in a few multiplications. Inlined: it runs twice per cell.
[[gnu::always_inline]] inline std::size_t AppendDigits(const char*& p, const char* e, std::uint64_t& m) {
  static constexpr std::uint64_t kScale[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
  const char* const start = p;
  while (e - p >= 8) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    const std::uint64_t nondigit = ((v + 0x4646464646464646) | (v - 0x3030303030303030)) & 0x8080808080808080;
    const std::size_t n = nondigit ? static_cast<std::size_t>(std::countr_zero(nondigit)) / 8 : 8;
    if (n == 0) return static_cast<std::size_t>(p - start);
    std::uint64_t x = (v - 0x3030303030303030) << (8 * (8 - n));  // the n digits on top, leading zeros below
    x = x * 10 + (x >> 8);
    x = (((x & 0x000000FF000000FF) * (100 + (1000000ULL << 32))) +
         (((x >> 16) & 0x000000FF000000FF) * (1 + (10000ULL << 32)))) >> 32;
    m = m * kScale[n] + x;
    p += n;
    if (n < 8) return static_cast<std::size_t>(p - start);
  }
  while (p < e && static_cast<unsigned char>(*p - '0') < 10) m = m * 10 + static_cast<unsigned>(*p++ - '0');
  return static_cast<std::size_t>(p - start);
}

// Clinger's fast path, for the plain decimals loggers write ("-123.456789"): an optional '-',
// digits with at most one '.', no exponent, at most 19 digits that make an integer m <= 2^53,
// and k of them after the point. m and 10^k are then exact doubles and m / 10^k is one correctly
// rounded IEEE division: the very double fast_float returns (the bit-exact round-trip tests
// hold). Any other spelling (an exponent, more digits, inf, nan, text) gives nullptr and
// fast_float decides. Returns the end of the number.
[[gnu::always_inline]] inline const char* ParsePlainDecimal(const char* p, const char* e, double& value) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,
                                      1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19};
  const bool negative = p < e && *p == '-';
  if (negative) ++p;
  std::uint64_t m = 0;
  std::size_t digits = AppendDigits(p, e, m);
  std::size_t fraction = 0;
  if (p < e && *p == '.') {
    ++p;
    fraction = AppendDigits(p, e, m);
    digits += fraction;
  }
  if (digits == 0 || digits > 19 || m > (std::uint64_t{1} << 53)) return nullptr;
  if (p < e && (*p == 'e' || *p == 'E')) return nullptr;
  const double magnitude = static_cast<double>(m) / kPow10[fraction];  // fraction <= digits <= 19
  value = negative ? -magnitude : magnitude;
  return p;
}

}  // namespace

std::vector<std::string_view> SplitLine(std::string_view line, char delimiter) {
  std::vector<std::string_view> cells;
  if (delimiter == kWhitespace) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i == line.size()) break;
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      cells.push_back(line.substr(start, i - start));
    }
    return cells;
  }
  std::size_t start = 0;
  for (;;) {
    const std::size_t stop = line.find(delimiter, start);
    cells.push_back(Trim(line.substr(start, stop == std::string_view::npos ? std::string_view::npos : stop - start)));
    if (stop == std::string_view::npos) break;
    start = stop + 1;
  }
  return cells;
}

double ParseCell(std::string_view cell, bool& is_number) {
  cell = Trim(cell);
  const char* first = cell.data();
  const char* last = first + cell.size();
  if (first != last && *first == '+') ++first;
  double value = kNaN;
  const auto result = fast_float::from_chars(first, last, value);
  is_number = !cell.empty() && result.ec == std::errc() && result.ptr == last;
  return is_number ? value : kNaN;
}

std::optional<TableShape> ScanTable(const std::filesystem::path& path, const TableLayout& layout,
                                    DiagnosticSink& sink) {
  const std::string where = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    sink.Error(where, 0, 0, "is a directory, expected a text file");
    return std::nullopt;
  }
  LineReader reader(path);
  if (!reader.is_open()) {
    sink.Error(where, 0, 0, fmt::format("cannot open: {}", std::strerror(errno)));
    return std::nullopt;
  }
  TableShape shape;
  shape.layout = layout;
  std::string_view line;
  std::size_t checked_bytes = 0;
  bool resolved = !layout.auto_delimiter;
  // The head only: up to the first data row, and at least kBinaryCheck bytes for the binary check
  // and the row-length sample. ReadTable makes the one pass over the whole file.
  while ((shape.data_lines == 0 || checked_bytes < kBinaryCheck) && reader.Next(line)) {
    ++shape.lines;
    if (checked_bytes < kBinaryCheck) {
      if (LooksBinary(line)) {
        sink.Error(where, reader.line_number(), 0,
                   "binary data (NUL or control bytes), expected a text table of numbers");
        return std::nullopt;
      }
      checked_bytes += line.size();
    }
    if (shape.lines <= layout.skip_lines) continue;
    if (IsBlank(line) || (!layout.comment.empty() && line.starts_with(layout.comment))) continue;
    if (!resolved) {
      shape.layout.delimiter = GuessDelimiter(line);
      resolved = true;
    }
    if (layout.header && shape.header_line == 0) {
      shape.header_line = reader.line_number();
      for (std::string_view name : SplitLine(line, shape.layout.delimiter)) shape.names.emplace_back(name);
      shape.columns = shape.names.size();
      continue;
    }
    if (shape.columns == 0) shape.columns = SplitLine(line, shape.layout.delimiter).size();
    ++shape.data_lines;
    shape.data_bytes += line.size() + 1;
  }
  if (reader.read_error()) {
    sink.Error(where, 0, 0, "read error (an unreadable or vanished file)");
    return std::nullopt;
  }
  if (shape.lines == 0) {
    sink.Error(where, 0, 0, "empty file, expected rows of numbers");
    return std::nullopt;
  }
  if (shape.data_lines == 0) {
    sink.Error(where, 0, 0, fmt::format("no data rows in {} lines{}", shape.lines,
                                        layout.header ? " (only a header)" : ""));
    return std::nullopt;
  }
  return shape;
}

std::size_t EstimateRows(const TableShape& shape, std::uintmax_t file_bytes) {
  const double bound = static_cast<double>(file_bytes / std::max<std::size_t>(shape.columns, 1) + 2);
  const double per_row = shape.data_lines > 0 && shape.data_bytes > 0
                             ? static_cast<double>(shape.data_bytes) / static_cast<double>(shape.data_lines)
                             : 1.0;
  const double guess = static_cast<double>(file_bytes) / per_row * 1.02 + 16.0;
  return static_cast<std::size_t>(std::min(bound, guess));
}

TableRead ReadTable(const std::filesystem::path& path, const TableShape& shape, std::size_t time_column,
                    RowStore& store, std::span<const std::string> labels, FileReport& report,
                    DiagnosticSink& sink) {
  TableRead out;
  const std::string where = path.string();
  Limiter limiter(sink, where);
  LineReader reader(path);
  report.path = where;
  report.columns = shape.columns;
  if (!reader.is_open()) {
    sink.Error(where, 0, 0, fmt::format("cannot open: {}", std::strerror(errno)));
    ++out.errors;
    return out;
  }
  std::error_code size_error;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, size_error);
  std::size_t capacity = std::max<std::size_t>(EstimateRows(shape, size_error ? 0 : file_bytes), 1);
  std::span<const ColumnTarget> targets = store.Reserve(capacity);
  out.lines.reserve(capacity);
  const char delimiter = shape.layout.delimiter;
  const std::size_t columns = shape.columns;
  const auto label = [&](std::size_t c) {
    return c < labels.size() ? labels[c] : fmt::format("column {}", c + 1);
  };
  std::size_t w = 0;  // the row being written; advances only when a row is kept
  double t_previous = -std::numeric_limits<double>::infinity();
  std::string_view line;
  bool header_seen = !shape.layout.header;
  while (reader.Next(line)) {
    ++report.lines;
    if (report.lines <= shape.layout.skip_lines) continue;
    if (IsBlank(line) || (!shape.layout.comment.empty() && line.starts_with(shape.layout.comment))) continue;
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    if (w == capacity) {  // the estimate fell short: half as much again (the store reallocates in place)
      capacity += capacity / 2 + 1024;
      targets = store.Reserve(capacity);
    }
    ++report.rows_read;
    const int line_number = reader.line_number();
    std::size_t column = 0;
    std::size_t masked = 0;
    double t_row = kNaN;
    const char* p = line.data();
    const char* const e = p + line.size();
    // The hot loop: fast_float parses from the cell start and stops at the first byte that is not
    // part of a number, which must then be the delimiter (or the end of the line).
    for (;;) {
      while (p < e && (*p == ' ' || *p == '\t') && !(delimiter == '\t' && *p == '\t')) ++p;
      if (delimiter == kWhitespace && p == e) break;
      const char* cell = p;
      if (p < e && *p == '+') ++p;
      double value = kNaN;
      const char* stop = ParsePlainDecimal(p, e, value);
      bool parsed = stop != nullptr;
      if (!parsed) {
        const auto result = fast_float::from_chars(p, e, value);
        stop = result.ptr;
        parsed = result.ec == std::errc();
      }
      const char* q = stop;
      while (q < e && (*q == ' ' || *q == '\t') && *q != delimiter) ++q;
      bool ok = parsed && stop != cell &&
                (q == e || (delimiter == kWhitespace ? q != stop : *q == delimiter));
      if (!ok) {  // not a number: find the cell's end and say what it held
        q = cell;
        if (delimiter == kWhitespace) {
          while (q < e && *q != ' ' && *q != '\t') ++q;
        } else {
          q = static_cast<const char*>(std::memchr(cell, delimiter, static_cast<std::size_t>(e - cell)));
          if (!q) q = e;
        }
        const std::string_view text = Trim(std::string_view(cell, static_cast<std::size_t>(q - cell)));
        value = kNaN;
        if (column < columns) {
          limiter.Report(Severity::kWarning, "cells that are not numbers", line_number,
                         static_cast<int>(cell - line.data()) + 1, label(column),
                         text.empty() ? std::string("empty cell, expected a number (kept as a missing value)")
                                      : fmt::format("{} is not a number (kept as a missing value)", Quoted(text)));
        }
      } else if (std::isinf(value) && std::find_if(cell, stop, [](char c) { return c == 'i' || c == 'I'; }) == stop) {
        limiter.Report(Severity::kWarning, "numbers out of the range of a double", line_number,
                       static_cast<int>(cell - line.data()) + 1, label(column),
                       fmt::format("{} is out of the range of a double (kept as a missing value)",
                                   Quoted(std::string_view(cell, static_cast<std::size_t>(stop - cell)))));
      }
      if (!std::isfinite(value)) ++masked;
      if (column == time_column) t_row = value;
      if (column < targets.size() && targets[column].base) targets[column].base[w * targets[column].stride] = value;
      ++column;
      p = q;
      if (p == e) break;
      if (delimiter != kWhitespace) ++p;  // past the delimiter; a trailing one opens an empty cell
    }
    if (column != columns) {
      const bool truncated = !reader.had_newline();
      const std::string kind = truncated ? "truncated last line" : "wrong column count";
      ++report.rows_dropped[kind];
      const std::string message = fmt::format("{} cells, expected {}{}", column, columns,
                                              truncated ? " (the last line has no newline: a truncated file); row dropped"
                                                        : "; row dropped");
      if (truncated) {
        limiter.Report(Severity::kWarning, kind, line_number, 0, {}, message);
      } else {
        limiter.Report(Severity::kError, kind, line_number, 0, {}, message);
        ++out.errors;
      }
      continue;
    }
    if (time_column != kNoTimeColumn) {
      const char* kind = nullptr;
      if (!std::isfinite(t_row)) kind = "missing time stamp";
      else if (t_row == t_previous) kind = "duplicate stamp";
      else if (t_row < t_previous) kind = "stamp earlier than the one before";
      if (kind) {
        ++report.rows_dropped[kind];
        limiter.Report(Severity::kWarning, kind, line_number, 0, label(time_column),
                       std::isfinite(t_row)
                           ? fmt::format("time {} s after {} s, expected a later stamp; row dropped", t_row, t_previous)
                           : std::string("the time stamp is not a number; row dropped"));
        continue;
      }
      t_previous = t_row;
    }
    report.values_masked += masked;
    out.lines.push_back(line_number);
    ++w;
  }
  if (reader.read_error()) {
    sink.Error(where, 0, 0, "read error while parsing");
    ++out.errors;
  }
  limiter.Flush();
  out.rows = w;
  report.rows_kept = w;
  return out;
}

void AnalyzeStamps(std::span<const double> t, std::span<const int> lines, double gap_factor,
                   FileReport& report, DiagnosticSink& sink) {
  if (t.empty()) return;
  report.t_first = t.front();
  report.t_last = t.back();
  if (t.size() < 2) return;
  std::vector<double> steps(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) steps[i - 1] = t[i] - t[i - 1];
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  report.rate_hz = median > 0 ? 1.0 / median : 0.0;
  std::size_t shown = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i] <= gap_factor * median) continue;
    const int line = i + 1 < lines.size() ? lines[i + 1] : 0;
    report.gaps.push_back({t[i], t[i + 1], line});
    if (++shown <= kShownPerKind) {
      sink.Warning(report.path, line, 0,
                   fmt::format("gap of {:.6g} s from t = {} s to t = {} s, expected steps of {:.6g} s; "
                               "values in the gap stay missing", steps[i], t[i], t[i + 1], median));
    }
  }
  if (shown > kShownPerKind) {
    sink.Note(report.path, 0, 0, fmt::format("{} more gaps (counted in the import summary)", shown - kShownPerKind));
  }
}

}  // namespace zmpkit::io
