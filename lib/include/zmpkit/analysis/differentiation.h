#pragma once
/// @file
/// Velocities and accelerations of logged signals: optional zero-phase Butterworth smoothing, then
/// Savitzky-Golay differentiation (or central finite differences when Savitzky-Golay is off). The
/// "raw" companions of every smoothed series use finite differences of the unsmoothed signal, so a
/// figure can show what the smoothing took away (the paper's Fig.3 oscillation).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "zmpkit/analysis/filters.h"

namespace zmpkit {

/// The defaults were chosen on the sample trials' ground truth (docs/analysis.md, "Choosing the
/// smoothing"): a walking robot's ZMP moves fast at every touchdown, so a low cut-off (the 6-10 Hz
/// of gait labs' marker data) smears real impacts; joint encoders are far less noisy than markers.
struct DerivativeOptions {
  /// Differentiation: a cubic over 0.03 s (5 samples at 100 Hz, 31 at 1 kHz); off = central
  /// finite differences.
  SavitzkyGolayOptions savitzky_golay{true, 0.03, 3};
  /// Smoothing before differentiation: 2nd-order Butterworth at 25 Hz, run forward and backward
  /// (a 4th-order zero-lag response); off = none.
  ButterworthOptions lowpass{true, 25.0, 2};
};

/// "" or what is wrong with the options at this sample step (window, order, cutoff against Nyquist).
std::string CheckDerivativeOptions(const DerivativeOptions& options, double dt);

/// Smooths and differentiates series sampled at one step dt. Built once per trial: the filter
/// designs are made here, not per series.
class Differentiator {
 public:
  /// @pre CheckDerivativeOptions(options, dt) is empty.
  Differentiator(const DerivativeOptions& options, double dt);

  /// The smoothed signal (a copy when smoothing is off).
  void Smooth(std::span<const double> x, std::span<double> out) const;
  /// The `derivative`-th derivative (1 or 2) of the smoothed signal.
  void Derivative(std::span<const double> x, int derivative, std::span<double> out) const;
  /// The `derivative`-th derivative of a signal Smooth already smoothed (differentiation only).
  void DifferentiateSmoothed(std::span<const double> smoothed, int derivative, std::span<double> out) const;
  /// Smooth of several signals of one length, the same numbers, faster (FiltFiltRows).
  void SmoothRows(std::span<const std::span<const double>> x, std::span<const std::span<double>> out) const;
  /// Derivative of several signals of one length, the same numbers, faster (FiltFiltRows). Unlike
  /// the one-signal forms, out[r] may be x[r] itself (a derivative in place); no out[r] may overlap
  /// another input.
  void DerivativeRows(std::span<const std::span<const double>> x, int derivative,
                      std::span<const std::span<double>> out) const;
  /// The `derivative`-th derivative of the signal by finite differences, without smoothing.
  void RawDerivative(std::span<const double> x, int derivative, std::span<double> out) const;

  double dt() const { return dt_; }
  /// The Savitzky-Golay window actually used [samples] (0 when off).
  int window_samples() const { return savitzky_golay_ ? savitzky_golay_->window() : 0; }

 private:
  double dt_;
  std::vector<SecondOrderSection> lowpass_;  // empty when smoothing is off
  std::optional<SavitzkyGolay> savitzky_golay_;
  mutable std::vector<double> scratch_;
};

}  // namespace zmpkit
