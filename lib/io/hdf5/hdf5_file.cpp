#include "io/hdf5/hdf5_file.h"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <mutex>

#include <fmt/format.h>

namespace zmpkit::io::hdf5 {

namespace {

// The fuzz build lowers the limit (tests/fuzz/CMakeLists.txt) so that a declared huge dataset costs
// megabytes, not the half gigabyte that libFuzzer's memory limit would count with ASan's overhead.
#ifdef ZMPKIT_HDF5_MAX_ELEMENTS
constexpr std::uint64_t kElementLimit = ZMPKIT_HDF5_MAX_ELEMENTS;
#else
constexpr std::uint64_t kElementLimit = kMaxElements;
#endif

// libhdf5's serial build keeps global state: one lock for every call into it.
std::recursive_mutex& Lock() {
  static std::recursive_mutex lock;
  return lock;
}

// libhdf5 prints its error stack to stderr by default; lib/ never prints. Turned off once. Its free
// lists keep every block it ever freed for reuse, without bound by default: a long-running process
// (a batch report, a fuzzer) reading many files would keep the largest of them all. Capped at 1 MiB
// each (1/4 MiB per list), and emptied when a file closes.
void SilenceErrorStack() {
  static const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    constexpr int kGlobal = 1 << 20, kPerList = 1 << 18;
    H5set_free_list_limits(kGlobal, kPerList, kGlobal, kPerList, kGlobal, kPerList);
    return true;
  }();
  (void)silenced;
}

// One libhdf5 identifier, closed by the function that matches its kind.
class Id {
 public:
  Id() = default;
  explicit Id(hid_t id) : id_(id) {}
  ~Id() { Reset(); }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id(Id&& other) noexcept : id_(other.id_) { other.id_ = -1; }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }
  void Reset() {
    if (id_ < 0) return;
    switch (H5Iget_type(id_)) {
      case H5I_FILE: H5Fclose(id_); break;
      case H5I_GROUP: H5Gclose(id_); break;
      case H5I_DATASET: H5Dclose(id_); break;
      case H5I_DATASPACE: H5Sclose(id_); break;
      case H5I_DATATYPE: H5Tclose(id_); break;
      case H5I_ATTR: H5Aclose(id_); break;
      case H5I_GENPROP_LST: H5Pclose(id_); break;
      default: H5Oclose(id_); break;
    }
    id_ = -1;
  }

 private:
  hid_t id_{-1};
};

// Each component of `path` a hard link that exists: H5Lexists on "a/b" fails when "a" is missing,
// and soft or external links (which could open other files) are not followed.
bool HardLinksExist(hid_t file, const std::string& path) {
  std::string prefix;
  std::size_t start = path.starts_with('/') ? 1 : 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    if (end == start) return false;
    prefix += "/" + path.substr(start, end - start);
    if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    H5L_info_t info;
    if (H5Lget_info(file, prefix.c_str(), &info, H5P_DEFAULT) < 0 || info.type != H5L_TYPE_HARD) return false;
    start = end + 1;
  }
  return true;
}

Id OpenObject(hid_t file, const std::string& path, const std::string& file_name) {
  if (!HardLinksExist(file, path)) throw Error(fmt::format("{}: no dataset or group '{}'", file_name, path));
  Id object(H5Oopen(file, path.c_str(), H5P_DEFAULT));
  if (!object.ok()) throw Error(fmt::format("{}: cannot open '{}'", file_name, path));
  return object;
}

Kind KindOfId(hid_t id) {
  switch (H5Iget_type(id)) {
    case H5I_GROUP: return Kind::kGroup;
    case H5I_DATASET: return Kind::kDataset;
    default: return Kind::kOther;
  }
}

