#pragma once
/// @file
/// Smoothing and differentiation of uniformly sampled signals for the analysis stage:
/// Savitzky-Golay (smoothed values and derivatives), plain finite differences (the "SG off" path)
/// and a zero-phase Butterworth low-pass. Samples are uniform (step `dt` [s]); a non-finite sample
/// is a masked one. Every filter works on each maximal run of finite samples on its own, so a gap
/// never leaks into its neighbours, and writes NaN where it has no defined answer: at masked
/// samples and on runs too short for the filter. Callers count those outputs as masked.
///
/// Inputs and outputs are separate buffers of equal length (`out` must not overlap `x`).

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zmpkit/analysis/intervals.h"

namespace zmpkit {

/// Whether every sample of `x` is finite (true for an empty `x`).
bool AllFinite(std::span<const double> x);

/// The maximal runs of finite samples of `x` (NaN and ±Inf end a run), in order.
std::vector<SampleInterval> FiniteRuns(std::span<const double> x);

/// The filters' NaN rule in one place: calls `filter(run of x, same run of out)` on each maximal
/// run of finite samples at least `min_run` long, which must write every output of its run, and
/// sets every other output to NaN.
/// @pre out.size() == x.size(), out does not overlap x (ZMPKIT_DEMAND)
void ApplyPerFiniteRun(std::span<const double> x, std::span<double> out, std::size_t min_run,
                       const std::function<void(std::span<const double>, std::span<double>)>& filter);

// --- Savitzky-Golay -----------------------------------------------------------------------------

/// Savitzky-Golay: least-squares polynomial of `order` over an odd `window` of samples.
struct SavitzkyGolayOptions {
  bool enabled{true};
  double window_s{0.05};  ///< window length [s]; the sample count follows SavitzkyGolayWindowSamples
  int order{3};           ///< polynomial degree
};

/// Highest polynomial order CheckSavitzkyGolay accepts (beyond it the fit follows the noise).
inline constexpr int kMaxSavitzkyGolayOrder = 10;
/// Longest window CheckSavitzkyGolay accepts [samples]; each output costs one pass over the window.
inline constexpr int kMaxSavitzkyGolayWindow = 10001;

/// The odd window in samples for `options.window_s` at step `dt`. The rule:
///  1. n = round(window_s / dt), and n + 1 if that is even (0.05 s at 1 kHz: 50 -> 51);
///  2. at least the smallest window that over-determines the fit: order + 1 made odd by rounding up
///     (order 3 -> 5, order 2 -> 3), and never below 3.
/// So the result is odd and greater than the order. `enabled` is not looked at.
/// @pre the options with enabled = true pass CheckSavitzkyGolay(options, dt, 0) (ZMPKIT_DEMAND)
int SavitzkyGolayWindowSamples(const SavitzkyGolayOptions& options, double dt);

/// "" when the options are usable at step `dt` for derivatives up to `highest_derivative`, else a
/// message naming the bad value and the allowed range (for the CLI to report). Disabled options
/// are not used, so they are not checked. Bounds: dt > 0 finite; window_s > 0 finite, at most
/// kMaxSavitzkyGolayWindow samples; highest_derivative <= order <= kMaxSavitzkyGolayOrder (a
/// polynomial of lower order has no such derivative: asking for one is an error, not a zero).
std::string CheckSavitzkyGolay(const SavitzkyGolayOptions& options, double dt, int highest_derivative = 2);

/// A Savitzky-Golay smoother and differentiator of a fixed window and order.
class SavitzkyGolay {
 public:
  /// @pre window odd, window > order >= 0 (ZMPKIT_DEMAND)
  SavitzkyGolay(int window, int order);

  /// The derivative-th derivative (0 = smoothed value, 1, 2) of x at every sample, step dt [s].
  /// Interior samples use the centred window; the first and last window/2 samples evaluate the
  /// polynomial fitted to the first/last full window at their offset (no padding, no shrinking:
  /// like scipy's mode='interp').
  /// NaN handling: applied separately on each maximal run of finite samples; a run shorter than
  /// `window` gives NaN outputs for its samples. Output NaN where input NaN.
  /// @pre out.size() == x.size(), out does not overlap x, dt > 0 finite,
  ///      0 <= derivative <= min(2, order) (ZMPKIT_DEMAND)
  void Apply(std::span<const double> x, double dt, int derivative, std::span<double> out) const;

  int window() const { return window_; }
  int order() const { return order_; }

