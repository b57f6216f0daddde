// The parameter section, read generically: group records (negative id) and parameter records
// (positive id: the group they belong to), each with the offset to the next. Every count is
// checked against the record's own extent before anything is allocated.

#include <algorithm>
#include <cctype>
#include <map>

#include <fmt/format.h>

#include "io/c3d/c3d_file.h"

namespace zmpkit::io::c3d {

namespace {

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string TrimRight(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  return s;
}

}  // namespace

const Parameter* C3dFile::Find(std::string_view group, std::string_view name) const {
  const std::string g = Upper(std::string(group)), n = Upper(std::string(name));
  for (const Parameter& p : parameters) {
    if (p.group == g && p.name == n) return &p;
  }
  return nullptr;
}

void ReadParameters(const Bytes& bytes, C3dFile& file) {
  const std::size_t start = (file.header.parameter_block - 1) * 512;
  const std::size_t blocks = bytes.U8(start + 2, "the parameter section's block count");
  if (blocks == 0) throw ParseError(start + 2, "the parameter section says it has 0 blocks; expected at least 1");
  // A section running past the end of the file is read as far as the file goes: the records'
  // own offsets decide where they end, and each read is checked.
  const std::size_t end = std::min(bytes.size(), start + blocks * 512);
  if (start + blocks * 512 > bytes.size()) {
    file.warnings.push_back(fmt::format("the parameter section claims {} blocks from byte {}, past the end of the file "
                                        "({} bytes)",
                                        blocks, start, bytes.size()));
  }
  std::map<int, std::string> groups;
  std::vector<std::pair<int, Parameter>> pending;  // group id -> parameter, named once all groups are known
  std::size_t pos = start + 4;
  while (pos + 2 <= end) {
    const int name_length = std::abs(bytes.I8(pos, "a parameter record's name length"));
    if (name_length == 0) break;  // the end of the list
    const int id = bytes.I8(pos + 1, "a parameter record's group id");
    const std::size_t record = pos;
    std::string name = Upper(bytes.Text(pos + 2, static_cast<std::size_t>(name_length), "a parameter record's name"));
    const std::size_t link = pos + 2 + static_cast<std::size_t>(name_length);
    const int next = bytes.I16(link, "a parameter record's offset to the next record");
    if (next != 0 && next < 2) {
      throw ParseError(link, fmt::format("record '{}': offset to the next record is {}; expected 0 (the last record) "
                                         "or at least 2",
                                         name, next));
    }
    const std::size_t record_end = next == 0 ? end : std::min(end, link + static_cast<std::size_t>(next));
    std::size_t at = link + 2;
    const auto need = [&](std::size_t n, const char* what) {
      if (at > record_end || n > record_end - at) {
        throw ParseError(at, fmt::format("record '{}' ends at byte {}, inside its {} ({} bytes expected)", name,
                                         record_end, what, n));
      }
    };
    if (id == 0) throw ParseError(record + 1, fmt::format("record '{}' has group id 0; expected a non-zero id", name));
    if (id < 0) {
      groups[-id] = name;
    } else {
      Parameter p;
      p.name = std::move(name);
      p.offset = record;
      need(2, "type and dimension count");
      p.type = bytes.I8(at, "a parameter's type");
      const std::size_t ndims = bytes.U8(at + 1, "a parameter's dimension count");
      at += 2;
      if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4) {
        throw ParseError(at - 2, fmt::format("parameter '{}' has type {}; expected -1 (char), 1 (byte), 2 (int16) or 4 "
                                             "(float)",
                                             p.name, p.type));
      }
      need(ndims, "dimensions");
      std::size_t count = 1;
      for (std::size_t d = 0; d < ndims; ++d) {
        p.dims.push_back(bytes.U8(at + d, "a parameter's dimension"));
        count *= static_cast<std::size_t>(p.dims.back());  // at most 255^7: fits, and is checked next
      }
      at += ndims;
      const std::size_t width = static_cast<std::size_t>(std::abs(p.type));
      if (count > (record_end - std::min(at, record_end)) / width) {
        throw ParseError(at, fmt::format("parameter '{}' has {} values of {} bytes, more than its record holds (it ends "
                                         "at byte {})",
                                         p.name, count, width, record_end));
      }
      if (p.type == -1) {
        const std::size_t length = p.dims.empty() ? 1 : static_cast<std::size_t>(p.dims[0]);
        const std::size_t n = length == 0 ? 0 : count / length;
        for (std::size_t i = 0; i < n; ++i) p.strings.push_back(TrimRight(bytes.Text(at + i * length, length, "a string")));
      } else {
        p.numbers.reserve(count);
        for (std::size_t i = 0; i < count; ++i) {
          const std::size_t o = at + i * width;
          p.numbers.push_back(p.type == 1 ? bytes.I8(o, "a byte value")
                              : p.type == 2 ? bytes.I16(o, "an int16 value")
                                            : bytes.F32(o, "a float value"));
        }
      }
      at += count * width;
      if (at < record_end) {
        const std::size_t n = bytes.U8(at, "a description length");
        if (n <= record_end - at - 1) p.description = TrimRight(bytes.Text(at + 1, n, "a description"));
      }
      pending.emplace_back(id, std::move(p));
    }
    if (next == 0) break;
    pos = link + static_cast<std::size_t>(next);
  }
  std::map<int, std::size_t> orphans;
  for (auto& [id, p] : pending) {
    auto it = groups.find(id);
    if (it == groups.end()) {
      ++orphans[id];
      p.group = fmt::format("GROUP{}", id);
    } else {
      p.group = it->second;
    }
    file.parameters.push_back(std::move(p));
  }
  for (const auto& [id, n] : orphans) {
    file.notes.push_back(fmt::format("{} parameter(s) name group id {}, which has no group record: kept as group "
                                     "'GROUP{}' and not used",
                                     n, id, id));
  }
}

}  // namespace zmpkit::io::c3d
