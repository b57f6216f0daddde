#include "zmpkit/core/diagnostics.h"

#include <algorithm>

#include <fmt/format.h>

namespace zmpkit {

std::string_view ToString(Severity severity) {
  switch (severity) {
    case Severity::kNote: return "note";
    case Severity::kWarning: return "warning";
    case Severity::kError: return "error";
  }
  return "error";
}

std::string Format(const Diagnostic& d) {
  std::string where = d.path.empty() ? std::string("<input>") : d.path;
  if (d.line > 0) {
    where += fmt::format(":{}", d.line);
    if (d.column > 0) where += fmt::format(":{}", d.column);
  }
  if (d.channel.empty()) return fmt::format("{}: {}: {}", where, ToString(d.severity), d.message);
  return fmt::format("{}: {}: [{}] {}", where, ToString(d.severity), d.channel, d.message);
}

void DiagnosticSink::Error(std::string path, int line, int column, std::string message) {
  Report({Severity::kError, std::move(path), line, column, {}, std::move(message)});
}
void DiagnosticSink::Warning(std::string path, int line, int column, std::string message) {
  Report({Severity::kWarning, std::move(path), line, column, {}, std::move(message)});
}
void DiagnosticSink::Note(std::string path, int line, int column, std::string message) {
  Report({Severity::kNote, std::move(path), line, column, {}, std::move(message)});
}

void CollectingSink::Report(Diagnostic diagnostic) { diagnostics_.push_back(std::move(diagnostic)); }

std::size_t CollectingSink::CountOf(Severity severity) const {
  return static_cast<std::size_t>(std::count_if(diagnostics_.begin(), diagnostics_.end(),
                                                [&](const Diagnostic& d) { return d.severity == severity; }));
}

void CountingSink::Report(Diagnostic diagnostic) {
  if (diagnostic.severity == Severity::kError) ++errors_;
  if (diagnostic.severity == Severity::kWarning) ++warnings_;
}

}  // namespace zmpkit
