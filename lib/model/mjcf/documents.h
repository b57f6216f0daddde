#pragma once
// Internal to the MJCF reader: the model's XML files. The main file and every file it
// <include>s are parsed once; Children() walks an element's children with each <include>
// replaced by the children of the included file's <mujoco> root, as MuJoCo splices them in.
// Diagnostics go to the file an element comes from, at its line. Not installed.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <tinyxml2.h>

#include "model/urdf/xml_support.h"
#include "zmpkit/core/diagnostics.h"

namespace zmpkit::model_internal::mjcf {

using tinyxml2::XMLElement;

class Documents {
 public:
  Documents(std::filesystem::path main_path, DiagnosticSink& sink);

  /// Reads and parses the main file and every file it includes (paths relative to the main
  /// file's folder, as MuJoCo resolves them). False after an error (a missing or malformed file,
  /// an include cycle).
  bool Load();

  const XMLElement* root() const { return root_; }
  const std::filesystem::path& main_path() const { return main_path_; }
  std::filesystem::path model_dir() const { return main_path_.parent_path(); }
  DiagnosticSink& sink() const { return *sink_; }

  /// The child elements of `element`, includes expanded (in place, recursively).
  std::vector<const XMLElement*> Children(const XMLElement* element) const;

  /// The report of the file `at` comes from (the main file's for nullptr).
  XmlReport& ReportOf(const XMLElement* at) const;
  void Error(const XMLElement* at, std::string channel, std::string message) const;
  void Warning(const XMLElement* at, std::string channel, std::string message) const;
  void Note(const XMLElement* at, std::string channel, std::string message) const;
  int errors() const;

  /// Counts something zmpkit ignores under `kind` ("<actuator>", "attributes of <joint>"):
  /// FlushIgnored() then gives one note per kind, at its first occurrence, with the count and
  /// the distinct `details` seen (attribute names).
  void Ignore(const XMLElement* at, const std::string& kind, std::string_view detail, std::string_view why);
  void FlushIgnored();

 private:
  struct File {
    std::filesystem::path path;
    std::unique_ptr<tinyxml2::XMLDocument> doc;
    std::unique_ptr<XmlReport> report;
  };
  struct Ignored {
    const XMLElement* first{nullptr};
    int count{0};
    std::vector<std::string> details;
    std::string why;
  };
  const XMLElement* Parse(const std::filesystem::path& path, const XMLElement* included_at);
  bool ExpandIncludes(const XMLElement* element, std::vector<std::filesystem::path>& stack);

  std::filesystem::path main_path_;
  DiagnosticSink* sink_;
  const XMLElement* root_{nullptr};
  std::vector<std::unique_ptr<File>> files_;
  std::map<const tinyxml2::XMLDocument*, XmlReport*> report_of_;
  std::map<const XMLElement*, const XMLElement*> included_root_;  // <include> → the file's <mujoco>
  std::map<std::string, Ignored, std::less<>> ignored_;
  std::vector<std::string> ignored_order_;
  int load_errors_{0};
};

}  // namespace zmpkit::model_internal::mjcf
