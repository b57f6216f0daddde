// POSIX mmap of a bag file (Debian is zmpkit's platform).

#include "io/bag/file_bytes.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace zmpkit::bag {

std::unique_ptr<FileBytes> FileBytes::Map(const std::filesystem::path& path, std::string& error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = std::strerror(errno);
    return nullptr;
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    error = S_ISREG(info.st_mode) ? std::strerror(errno) : "not a regular file";
    ::close(fd);
    return nullptr;
  }
  std::unique_ptr<FileBytes> file(new FileBytes());
  file->size_ = static_cast<std::size_t>(info.st_size);
  if (file->size_ > 0) {
    void* data = ::mmap(nullptr, file->size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (data == MAP_FAILED) {
      error = std::strerror(errno);
      ::close(fd);
      return nullptr;
    }
    ::madvise(data, file->size_, MADV_SEQUENTIAL);  // the readers go front to back
    file->data_ = static_cast<const std::byte*>(data);
    file->mapped_ = true;
  }
  ::close(fd);  // the mapping keeps the file
  return file;
}

std::unique_ptr<FileBytes> FileBytes::Own(std::vector<std::byte> bytes) {
  std::unique_ptr<FileBytes> file(new FileBytes());
  file->owned_ = std::move(bytes);
  file->data_ = file->owned_.data();
  file->size_ = file->owned_.size();
  return file;
}

FileBytes::~FileBytes() {
  if (mapped_) ::munmap(const_cast<std::byte*>(data_), size_);
}

}  // namespace zmpkit::bag