// The dataset's dimensions in HDF5 order and its element count, refused beyond kElementLimit.
std::vector<hsize_t> Extent(hid_t dataset, const std::string& where, std::uint64_t& elements) {
  Id space(H5Dget_space(dataset));
  if (!space.ok()) throw Error(fmt::format("{}: no dataspace", where));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0 || rank > 32) throw Error(fmt::format("{}: unreadable dataspace", where));
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0) {
    throw Error(fmt::format("{}: unreadable dimensions", where));
  }
  elements = H5Sget_simple_extent_type(space.get()) == H5S_NULL ? 0 : 1;
  for (hsize_t d : dims) {
    if (d != 0 && elements > kElementLimit / d) {
      throw Error(fmt::format("{}: more than {} values; zmpkit refuses arrays this large", where, kElementLimit));
    }
    elements *= d;
  }
  return dims;
}

void AppendUtf8(std::string& out, std::uint32_t code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

std::string TrimRight(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  return s;
}

herr_t CollectName(hid_t, const char* name, const H5L_info_t* info, void* data) {
  auto* names = static_cast<std::vector<std::string>*>(data);
  if (info->type == H5L_TYPE_HARD) names->emplace_back(name);  // soft and external links are not followed
  return 0;
}

}  // namespace

bool LooksLikeHdf5(const unsigned char* head, std::size_t size) {
  static constexpr unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1A, '\n'};
  // The superblock may follow a user block of 512, 1024, 2048... bytes.
  for (std::size_t at = 0; at + 8 <= size; at = at == 0 ? 512 : 2 * at) {
    if (std::memcmp(head + at, kSignature, 8) == 0) return true;
  }
  return false;
}

bool LooksLikeMat73(const unsigned char* head, std::size_t size) {
  static constexpr char kText[] = "MATLAB 7.3 MAT-file";
  return size >= sizeof kText - 1 && std::memcmp(head, kText, sizeof kText - 1) == 0;
}

File::File(const std::filesystem::path& path) : name_(path.string()) {
  std::lock_guard<std::recursive_mutex> guard(Lock());
  SilenceErrorStack();
  if (H5Fis_hdf5(name_.c_str()) <= 0) throw Error(fmt::format("{}: not an HDF5 file (no HDF5 signature)", name_));
  Id access(H5Pcreate(H5P_FILE_ACCESS));
  // Every object opened through the file is closed with it.
  if (access.ok()) H5Pset_fclose_degree(access.get(), H5F_CLOSE_STRONG);
  file_ = H5Fopen(name_.c_str(), H5F_ACC_RDONLY, access.ok() ? access.get() : H5P_DEFAULT);
  if (file_ < 0) throw Error(fmt::format("{}: libhdf5 cannot open it (a damaged or truncated HDF5 file)", name_));
}

File::~File() {
  std::lock_guard<std::recursive_mutex> guard(Lock());
  if (file_ >= 0) H5Fclose(file_);
  H5garbage_collect();
}

std::vector<Child> File::Children(const std::string& group) const {
  std::lock_guard<std::recursive_mutex> guard(Lock());
  Id object = group == "/" ? Id(H5Gopen2(file_, "/", H5P_DEFAULT)) : OpenObject(file_, group, name_);
  if (!object.ok() || KindOfId(object.get()) != Kind::kGroup) throw Error(fmt::format("{}: '{}' is not a group", name_, group));
  std::vector<std::string> names;
  hsize_t index = 0;
  if (H5Literate(object.get(), H5_INDEX_NAME, H5_ITER_INC, &index, CollectName, &names) < 0) {
    throw Error(fmt::format("{}: cannot list the group '{}'", name_, group));
  }
  std::vector<Child> children;
  for (std::string& name : names) {
    Id child(H5Oopen(object.get(), name.c_str(), H5P_DEFAULT));
    children.push_back({std::move(name), child.ok() ? KindOfId(child.get()) : Kind::kOther});
  }
  return children;
}

bool File::Exists(const std::string& path) const {
  std::lock_guard<std::recursive_mutex> guard(Lock());
  return path == "/" || HardLinksExist(file_, path);
}

Kind File::KindOf(const std::string& path) const {
  std::lock_guard<std::recursive_mutex> guard(Lock());
  if (path == "/") return Kind::kGroup;
  if (!HardLinksExist(file_, path)) return Kind::kOther;
  Id object(H5Oopen(file_, path.c_str(), H5P_DEFAULT));
  return object.ok() ? KindOfId(object.get()) : Kind::kOther;
}

