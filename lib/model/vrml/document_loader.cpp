#include "model/vrml/document_loader.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "model/vrml/lexer.h"
#include "model/vrml/parser.h"
#include "model/vrml/text.h"

namespace zmpkit::vrml {

namespace {

// Robot models are tens of kilobytes; a gigabyte is a mistake (a log given as the model),
// not a model, and should not be read into memory.
constexpr std::uintmax_t kMaxFileBytes = 256u << 20;

std::string Key(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
  return (error ? path.lexically_normal() : canonical).string();
}

}  // namespace

const Document* DocumentLoader::Load(const std::filesystem::path& path, const std::string& display_path) {
  const std::string key = Key(path);
  if (const auto it = documents_.find(key); it != documents_.end()) return it->second.get();
  documents_[key] = nullptr;  // a failed file stays failed, and is reported once

  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    sink_.Error(display_path, 0, 0, "cannot open the model file: no such file");
    return nullptr;
  }
  if (std::filesystem::is_directory(status)) {
    sink_.Error(display_path, 0, 0, "cannot read the model file: it is a directory");
    return nullptr;
  }
  if (!std::filesystem::is_regular_file(status)) {
    // A device or a pipe could be endless (/dev/zero); models are files.
    sink_.Error(display_path, 0, 0, "cannot read the model file: it is not a regular file");
    return nullptr;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxFileBytes) {
    sink_.Error(display_path, 0, 0,
                fmt::format("the file is {} bytes; a VRML robot model is expected to be under {} bytes",
                            size, kMaxFileBytes));
    return nullptr;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    sink_.Error(display_path, 0, 0, "cannot open the model file for reading");
    return nullptr;
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) {
    sink_.Error(display_path, 0, 0, "error while reading the model file");
    return nullptr;
  }
  const std::string text = std::move(contents).str();

  std::optional<std::vector<Token>> tokens = Tokenize(text, display_path, sink_);
  if (!tokens) return nullptr;
  std::optional<Document> document = Parse(*tokens, display_path, sink_);
  if (!document) return nullptr;
  auto stored = std::make_unique<Document>(std::move(*document));
  const Document* result = stored.get();
  documents_[key] = std::move(stored);
  return result;
}

const Document* DocumentLoader::LoadInline(const Document& includer, const FieldValue& url) {
  const int line = url.location.line;
  const int column = url.location.column;
  if (url.strings.empty()) {
    sink_.Error(includer.path, line, column, "Inline has no url; expected url \"file.wrl\"");
    return nullptr;
  }
  const std::filesystem::path base = std::filesystem::path(includer.path).parent_path();
  std::string tried;
  for (const std::string& entry : url.strings) {
    std::string_view name = entry;
    if (name.starts_with("file://")) name.remove_prefix(7);
    if (name.find("://") != std::string_view::npos) {
      tried += fmt::format("{}\"{}\" (not a local file)", tried.empty() ? "" : ", ", Printable(name, 80));
      continue;
    }
    // VRML97 4.5.3: a relative url is relative to the file that holds it.
    const std::filesystem::path candidate =
        std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : base / name;
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error)) {
      return Load(candidate, candidate.lexically_normal().string());
    }
    tried += fmt::format("{}\"{}\" (looked for {})", tried.empty() ? "" : ", ", Printable(name, 80),
                         Printable(candidate.lexically_normal().string(), 200));
  }
  sink_.Error(includer.path, line, column,
              fmt::format("Inline file not found: {}; expected a path relative to this file", tried));
  return nullptr;
}

}  // namespace zmpkit::vrml
