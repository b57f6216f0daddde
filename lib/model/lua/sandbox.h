#pragma once
// Internal: running a Lua file (an RBDL Lua model) in a sandbox and handing back what it returns
// as plain C++ values. Not installed.
//
// The sandbox is a fresh Lua 5.4 state with only the base, math, string and table libraries;
// `dofile`, `loadfile` and `string.dump` are gone, `load` takes text chunks only, `print` and
// `warn` are captured instead of printing, and `require` loads `<name>.lua` from the model's own
// folder only (a dotted name maps to sub-folders; no "..", no absolute paths, no symlink out of
// the folder). An allocator caps the memory, a count hook caps the instructions, `pcall` and
// `xpcall` cannot swallow those two limits, and string patterns too costly for the subject's
// length are refused (the pattern matcher is C code the count hook never sees), as are
// string.rep and table.move loops that would run on without allocating. A hostile file
// therefore ends in an error, never in a hang or a crash.
//
// The result is copied out with raw accesses only (no metamethod runs outside the sandbox's
// protected call), with a budget on the number of values so that shared sub-tables cannot blow
// up the copy.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace zmpkit::model_internal {

/// A Lua value copied out of the sandbox. Tables keep their sequence part (t[1..n], n the
/// largest such that every index up to it is present) and their string keys; other keys are
/// only counted.
struct LuaValue {
  enum class Type { kNil, kBoolean, kNumber, kString, kTable, kOther };
  Type type{Type::kNil};
  bool boolean{false};
  double number{0.0};
  std::string text;                   ///< kString: the string; kOther: the Lua type's name
  std::vector<LuaValue> array;        ///< kTable: t[1..n]
  std::vector<std::string> keys;      ///< kTable: the string keys, sorted
  std::vector<LuaValue> values;       ///< kTable: the values of `keys`
  std::size_t other_keys{0};          ///< kTable: keys neither in 1..n nor strings

  bool is_table() const { return type == Type::kTable; }
  bool is_number() const { return type == Type::kNumber; }
  bool is_string() const { return type == Type::kString; }
  bool is_nil() const { return type == Type::kNil; }
  /// The value at string key `key`, or nullptr.
  const LuaValue* Field(std::string_view key) const;
  /// "a number", "a table", ... for messages.
  std::string_view TypeName() const;
};

#ifndef ZMPKIT_LUA_INSTRUCTION_LIMIT
#define ZMPKIT_LUA_INSTRUCTION_LIMIT 100000000  // fuzz builds set a tenth (tests/fuzz/CMakeLists.txt)
#endif

struct LuaSandboxLimits {
  std::size_t memory_bytes{128u << 20};          ///< everything the Lua state allocates
  /// Everything it allocates over the run, freed or not: a loop that builds a megabyte string per
  /// instruction and drops it stays under the memory and instruction limits and would still run
  /// for hours (string.rep and concatenation copy in C).
  std::size_t allocated_bytes{256u << 20};
  std::uint64_t instructions{ZMPKIT_LUA_INSTRUCTION_LIMIT};  ///< Lua VM instructions, required files included
  std::size_t file_bytes{16u << 20};             ///< each file the model runs
  std::size_t values{500'000};                   ///< values copied out of the result
  double pattern_cost{1e9};                      ///< (subject length + 1)^(quantifiers + 1) at most
};

struct LuaRunResult {
  /// The file's first return value; when that is not a table, the global `model` if it is one
  /// (`returned_global` is then true). Empty after an error.
  std::optional<LuaValue> value;
  bool returned_global{false};
  /// The error: the file and line Lua names (line 0 when it names none) and its message.
  bool failed{false};
  std::string error_path;
  int error_line{0};
  std::string error_message;
  /// What the file passed to print() and warn(), a line each (at most 20 kept).
  std::vector<std::string> printed;
  std::size_t printed_dropped{0};
};

/// Runs `text` (the contents of `path`, reported as `path_text`) in a new sandbox whose
/// `require` loads from `path`'s folder.
LuaRunResult RunLuaSandboxed(const std::filesystem::path& path, const std::string& path_text,
                             const std::string& text, const LuaSandboxLimits& limits = {});

}  // namespace zmpkit::model_internal
