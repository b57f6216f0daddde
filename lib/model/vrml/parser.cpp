#include "model/vrml/parser.h"

#include <cstdint>
#include <limits>
#include <unordered_map>

#include <fmt/format.h>

#include "model/vrml/node_types.h"
#include "model/vrml/text.h"

namespace zmpkit::vrml {

namespace {

// Deep enough for any robot (SampleRobot nests about 40 levels); shallow enough that a hostile
// file of a million '[' cannot overflow the stack of this recursive-descent parser.
constexpr int kMaxDepth = 256;

// Numbers per element of a numeric field type; 0 for the others.
int NumbersPerElement(FieldType type) {
  switch (type) {
    case FieldType::kSFFloat: case FieldType::kSFInt32: case FieldType::kSFTime:
    case FieldType::kMFFloat: case FieldType::kMFInt32: case FieldType::kMFTime:
      return 1;
    case FieldType::kSFVec2f: case FieldType::kMFVec2f:
      return 2;
    case FieldType::kSFColor: case FieldType::kSFVec3f: case FieldType::kMFColor:
    case FieldType::kMFVec3f:
      return 3;
    case FieldType::kSFRotation: case FieldType::kMFRotation:
      return 4;
    default:
      return 0;
  }
}

bool IsMulti(FieldType type) {
  switch (type) {
    case FieldType::kMFColor: case FieldType::kMFFloat: case FieldType::kMFInt32:
    case FieldType::kMFNode: case FieldType::kMFRotation: case FieldType::kMFString:
    case FieldType::kMFTime: case FieldType::kMFVec2f: case FieldType::kMFVec3f:
      return true;
    default:
      return false;
  }
}

bool IsIntegerType(FieldType type) {
  return type == FieldType::kSFInt32 || type == FieldType::kMFInt32;
}

// What a value of the type looks like, for "expects ..." messages.
std::string Expectation(FieldType type) {
  switch (type) {
    case FieldType::kSFBool: return "SFBool (TRUE or FALSE)";
    case FieldType::kSFFloat: case FieldType::kSFTime: return fmt::format("{} (a number)", ToString(type));
    case FieldType::kSFInt32: return "SFInt32 (an integer)";
    case FieldType::kSFVec2f: return "SFVec2f (2 numbers)";
    case FieldType::kSFVec3f: return "SFVec3f (3 numbers)";
    case FieldType::kSFColor: return "SFColor (3 numbers)";
    case FieldType::kSFRotation: return "SFRotation (4 numbers: axis x y z, angle)";
    case FieldType::kSFString: return "SFString (a quoted string)";
    case FieldType::kSFNode: return "SFNode (a node, USE or NULL)";
    case FieldType::kSFImage: return "SFImage (integers)";
    case FieldType::kMFNode: return "MFNode (a node or [ nodes ])";
    case FieldType::kMFString: return "MFString (a string or [ strings ])";
    default: return fmt::format("{} (a value or [ values ])", ToString(type));
  }
}

// An open construct, for "the file ends inside ..." messages.
struct OpenConstruct {
  std::string what;
  SourceLocation location;
};

class Parser {
 public:
  Parser(const std::vector<Token>& tokens, const std::string& path, DiagnosticSink& sink)
      : tokens_(tokens), path_(path), sink_(sink) {
    scopes_.emplace_back();
  }

  std::optional<Document> Run() {
    Document document;
    document.path = path_;
    while (Peek().kind != TokenKind::kEnd) {
      if (Peek().kind == TokenKind::kCloseBracket || Peek().kind == TokenKind::kCloseBrace) {
        return Fail(Peek(), fmt::format("unbalanced {}: nothing is open here", Describe(Peek())));
      }
      if (!ParseStatement(document.roots)) return std::nullopt;
    }
    document.end = Peek().location;
    for (auto& [name, proto] : protos_) document.protos.push_back(proto);
    return document;
  }

 private:
  // ---- tokens -------------------------------------------------------------------------------

