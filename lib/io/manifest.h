#pragma once
// The YAML trial manifest (docs/formats.md, "Trial manifest"): what a trial's files are, which
// columns hold which roles in which units and frames, the robot model, sensor poses, soles and
// the trial's settings. It is also the index of zmpkit's own export.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/assemble.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/frames.h"
#include "zmpkit/core/trial.h"
#include "zmpkit/model/robot_model.h"

namespace zmpkit::io {

inline constexpr const char* kManifestName = "trial.yaml";

/// A column named by its header name or by its 1-based index.
struct ColumnRef {
  std::string name;
  std::size_t index{0};  ///< 1-based; 0 when named
  int line{0};
};

/// Many columns at once (`columns: {match: "leg_*"}`, `{regex: ...}`, `"8-109"`): expanded against
/// the file's header, in file order, each column's header naming its component.
struct ColumnSelection {
  enum class Kind { kGlob, kRegex, kRange };
  Kind kind{Kind::kGlob};
  std::string pattern;       ///< glob or regex
  std::size_t first{0};      ///< range, 1-based inclusive
  std::size_t last{0};
  int line{0};
  int column{0};
};

struct ManifestChannel {
  Role role{Role::kOther};
  std::string qualifier;
  std::string frame;
  std::string unit;             ///< empty: SI
  std::string source;
  std::optional<Interpolation> how;
  std::vector<ColumnRef> columns;
  std::optional<ColumnSelection> selection;  ///< instead of `columns`
  std::vector<std::string> components;  ///< empty: the column names
  int line{0};
  int frame_line{0};
};

struct ManifestFile {
  std::filesystem::path path;  ///< resolved against the manifest's folder
  std::string delimiter{"auto"};
  bool header{true};
  std::size_t skip_lines{0};
  std::string comment{"#"};
  bool master{false};
  std::optional<ColumnRef> time;
  std::string time_unit{"s"};
  std::optional<ColumnRef> stamp_ns;
  std::vector<ManifestChannel> channels;
  int line{0};
};

struct ManifestPose {
  std::string name;
  std::string link;
  RigidTransform X_LS;
  bool has_pose{false};  ///< translation, rotation or rpy given; else a sole keeps the model's frame
  std::vector<Eigen::Vector2d> polygon;  ///< soles only
  std::string side;  ///< "left", "right", or empty when the manifest does not say
  int line{0};
};

struct Manifest {
  std::filesystem::path path;
  std::string name;
  std::string format{"zmpkit_csv"};
  std::filesystem::path input;  ///< for other formats: the file or base they read
  std::filesystem::path robot;  ///< resolved against the manifest's folder
  std::string robot_as_written;  ///< the `robot:` value as the manifest spells it
  int robot_line{0};
  TrialSettings settings;
  std::optional<double> gap_factor;
  std::optional<double> resample_hz;              ///< settings.resample_hz (ImportOptions::resample_hz)
  std::optional<double> time_jitter_tolerance_s;  ///< settings.time_jitter_tolerance [s]
  std::map<std::string, std::string> ports;
  std::vector<ManifestPose> sensors;
  std::vector<ManifestPose> soles;
  std::vector<ManifestFile> files;
  /// Joints the log lacks, held at a value [rad or m] (`fixed_joints: {name: value}`).
  std::vector<std::pair<std::string, double>> fixed_joints;
  int fixed_joints_line{0};
};

/// Parses a manifest; nullopt after errors (each with the manifest's line and column).
std::optional<Manifest> ReadManifest(const std::filesystem::path& path, DiagnosticSink& sink);

/// Role from its name in manifests and exports ("joint_positions"); nullopt if unknown.
std::optional<Role> RoleFromString(std::string_view text);

/// Applies the manifest's sensor poses and soles to a model (replacing by name, else adding).
/// Returns false after an error (a link the model does not have).

bool ApplyModelOverrides(const Manifest& manifest, RobotModel& model, DiagnosticSink& sink);

/// Exact decimal text of a double for exports ("{}" is the shortest that reads back the same).
std::string ExactText(double value);

}  // namespace zmpkit::io
