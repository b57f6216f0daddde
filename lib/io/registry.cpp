// The importer registry: explicit registration, detection by content then by name.

#include <algorithm>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "io/builtin.h"
#include "io/missing_joints.h"
#include "zmpkit/io/importer.h"

namespace zmpkit {

int Importer::ProbePath(const std::filesystem::path&) const { return 0; }

void ImporterRegistry::Add(std::unique_ptr<Importer> importer) { importers_.push_back(std::move(importer)); }

const Importer* ImporterRegistry::Find(std::string_view name) const {
  for (const auto& importer : importers_) {
    if (importer->name() == name) return importer.get();
  }
  return nullptr;
}

namespace {

std::vector<std::byte> ReadHead(const std::filesystem::path& path) {
  std::vector<std::byte> head(kProbeBytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

std::string Names(const ImporterRegistry& registry) {
  std::string names;
  for (const auto& importer : registry.importers()) names += (names.empty() ? "" : ", ") + std::string(importer->name());
  return names;
}

}  // namespace

// Each importer scores the first bytes (content) and the path (a directory, a base name, a
// suffix); the sum decides. Content scores dominate (up to 100), names add at most 80, so a
// file whose content is recognized is never taken by another format for its name alone.
const Importer* ImporterRegistry::Detect(const std::filesystem::path& path, DiagnosticSink& sink) const {
  std::error_code ec;
  const bool is_file = std::filesystem::is_regular_file(path, ec);
  const std::vector<std::byte> head = is_file ? ReadHead(path) : std::vector<std::byte>{};
  const Importer* best = nullptr;
  int best_score = 0;
  bool tie = false;
  for (const auto& importer : importers_) {
    const int score = (is_file ? importer->Probe(head) : 0) + importer->ProbePath(path);
    if (score > best_score) {
      best = importer.get(), best_score = score, tie = false;
    } else if (score == best_score && score > 0) {
      tie = true;
    }
  }
  if (best && !tie) return best;
  if (tie) {
    sink.Error(path.string(), 0, 0, fmt::format("more than one format fits this input; choose one with --format ({})", Names(*this)));
    return nullptr;
  }
  if (!std::filesystem::exists(path, ec)) {
    sink.Error(path.string(), 0, 0, "no such file or directory, and no files of a known format start with this name");
  } else if (is_file && head.empty()) {
    sink.Error(path.string(), 0, 0, "empty or unreadable file; no format to detect");
  } else {
    sink.Error(path.string(), 0, 0, fmt::format("not a trial format zmpkit knows; tried {}", Names(*this)));
  }
  return nullptr;
}

void RegisterBuiltinImporters(ImporterRegistry& registry) {
  registry.Add(io::MakeManifestImporter());
  registry.Add(io::MakeDelimitedImporter());
  registry.Add(io::MakeHrpsysSeqplayImporter());
  registry.Add(io::MakeHrpsysDataLoggerImporter());
  registry.Add(io::MakeOpenHrpLogImporter());
  registry.Add(io::MakeGrxuiCsvImporter());
  registry.Add(io::MakeC3dImporter());
  registry.Add(io::MakeEurobenchImporter());
  registry.Add(io::MakeMatImporter());
}

const ImporterRegistry& BuiltinImporters() {
  static const ImporterRegistry registry = [] {
    ImporterRegistry r;
    RegisterBuiltinImporters(r);
    return r;
  }();
  return registry;
}

std::optional<ImportedTrial> ImportTrial(const std::filesystem::path& path, const ImportOptions& options,
                                         DiagnosticSink& sink) {
  const ImporterRegistry& registry = BuiltinImporters();
  const Importer* importer = nullptr;
  if (!options.format.empty()) {
    importer = registry.Find(options.format);
    if (!importer) {
      sink.Error(path.string(), 0, 0, fmt::format("unknown format '{}', expected one of {}", options.format, Names(registry)));
      return std::nullopt;
    }
  } else {
    importer = registry.Detect(path, sink);
    if (!importer) return std::nullopt;
  }
  std::optional<ImportedTrial> imported = importer->Read(path, options, sink);
  if (imported) {
    imported->report.trial_path = path.string();
    imported->report.format = std::string(importer->name());
    io::ResolveJoints(*imported, options, path.string(), sink);
    // A time base that was shifted or resampled is a repair the user must see on every verb.
    if (imported->report.time_base.method != "as logged") {
      for (const std::string& note : imported->report.notes) {
        if (note.starts_with("time base:")) sink.Note(path.string(), 0, 0, note);
      }
    }
  }
  return imported;
}

}  // namespace zmpkit
