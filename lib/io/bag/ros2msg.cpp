// The ros2msg text: one section per type, split at lines of '='; in each, `type name [default]`
// fields and `type NAME=value` constants, '#' comments. Names resolve as rosidl does: a bare type
// is in the section's own package, `Header` is std_msgs/Header, builtin_interfaces/Time and
// Duration are known even when the text leaves them out.

#include "io/bag/ros2msg.h"

#include <cctype>
#include <charconv>
#include <map>

#include <fmt/format.h>

namespace zmpkit::bag::ros2 {

std::size_t PrimitiveSize(Primitive primitive) {
  switch (primitive) {
    case Primitive::kBool: case Primitive::kByte: case Primitive::kChar: case Primitive::kInt8: case Primitive::kUint8: return 1;
    case Primitive::kInt16: case Primitive::kUint16: return 2;
    case Primitive::kFloat32: case Primitive::kInt32: case Primitive::kUint32: case Primitive::kString: case Primitive::kWString: return 4;
    case Primitive::kFloat64: case Primitive::kInt64: case Primitive::kUint64: return 8;
    case Primitive::kNested: return 0;
  }
  return 0;
}

std::string_view PrimitiveName(Primitive primitive) {
  static constexpr std::string_view kNames[] = {"bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16",
                                                "uint16", "int32", "uint32", "int64", "uint64", "string", "wstring", "nested"};
  return kNames[static_cast<int>(primitive)];
}

std::string CanonicalTypeName(std::string_view name) {
  const std::size_t msg = name.find("/msg/");
  if (msg == std::string_view::npos) return std::string(name);
  return std::string(name.substr(0, msg)) + "/" + std::string(name.substr(msg + 5));
}

namespace {

const std::map<std::string_view, Primitive> kPrimitives = {
    {"bool", Primitive::kBool},       {"byte", Primitive::kByte},       {"char", Primitive::kChar},
    {"float32", Primitive::kFloat32}, {"float64", Primitive::kFloat64}, {"int8", Primitive::kInt8},
    {"uint8", Primitive::kUint8},     {"int16", Primitive::kInt16},     {"uint16", Primitive::kUint16},
    {"int32", Primitive::kInt32},     {"uint32", Primitive::kUint32},   {"int64", Primitive::kInt64},
    {"uint64", Primitive::kUint64},   {"string", Primitive::kString},   {"wstring", Primitive::kWString},
};

std::string_view Trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

bool IsSeparator(std::string_view line) {
  return line.size() >= 3 && line.find_first_not_of('=') == std::string_view::npos;
}

bool ParseCount(std::string_view text, std::uint64_t& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

bool IsName(std::string_view name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])))) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

struct Section {
  std::string name;  // canonical
  std::vector<std::pair<int, std::string_view>> lines;
};

class Parser {
 public:
  Parser(const std::string& where, DiagnosticSink& sink) : where_(where), sink_(sink) {}

  std::optional<MessageDefinition> Run(std::string_view type_name, std::string_view text) {
    if (!Split(type_name, text)) return std::nullopt;
    // Parse the root, then each type it names, depth first; a type is parsed once.
    MessageDefinition definition;
    if (!Resolve(sections_.front().name, definition)) return std::nullopt;
    return definition;
  }

 private:
  bool Error(int line, const std::string& section, const std::string& message) {
    sink_.Error(where_, 0, 0, fmt::format("message definition of {}, line {}: {}", section, line, message));
    return false;
  }

