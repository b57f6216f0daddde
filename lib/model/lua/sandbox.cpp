#include "model/lua/sandbox.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>

#include <fmt/format.h>
#include <lua.hpp>

// Lua reports errors by longjmp (Debian builds it as C). Every function here that Lua may leave
// by an error (the C functions the sandbox installs) keeps no C++ object with a destructor alive
// at the points where it raises: messages are built into plain buffers first, and C++ work is
// done in helpers that return before the raise.

namespace zmpkit::model_internal {
namespace {

namespace fs = std::filesystem;

constexpr int kHookEvery = 1000;          // instructions between two count-hook calls
constexpr std::size_t kPrintedKept = 20;  // print()/warn() lines kept
constexpr std::size_t kPrintedWidth = 300;
constexpr int kMaxDepth = 100;            // table nesting copied out
constexpr const char* kLoadedKey = "zmpkit.sandbox.loaded";

enum class Abort { kNone, kInstructions, kMemory, kAllocated };

struct Sandbox {
  LuaSandboxLimits limits;
  std::size_t used{0};
  std::size_t allocated{0};  // over the run, freed or not (LuaSandboxLimits::allocated_bytes)
  std::uint64_t executed{0};
  Abort abort{Abort::kNone};  // once set, nothing in the sandbox can catch the error any more
  fs::path dir;               // the model's folder, canonical
  fs::path dir_as_given;      // as the user named it, for messages
  const std::string* main_text{nullptr};
  std::string main_chunkname;
  std::vector<std::pair<std::string, std::string>> chunks;  // Lua's short source → path text
  std::vector<std::string> printed;
  std::size_t printed_dropped{0};
  std::string pending_warning;
};

Sandbox* Of(lua_State* L) {
  void* ud = nullptr;
  lua_getallocf(L, &ud);
  return static_cast<Sandbox*>(ud);
}

// How Lua shows a "@name" chunk in messages (luaO_chunkid): the name, or "..." and its tail
// when it does not fit in LUA_IDSIZE.
std::string ShortSource(const std::string& chunkname) {
  const std::string name = chunkname.substr(1);
  constexpr std::size_t kRoom = LUA_IDSIZE - 1;
  if (name.size() <= kRoom) return name;
  return "..." + name.substr(name.size() - (kRoom - 3));
}

void Keep(Sandbox& s, std::string_view line) {
  try {
    if (s.printed.size() < kPrintedKept) {
      s.printed.emplace_back(line.substr(0, kPrintedWidth));
    } else {
      ++s.printed_dropped;
    }
  } catch (...) {
    ++s.printed_dropped;
  }
}

// ---- the limits -----------------------------------------------------------------------------

void* Allocate(void* ud, void* ptr, std::size_t old_size, std::size_t new_size) {
  auto* s = static_cast<Sandbox*>(ud);
  const std::size_t old = ptr != nullptr ? old_size : 0;  // with no block, old_size is a type tag
  if (new_size == 0) {
    std::free(ptr);
    s->used -= old;
    return nullptr;
  }
  if (new_size > old && s->used - old + new_size > s->limits.memory_bytes) return nullptr;
  // Refused here, at once: a hook would see it only every kHookEvery instructions, gigabytes later.
  if (new_size > old && s->allocated + (new_size - old) > s->limits.allocated_bytes) {
    if (s->abort == Abort::kNone) s->abort = Abort::kAllocated;
    return nullptr;
  }
  void* block = std::realloc(ptr, new_size);
  if (block == nullptr) return nullptr;
  s->used = s->used - old + new_size;
  if (new_size > old) s->allocated += new_size - old;
  return block;
}

int RaiseAbort(lua_State* L, lua_Debug* where) {
  Sandbox* s = Of(L);
  const char* src = "?";
  int line = 0;
  if (where != nullptr && lua_getinfo(L, "Sl", where) != 0) {
    src = where->short_src;
    line = where->currentline;
  }
  // lua_pushfstring, not luaL_error: inside a hook, luaL_error would name the caller's line.
  if (s->abort == Abort::kMemory) {
    lua_pushfstring(L, "%s:%d: the model needs more than %d MiB, the sandbox's memory limit", src, line,
                    static_cast<int>(s->limits.memory_bytes >> 20));
  } else if (s->abort == Abort::kAllocated) {
    lua_pushfstring(L, "%s:%d: the model allocated more than %d MiB in all, the sandbox's limit (ever new strings "
                    "built in a loop?)",
                    src, line, static_cast<int>(std::min<std::size_t>(s->limits.allocated_bytes >> 20, 2'000'000'000)));
  } else {
    lua_pushfstring(L, "%s:%d: the model ran more than %d Lua instructions, the sandbox's limit (an endless loop?)",
                    src, line, static_cast<int>(std::min<std::uint64_t>(s->limits.instructions, 2'000'000'000)));
  }
  return lua_error(L);
}

void CountHook(lua_State* L, lua_Debug* ar) {
  Sandbox* s = Of(L);
  s->executed += kHookEvery;
  if (s->executed > s->limits.instructions && s->abort == Abort::kNone) s->abort = Abort::kInstructions;
  if (s->abort != Abort::kNone) RaiseAbort(L, ar);
}

// pcall and xpcall that re-raise once a limit was hit, so that the model cannot catch its way
// past them.
int AfterProtectedCall(lua_State* L, int status) {
  Sandbox* s = Of(L);
  if (status == LUA_ERRMEM && s->abort == Abort::kNone) s->abort = Abort::kMemory;
  if (s->abort != Abort::kNone) return lua_error(L);
  luaL_checkstack(L, 1, "pcall");
  lua_pushboolean(L, status == LUA_OK);
  lua_insert(L, 1);
  return lua_gettop(L);
}

int SandboxPcall(lua_State* L) {
  luaL_checkany(L, 1);
  const int status = lua_pcall(L, lua_gettop(L) - 1, LUA_MULTRET, 0);
  return AfterProtectedCall(L, status);
}

int SandboxXpcall(lua_State* L) {
  const int n = lua_gettop(L);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_pushvalue(L, 1);  // f, msgh, args..., f
  lua_copy(L, 2, 1);    // msgh, msgh, args..., f
  lua_replace(L, 2);    // msgh, f, args...
  const int status = lua_pcall(L, n - 2, LUA_MULTRET, 1);
  lua_remove(L, 1);
  return AfterProtectedCall(L, status);
}

// string.find/match/gmatch/gsub: refused when the worst case of Lua's backtracking matcher,
// about (subject length + 1)^(quantifiers + 1) · (pattern length + 1), is over the limit.
int GuardedPattern(lua_State* L) {
  Sandbox* s = Of(L);
  const bool plain_allowed = lua_toboolean(L, lua_upvalueindex(2)) != 0;
  if ((lua_type(L, 1) == LUA_TSTRING || lua_type(L, 1) == LUA_TNUMBER) &&
      (lua_type(L, 2) == LUA_TSTRING || lua_type(L, 2) == LUA_TNUMBER)) {
    std::size_t n = 0;
    std::size_t m = 0;
    lua_tolstring(L, 1, &n);
    const char* pattern = lua_tolstring(L, 2, &m);
    int quantifiers = 0;
    if (!(plain_allowed && lua_toboolean(L, 4))) {
      for (std::size_t i = 0; i < m; ++i) {
        if (pattern[i] == '%') {
          ++i;
        } else if (pattern[i] == '[') {
          for (++i; i < m && pattern[i] != ']'; ++i) {
            if (pattern[i] == '%') ++i;
          }
        } else if (std::strchr("*+-?", pattern[i]) != nullptr) {
          ++quantifiers;
        }
      }
    }
    const double cost = std::pow(static_cast<double>(n) + 1.0, quantifiers + 1) * (static_cast<double>(m) + 1.0);
    if (cost > s->limits.pattern_cost) {
      return luaL_error(L, "a pattern with %d repetitions over a string of %d bytes is too costly for the sandbox",
                        quantifiers, static_cast<int>(std::min<std::size_t>(n, 2'000'000'000)));
    }
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// string.rep and table.move loop in C for as many times as asked even when that produces
// nothing (an empty string, moving nils), which the allocator cannot stop: refused beyond what
// the memory limit could hold anyway.
int GuardedRep(lua_State* L) {
  std::size_t length = 0;
  std::size_t separator = 0;
  luaL_checklstring(L, 1, &length);
  const lua_Integer n = luaL_checkinteger(L, 2);
  luaL_optlstring(L, 3, "", &separator);
  if (n > 0 && length + separator == 0) {
    lua_pushliteral(L, "");
    return 1;
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

int GuardedMove(lua_State* L) {
  const lua_Integer first = luaL_checkinteger(L, 2);
  const lua_Integer last = luaL_checkinteger(L, 3);
  const auto limit = static_cast<lua_Integer>(Of(L)->limits.memory_bytes / 16);
  if (last >= first && (first < 0 ? last > limit + first : last - first > limit)) {
    return luaL_error(L, "table.move of more elements than the sandbox's memory could hold");
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

// ---- what the model may do ------------------------------------------------------------------

// load() for text chunks only (a binary chunk can crash the VM).
int SandboxLoad(lua_State* L) {
  if (lua_gettop(L) < 3) lua_settop(L, 3);
  lua_pushliteral(L, "t");
  lua_replace(L, 3);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

int SandboxPrint(lua_State* L) {
  const int n = lua_gettop(L);
  luaL_Buffer buffer;
  luaL_buffinit(L, &buffer);
  for (int i = 1; i <= n; ++i) {
    if (i > 1) luaL_addchar(&buffer, '\t');
    luaL_tolstring(L, i, nullptr);
    luaL_addvalue(&buffer);
  }
  luaL_pushresult(&buffer);
  std::size_t length = 0;
  const char* text = lua_tolstring(L, -1, &length);
  Keep(*Of(L), std::string_view(text, length));
  return 0;
}

void SandboxWarn(void* ud, const char* message, int to_continue) {
  auto* s = static_cast<Sandbox*>(ud);
  try {
    if (s->pending_warning.size() < kPrintedWidth) s->pending_warning += message;
    if (to_continue == 0) {
      if (s->pending_warning.empty() || s->pending_warning.front() != '@') Keep(*s, "warning: " + s->pending_warning);
      s->pending_warning.clear();
    }
  } catch (...) {
    ++s->printed_dropped;
  }
}

bool ValidModuleName(std::string_view name) {
  if (name.empty() || name.size() > 200) return false;
  bool segment_start = true;
  for (const char c : name) {
    if (c == '.') {
      if (segment_start) return false;
      segment_start = true;
      continue;
    }
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
    segment_start = false;
  }
  return !segment_start;
}

// Blanks a first line "#!..." as luaL_loadfile skips it, keeping the line count.
void SkipShebang(std::string& text) {
  if (!text.empty() && text.front() == '#') {
    const std::size_t end = text.find('\n');
    text.erase(0, end == std::string::npos ? text.size() : end);
  }
}

enum class ModuleLoad { kLoaded, kRefused, kSyntaxError };

// Finds, reads and compiles module `name`, pushing its chunk (kLoaded) or its syntax error
// (kSyntaxError); for kRefused, `error` says why. Raises nothing.
ModuleLoad LoadModule(lua_State* L, Sandbox& s, const char* name, char* error, std::size_t error_size) {
  try {
    if (!ValidModuleName(name)) {
      std::snprintf(error, error_size,
                    "require '%.200s': the sandbox loads only modules beside the model, named with letters, "
                    "digits, '_', '-' and '.' between folder names (no '..', no absolute path)",
                    name);
      return ModuleLoad::kRefused;
    }
    std::string relative = name;
    std::replace(relative.begin(), relative.end(), '.', '/');
    relative += ".lua";
    std::error_code ec;
    const fs::path file = fs::weakly_canonical(s.dir / relative, ec);
    const fs::path inside = ec ? fs::path() : file.lexically_relative(s.dir);
    if (ec || inside.empty() || *inside.begin() == ".." || !fs::is_regular_file(file, ec)) {
      std::snprintf(error, error_size, "require '%.200s': no file %.300s in the model's folder (%.300s)", name,
                    relative.c_str(), s.dir_as_given.string().c_str());
      return ModuleLoad::kRefused;
    }
    const auto size = fs::file_size(file, ec);
    if (ec || size > s.limits.file_bytes) {
      std::snprintf(error, error_size, "require '%.200s': %.300s is larger than the sandbox's %d MiB per file", name,
                    relative.c_str(), static_cast<int>(s.limits.file_bytes >> 20));
      return ModuleLoad::kRefused;
    }
    std::ifstream in(file, std::ios::binary);
    std::ostringstream contents;
    contents << in.rdbuf();
    std::string text = std::move(contents).str();
    SkipShebang(text);
    const std::string chunkname = "@" + relative;
    s.chunks.emplace_back(ShortSource(chunkname), (s.dir_as_given / relative).string());
    const int status = luaL_loadbufferx(L, text.data(), text.size(), chunkname.c_str(), "t");
    return status == LUA_OK ? ModuleLoad::kLoaded : ModuleLoad::kSyntaxError;
  } catch (...) {
    std::snprintf(error, error_size, "require '%.200s': out of memory", name);
    return ModuleLoad::kRefused;
  }
}

int SandboxRequire(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  lua_settop(L, 1);
  lua_getfield(L, LUA_REGISTRYINDEX, kLoadedKey);  // 2: the modules loaded so far
  lua_pushvalue(L, 1);
  if (lua_rawget(L, 2) != LUA_TNIL) return 1;
  lua_pop(L, 1);
  char error[1024] = "";
  switch (LoadModule(L, *Of(L), name, error, sizeof error)) {
    case ModuleLoad::kRefused: return luaL_error(L, "%s", error);
    case ModuleLoad::kSyntaxError: return lua_error(L);  // Lua's message names the module's line
    case ModuleLoad::kLoaded: break;
  }
  lua_pushvalue(L, 1);  // a module that requires itself gets `true`, as with Lua's require
  lua_pushboolean(L, 1);
  lua_rawset(L, 2);
  lua_pushvalue(L, 1);
  lua_call(L, 1, 1);  // 3: the module's value
  if (lua_isnil(L, 3)) {
    lua_pushboolean(L, 1);
    lua_replace(L, 3);
  }
  lua_pushvalue(L, 1);
  lua_pushvalue(L, 3);
  lua_rawset(L, 2);
  return 1;
}

void Open(lua_State* L, const char* name, lua_CFunction open) {
  luaL_requiref(L, name, open, 1);
  lua_pop(L, 1);
}

// Wraps `table[field]` in `guard` (the original as upvalue 1, `flag` as upvalue 2).
void Wrap(lua_State* L, int table, const char* field, lua_CFunction guard, bool flag) {
  lua_getfield(L, table, field);
  lua_pushboolean(L, flag ? 1 : 0);
  lua_pushcclosure(L, guard, 2);
  lua_setfield(L, table, field);
}

// Runs in protected mode: builds the sandbox, runs the model, returns (its result, global model).
int ProtectedMain(lua_State* L) {
  Sandbox* s = Of(L);
  Open(L, LUA_GNAME, luaopen_base);
  Open(L, LUA_MATHLIBNAME, luaopen_math);
  Open(L, LUA_STRLIBNAME, luaopen_string);
  Open(L, LUA_TABLIBNAME, luaopen_table);
  lua_setwarnf(L, SandboxWarn, s);

  lua_pushglobaltable(L);
  const int globals = lua_gettop(L);
  for (const char* name : {"dofile", "loadfile"}) {
    lua_pushnil(L);
    lua_setfield(L, globals, name);
  }
  lua_getfield(L, globals, "load");
  lua_pushcclosure(L, SandboxLoad, 1);
  lua_setfield(L, globals, "load");
  lua_pushcfunction(L, SandboxPcall);
  lua_setfield(L, globals, "pcall");
  lua_pushcfunction(L, SandboxXpcall);
  lua_setfield(L, globals, "xpcall");
  lua_pushcfunction(L, SandboxPrint);
  lua_setfield(L, globals, "print");
  lua_pushcfunction(L, SandboxRequire);
  lua_setfield(L, globals, "require");

  lua_getfield(L, globals, LUA_STRLIBNAME);
  const int string_table = lua_gettop(L);
  lua_pushnil(L);
  lua_setfield(L, string_table, "dump");
  Wrap(L, string_table, "find", GuardedPattern, true);
  Wrap(L, string_table, "match", GuardedPattern, false);
  Wrap(L, string_table, "gmatch", GuardedPattern, false);
  Wrap(L, string_table, "gsub", GuardedPattern, false);
  Wrap(L, string_table, "rep", GuardedRep, false);
  lua_getfield(L, globals, LUA_TABLIBNAME);
  Wrap(L, lua_gettop(L), "move", GuardedMove, false);
  lua_settop(L, 0);

  lua_newtable(L);
  lua_setfield(L, LUA_REGISTRYINDEX, kLoadedKey);

  const std::string& text = *s->main_text;
  if (luaL_loadbufferx(L, text.data(), text.size(), s->main_chunkname.c_str(), "t") != LUA_OK) return lua_error(L);
  lua_call(L, 0, 1);
  lua_getglobal(L, "model");
  return 2;
}

// ---- copying the result out -----------------------------------------------------------------

class Copier {
 public:
  Copier(lua_State* L, std::size_t budget) : L_(L), budget_(budget) {}

  bool Copy(int index, LuaValue& out, int depth) {
    if (budget_ == 0) {
      error_ = "the model's table holds too many values for the sandbox";
      return false;
    }
    --budget_;
    index = lua_absindex(L_, index);
    switch (lua_type(L_, index)) {
      case LUA_TNIL: out.type = LuaValue::Type::kNil; return true;
      case LUA_TBOOLEAN:
        out.type = LuaValue::Type::kBoolean;
        out.boolean = lua_toboolean(L_, index) != 0;
        return true;
      case LUA_TNUMBER:
        out.type = LuaValue::Type::kNumber;
        out.number = lua_tonumberx(L_, index, nullptr);
        return true;
      case LUA_TSTRING: {
        std::size_t length = 0;
        const char* text = lua_tolstring(L_, index, &length);  // a string: no conversion, no allocation
        out.type = LuaValue::Type::kString;
        out.text.assign(text, length);
        return true;
      }
      case LUA_TTABLE: return CopyTable(index, out, depth);
      default:
        out.type = LuaValue::Type::kOther;
        out.text = lua_typename(L_, lua_type(L_, index));
        return true;
    }
  }
  const std::string& error() const { return error_; }

 private:
  bool CopyTable(int index, LuaValue& out, int depth) {
    const void* identity = lua_topointer(L_, index);
    if (std::find(ancestors_.begin(), ancestors_.end(), identity) != ancestors_.end()) {
      out.type = LuaValue::Type::kOther;  // a table that holds itself: not descended into
      out.text = "table (holding itself)";
      return true;
    }
    if (depth > kMaxDepth || !lua_checkstack(L_, 4)) {
      error_ = fmt::format("the model's tables nest deeper than {} levels", kMaxDepth);
      return false;
    }
    out.type = LuaValue::Type::kTable;
    ancestors_.push_back(identity);
    std::map<lua_Integer, LuaValue> numbered;
    std::vector<std::pair<std::string, LuaValue>> named;
    bool ok = true;
    lua_pushnil(L_);
    while (lua_next(L_, index) != 0) {
      LuaValue value;
      if (ok) ok = Copy(-1, value, depth + 1);
      if (ok) {
        if (lua_type(L_, -2) == LUA_TSTRING) {
          std::size_t length = 0;
          const char* key = lua_tolstring(L_, -2, &length);
          named.emplace_back(std::string(key, length), std::move(value));
        } else if (lua_isinteger(L_, -2) && lua_tointeger(L_, -2) >= 1) {
          numbered.emplace(lua_tointeger(L_, -2), std::move(value));
        } else {
          ++out.other_keys;
        }
      }
      lua_pop(L_, 1);
    }
    ancestors_.pop_back();
    if (!ok) return false;
    lua_Integer next = 1;
    for (auto& [key, value] : numbered) {
      if (key == next) {
        out.array.push_back(std::move(value));
        ++next;
      } else {
        ++out.other_keys;
      }
    }
    std::sort(named.begin(), named.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [key, value] : named) {
      out.keys.push_back(std::move(key));
      out.values.push_back(std::move(value));
    }
    return true;
  }

  lua_State* L_;
  std::size_t budget_;
  std::vector<const void*> ancestors_;
  std::string error_;
};

}  // namespace

const LuaValue* LuaValue::Field(std::string_view key) const {
  const auto it = std::lower_bound(keys.begin(), keys.end(), key);
  if (it == keys.end() || *it != key) return nullptr;
  return &values[static_cast<std::size_t>(it - keys.begin())];
}

std::string_view LuaValue::TypeName() const {
  switch (type) {
    case Type::kNil: return "nil";
    case Type::kBoolean: return "a boolean";
    case Type::kNumber: return "a number";
    case Type::kString: return "a string";
    case Type::kTable: return "a table";
    case Type::kOther: return text;
  }
  return "nil";
}

LuaRunResult RunLuaSandboxed(const std::filesystem::path& path, const std::string& path_text,
                             const std::string& text, const LuaSandboxLimits& limits) {
  LuaRunResult result;
  const auto fail = [&](std::string path_of_error, int line, std::string message) {
    result.failed = true;
    result.error_path = std::move(path_of_error);
    result.error_line = line;
    result.error_message = std::move(message);
  };
  if (text.size() > limits.file_bytes) {
    fail(path_text, 0, fmt::format("the file is larger than the sandbox's {} MiB", limits.file_bytes >> 20));
    return result;
  }
  Sandbox s;
  s.limits = limits;
  std::error_code ec;
  s.dir_as_given = path.parent_path();
  s.dir = fs::weakly_canonical(path.parent_path().empty() ? fs::path(".") : path.parent_path(), ec);
  if (ec) s.dir = fs::absolute(path.parent_path(), ec);
  std::string main_text = text;
  SkipShebang(main_text);
  s.main_text = &main_text;
  s.main_chunkname = "@" + path.filename().string();
  s.chunks.emplace_back(ShortSource(s.main_chunkname), path_text);

  lua_State* L = lua_newstate(Allocate, &s);
  if (L == nullptr) {
    fail(path_text, 0, "cannot create a Lua state");
    return result;
  }
  lua_sethook(L, CountHook, LUA_MASKCOUNT, kHookEvery);
  lua_pushcfunction(L, ProtectedMain);
  const int status = lua_pcall(L, 0, 2, 0);
  if (status != LUA_OK) {
    std::string message;
    if (s.abort == Abort::kAllocated) {
      message = fmt::format("the model allocated more than {} MiB in all, the sandbox's limit (ever new strings "
                            "built in a loop?)",
                            limits.allocated_bytes >> 20);
    } else if (status == LUA_ERRMEM || s.abort == Abort::kMemory) {
      message = fmt::format("the model needs more than {} MiB, the sandbox's memory limit", limits.memory_bytes >> 20);
    } else if (lua_type(L, -1) == LUA_TSTRING) {
      std::size_t length = 0;
      const char* raw = lua_tolstring(L, -1, &length);
      message.assign(raw, length);
    } else {
      message = fmt::format("the model raised an error that is {} (not a message)", luaL_typename(L, -1));
    }
    // "chunk:line: message" → the file and line.
    std::string where = path_text;
    int line = 0;
    for (const auto& [source, file] : s.chunks) {
      if (message.size() > source.size() + 1 && message.compare(0, source.size(), source) == 0 &&
          message[source.size()] == ':') {
        std::size_t at = source.size() + 1;
        int number = 0;
        while (at < message.size() && message[at] >= '0' && message[at] <= '9' && number < 100'000'000) {
          number = number * 10 + (message[at] - '0');
          ++at;
        }
        if (at < message.size() && message[at] == ':' && number > 0) {
          where = file;
          line = number;
          message.erase(0, at + 1);
          if (!message.empty() && message.front() == ' ') message.erase(0, 1);
        }
        break;
      }
    }
    fail(where, line, message);
  } else {
    try {
      LuaValue value;
      Copier copier(L, limits.values);
      const bool returned_table = lua_type(L, -2) == LUA_TTABLE;
      const bool global_table = lua_type(L, -1) == LUA_TTABLE;
      if (!copier.Copy(returned_table || !global_table ? -2 : -1, value, 0)) {
        fail(path_text, 0, copier.error());
      } else {
        result.value = std::move(value);
        result.returned_global = !returned_table && global_table;
      }
    } catch (const std::bad_alloc&) {
      fail(path_text, 0, "out of memory copying the model's table");
    }
  }
  lua_close(L);
  result.printed = std::move(s.printed);
  result.printed_dropped = s.printed_dropped;
  return result;
}

}  // namespace zmpkit::model_internal
