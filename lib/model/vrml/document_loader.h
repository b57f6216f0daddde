#pragma once
/// @file
/// Reading and parsing VRML files, once each: the model file and the files its Inline nodes name
/// (resolved relative to the including file). Internal to the VRML loader.

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "model/vrml/ast.h"

namespace zmpkit::vrml {

class DocumentLoader {
 public:
  explicit DocumentLoader(DiagnosticSink& sink) : sink_(sink) {}

  /// The parsed file, or nullptr after reporting why not (missing, unreadable, not VRML97, a
  /// syntax error). `display_path` is how diagnostics name the file.
  const Document* Load(const std::filesystem::path& path, const std::string& display_path);

  /// The file an `Inline { url [...] }` names: the first url that exists, relative to the
  /// directory of `includer`. Reports a missing file at `url`'s location in the includer.
  const Document* LoadInline(const Document& includer, const FieldValue& url);

 private:
  DiagnosticSink& sink_;
  std::map<std::string, std::unique_ptr<Document>> documents_;  ///< by normalized path; null = failed
};

}  // namespace zmpkit::vrml
