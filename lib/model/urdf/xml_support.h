#pragma once
// Internal helpers shared by the URDF, rsdf and MJCF readers: reading a file, parsing it with
// tinyxml2 into diagnostics with line numbers, and strict number parsing. Not installed.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <tinyxml2.h>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/frames.h"

namespace zmpkit::model_internal {

/// The whole file as text; nullopt after an error when it cannot be opened or read.
std::optional<std::string> ReadTextFile(const std::filesystem::path& path, const std::string& path_text,
                                        DiagnosticSink& sink);

/// Parses `text` into `doc`. On failure reports one error at the line tinyxml2 names (line 1
/// for an empty file) and returns false. `expected` names what the file should be ("a URDF
/// <robot> document").
bool ParseXml(const std::string& text, const std::string& path_text, std::string_view expected,
              tinyxml2::XMLDocument& doc, DiagnosticSink& sink);

/// Whitespace-separated finite numbers; nullopt if any token is not a finite number.
std::optional<std::vector<double>> ParseNumbers(std::string_view text);

/// Lower-case ASCII copy.
std::string ToLower(std::string_view text);

/// Where diagnostics about one XML file go, with the file's path, so that readers can say
/// `Error(element, "...")` and count what failed.
class XmlReport {
 public:
  XmlReport(std::string path_text, DiagnosticSink& sink) : path_(std::move(path_text)), sink_(&sink) {}

  const std::string& path() const { return path_; }
  DiagnosticSink& sink() const { return *sink_; }
  int errors() const { return errors_; }

  void Error(int line, std::string channel, std::string message);
  void Warning(int line, std::string channel, std::string message);
  void Note(int line, std::string channel, std::string message);
  void Error(const tinyxml2::XMLElement* at, std::string channel, std::string message) {
    Error(at != nullptr ? at->GetLineNum() : 0, std::move(channel), std::move(message));
  }
  void Warning(const tinyxml2::XMLElement* at, std::string channel, std::string message) {
    Warning(at != nullptr ? at->GetLineNum() : 0, std::move(channel), std::move(message));
  }

  /// Attribute `name` of `element` as exactly `count` finite numbers. Absent: `fallback` when
  /// given, else an error if `required`, else nullopt. A malformed value is an error naming the
  /// value seen and `expected`.
  std::optional<std::vector<double>> Numbers(const tinyxml2::XMLElement* element, const char* name,
                                             int count, std::string_view channel,
                                             std::string_view expected, bool required);
  /// As Numbers, for one number.
  std::optional<double> Number(const tinyxml2::XMLElement* element, const char* name,
                               std::string_view channel, std::string_view expected, bool required);

 private:
  std::string path_;
  DiagnosticSink* sink_;
  int errors_{0};
};

/// A sink that passes everything on with errors turned into warnings: for optional side files
/// (auto-found rsdf files) whose problems must not fail the model.
class DowngradingSink final : public DiagnosticSink {
 public:
  explicit DowngradingSink(DiagnosticSink& target) : target_(&target) {}
  void Report(Diagnostic diagnostic) override;

 private:
  DiagnosticSink* target_;
};

/// Pose from URDF-style `xyz` and `rpy` attributes of an <origin> element (identity when the
/// element is null). Errors go to `report`; nullopt when a value is malformed.
std::optional<RigidTransform> ReadOrigin(const tinyxml2::XMLElement* origin, std::string_view channel,
                                         XmlReport& report);

}  // namespace zmpkit::model_internal
