#pragma once
// The YARP robot logger's layout (bipedal-locomotion-framework's YarpRobotLoggerDevice, written
// by robometry): a root struct holding groups, nested to any depth, where every group with a
// `data` and a `timestamps` dataset is one signal (`data` k x 1 x N in MATLAB, the samples last;
// `timestamps` 1 x N), optionally named component by component by `elements_names` (a cell of
// char arrays); the joints are named by the root's `description_list`. Recognized without a
// manifest.

#include <string>
#include <vector>

#include "io/hdf5/hdf5_file.h"

namespace zmpkit::io::hdf5 {

struct YarpSignal {
  std::string group;                        ///< "/robot_logger_device/joints_state/positions"
  std::vector<std::string> elements_names;  ///< empty when the group has none
};

struct YarpLayout {
  std::vector<YarpSignal> signals;
  std::vector<std::string> description_list;  ///< the joints, empty when no group has one
  std::string description_list_path;
  std::vector<std::string> skipped;  ///< groups with `data` that are not signals, and why
};

/// Every signal below `root` (MATLAB's and h5py's bookkeeping groups "#refs#" and "#subsystem#"
/// skipped), in name order. Throws Error for a group with a numeric `data` and no `timestamps`.
YarpLayout FindYarpSignals(const File& file, const std::string& root = "/");

/// True when a group below the root holds a `data` dataset (a signal, or one missing its timestamps).
bool HasYarpSignals(const File& file);

}  // namespace zmpkit::io::hdf5