  const Token& Peek(std::size_t ahead = 0) const {
    const std::size_t i = index_ + ahead;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  const Token& Next() {
    const Token& token = Peek();
    if (index_ + 1 < tokens_.size()) ++index_;
    return token;
  }
  bool PeekIdentifier(std::string_view name, std::size_t ahead = 0) const {
    return Peek(ahead).kind == TokenKind::kIdentifier && Peek(ahead).text == name;
  }

  // Reports an error at `token`. At the end of the file the message names the innermost open
  // construct, since a truncated file is the usual reason.
  std::nullopt_t Fail(const Token& token, const std::string& message) {
    if (token.kind == TokenKind::kEnd && !open_.empty()) {
      const OpenConstruct& open = open_.back();
      sink_.Error(path_, token.location.line, token.location.column,
                  fmt::format("unexpected end of file inside {} opened at line {}:{} ({}); is the "
                              "file truncated?",
                              open.what, open.location.line, open.location.column, message));
    } else {
      sink_.Error(path_, token.location.line, token.location.column, message);
    }
    return std::nullopt;
  }

  bool Expect(TokenKind kind, std::string_view what_for) {
    if (Peek().kind == kind) {
      Next();
      return true;
    }
    const std::string_view want = kind == TokenKind::kOpenBrace      ? "'{'"
                                  : kind == TokenKind::kCloseBrace   ? "'}'"
                                  : kind == TokenKind::kOpenBracket  ? "'['"
                                  : kind == TokenKind::kCloseBracket ? "']'"
                                  : kind == TokenKind::kPeriod       ? "'.'"
                                                                     : "a name";
    Fail(Peek(), fmt::format("expected {} {}, saw {}", want, what_for, Describe(Peek())));
    return false;
  }

  bool ExpectIdentifier(std::string_view what, std::string& out) {
    if (Peek().kind != TokenKind::kIdentifier) {
      Fail(Peek(), fmt::format("expected {}, saw {}", what, Describe(Peek())));
      return false;
    }
    out = Next().text;
    return true;
  }

  bool Enter(const Token& at, std::string what) {
    if (static_cast<int>(open_.size()) >= kMaxDepth) {
      Fail(at, fmt::format("nesting is deeper than {} levels; expected a robot model, not a stress "
                           "test", kMaxDepth));
      return false;
    }
    open_.push_back({std::move(what), at.location});
    return true;
  }
  void Leave() { open_.pop_back(); }

  // ---- statements ---------------------------------------------------------------------------

  bool ParseStatement(std::vector<NodePtr>& out) {
    if (PeekIdentifier("PROTO")) return ParseProto();
    if (PeekIdentifier("EXTERNPROTO")) return ParseExternProto();
    if (PeekIdentifier("ROUTE")) return ParseRoute();
    NodePtr node;
    if (!ParseNodeStatement(node, "a node, PROTO, EXTERNPROTO or ROUTE")) return false;
    if (node) out.push_back(std::move(node));
    return true;
  }

  // node | DEF name node | USE name. `allow_null` for SFNode values.
  bool ParseNodeStatement(NodePtr& out, std::string_view expected, bool allow_null = false) {
    const Token& first = Peek();
    if (first.kind != TokenKind::kIdentifier) {
      Fail(first, fmt::format("expected {}, saw {}", expected, Describe(first)));
      return false;
    }
    if (first.text == "NULL" && allow_null) {
      Next();
      out = nullptr;
      return true;
    }
    if (first.text == "USE") {
      Next();
      std::string name;
      if (!ExpectIdentifier("a DEF name after USE", name)) return false;
      const Token& name_token = tokens_[index_ - 1];
      const auto it = scopes_.back().find(name);
      if (it == scopes_.back().end()) {
        Fail(name_token, fmt::format("USE '{}' names no node DEFined before it in this {}",
                                     Printable(name, 60), scopes_.size() > 1 ? "PROTO body" : "file"));
        return false;
      }
      for (const Node* open : open_nodes_) {
        if (open == it->second.get()) {
          Fail(name_token,
               fmt::format("USE '{}' inside the definition of {} '{}' (line {}) would make the "
                           "scene graph a cycle; expected a node defined outside it",
                           Printable(name, 60), open->type, Printable(name, 60), open->location.line));
          return false;
        }
      }
      out = it->second;
      return true;
    }
    std::string def_name;
    if (first.text == "DEF") {
      Next();
      if (!ExpectIdentifier("a name after DEF", def_name)) return false;
    }
    return ParseNode(std::move(def_name), out, expected);
  }

  bool ParseNode(std::string def_name, NodePtr& out, std::string_view expected) {
    const Token& type_token = Peek();
    if (type_token.kind != TokenKind::kIdentifier) {
      Fail(type_token, fmt::format("expected {}, saw {}", expected, Describe(type_token)));
      return false;
    }
    auto node = std::make_shared<Node>();
    node->type = type_token.text;
    node->def_name = def_name;
    node->location = type_token.location;
    if (const auto it = protos_.find(node->type); it != protos_.end()) {
      node->proto = it->second;
    } else if (!IsStandardNodeType(node->type)) {
      Fail(type_token,
           fmt::format("unknown node type '{}'; expected a standard VRML97 node or a PROTO declared "
                       "earlier in the file",
                       Printable(node->type, 60)));
      return false;
    }
    Next();
    if (!Expect(TokenKind::kOpenBrace, fmt::format("after node type '{}'", node->type))) return false;
    // The name is bound before the body is read, so that a USE of it inside the body is caught
    // as a cycle rather than reported as an unknown name.
    if (!def_name.empty()) scopes_.back()[def_name] = node;
    if (!Enter(type_token, def_name.empty() ? node->type
                                            : fmt::format("{} '{}'", node->type, Printable(def_name, 60)))) {
      return false;
    }
    open_nodes_.push_back(node.get());
    const bool ok = ParseNodeBody(*node);
    open_nodes_.pop_back();
    if (!ok) return false;
    Leave();
    out = std::move(node);
    return true;
  }

  bool ParseNodeBody(Node& node) {
    while (true) {
      const Token& token = Peek();
      if (token.kind == TokenKind::kCloseBrace) {
        Next();
        return true;
      }
      if (token.kind != TokenKind::kIdentifier) {
        Fail(token, fmt::format("expected a field name or '}}' in {} node, saw {}", node.type,
                                Describe(token)));
        return false;
      }
      if (token.text == "ROUTE") {
        if (!ParseRoute()) return false;
        continue;
      }
      if (token.text == "PROTO") {
        if (!ParseProto()) return false;
        continue;
      }
      if (token.text == "EXTERNPROTO") {
        if (!ParseExternProto()) return false;
        continue;
      }
      if (node.type == "Script" && !node.proto &&
          (token.text == "field" || token.text == "exposedField" || token.text == "eventIn" ||
           token.text == "eventOut")) {
        if (!ParseScriptInterface()) return false;
        continue;
      }
      if (!ParseField(node)) return false;
    }
  }

  bool ParseField(Node& node) {
    const Token& name_token = Next();
    Field field;
    field.name = name_token.text;
    field.location = name_token.location;

    FieldType type = FieldType::kUnknown;
    const bool is_reference = PeekIdentifier("IS");
    if (node.proto) {
      const InterfaceField* declared = node.proto->Find(field.name);
      if (!declared) {
        Fail(name_token, fmt::format("unknown field '{}' on {} (PROTO declared at line {}); its "
                                     "fields are {}",
                                     Printable(field.name, 60), node.type, node.proto->location.line,
                                     FieldList(*node.proto)));
        return false;
      }
      type = declared->type;
    } else if (HasFieldTable(node.type)) {
      const std::optional<FieldType> standard = StandardFieldType(node.type, field.name);
      // Inside a PROTO body, `IS` may also connect events (addChildren IS addChildren), which
      // the table of fields leaves out; those are accepted unchecked.
      if (!standard && !(is_reference && proto_depth_ > 0)) {
        Fail(name_token, fmt::format("unknown field '{}' on a {} node", Printable(field.name, 60),
                                     node.type));
        return false;
      }
      if (standard) type = *standard;
    }
    field.value.type = type;
    field.value.location = Peek().location;

    if (is_reference) {
      if (proto_depth_ == 0) {
        Fail(Peek(), fmt::format("'IS' outside a PROTO body (field '{}')", Printable(field.name, 60)));
        return false;
      }
      Next();
      if (!ExpectIdentifier("a PROTO interface field name after IS", field.value.is_reference)) {
        return false;
      }
    } else {
      // OpenHRP accepts jointAxis as "X"/"Y"/"Z" or as a vector, whichever the PROTO declares
      // (BodyInfo_impl.cpp): read whichever is written, and let the builder interpret it.
      if (field.name == "jointAxis" &&
          (type == FieldType::kSFString || type == FieldType::kSFVec3f)) {
        type = Peek().kind == TokenKind::kString ? FieldType::kSFString : FieldType::kSFVec3f;
        field.value.type = type;
      }
      if (!ParseValue(type, field.value, node, field.name)) return false;
    }
    if (const Field* earlier = node.Find(field.name)) {
      sink_.Warning(path_, field.location.line, field.location.column,
                    fmt::format("field '{}' is given twice on this {} (first at line {}); the last "
                                "value is used",
                                Printable(field.name, 60), node.type, earlier->location.line));
    }
    node.fields.push_back(std::move(field));
    return true;
  }

  static std::string FieldList(const ProtoDeclaration& proto) {
    std::string list;
    for (const InterfaceField& f : proto.interface) {
      if (f.kind == "eventIn" || f.kind == "eventOut") continue;
      if (!list.empty()) list += ", ";
      list += f.name;
    }
    return list.empty() ? "none" : list;
  }

  // ---- values -------------------------------------------------------------------------------

  bool FailValue(const Node& node, const std::string& field_name, FieldType type, const Token& at,
                 std::string_view detail = {}) {
    Fail(at, fmt::format("field '{}' of {} expects {}, saw {}{}", Printable(field_name, 60), node.type,
                         Expectation(type), Describe(at), detail));
    return false;
  }

  bool ParseNumber(FieldType type, FieldValue& value, const Node& node, const std::string& name) {
    const Token& token = Peek();
    if (token.kind != TokenKind::kNumber) return FailValue(node, name, type, token);
    if (IsIntegerType(type)) {
      if (!token.integer) return FailValue(node, name, type, token, " (not an integer)");
      if (token.number < std::numeric_limits<std::int32_t>::min() ||
          token.number > std::numeric_limits<std::int32_t>::max()) {
        return FailValue(node, name, type, token, " (out of the 32-bit range)");
      }
    }
    value.numbers.push_back(token.number);
    Next();
    return true;
  }

  bool ParseValue(FieldType type, FieldValue& value, const Node& node, const std::string& name) {
    if (!Enter(Peek(), fmt::format("the value of field '{}'", Printable(name, 60)))) return false;
    const bool ok = ParseValueInner(type, value, node, name);
    if (ok) Leave();
    return ok;
  }

  bool ParseValueInner(FieldType type, FieldValue& value, const Node& node, const std::string& name) {
    if (type == FieldType::kUnknown) return ParseUntypedValue(value, node, name);
    const int per_element = NumbersPerElement(type);
    const bool multi = IsMulti(type);
    const bool bracketed = multi && Peek().kind == TokenKind::kOpenBracket;
    const SourceLocation open = Peek().location;
    if (bracketed) Next();
    // A '}' inside a list: the usual slip is a list closed with the wrong bracket.
    auto wrong_close = [&] {
      if (!bracketed || Peek().kind != TokenKind::kCloseBrace) return false;
      Fail(Peek(), fmt::format("'}}' where ']' should close the list of field '{}' of {} opened at "
                               "line {}:{}",
                               Printable(name, 60), node.type, open.line, open.column));
      return true;
    };

    if (per_element > 0) {
      if (!bracketed) {
        for (int i = 0; i < per_element; ++i) {
          if (!ParseNumber(type, value, node, name)) return false;
        }
        return true;
      }
      while (Peek().kind != TokenKind::kCloseBracket) {
        if (wrong_close()) return false;
        if (Peek().kind != TokenKind::kNumber) {
          return FailValue(node, name, type, Peek(), " (expected a number or ']')");
        }
        if (!ParseNumber(type, value, node, name)) return false;
      }
      if (value.numbers.size() % static_cast<std::size_t>(per_element) != 0) {
        Fail(Peek(), fmt::format("field '{}' of {} ({}) holds {} numbers; expected a multiple of {}",
                                 Printable(name, 60), node.type, ToString(type), value.numbers.size(),
                                 per_element));
        return false;
      }
      Next();
      return true;
    }

    switch (type) {
      case FieldType::kSFBool: {
        if (PeekIdentifier("TRUE") || PeekIdentifier("FALSE")) {
          value.bools.push_back(Next().text == "TRUE");
          return true;
        }
        return FailValue(node, name, type, Peek());
      }
      case FieldType::kSFString:
      case FieldType::kMFString: {
        do {
          if (bracketed && Peek().kind == TokenKind::kCloseBracket) break;
          if (wrong_close()) return false;
          if (Peek().kind != TokenKind::kString) return FailValue(node, name, type, Peek());
          value.strings.push_back(Next().text);
        } while (bracketed);
        if (bracketed) Next();
        return true;
      }
      case FieldType::kSFNode:
      case FieldType::kMFNode: {
        do {
          if (bracketed && Peek().kind == TokenKind::kCloseBracket) break;
          if (wrong_close()) return false;
          NodePtr child;
          if (!ParseNodeStatement(child, fmt::format("a node for field '{}' of {}",
                                                     Printable(name, 60), node.type),
                                  /*allow_null=*/type == FieldType::kSFNode)) {
            return false;
          }
          if (child) value.nodes.push_back(std::move(child));
        } while (bracketed);
        if (bracketed) Next();
        return true;
      }
      case FieldType::kSFImage: {
        // width height components, then width*height pixels: a run of integers.
        while (Peek().kind == TokenKind::kNumber) {
          if (!ParseNumber(FieldType::kSFInt32, value, node, name)) return false;
        }
        return true;
      }
      default:
        return FailValue(node, name, type, Peek());
    }
  }

  // A value whose type is not known (fields of Script): numbers, strings, booleans, nodes,
  // or a bracketed list of them.
  bool ParseUntypedValue(FieldValue& value, const Node& node, const std::string& name) {
    const bool bracketed = Peek().kind == TokenKind::kOpenBracket;
    if (bracketed) Next();
    bool any = false;
    while (true) {
      const Token& token = Peek();
      if (bracketed && token.kind == TokenKind::kCloseBracket) {
        Next();
        return true;
      }
      if (!bracketed && any && token.kind != TokenKind::kNumber) return true;
      if (token.kind == TokenKind::kNumber) {
        value.numbers.push_back(Next().number);
      } else if (token.kind == TokenKind::kString) {
        value.strings.push_back(Next().text);
        if (!bracketed) return true;
      } else if (token.kind == TokenKind::kIdentifier &&
                 (token.text == "TRUE" || token.text == "FALSE")) {
        value.bools.push_back(Next().text == "TRUE");
        if (!bracketed) return true;
      } else if (token.kind == TokenKind::kIdentifier && token.text == "NULL") {
        Next();
        if (!bracketed) return true;
      } else if (token.kind == TokenKind::kIdentifier) {
        NodePtr child;
        if (!ParseNodeStatement(child, "a value")) return false;
        if (child) value.nodes.push_back(std::move(child));
        if (!bracketed) return true;
      } else {
        Fail(token, fmt::format("expected a value for field '{}' of {}, saw {}", Printable(name, 60),
                                node.type, Describe(token)));
        return false;
      }
      any = true;
    }
  }

  // ---- PROTO, EXTERNPROTO, ROUTE, Script -----------------------------------------------------

  bool ParseInterfaceEntry(ProtoDeclaration& proto, bool external) {
    const Token& kind_token = Next();
    InterfaceField entry;
    entry.kind = kind_token.text;
    entry.location = kind_token.location;
    if (kind_token.kind != TokenKind::kIdentifier ||
        (entry.kind != "field" && entry.kind != "exposedField" && entry.kind != "eventIn" &&
         entry.kind != "eventOut")) {
      Fail(kind_token, fmt::format("expected field, exposedField, eventIn, eventOut or ']' in the "
                                   "interface of PROTO '{}', saw {}",
                                   Printable(proto.name, 60), Describe(kind_token)));
      return false;
    }
    const Token& type_token = Peek();
    const std::optional<FieldType> type =
        type_token.kind == TokenKind::kIdentifier ? FieldTypeFromName(type_token.text) : std::nullopt;
    if (!type) {
      Fail(type_token, fmt::format("expected a field type (SFFloat, MFNode, ...) in the interface of "
                                   "PROTO '{}', saw {}",
                                   Printable(proto.name, 60), Describe(type_token)));
      return false;
    }
    Next();
    entry.type = *type;
    if (!ExpectIdentifier(fmt::format("a field name in the interface of PROTO '{}'",
                                      Printable(proto.name, 60)),
                          entry.name)) {
      return false;
    }
    const bool has_value = !external && (entry.kind == "field" || entry.kind == "exposedField");
    if (has_value) {
      FieldValue value;
      value.type = entry.type;
      value.location = Peek().location;
      Node context;  // for messages: "field 'x' of PROTO Joint expects ..."
      context.type = fmt::format("PROTO {}", proto.name);
      if (!ParseValue(entry.type, value, context, entry.name)) return false;
      entry.default_value = std::move(value);
    }
    if (proto.Find(entry.name)) {
      Fail(kind_token, fmt::format("PROTO '{}' declares field '{}' twice", Printable(proto.name, 60),
                                   Printable(entry.name, 60)));
      return false;
    }
    proto.interface.push_back(std::move(entry));
    return true;
  }

  bool ParseInterface(ProtoDeclaration& proto, bool external) {
    if (!Expect(TokenKind::kOpenBracket, fmt::format("to open the interface of PROTO '{}'",
                                                     Printable(proto.name, 60)))) {
      return false;
    }
    if (!Enter(tokens_[index_ - 1], fmt::format("the interface of PROTO '{}'", Printable(proto.name, 60)))) {
      return false;
    }
    while (Peek().kind != TokenKind::kCloseBracket) {
      if (!ParseInterfaceEntry(proto, external)) return false;
    }
    Next();
    Leave();
    return true;
  }

  bool ParseProto() {
    const Token& keyword = Next();
    auto proto = std::make_shared<ProtoDeclaration>();
    proto->location = keyword.location;
    if (!ExpectIdentifier("a PROTO name", proto->name)) return false;
    if (!ParseInterface(*proto, /*external=*/false)) return false;
    if (!Expect(TokenKind::kOpenBrace, fmt::format("to open the body of PROTO '{}'",
                                                   Printable(proto->name, 60)))) {
      return false;
    }
    if (!Enter(keyword, fmt::format("the body of PROTO '{}'", Printable(proto->name, 60)))) return false;
    // A PROTO body has its own DEF names (VRML97 4.8.3).
    scopes_.emplace_back();
    ++proto_depth_;
    while (Peek().kind != TokenKind::kCloseBrace) {
      if (Peek().kind == TokenKind::kEnd || Peek().kind == TokenKind::kCloseBracket) {
        Fail(Peek(), fmt::format("expected a node or '}}' in the body of PROTO '{}', saw {}",
                                 Printable(proto->name, 60), Describe(Peek())));
        return false;
      }
      if (!ParseStatement(proto->body)) return false;
    }
    Next();
    --proto_depth_;
    scopes_.pop_back();
    Leave();
    Declare(proto);
    return true;
  }

  bool ParseExternProto() {
    const Token& keyword = Next();
    auto proto = std::make_shared<ProtoDeclaration>();
    proto->location = keyword.location;
    proto->external = true;
    if (!ExpectIdentifier("an EXTERNPROTO name", proto->name)) return false;
    if (!ParseInterface(*proto, /*external=*/true)) return false;
    FieldValue urls;
    Node context;
    context.type = fmt::format("EXTERNPROTO {}", proto->name);
    if (!ParseValue(FieldType::kMFString, urls, context, "url")) return false;
    proto->urls = std::move(urls.strings);
    Declare(proto);
    return true;
  }

  void Declare(const std::shared_ptr<ProtoDeclaration>& proto) {
    if (const auto it = protos_.find(proto->name); it != protos_.end()) {
      sink_.Warning(path_, proto->location.line, proto->location.column,
                    fmt::format("PROTO '{}' is declared again (first at line {}); later nodes use "
                                "this declaration",
                                Printable(proto->name, 60), it->second->location.line));
    }
    protos_[proto->name] = proto;
  }

  // ROUTE node.event TO node.event: events do not matter for a static model; check and drop.
  bool ParseRoute() {
    Next();
    std::string ignored;
    if (!ExpectIdentifier("a node name after ROUTE", ignored)) return false;
    if (!Expect(TokenKind::kPeriod, "in ROUTE node.event")) return false;
    if (!ExpectIdentifier("an event name in ROUTE", ignored)) return false;
    if (!PeekIdentifier("TO")) {
      Fail(Peek(), fmt::format("expected TO in ROUTE, saw {}", Describe(Peek())));
      return false;
    }
    Next();
    if (!ExpectIdentifier("a node name after TO", ignored)) return false;
    if (!Expect(TokenKind::kPeriod, "in ROUTE ... TO node.event")) return false;
    return ExpectIdentifier("an event name in ROUTE", ignored);
  }

  // `field SFInt32 x 0`, `eventIn SFFloat set_x [IS y]` inside a Script node.
  bool ParseScriptInterface() {
    ProtoDeclaration script;
    script.name = "Script";
    const std::size_t start = index_;
    const bool is_field = PeekIdentifier("field") || PeekIdentifier("exposedField");
    // `field T name IS x` has no value; read the entry as external (no value) then take the IS.
    if (!is_field || PeekIdentifier("IS", 3)) {
      if (!ParseInterfaceEntry(script, /*external=*/true)) return false;
      if (PeekIdentifier("IS")) {
        Next();
        std::string ignored;
        return ExpectIdentifier("an interface field name after IS", ignored);
      }
      return true;
    }
    index_ = start;
    return ParseInterfaceEntry(script, /*external=*/false);
  }

  const std::vector<Token>& tokens_;
  const std::string& path_;
  DiagnosticSink& sink_;
  std::size_t index_{0};
  std::unordered_map<std::string, std::shared_ptr<ProtoDeclaration>> protos_;
  std::vector<std::unordered_map<std::string, NodePtr>> scopes_;  ///< DEF names; one per PROTO body
  std::vector<const Node*> open_nodes_;  ///< nodes whose body is being read (cycle check)
  std::vector<OpenConstruct> open_;
  int proto_depth_{0};
};

}  // namespace

std::optional<Document> Parse(const std::vector<Token>& tokens, const std::string& path,
                              DiagnosticSink& sink) {
  if (tokens.empty()) {
    sink.Error(path, 1, 1, "empty token list");  // Tokenize always ends with kEnd; defensive
    return std::nullopt;
  }
  return Parser(tokens, path, sink).Run();
}

}  // namespace zmpkit::vrml
