#pragma once
/// @file
/// Time series with validity masks. Undefined values are NaN *and* marked invalid in the mask,
/// never a plausible zero. Storage is columnar: one `components x samples` block per series, so
/// one sample's components are contiguous (as MuJoCo stores `nbody x 3`).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace zmpkit {

/// A series of `samples` values of `components` components each (3 for a position, the number of
/// joints for joint positions). Invariant: a value not marked valid is NaN.
class Series {
 public:
  Series() = default;
  /// A series with every value NaN and invalid.
  Series(std::vector<std::string> component_names, std::size_t samples);
  /// A series that takes over `values` (`components x samples`, one row per name); every
  /// non-finite value becomes NaN and masked. Importers parse straight into one block and hand
  /// it over, so a large log is never held twice.
  static Series FromValues(std::vector<std::string> component_names, Eigen::MatrixXd values);

  std::size_t size() const { return static_cast<std::size_t>(values_.cols()); }
  std::size_t components() const { return static_cast<std::size_t>(values_.rows()); }
  const std::vector<std::string>& component_names() const { return component_names_; }

  double value(std::size_t component, std::size_t sample) const {
    return values_(static_cast<Eigen::Index>(component), static_cast<Eigen::Index>(sample));
  }
  bool valid(std::size_t component, std::size_t sample) const {
    return valid_[sample * components() + component] != 0;
  }
  /// True when every component of the sample is valid.
  bool sample_valid(std::size_t sample) const;

  /// Sets a value; it is valid exactly when it is finite (NaN and ±Inf become masked values).
  void Set(std::size_t component, std::size_t sample, double value);
  /// Marks a value as undefined: NaN and invalid.
  void Mask(std::size_t component, std::size_t sample);

  /// The values, `components x samples`; masked values are NaN.
  const Eigen::MatrixXd& values() const { return values_; }
  /// One sample's components.
  Eigen::VectorXd sample(std::size_t sample) const { return values_.col(static_cast<Eigen::Index>(sample)); }

  /// How many values are masked, over all components and samples.
  std::size_t masked_count() const;

 private:
  std::vector<std::string> component_names_;
  Eigen::MatrixXd values_;
  std::vector<std::uint8_t> valid_;  // sample-major, like values_
};

/// A time base is uniform when every step is within this fraction of the mean step: what the
/// analysis' filters assume, and what importers test before they resample an irregular log.
inline constexpr double kUniformStepTolerance = 0.01;

/// The time base of a trial: `t` [s] strictly increasing, with the original stamps kept for
/// exact alignment (integer nanoseconds where the source had integer stamps, else empty).
struct TimeBase {
  std::vector<double> t;               ///< [s]
  std::vector<std::int64_t> stamp_ns;  ///< original stamps [ns], empty when the source had none

  std::size_t size() const { return t.size(); }
  double duration() const { return t.empty() ? 0.0 : t.back() - t.front(); }
  /// Index of the first sample not strictly after the one before it, or size() if none.
  std::size_t FirstNonIncreasing() const;
};

}  // namespace zmpkit
