#pragma once
/// @file
/// Velocities and accelerations of logged signals: optional zero-phase Butterworth smoothing, then
/// Savitzky-Golay differentiation (or central finite differences when Savitzky-Golay is off). The
/// "raw" companions of every smoothed series use finite differences of the unsmoothed signal, so a
/// figure can show what the smoothing took away (the paper's Fig.3 oscillation).

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "zmpkit/analysis/filters.h"

namespace zmpkit {

/// The defaults were chosen on the sample trials' ground truth (docs/analysis.md, "Choosing the
/// smoothing"): a walking robot's ZMP moves fast at every touchdown, so a low cut-off (the 6-10 Hz
/// of gait labs' marker data) smears real impacts; joint encoders are far less noisy than markers.
/// Where the motion's velocities come from (--derivatives): auto, the logged ones where the trial
/// has them; logged, the same, and a warning for each quantity that has none; differentiate, the
/// positions differentiated whatever is logged.
enum class DerivativeSource { kAuto, kLogged, kDifferentiate };

/// "auto", "logged", "differentiate".
std::string_view ToString(DerivativeSource source);

struct DerivativeOptions {
  /// Differentiation: a cubic over 0.03 s (5 samples at 100 Hz, 31 at 1 kHz); off = central
  /// finite differences.
  SavitzkyGolayOptions savitzky_golay{true, 0.03, 3};
  /// Smoothing before differentiation: 2nd-order Butterworth at 25 Hz, run forward and backward
  /// (a 4th-order zero-lag response); off = none.
  ButterworthOptions lowpass{true, 25.0, 2};
  /// The cut-off above is a default that scales with the rate: where it is above
  /// kDefaultCutoffShareOfNyquist of the Nyquist frequency it becomes that share (a 50 Hz log:
  /// 12.5 Hz; 100 Hz and faster keep 25 Hz). false: the cut-off as given (--lowpass-hz), and
  /// refused above Nyquist.
  bool lowpass_scales_with_rate{true};
  /// The base pose's own smoothing before its rates (--base-lowpass-hz): a real base estimate is
  /// noisier than the encoders. Empty: the joints' (`lowpass`).
  std::optional<ButterworthOptions> base_lowpass;
  /// --lowpass-hz auto: the motion's cut-off chosen from the joints' logged angles by Winter's
  /// residual analysis (residual_analysis.h); `lowpass.cutoff_hz` stays where none is found.
  bool lowpass_auto{false};
  /// --base-lowpass-hz auto (and --lowpass-hz auto without a base cut-off): the base pose's own
  /// cut-off chosen from its logged position and angles.
  bool base_lowpass_auto{false};
  /// --derivatives: logged velocities in place of differentiated ones (motion.h, DerivativeChoice).
  DerivativeSource source{DerivativeSource::kAuto};
};

/// The share of the Nyquist frequency a default cut-off is held to (DerivativeOptions).
inline constexpr double kDefaultCutoffShareOfNyquist = 0.5;

/// The options as they apply at step dt: a default cut-off scaled to the rate, and the Savitzky-
/// Golay window as the samples it takes (window_s = samples x dt). Each value that changes gets a
/// line in `notes` (when given), which the analysis reports.
DerivativeOptions ScaledToRate(const DerivativeOptions& options, double dt, std::vector<std::string>* notes);

/// "" or what is wrong with the options at this sample step (window, order, cutoff against Nyquist),
/// after ScaledToRate.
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
