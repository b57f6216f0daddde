#pragma once
// Small helpers the loader tests share: diagnostics as text, a diagnostic by severity and fragment,
// the line of a marker in a fixture, and a whole file as text.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "zmpkit/core/diagnostics.h"

namespace zmpkit::testing {

/// Every diagnostic of `sink`, one formatted line each (for a failing assertion's message).
inline std::string AllDiagnostics(const CollectingSink& sink) {
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += Format(d) + "\n";
  return text;
}

/// The first diagnostic of this severity whose message holds `fragment`, or nullptr.
inline const Diagnostic* FindDiagnostic(const CollectingSink& sink, Severity severity, const std::string& fragment) {
  for (const Diagnostic& d : sink.diagnostics()) {
    if (d.severity == severity && d.message.find(fragment) != std::string::npos) return &d;
  }
  return nullptr;
}

inline bool HasDiagnostic(const CollectingSink& sink, Severity severity, const std::string& fragment) {
  return FindDiagnostic(sink, severity, fragment) != nullptr;
}

/// 1-based line of the nth line (1: the first) holding `marker`, or 0.
inline int LineOf(const std::filesystem::path& path, const std::string& marker, int nth = 1) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(marker) != std::string::npos && --nth == 0) return n;
  }
  return 0;
}

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace zmpkit::testing
