#pragma once
/// @file
/// Reading typed values out of parsed nodes with PROTO defaults applied, reporting a value of
/// the wrong shape where it is written (or at the node when it comes from a default).
/// Internal to the VRML loader.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "model/vrml/ast.h"

namespace zmpkit::vrml {

/// The value written on `node`, else its PROTO's default, else nullptr.
const FieldValue* FindValue(const Node& node, std::string_view name);

/// Whether `node` writes the field itself (not only through a default).
inline bool Written(const Node& node, std::string_view name) { return node.Find(name) != nullptr; }

/// "Joint 'WAIST'", "Segment", for messages.
std::string NodeLabel(const Node& node);

/// Typed access that reports problems and remembers that one happened. Each getter returns
/// `fallback` when the field is absent or bad.
class FieldReader {
 public:
  explicit FieldReader(DiagnosticSink& sink) : sink_(sink) {}

  double Float(const Document& doc, const Node& node, std::string_view name, double fallback);
  int Int(const Document& doc, const Node& node, std::string_view name, int fallback);
  bool Bool(const Document& doc, const Node& node, std::string_view name, bool fallback);
  Eigen::Vector3d Vec3(const Document& doc, const Node& node, std::string_view name,
                       const Eigen::Vector3d& fallback);
  /// An SFRotation (axis x y z, angle [rad]) as a rotation matrix.
  Eigen::Matrix3d Rotation(const Document& doc, const Node& node, std::string_view name);
  std::string String(const Document& doc, const Node& node, std::string_view name,
                     std::string fallback);
  /// All the numbers of an MF field (empty when absent); every one must be finite.
  std::vector<double> Numbers(const Document& doc, const Node& node, std::string_view name);
  /// The nodes of an SFNode/MFNode field (empty when absent or NULL).
  const std::vector<NodePtr>& Nodes(const Node& node, std::string_view name) const;

  /// Where a field's problem is reported: its value when written, else the node.
  static SourceLocation LocationOf(const Node& node, std::string_view name);

  void Error(const Document& doc, SourceLocation at, std::string message);
  void Warning(const Document& doc, SourceLocation at, std::string message);
  void Note(const Document& doc, SourceLocation at, std::string message);
  /// Records a failure already reported elsewhere (by the document loader).
  void MarkFailed() { failed_ = true; }
  bool failed() const { return failed_; }
  DiagnosticSink& sink() { return sink_; }

 private:
  // The numbers of a field, checked to be `count` finite values; nullptr (after an error) if not.
  const std::vector<double>* FixedNumbers(const Document& doc, const Node& node,
                                          std::string_view name, std::size_t count,
                                          std::string_view what);

  DiagnosticSink& sink_;
  bool failed_{false};
};

}  // namespace zmpkit::vrml
