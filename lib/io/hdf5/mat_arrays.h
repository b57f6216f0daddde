#pragma once
// MATLAB arrays read from a v7.3 file as a trial needs them: a time vector (strictly increasing,
// in seconds) and a components x samples matrix from an array that holds the samples along one of
// its dimensions. MATLAB's N x k (one row per sample, h5py's (k, N)) and k x N, and the YARP
// logger's k x 1 x N, are told apart by which dimension has the time's length, or by an explicit
// orientation where both have it.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "io/hdf5/hdf5_file.h"

namespace zmpkit::io::hdf5 {

enum class Orientation {
  kAuto,              ///< the dimension with the time's length holds the samples
  kSamplesInRows,     ///< MATLAB N x k: one row per sample (h5py shape (k, N))
  kSamplesInColumns,  ///< MATLAB k x N: one column per sample (h5py shape (N, k))
};

/// "samples_in_rows", ... as manifests spell them; nullopt for another spelling.
std::optional<Orientation> OrientationFromString(const std::string& text);
const char* ToString(Orientation orientation);

/// The array's dimensions as MATLAB shows them: "26x1188".
std::string DimsText(const std::vector<std::uint64_t>& dims);

/// `array` as components x `samples`. The singleton dimensions are dropped first (the YARP
/// logger's k x 1 x N becomes k x N). kAuto picks the dimension of length `samples`; where both
/// have it, `tie` decides (kAuto there: an error asking for an orientation). Throws Error naming
/// `where` and the dimensions found.
Eigen::MatrixXd ComponentsBySamples(const NumericArray& array, std::size_t samples, Orientation orientation,
                                    Orientation tie, const std::string& where, Orientation* used = nullptr);

/// The stamps of a time array (a vector, any orientation) times `to_seconds`. Throws Error at the
/// first stamp that is not finite or not after the one before (its 1-based index and value).
std::vector<double> TimeVector(const NumericArray& array, double to_seconds, const std::string& where);

}  // namespace zmpkit::io::hdf5
