#pragma once
/// @file
/// Diagnostics: how zmpkit reports bad input. Loaders and importers never print and never exit;
/// they send each problem, with where it was found, to a DiagnosticSink. The text form is the
/// compiler-style `path:line:column: severity: message` that editors and CI logs understand.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace zmpkit {

enum class Severity { kNote, kWarning, kError };

std::string_view ToString(Severity severity);

/// One problem found in an input, with its location. Line and column are 1-based; 0 means
/// "not known" and is left out of the formatted text.
struct Diagnostic {
  Severity severity{Severity::kError};
  std::string path;     ///< The file, as the user named it.
  int line{0};          ///< 1-based line, 0 when the whole file is meant.
  int column{0};        ///< 1-based column, 0 when the whole line is meant.
  std::string channel;  ///< Optional: the channel, joint or link the problem concerns.
  std::string message;  ///< What is wrong, the value seen, what was expected.
};

/// `path:line:column: severity: message` (line and column left out when unknown; the channel,
/// when set, is named in brackets before the message).
std::string Format(const Diagnostic& diagnostic);

/// Where diagnostics go. The library calls Report; what happens next is the caller's choice.
class DiagnosticSink {
 public:
  virtual ~DiagnosticSink() = default;
  virtual void Report(Diagnostic diagnostic) = 0;

  void Error(std::string path, int line, int column, std::string message);
  void Warning(std::string path, int line, int column, std::string message);
  void Note(std::string path, int line, int column, std::string message);
};

/// A sink that keeps every diagnostic, for callers that decide after the fact (the CLI, tests).
class CollectingSink final : public DiagnosticSink {
 public:
  void Report(Diagnostic diagnostic) override;

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  std::size_t CountOf(Severity severity) const;
  std::size_t error_count() const { return CountOf(Severity::kError); }
  std::size_t warning_count() const { return CountOf(Severity::kWarning); }
  bool has_errors() const { return error_count() > 0; }
  void Clear() { diagnostics_.clear(); }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A sink that counts what it is given and forgets it, for callers that only ask "did it fail".
class CountingSink final : public DiagnosticSink {
 public:
  void Report(Diagnostic diagnostic) override;
  std::size_t errors() const { return errors_; }
  std::size_t warnings() const { return warnings_; }

 private:
  std::size_t errors_{0};
  std::size_t warnings_{0};
};

}  // namespace zmpkit
