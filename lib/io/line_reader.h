#pragma once
// Reads a text file line by line through one fixed buffer, so a file is never held whole in
// memory (a 10-minute 1 kHz log is hundreds of MB) and page-cache reads stay out of our RSS.

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace zmpkit::io {

class LineReader {
 public:
  explicit LineReader(const std::filesystem::path& path, std::size_t buffer_bytes = std::size_t{1} << 22);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  bool is_open() const { return file_ != nullptr; }
  bool read_error() const { return read_error_; }
  /// The next line without its "\n" (and without a "\r" before it); false at the end of the file.
  bool Next(std::string_view& line);
  /// 1-based number of the line Next returned last.
  int line_number() const { return line_number_; }
  /// Whether the line Next returned last ended with "\n" (the last line of a file may not).
  bool had_newline() const { return had_newline_; }

 private:
  bool Refill();
  std::FILE* file_{nullptr};
  std::vector<char> buffer_;
  std::size_t begin_{0};
  std::size_t end_{0};
  bool eof_{false};
  bool read_error_{false};
  bool had_newline_{true};
  int line_number_{0};
};

}  // namespace zmpkit::io
