#include "io/hdf5/mat_arrays.h"

#include <cmath>

#include <fmt/format.h>

namespace zmpkit::io::hdf5 {

std::optional<Orientation> OrientationFromString(const std::string& text) {
  if (text == "auto") return Orientation::kAuto;
  if (text == "samples_in_rows") return Orientation::kSamplesInRows;
  if (text == "samples_in_columns") return Orientation::kSamplesInColumns;
  return std::nullopt;
}

const char* ToString(Orientation orientation) {
  switch (orientation) {
    case Orientation::kSamplesInRows: return "samples_in_rows";
    case Orientation::kSamplesInColumns: return "samples_in_columns";
    default: return "auto";
  }
}

std::string DimsText(const std::vector<std::uint64_t>& dims) {
  std::string text;
  for (std::uint64_t d : dims) text += fmt::format("{}{}", text.empty() ? "" : "x", d);
  return text.empty() ? "scalar" : text;
}

Eigen::MatrixXd ComponentsBySamples(const NumericArray& array, std::size_t samples, Orientation orientation,
                                    Orientation tie, const std::string& where, Orientation* used) {
  std::vector<std::uint64_t> kept;
  for (std::uint64_t d : array.dims) {
    if (d != 1) kept.push_back(d);
  }
  if (kept.size() > 2) {
    throw Error(fmt::format("{}: a {} array, expected a matrix (samples along one dimension, components along the other)",
                            where, DimsText(array.dims)));
  }
  // As a MATLAB matrix rows x cols (column-major): a vector is one row per sample here.
  std::uint64_t rows = kept.empty() ? 1 : kept[0];
  std::uint64_t cols = kept.size() == 2 ? kept[1] : 1;
  if (kept.size() == 1 && orientation == Orientation::kSamplesInColumns) std::swap(rows, cols);
  Orientation how = orientation;
  if (how == Orientation::kAuto) {
    const bool in_rows = rows == samples, in_columns = cols == samples;
    if (in_rows && in_columns && samples != 1) how = tie;
    else if (in_rows) how = Orientation::kSamplesInRows;
    else if (in_columns) how = Orientation::kSamplesInColumns;
    if (how == Orientation::kAuto) {
      if (in_rows) {
        throw Error(fmt::format("{}: a {} array, both dimensions as long as the time ({} samples); say which holds the "
                                "samples with 'orientation: samples_in_rows' or 'samples_in_columns'",
                                where, DimsText(array.dims), samples));
      }
      throw Error(fmt::format("{}: a {} array, expected {} samples (the time's length) along one dimension", where,
                              DimsText(array.dims), samples));
    }
  }
  const std::uint64_t along = how == Orientation::kSamplesInRows ? rows : cols;
  if (along != samples) {
    throw Error(fmt::format("{}: a {} array read {}: {} samples, but the time has {}", where, DimsText(array.dims),
                            ToString(how), along, samples));
  }
  if (used) *used = how;
  const auto r = static_cast<Eigen::Index>(rows), c = static_cast<Eigen::Index>(cols);
  const Eigen::Map<const Eigen::MatrixXd> m(array.values.data(), r, c);
  if (how == Orientation::kSamplesInRows) return m.transpose();
  return m;
}

std::vector<double> TimeVector(const NumericArray& array, double to_seconds, const std::string& where) {
  std::size_t long_dims = 0;
  for (std::uint64_t d : array.dims) long_dims += d != 1 ? 1 : 0;
  if (long_dims > 1) throw Error(fmt::format("{}: a {} array, expected a time vector", where, DimsText(array.dims)));
  if (array.values.empty()) throw Error(fmt::format("{}: an empty time vector", where));
  std::vector<double> t(array.values.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    t[k] = array.values[k] * to_seconds;
    if (!std::isfinite(t[k])) throw Error(fmt::format("{}: time sample {} is {}, expected a finite time", where, k + 1, array.values[k]));
    if (k > 0 && !(t[k] > t[k - 1])) {
      throw Error(fmt::format("{}: time sample {} ({}) is not after sample {} ({}); the time must increase strictly", where,
                              k + 1, array.values[k], k, array.values[k - 1]));
    }
  }
  return t;
}

}  // namespace zmpkit::io::hdf5
