#pragma once
/// @file
/// Winter's residual analysis (Winter, Biomechanics and Motor Control of Human Movement, 4th ed.,
/// §3.4.4.3): the cut-off of a zero-phase Butterworth low-pass chosen from the data. The residual
/// R(fc) = RMS(x − x̂_fc) between the signal and its filtered copy falls as fc rises; above the
/// signal's band only noise is left to take away, and R(fc) falls along a straight line whose
/// intercept at fc = 0 is the noise's RMS. The chosen cut-off is where R(fc) equals that RMS: the
/// residual left by a lower cut-off is more than the noise, so it is signal.
///
/// The line is fitted to R(fc) as the book does. For white noise R² falls linearly with fc (the power
/// a low-pass passes grows with its band), so R is a square root that bends and the tail's line meets
/// fc = 0 a little above the noise RMS (within 5 % on the constructed cases of the tests): the
/// crossing is then a little further into the signal's band, the conservative side (a line fitted
/// to R² gave an intercept below the noise and crossings deep in the noise).

#include <span>
#include <string>
#include <vector>

namespace zmpkit {

struct ResidualAnalysisOptions {
  int order{2};  ///< the Butterworth order of one pass (FiltFilt runs it twice), as the analysis filters
  /// The noise region the line is fitted over, as shares of the Nyquist frequency, and its points.
  double tail_low_share{0.4};
  double tail_high_share{0.8};
  int tail_points{9};
  /// The lowest cut-off considered [Hz] (a walk's joints move at a step's rate, about 1 Hz).
  double lowest_cutoff_hz{0.5};
};

struct ResidualAnalysis {
  bool found{false};       ///< false: no cut-off found (`problem` says why)
  double cutoff_hz{0.0};   ///< where R(fc) = noise_rms
  double noise_rms{0.0};   ///< the intercept at fc = 0 of the line fitted to R(fc) over the tail
  double tail_low_hz{0.0}, tail_high_hz{0.0};  ///< the fitted tail
  std::size_t signals{0};  ///< how many signals were pooled
  std::string problem;     ///< why none was found, for the user
};

/// The residual R(fc) of the signals pooled: √(mean over every finite sample of every signal of
/// (x − FiltFilt(x))²), at sample rate `rate_hz`. NaN when no sample is finite.
/// @pre 0 < cutoff_hz < rate_hz / 2
double PooledResidual(std::span<const std::span<const double>> signals, double cutoff_hz, double rate_hz, int order);

/// Winter's residual analysis of the signals pooled (one R² summed over them: signals of one unit,
/// a group's joint angles, that share one filter). Signals are the logged values (NaN where
/// masked; each finite run is filtered on its own, as the analysis does).
ResidualAnalysis AnalyzeResiduals(std::span<const std::span<const double>> signals, double rate_hz,
                                  const ResidualAnalysisOptions& options = {});

}  // namespace zmpkit