std::string File::StringAttribute(const std::string& path, const char* name) const {
  std::lock_guard<std::recursive_mutex> guard(Lock());
  if (path != "/" && !HardLinksExist(file_, path)) return {};
  if (H5Aexists_by_name(file_, path.c_str(), name, H5P_DEFAULT) <= 0) return {};
  Id attribute(H5Aopen_by_name(file_, path.c_str(), name, H5P_DEFAULT, H5P_DEFAULT));
  if (!attribute.ok()) return {};
  Id type(H5Aget_type(attribute.get()));
  if (!type.ok() || H5Tget_class(type.get()) != H5T_STRING) return {};
  Id space(H5Aget_space(attribute.get()));
  if (!space.ok() || H5Sget_simple_extent_npoints(space.get()) != 1) return {};
  if (H5Tis_variable_str(type.get()) > 0) return {};  // the global heap: not read (see ReadStringsOf)
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0 || size > 4096) return {};
  std::string value(size, '\0');
  Id memory(H5Tcopy(H5T_C_S1));
  H5Tset_size(memory.get(), size);
  H5Tset_cset(memory.get(), H5Tget_cset(type.get()));
  if (H5Aread(attribute.get(), memory.get(), value.data()) < 0) return {};
  return TrimRight(value.substr(0, value.find('\0')));
}

NumericArray File::ReadNumeric(const std::string& path) const {
  std::lock_guard<std::recursive_mutex> guard(Lock());
  const std::string where = fmt::format("{}: '{}'", name_, path);
  Id object = OpenObject(file_, path, name_);
  if (KindOfId(object.get()) != Kind::kDataset) throw Error(fmt::format("{} is a group, expected a numeric dataset", where));
  Id type(H5Dget_type(object.get()));
  const H5T_class_t type_class = type.ok() ? H5Tget_class(type.get()) : H5T_NO_CLASS;
  if (type_class != H5T_INTEGER && type_class != H5T_FLOAT) {
    throw Error(fmt::format("{} holds {}, expected numbers (integer or floating point)", where,
                            type_class == H5T_STRING ? "text" : type_class == H5T_REFERENCE ? "references (a MATLAB cell)"
                                                             : type_class == H5T_COMPOUND   ? "a compound type"
                                                                                           : "a non-numeric type"));
  }
  std::uint64_t elements = 0;
  const std::vector<hsize_t> dims = Extent(object.get(), where, elements);
  NumericArray array;
  array.dims.assign(dims.rbegin(), dims.rend());  // MATLAB's order
  // MATLAB writes an empty array as its dimensions with MATLAB_empty set: no values.
  if (H5Aexists(object.get(), "MATLAB_empty") > 0) {
    array.dims.assign(array.dims.size(), 0);
    return array;
  }
  array.values.resize(elements);
  if (elements > 0 && H5Dread(object.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, array.values.data()) < 0) {
    throw Error(fmt::format("{}: the values cannot be read (damaged storage or an unsupported filter)", where));
  }
  return array;
}

std::vector<std::string> File::ReadStrings(const std::string& path) const {
  std::lock_guard<std::recursive_mutex> guard(Lock());
  Id object = OpenObject(file_, path, name_);
  if (KindOfId(object.get()) != Kind::kDataset) throw Error(fmt::format("{}: '{}' is a group, expected text", name_, path));
  return ReadStringsOf(object.get(), path, 0);
}