 private:
  int window_;
  int order_;
  // Least-squares pseudo-inverse of the window's Vandermonde matrix, (order+1) x window: row c
  // maps window samples to the coefficient of u^c, u = offset / half_window_scale_ in [-1, 1]
  // (scaled so that the fit stays well conditioned for long windows).
  Eigen::MatrixXd fit_;
  double half_window_scale_;
};

// --- Finite differences ------------------------------------------------------------------------

/// Derivatives by finite differences (the "SG off" path), each maximal run of finite samples on
/// its own. derivative 1: central (x[i+1]-x[i-1])/(2dt), ends (∓3x0 ±4x1 ∓x2)/(2dt);
/// derivative 2: (x[i+1]-2x[i]+x[i-1])/dt^2, ends (2x0-5x1+4x2-x3)/dt^2 (second order; a run of
/// exactly 3 samples has only its parabola, (x0-2x1+x2)/dt^2, at all three). All are exact on
/// quadratics. Runs shorter than 3 samples give NaN. derivative 0 copies (non-finite -> NaN).
/// @pre out.size() == x.size(), out does not overlap x, dt > 0 finite, 0 <= derivative <= 2
void FiniteDifference(std::span<const double> x, double dt, int derivative, std::span<double> out);

// --- Butterworth ---------------------------------------------------------------------------------

struct ButterworthOptions {
  bool enabled{true};
  double cutoff_hz{8.0};  ///< -3 dB frequency of one pass (FiltFilt attenuates it to 1/2)
  int order{2};
};

inline constexpr int kMaxButterworthOrder = 8;

/// "" when a Butterworth low-pass of these options can be designed at `sample_rate_hz`, else a
/// message naming the bad value and the allowed range (order 1..8, 0 < cutoff < Nyquist, a
/// positive finite sample rate). Disabled options are not used, so they are not checked.
std::string CheckButterworth(const ButterworthOptions& options, double sample_rate_hz);

/// One biquad in transposed direct form II; a0 = 1. A first-order section has b2 = a2 = 0.
struct SecondOrderSection {
  double b0, b1, b2, a1, a2;
};

/// A digital Butterworth low-pass as cascaded second-order sections: the analog prototype's
/// conjugate pole pairs, each mapped by the bilinear transform with the cutoff pre-warped, so
/// |H(cutoff)| = 1/sqrt(2) exactly; for an odd order one first-order section, last. Each section
/// has unit gain at DC.
/// @pre CheckButterworth({true, cutoff_hz, order}, sample_rate_hz) is empty (ZMPKIT_DEMAND)
std::vector<SecondOrderSection> DesignButterworthLowPass(int order, double cutoff_hz, double sample_rate_hz);

/// Forward-backward (zero-phase) filtering: magnitude |H|^2, no delay.
/// Edges: odd reflection padding (2*x[0]-x[pad..1] before the run, likewise after it) of
/// padlen = 3*(2*sections+1) samples, clipped to run length - 1. At the start of each pass every
/// section's state is its steady-state response to the straight line fitted (least squares) to
/// the first max(padlen, 2) samples that pass sees: for the forward pass the reflected pad,
/// which an outlier on the end sample shifts but does not tilt. For a constant that line is the
/// constant and the state is scipy's lfilter_zi times the first value; unlike lfilter_zi it also
/// absorbs a slope, so a constant *or a ramp* passes exactly, edges included (constant-only
/// states leave a transient of about slope x group delay, which padlen is far too short to hide
/// at low cutoffs).
/// Each maximal run of finite samples is filtered on its own; runs shorter than 2 samples give
/// NaN. No sections: the runs are copied.
/// @pre out.size() == x.size(), out does not overlap x (ZMPKIT_DEMAND)
void FiltFilt(std::span<const SecondOrderSection> sections, std::span<const double> x, std::span<double> out);

/// FiltFilt of several series at once, `out[r]` = FiltFilt(sections, x[r]) to the last bit, only
/// faster: the filter's recursion is a chain of dependent multiply-adds, so rows without masked
/// samples are filtered a few at a time, interleaved, their chains overlapping in the CPU. Rows
/// with masked samples take FiltFilt's run-by-run path.
/// @pre x.size() == out.size(), out[r].size() == x[r].size(), no output overlaps an input
///      (ZMPKIT_DEMAND for the sizes)
void FiltFiltRows(std::span<const SecondOrderSection> sections, std::span<const std::span<const double>> x,
                  std::span<const std::span<double>> out);

/// Magnitude of the single-pass frequency response at f_hz (for tests and for stating on figures).
/// @pre sample_rate_hz > 0 finite (ZMPKIT_DEMAND)
double ButterworthMagnitude(std::span<const SecondOrderSection> sections, double f_hz, double sample_rate_hz);

}  // namespace zmpkit
