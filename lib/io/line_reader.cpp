#include "io/line_reader.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstring>

namespace zmpkit::io {

// The buffer is no larger than the file (plus one byte to see the end): a small file costs no
// 4 MB allocation, and Refill grows the buffer if the file grows or a line does not fit.
LineReader::LineReader(const std::filesystem::path& path, std::size_t buffer_bytes)
    : file_(std::fopen(path.c_str(), "rb")) {
  std::size_t bytes = buffer_bytes;
  struct stat info {};
  if (file_ && fstat(fileno(file_), &info) == 0 && S_ISREG(info.st_mode) && info.st_size >= 0) {
    bytes = std::min(bytes, std::max<std::size_t>(static_cast<std::size_t>(info.st_size) + 1, 4096));
  }
  buffer_.resize(std::max<std::size_t>(bytes, 1));
}

LineReader::~LineReader() {
  if (file_) std::fclose(file_);
}

// Moves the unread tail to the front and reads more after it; grows the buffer when one line
// fills it whole.
bool LineReader::Refill() {
  if (eof_ || !file_) return false;
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);
  const std::size_t n = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
  if (n == 0) {
    eof_ = true;
    read_error_ = std::ferror(file_) != 0;
    return false;
  }
  end_ += n;
  return true;
}

bool LineReader::Next(std::string_view& line) {
  for (;;) {
    const char* start = buffer_.data() + begin_;
    const void* newline = std::memchr(start, '\n', end_ - begin_);
    if (newline) {
      const char* stop = static_cast<const char*>(newline);
      std::size_t length = static_cast<std::size_t>(stop - start);
      begin_ += length + 1;
      if (length > 0 && start[length - 1] == '\r') --length;
      line = std::string_view(start, length);
      had_newline_ = true;
      ++line_number_;
      return true;
    }
    if (!Refill()) break;
  }
  if (begin_ < end_) {  // a last line without "\n"
    const char* start = buffer_.data() + begin_;
    std::size_t length = end_ - begin_;
    begin_ = end_;
    if (length > 0 && start[length - 1] == '\r') --length;
    line = std::string_view(start, length);
    had_newline_ = false;
    ++line_number_;
    return true;
  }
  return false;
}

}  // namespace zmpkit::io