std::vector<std::string> File::ReadStringsOf(std::int64_t dataset, const std::string& path, int depth) const {
  const std::string where = fmt::format("{}: '{}'", name_, path);
  if (depth > 4) throw Error(fmt::format("{}: cells nested deeper than 4, expected a cell of char arrays", where));
  Id type(H5Dget_type(dataset));
  if (!type.ok()) throw Error(fmt::format("{}: unreadable type", where));
  std::uint64_t elements = 0;
  const std::vector<hsize_t> dims = Extent(dataset, where, elements);
  if (H5Aexists(dataset, "MATLAB_empty") > 0) return {""};
  std::vector<std::string> strings;
  switch (H5Tget_class(type.get())) {
    case H5T_STRING: {
      Id space(H5Dget_space(dataset));
      // Variable-length strings live in the global heap, where libhdf5 1.10 can loop without end
      // on a damaged file (fuzz_matlab_v73 found it in H5HG_read): not read. MATLAB writes char
      // arrays and cells; h5py writes fixed-length strings for numpy bytes arrays.
      if (H5Tis_variable_str(type.get()) > 0) {
        throw Error(fmt::format("{}: variable-length strings, which zmpkit does not read; store the names as a MATLAB cell "
                                "of char arrays or as fixed-length strings", where));
      } else {
        const std::size_t size = H5Tget_size(type.get());
        if (size == 0 || size > 65536 || elements * size > kElementLimit) throw Error(fmt::format("{}: strings too long", where));
        std::string buffer(elements * size, '\0');
        Id memory(H5Tcopy(H5T_C_S1));
        H5Tset_size(memory.get(), size);
  H5Tset_cset(memory.get(), H5Tget_cset(type.get()));
        if (elements > 0 && H5Dread(dataset, memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0) {
          throw Error(fmt::format("{}: the strings cannot be read", where));
        }
        for (std::size_t i = 0; i < elements; ++i) {
          const std::string one = buffer.substr(i * size, size);
          strings.push_back(TrimRight(one.substr(0, one.find('\0'))));
        }
      }
      return strings;
    }
    case H5T_INTEGER: {
      // A MATLAB char array: UTF-16 code units, MATLAB dims [rows, length]; each row one string.
      std::vector<std::uint16_t> units(elements);
      if (elements > 0 && H5Dread(dataset, H5T_NATIVE_UINT16, H5S_ALL, H5S_ALL, H5P_DEFAULT, units.data()) < 0) {
        throw Error(fmt::format("{}: the characters cannot be read", where));
      }
      // HDF5 dims [length, rows] (C order) = MATLAB [rows, length] column-major.
      const std::size_t rows = dims.size() >= 2 ? static_cast<std::size_t>(dims.back()) : 1;
      const std::size_t length = rows ? elements / rows : 0;
      if (dims.size() >= 2 && (dims[dims.size() - 1] == 1 || dims[0] == 1)) {
        std::string one;
        for (std::uint16_t u : units) AppendUtf8(one, u);
        return {one};
      }
      for (std::size_t r = 0; r < rows; ++r) {
        std::string one;
        for (std::size_t c = 0; c < length; ++c) AppendUtf8(one, units[r + c * rows]);
        strings.push_back(TrimRight(one));
      }
      return strings;
    }
    case H5T_REFERENCE: {
      // A MATLAB cell: object references to the elements (in "#refs#"), each read as text.
      if (H5Tequal(type.get(), H5T_STD_REF_OBJ) <= 0) throw Error(fmt::format("{}: region references, expected a cell", where));
      std::vector<hobj_ref_t> refs(elements);
      if (elements > 0 && H5Dread(dataset, H5T_STD_REF_OBJ, H5S_ALL, H5S_ALL, H5P_DEFAULT, refs.data()) < 0) {
        throw Error(fmt::format("{}: the cell's references cannot be read", where));
      }
      for (std::size_t i = 0; i < refs.size(); ++i) {
        Id element(H5Rdereference2(dataset, H5P_DEFAULT, H5R_OBJECT, &refs[i]));
        if (!element.ok() || KindOfId(element.get()) != Kind::kDataset) {
          throw Error(fmt::format("{}: cell element {} is not a dataset, expected a char array", where, i + 1));
        }
        std::vector<std::string> inner = ReadStringsOf(element.get(), fmt::format("{}{{{}}}", path, i + 1), depth + 1);
        if (inner.size() != 1) throw Error(fmt::format("{}: cell element {} holds {} strings, expected one", where, i + 1, inner.size()));
        strings.push_back(std::move(inner[0]));
      }
      return strings;
    }
    default:
      throw Error(fmt::format("{}: expected text (a char array, HDF5 strings or a cell of char arrays)", where));
  }
}

}  // namespace zmpkit::io::hdf5
