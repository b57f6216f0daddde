#pragma once
/// @file
/// Importers turn a lab's log into one Trial. One interface, one explicit registry
/// (RegisterBuiltinImporters: no static self-registration, which linkers drop from static
/// libraries). The format of an input is found by content first (Probe on its first bytes), then
/// by name; ImportOptions::format forces one. A trial is named by a file or by a directory.

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/trial.h"
#include "zmpkit/io/import_report.h"

namespace zmpkit {

struct ImportOptions {
  std::string format;                   ///< an importer name to force one; empty: detect
  std::filesystem::path model;          ///< a robot model, overriding the one the trial names
  std::filesystem::path manifest;       ///< a trial manifest for formats that do not carry one
  /// hrpsys DataLogger: port -> role overrides ("sh_qOut" -> "joint_positions", "st_zmp" -> "ignore").
  std::map<std::string, std::string> port_roles;
  /// Consecutive stamps further apart than gap_factor x the median step are a gap.
  double gap_factor{1.5};
  /// The trial's time base. One whose steps are not uniform (each within kUniformStepTolerance of
  /// the mean) is resampled onto a uniform grid at its median step, each channel by its kind
  /// (angles unwrapped, quaternions slerped, flags held), gaps left masked; > 0: every trial is
  /// resampled onto this rate [Hz].
  double resample_hz{0.0};
  /// > 0: an irregular time base whose stamps all lie within this of a uniform grid (fitted by least
  /// squares) is shifted onto that grid instead of resampled [s]; otherwise it is resampled.
  double time_jitter_tolerance_s{0.0};
  /// C3D force plates: a plate's CoP and free moment are undefined (NaN, masked) where its normal
  /// force is below this [N] (formats.md §6.4: sources use 5-20 N); its wrench is kept regardless.
  double plate_cop_min_force_n{10.0};
  /// A model already loaded (a manifest's, with its sensor and sole overrides): used instead of
  /// loading `model`.
  std::shared_ptr<const RobotModel> loaded_model;
  /// Settings for the trial (a manifest's); default: TrialSettings{}.
  std::optional<TrialSettings> settings;
  /// Model joints the log lacks: an error at analysis (kError, the default), or held at 0 (kZero,
  /// `--missing-joints zero`), each with a warning naming them.
  enum class MissingJoints { kError, kZero };
  MissingJoints missing_joints{MissingJoints::kError};
  /// Joints held at a value [rad or m] when the log lacks them (a manifest's `fixed_joints:`).
  std::map<std::string, double> fixed_joints;
};

/// A trial and the account of how it was imported.
struct ImportedTrial {
  Trial trial;
  ImportReport report;
};

/// Bytes an importer may look at to recognize its format.
inline constexpr std::size_t kProbeBytes = 4096;

class Importer {
 public:
  virtual ~Importer() = default;
  /// A stable name, as `--format` spells it: "zmpkit_csv", "hrpsys_seqplay", ...
  virtual std::string_view name() const = 0;
  /// A line for `--help`: what the importer reads.
  virtual std::string_view description() const = 0;
  /// File name endings it reads (".pos", ".log", ...); used only after content probes tie.
  virtual std::vector<std::string_view> extensions() const = 0;
  /// How sure it is, 0-100, that a file starting with `head` is its format (0 = not mine).
  virtual int Probe(std::span<const std::byte> head) const = 0;
  /// How sure it is that a path its content probe cannot judge (a directory, a base name whose
  /// files carry the format in their suffixes) is its format. Default: 0.
  virtual int ProbePath(const std::filesystem::path& path) const;
  /// Reads a trial. On failure returns nullopt after at least one error to `sink`.
  virtual std::optional<ImportedTrial> Read(const std::filesystem::path& path, const ImportOptions& options,
                                            DiagnosticSink& sink) const = 0;
};

class ImporterRegistry {
 public:
  void Add(std::unique_ptr<Importer> importer);
  const Importer* Find(std::string_view name) const;
  const std::vector<std::unique_ptr<Importer>>& importers() const { return importers_; }
  /// The importer for `path`: the best content probe, then a name match; nullptr (with an error
  /// naming the path and the formats tried) when none recognizes it.
  const Importer* Detect(const std::filesystem::path& path, DiagnosticSink& sink) const;

 private:
  std::vector<std::unique_ptr<Importer>> importers_;
};

/// Adds every importer zmpkit has, in a fixed order.
void RegisterBuiltinImporters(ImporterRegistry& registry);
/// The registry with the built-in importers, built once.
const ImporterRegistry& BuiltinImporters();

/// Detects the format (or takes options.format) and reads the trial.
std::optional<ImportedTrial> ImportTrial(const std::filesystem::path& path, const ImportOptions& options,
                                         DiagnosticSink& sink);

}  // namespace zmpkit
