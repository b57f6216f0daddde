#include "model/mjcf/documents.h"

#include <algorithm>

#include <fmt/format.h>

namespace zmpkit::model_internal::mjcf {

namespace fs = std::filesystem;

namespace {
constexpr std::string_view kExpectedDocument = "an MJCF <mujoco> document";

std::string Canonical(const fs::path& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path.lexically_normal().string() : canonical.string();
}
}  // namespace

Documents::Documents(fs::path main_path, DiagnosticSink& sink) : main_path_(std::move(main_path)), sink_(&sink) {}

const XMLElement* Documents::Parse(const fs::path& path, const XMLElement* included_at) {
  const std::string path_text = path.string();
  if (included_at != nullptr) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      Error(included_at, "",
            fmt::format("<include file=\"{}\">: the file {} does not exist; expected an MJCF file, relative to "
                        "the main model's folder",
                        included_at->Attribute("file"), path_text));
      return nullptr;
    }
  }
  CountingSink counter;
  struct Tee final : DiagnosticSink {
    DiagnosticSink* a;
    DiagnosticSink* b;
    void Report(Diagnostic d) override {
      a->Report(d);
      b->Report(std::move(d));
    }
  } tee;
  tee.a = sink_;
  tee.b = &counter;
  auto file = std::make_unique<File>();
  file->path = path;
  file->doc = std::make_unique<tinyxml2::XMLDocument>();
  file->report = std::make_unique<XmlReport>(path_text, *sink_);
  const auto text = ReadTextFile(path, path_text, tee);
  if (!text || !ParseXml(*text, path_text, kExpectedDocument, *file->doc, tee)) {
    load_errors_ += static_cast<int>(std::max<std::size_t>(1, counter.errors()));
    return nullptr;
  }
  const XMLElement* root = file->doc->RootElement();
  report_of_[file->doc.get()] = file->report.get();
  files_.push_back(std::move(file));
  if (std::string_view(root->Name()) != "mujoco") {
    Error(root, "",
          fmt::format("the root element is <{}>; expected {}{}", root->Name(), kExpectedDocument,
                      std::string_view(root->Name()) == "robot" ? " (this is URDF: load it as URDF)" : ""));
    return nullptr;
  }
  return root;
}

bool Documents::Load() {
  root_ = Parse(main_path_, nullptr);
  if (root_ == nullptr) return false;
  std::vector<fs::path> stack{Canonical(main_path_)};
  return ExpandIncludes(root_, stack) && errors() == 0;
}

bool Documents::ExpandIncludes(const XMLElement* element, std::vector<fs::path>& stack) {
  for (const XMLElement* e = element->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "include") {
      if (!ExpandIncludes(e, stack)) return false;
      continue;
    }
    const char* file = e->Attribute("file");
    if (file == nullptr) {
      Error(e, "", "<include> has no 'file' attribute; expected the path of an MJCF file to include");
      return false;
    }
    const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : model_dir() / file;
    const fs::path canonical = Canonical(path);
    if (std::find(stack.begin(), stack.end(), canonical) != stack.end()) {
      std::vector<std::string> chain;
      for (const fs::path& p : stack) chain.push_back(p.filename().string());
      chain.push_back(canonical.filename().string());
      Error(e, "",
            fmt::format("<include file=\"{}\">: the file is already included by this chain ({}): an include "
                        "cycle; expected each file to be included once",
                        file, fmt::join(chain, " -> ")));
      return false;
    }
    const XMLElement* root = Parse(path, e);
    if (root == nullptr) return false;
    included_root_[e] = root;
    stack.push_back(canonical);
    const bool ok = ExpandIncludes(root, stack);
    stack.pop_back();
    if (!ok) return false;
  }
  return true;
}

std::vector<const XMLElement*> Documents::Children(const XMLElement* element) const {
  std::vector<const XMLElement*> children;
  for (const XMLElement* e = element->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) == "include") {
      if (const auto it = included_root_.find(e); it != included_root_.end()) {
        const auto inner = Children(it->second);
        children.insert(children.end(), inner.begin(), inner.end());
      }
      continue;
    }
    children.push_back(e);
  }
  return children;
}

XmlReport& Documents::ReportOf(const XMLElement* at) const {
  if (at != nullptr) {
    if (const auto it = report_of_.find(at->GetDocument()); it != report_of_.end()) return *it->second;
  }
  return *files_.front()->report;
}

void Documents::Error(const XMLElement* at, std::string channel, std::string message) const {
  ReportOf(at).Error(at, std::move(channel), std::move(message));
}
void Documents::Warning(const XMLElement* at, std::string channel, std::string message) const {
  ReportOf(at).Warning(at, std::move(channel), std::move(message));
}
void Documents::Note(const XMLElement* at, std::string channel, std::string message) const {
  ReportOf(at).Note(at != nullptr ? at->GetLineNum() : 0, std::move(channel), std::move(message));
}

int Documents::errors() const {
  int total = load_errors_;
  for (const auto& file : files_) total += file->report->errors();
  return total;
}

void Documents::Ignore(const XMLElement* at, const std::string& kind, std::string_view detail, std::string_view why) {
  auto [it, inserted] = ignored_.try_emplace(kind);
  Ignored& entry = it->second;
  if (inserted) {
    entry.first = at;
    entry.why = why;
    ignored_order_.push_back(kind);
  }
  ++entry.count;
  if (!detail.empty() && std::find(entry.details.begin(), entry.details.end(), detail) == entry.details.end()) {
    entry.details.emplace_back(detail);
  }
}

void Documents::FlushIgnored() {
  for (const std::string& kind : ignored_order_) {
    const Ignored& entry = ignored_.at(kind);
    const std::string details = entry.details.empty() ? "" : fmt::format(" ({})", fmt::join(entry.details, ", "));
    Note(entry.first, "",
         fmt::format("{}{}: {} time{}, the first here; {}", kind, details, entry.count, entry.count == 1 ? "" : "s",
                     entry.why));
  }
  ignored_.clear();
  ignored_order_.clear();
}

}  // namespace zmpkit::model_internal::mjcf
