#include "model/urdf/xml_support.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

namespace zmpkit::model_internal {

std::optional<std::string> ReadTextFile(const std::filesystem::path& path, const std::string& path_text,
                                        DiagnosticSink& sink) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    sink.Error(path_text, 0, 0, "cannot open the file: it does not exist");
    return std::nullopt;
  }
  if (std::filesystem::is_directory(path, ec)) {
    sink.Error(path_text, 0, 0, "cannot read the file: it is a directory");
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    sink.Error(path_text, 0, 0, "cannot open the file for reading");
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    sink.Error(path_text, 0, 0, "cannot read the file");
    return std::nullopt;
  }
  return std::move(text).str();
}

bool ParseXml(const std::string& text, const std::string& path_text, std::string_view expected,
              tinyxml2::XMLDocument& doc, DiagnosticSink& sink) {
  const bool blank = std::all_of(text.begin(), text.end(),
                                 [](unsigned char c) { return std::isspace(c) != 0; });
  if (blank) {
    sink.Error(path_text, 1, 0, fmt::format("the file is empty; expected {}", expected));
    return false;
  }
  if (doc.Parse(text.data(), text.size()) == tinyxml2::XML_SUCCESS) {
    if (doc.RootElement() == nullptr) {
      sink.Error(path_text, 1, 0, fmt::format("the file holds no XML element; expected {}", expected));
      return false;
    }
    return true;
  }
  const int line = std::max(1, doc.ErrorLineNum());
  std::string what;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      what = "the file holds no XML element";
      break;
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      what = "this is not XML (text outside any element)";
      break;
    case tinyxml2::XML_ERROR_PARSING:
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      what = "malformed XML: an element is not closed (is the file truncated?)";
      break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      what = "malformed XML: a closing tag does not match the element it closes";
      break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      what = "malformed XML attribute";
      break;
    default:
      what = fmt::format("malformed XML ({})", doc.ErrorName());
      break;
  }
  sink.Error(path_text, line, 0, fmt::format("{}; expected {}", what, expected));
  return false;
}

std::optional<std::vector<double>> ParseNumbers(std::string_view text) {
  std::vector<double> values;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) != 0) ++i;
    if (i == text.size()) break;
    std::size_t end = i;
    while (end < text.size() && std::isspace(static_cast<unsigned char>(text[end])) == 0) ++end;
    const char* first = text.data() + i;
    const char* last = text.data() + end;
    if (*first == '+') ++first;  // from_chars refuses a leading '+', XML numbers allow it
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last || !std::isfinite(value)) return std::nullopt;
    values.push_back(value);
    i = end;
  }
  return values;
}

std::string ToLower(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

void XmlReport::Error(int line, std::string channel, std::string message) {
  ++errors_;
  sink_->Report({Severity::kError, path_, line, 0, std::move(channel), std::move(message)});
}
void XmlReport::Warning(int line, std::string channel, std::string message) {
  sink_->Report({Severity::kWarning, path_, line, 0, std::move(channel), std::move(message)});
}
void XmlReport::Note(int line, std::string channel, std::string message) {
  sink_->Report({Severity::kNote, path_, line, 0, std::move(channel), std::move(message)});
}

std::optional<std::vector<double>> XmlReport::Numbers(const tinyxml2::XMLElement* element,
                                                      const char* name, int count,
                                                      std::string_view channel,
                                                      std::string_view expected, bool required) {
  const char* text = element->Attribute(name);
  if (text == nullptr) {
    if (required) {
      Error(element, std::string(channel),
            fmt::format("<{}> has no '{}' attribute; expected {}", element->Name(), name, expected));
    }
    return std::nullopt;
  }
  auto values = ParseNumbers(text);
  if (!values || static_cast<int>(values->size()) != count) {
    Error(element, std::string(channel),
          fmt::format("<{} {}=\"{}\">: expected {}", element->Name(), name, text, expected));
    return std::nullopt;
  }
  return values;
}

std::optional<double> XmlReport::Number(const tinyxml2::XMLElement* element, const char* name,
                                        std::string_view channel, std::string_view expected,
                                        bool required) {
  auto values = Numbers(element, name, 1, channel, expected, required);
  if (!values) return std::nullopt;
  return values->front();
}

void DowngradingSink::Report(Diagnostic diagnostic) {
  if (diagnostic.severity == Severity::kError) diagnostic.severity = Severity::kWarning;
  target_->Report(std::move(diagnostic));
}

std::optional<RigidTransform> ReadOrigin(const tinyxml2::XMLElement* origin, std::string_view channel,
                                         XmlReport& report) {
  RigidTransform X;
  if (origin == nullptr) return X;
  const int errors_before = report.errors();
  const auto xyz = report.Numbers(origin, "xyz", 3, channel, "three numbers x y z [m]", false);
  const auto rpy = report.Numbers(origin, "rpy", 3, channel, "three numbers roll pitch yaw [rad]", false);
  if (report.errors() != errors_before) return std::nullopt;
  if (xyz) X.p = Eigen::Vector3d((*xyz)[0], (*xyz)[1], (*xyz)[2]);
  if (rpy) X.R = RpyToRotation((*rpy)[0], (*rpy)[1], (*rpy)[2]);
  return X;
}

}  // namespace zmpkit::model_internal
