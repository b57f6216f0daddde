#pragma once
// The trial manifest's `datasets:` section (docs/formats.md, "MATLAB v7.3"): which datasets of a
// MATLAB file hold which roles, with which time, orientation, components and units. Plain MATLAB
// structs of arrays need it; a YARP logger file is read without it, and a section there maps its
// signals (named by their group) to roles.
//
//   datasets:
//     time: estimatorJointsTime        # the default time of every channel (a dataset path)
//     time_unit: s                     # s, ms, us, ns
//     orientation: auto                # samples_in_rows (MATLAB N x k), samples_in_columns (k x N)
//     channels:
//       - {dataset: estimatorJointsPos, role: joint_positions, components: [neck_pitch, ...]}
//       - {dataset: lfForceZ, role: foot_normal_force, qualifier: l_sole_fz}
//       - {dataset: linkBasePos, role: base_position, rows: [1, 2, 3], unit: m}

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/assemble.h"
#include "io/hdf5/mat_arrays.h"
#include "zmpkit/core/diagnostics.h"
#include "zmpkit/core/trial.h"

namespace zmpkit::io::hdf5 {

/// The manifest spelling of a foot sensor that logs only the normal force: the importer makes a
/// foot_force (0, 0, F_n) and a zero foot_moment of it, the CoP assumed at the sensor's origin.
inline constexpr const char* kFootNormalForceRole = "foot_normal_force";

struct DatasetChannel {
  std::string dataset;  ///< a dataset path, or a YARP logger signal's group
  Role role{Role::kOther};
  bool normal_force_only{false};  ///< role foot_normal_force: F_z only
  std::string qualifier;
  std::string frame;
  std::vector<std::string> components;  ///< empty: elements_names, description_list or the role's
  std::vector<std::size_t> select;      ///< 1-based rows or columns along the components; empty: all
  bool select_rows{false};              ///< `rows:` (samples in columns) rather than `columns:`
  std::string unit;                     ///< empty: SI
  std::string time;                     ///< empty: the section's (or the signal's timestamps)
  std::optional<Orientation> orientation;
  std::optional<Interpolation> how;
  int line{0};
};

struct DatasetsSection {
  std::filesystem::path manifest;
  std::string time;
  double time_to_seconds{1.0};
  Orientation orientation{Orientation::kAuto};
  std::vector<DatasetChannel> channels;
  int line{0};
};

/// The `datasets:` section of the manifest at `path`; nullopt without one (no error), or after
/// errors at the section's lines (`ok` false).
std::optional<DatasetsSection> ReadDatasetsSection(const std::filesystem::path& path, DiagnosticSink& sink, bool& ok);

}  // namespace zmpkit::io::hdf5
