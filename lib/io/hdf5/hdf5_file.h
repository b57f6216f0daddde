#pragma once
// The HDF5 access layer of the MATLAB v7.3 reader: libhdf5's C API behind a small read-only class
// that throws `hdf5::Error` (naming the object's path and what was expected) instead of printing
// libhdf5's error stack. It knows MATLAB's conventions only as far as reading needs them: the
// `MATLAB_class` attribute, char arrays (uint16 code units), cells (object references).
//
// libhdf5 (Debian's serial build) is not thread-safe: every call goes through one process-wide
// lock, so importers on several threads stay correct (and serialised while they read).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace zmpkit::io::hdf5 {

/// A read that failed: `what()` names the object's path and what was expected.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A dataset's element count beyond this is refused: a corrupt or hostile file can declare huge
/// dimensions with no storage behind them (64 Mi values: 512 MB of doubles).
inline constexpr std::uint64_t kMaxElements = std::uint64_t{1} << 26;

enum class Kind { kGroup, kDataset, kOther };

struct Child {
  std::string name;
  Kind kind{Kind::kOther};
};

/// A numeric array in MATLAB's view: `dims` in MATLAB order (the reverse of HDF5's, as h5py shows
/// them), `values` column-major (the first index fastest), converted to double.
struct NumericArray {
  std::vector<std::uint64_t> dims;
  std::vector<double> values;
};

class File {
 public:
  /// Opens `path` read-only; throws Error when it is not an HDF5 file libhdf5 can open.
  explicit File(const std::filesystem::path& path);
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  /// The members of a group ("/" the root), in name order. Throws when `group` is not a group.
  std::vector<Child> Children(const std::string& group) const;
  Kind KindOf(const std::string& path) const;  ///< kOther also when the path does not exist
  bool Exists(const std::string& path) const;
  /// A string attribute (MATLAB_class, ...); empty when absent or not a string.
  std::string StringAttribute(const std::string& path, const char* name) const;
  /// A numeric dataset (integer or float, any rank) as doubles. Throws for other types, for more
  /// than kMaxElements values and for read failures.
  NumericArray ReadNumeric(const std::string& path) const;
  /// Text: a MATLAB char array (uint16 code units, MATLAB_class "char"), an HDF5 string dataset
  /// (fixed or variable length, one or more strings), a MATLAB cell of char arrays (object
  /// references, MATLAB_class "cell"), one string per element in MATLAB's column-major order.
  std::vector<std::string> ReadStrings(const std::string& path) const;

 private:
  std::vector<std::string> ReadStringsOf(std::int64_t dataset, const std::string& path, int depth) const;
  std::int64_t file_{-1};
  std::string name_;
};

/// True when `head` starts like an HDF5 file: the signature at byte 0, or a MATLAB v7.3 header
/// ("MATLAB 7.3 MAT-file", the signature at byte 512, after the 512-byte user block).
bool LooksLikeHdf5(const unsigned char* head, std::size_t size);
bool LooksLikeMat73(const unsigned char* head, std::size_t size);

}  // namespace zmpkit::io::hdf5