  bool Split(std::string_view type_name, std::string_view text) {
    sections_.push_back({CanonicalTypeName(type_name), {}});
    int number = 0;
    bool expect_header = false;
    for (std::size_t start = 0; start <= text.size();) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      const std::string_view line = Trim(text.substr(start, end - start));
      ++number;
      start = end + 1;
      if (IsSeparator(line)) {
        expect_header = true;
        continue;
      }
      if (expect_header) {
        if (line.empty()) continue;
        if (line.substr(0, 4) != "MSG:") {
          return Error(number, sections_.back().name, fmt::format("\"{}\" after a line of '=': expected \"MSG: package/Type\"", line));
        }
        sections_.push_back({CanonicalTypeName(Trim(line.substr(4))), {}});
        expect_header = false;
        continue;
      }
      sections_.back().lines.emplace_back(number, line);
    }
    return true;
  }

  // The index of `name` in `definition`, parsing it (and what it uses) first if needed.
  bool Resolve(const std::string& name, MessageDefinition& definition, std::size_t* index = nullptr, int line = 0,
               const std::string& from = {}) {
    if (const auto done = parsed_.find(name); done != parsed_.end()) {
      if (done->second == kInProgress) return Error(line, from, fmt::format("type {} contains itself", name));
      if (index) *index = done->second;
      return true;
    }
    const Section* section = nullptr;
    for (const Section& s : sections_) {
      if (s.name == name) section = &s;
    }
    Section builtin;  // types every ROS 2 message may use without the schema text carrying them
    if (!section && (name == "builtin_interfaces/Time" || name == "builtin_interfaces/Duration")) {
      builtin.name = name;
      builtin.lines = {{1, "int32 sec"}, {2, "uint32 nanosec"}};
      section = &builtin;
    }
    if (!section) {
      return Error(line, from, fmt::format("type {} is not defined in the schema (no \"MSG: {}\" section)", name, name));
    }
    parsed_[name] = kInProgress;
    const std::size_t at = definition.types.size();
    definition.types.push_back({name, {}, {}});
    const std::string package = name.substr(0, name.find('/'));
    for (const auto& [number, text] : section->lines) {
      if (!ParseLine(number, text, package, definition, at)) return false;
    }
    parsed_[name] = at;
    if (index) *index = at;
    return true;
  }

  bool ParseLine(int number, std::string_view line, const std::string& package, MessageDefinition& definition, std::size_t at) {
    const std::string section = definition.types[at].name;  // a copy: Resolve below grows `types`
    const std::size_t hash = line.find('#');
    const std::string_view code = Trim(line.substr(0, hash));
    if (code.empty()) return true;
    const std::size_t space = code.find_first_of(" \t");
    if (space == std::string_view::npos) return Error(number, section, fmt::format("\"{}\": expected a type and a name", code));
    const std::string_view type_text = code.substr(0, space);
    std::string_view rest = Trim(code.substr(space));
    FieldType type;
    if (!ParseType(number, section, type_text, package, type)) return false;
    const std::size_t equals = rest.find('=');
    const std::size_t name_end = rest.find_first_of(" \t=");
    const std::string_view name = rest.substr(0, name_end);
    if (!IsName(name)) return Error(number, section, fmt::format("\"{}\" is not a field name", name));
    if (equals != std::string_view::npos && Trim(rest.substr(name_end, equals - name_end)).empty()) {
      // A constant: for strings the value is the rest of the line as written (a '#' included).
      Constant constant{std::string(name), type, std::string(Trim(rest.substr(equals + 1))), number};
      if (type.primitive == Primitive::kString) {
        const std::string_view full = line.substr(line.find('=') + 1);
        constant.value = std::string(Trim(full));
      }
      if (type.array != FieldType::Array::kNone || type.primitive == Primitive::kNested) {
        return Error(number, section, fmt::format("constant {}: constants are of a builtin type, not arrays or messages", name));
      }
      definition.types[at].constants.push_back(std::move(constant));
      return true;
    }
    Field field{std::string(name), type, std::string(Trim(rest.substr(name.size()))), number};
    if (type.primitive == Primitive::kNested) {
      if (!Resolve(type.nested, definition, &field.type.nested_index, number, section)) return false;
    }
    definition.types[at].fields.push_back(std::move(field));
    return true;
  }

  bool ParseType(int number, const std::string& section, std::string_view text, const std::string& package, FieldType& type) {
    std::string_view base = text;
    if (const std::size_t bracket = text.find('['); bracket != std::string_view::npos) {
      if (text.back() != ']') return Error(number, section, fmt::format("type \"{}\": an array's ']' is missing", text));
      const std::string_view inside = text.substr(bracket + 1, text.size() - bracket - 2);
      base = text.substr(0, bracket);
      if (inside.empty()) {
        type.array = FieldType::Array::kUnbounded;
      } else if (inside.substr(0, 2) == "<=") {
        type.array = FieldType::Array::kBounded;
        if (!ParseCount(inside.substr(2), type.array_size)) return Error(number, section, fmt::format("type \"{}\": bad bound", text));
      } else {
        type.array = FieldType::Array::kFixed;
        if (!ParseCount(inside, type.array_size)) return Error(number, section, fmt::format("type \"{}\": bad array size", text));
      }
    }
    if (const std::size_t bound = base.find("<="); bound != std::string_view::npos) {
      const std::string_view string_type = base.substr(0, bound);
      if (string_type != "string" && string_type != "wstring") {
        return Error(number, section, fmt::format("type \"{}\": only strings take a bound", text));
      }
      if (!ParseCount(base.substr(bound + 2), type.string_bound)) return Error(number, section, fmt::format("type \"{}\": bad bound", text));
      base = string_type;
    }
    if (const auto primitive = kPrimitives.find(base); primitive != kPrimitives.end()) {
      type.primitive = primitive->second;
      return true;
    }
    type.primitive = Primitive::kNested;
    if (base == "Header") {
      type.nested = "std_msgs/Header";
    } else if (base.find('/') == std::string_view::npos) {
      type.nested = package + "/" + std::string(base);
    } else {
      type.nested = CanonicalTypeName(base);
    }
    for (const char c : type.nested) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '/') {
        return Error(number, section, fmt::format("\"{}\" is not a type name", base));
      }
    }
    return true;
  }

  static constexpr std::size_t kInProgress = static_cast<std::size_t>(-1);
  const std::string& where_;
  DiagnosticSink& sink_;
  std::vector<Section> sections_;
  std::map<std::string, std::size_t> parsed_;
};

}  // namespace

std::optional<MessageDefinition> ParseRos2Msg(std::string_view type_name, std::string_view text, const std::string& where,
                                              DiagnosticSink& sink) {
  return Parser(where, sink).Run(type_name, text);
}

}  // namespace zmpkit::bag::ros2
