#include "zmpkit/analysis/differentiation.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "zmpkit/core/assert.h"

namespace zmpkit {

std::string_view ToString(DerivativeSource source) {
  switch (source) {
    case DerivativeSource::kLogged: return "logged";
    case DerivativeSource::kDifferentiate: return "differentiate";
    case DerivativeSource::kAuto: break;
  }
  return "auto";
}

DerivativeOptions ScaledToRate(const DerivativeOptions& options, double dt, std::vector<std::string>* notes) {
  DerivativeOptions scaled = options;
  if (!(dt > 0.0) || !std::isfinite(dt)) return scaled;
  const double nyquist = 0.5 / dt;
  const double cap = kDefaultCutoffShareOfNyquist * nyquist;
  if (options.lowpass.enabled && options.lowpass_scales_with_rate && options.lowpass.cutoff_hz > cap) {
    scaled.lowpass.cutoff_hz = cap;
    if (notes) {
      notes->push_back(fmt::format("motion low-pass: the default cut-off {:g} Hz is above {:g} × Nyquist at {:g} Hz; "
                                   "{:g} Hz used (--lowpass-hz sets it)",
                                   options.lowpass.cutoff_hz, kDefaultCutoffShareOfNyquist, 1.0 / dt, cap));
    }
  }
  if (options.savitzky_golay.enabled && CheckSavitzkyGolay(options.savitzky_golay, dt, 2).empty()) {
    const int samples = SavitzkyGolayWindowSamples(options.savitzky_golay, dt);
    const double window_s = samples * dt;
    // The window is kept as given (window_samples goes to the outputs beside it); a window the rate
    // stretches by more than the rounding to an odd count is said.
    if (std::abs(window_s - options.savitzky_golay.window_s) > dt + 1e-12 && notes) {
      notes->push_back(fmt::format("Savitzky-Golay: a {:g} s window is {} samples at {:g} Hz (at least {} for order "
                                   "{}), so {:g} s (--sg-window sets it)",
                                   options.savitzky_golay.window_s, samples, 1.0 / dt, samples,
                                   options.savitzky_golay.order, window_s));
    }
  }
  return scaled;
}

std::string CheckDerivativeOptions(const DerivativeOptions& unscaled, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return fmt::format("the sample step {} s is not a positive number", dt);
  const DerivativeOptions options = ScaledToRate(unscaled, dt, nullptr);
  if (options.lowpass.enabled) {
    std::string lowpass_problem = CheckButterworth(options.lowpass, 1.0 / dt);
    if (!lowpass_problem.empty()) return lowpass_problem;
  }
  if (options.base_lowpass && options.base_lowpass->enabled) {
    std::string base_problem = CheckButterworth(*options.base_lowpass, 1.0 / dt);
    if (!base_problem.empty()) return "base smoothing: " + base_problem;
  }
  // Accelerations need a polynomial of at least order 2.
  std::string problem = CheckSavitzkyGolay(options.savitzky_golay, dt, 2);
  if (!problem.empty()) return problem;
  return {};
}

Differentiator::Differentiator(const DerivativeOptions& unscaled, double dt) : dt_(dt) {
  ZMPKIT_DEMAND_MSG(CheckDerivativeOptions(unscaled, dt).empty(), "derivative options were not checked");
  const DerivativeOptions options = ScaledToRate(unscaled, dt, nullptr);
  if (options.lowpass.enabled) {
    lowpass_ = DesignButterworthLowPass(options.lowpass.order, options.lowpass.cutoff_hz, 1.0 / dt);
  }
  if (options.savitzky_golay.enabled) {
    savitzky_golay_.emplace(SavitzkyGolayWindowSamples(options.savitzky_golay, dt), options.savitzky_golay.order);
  }
}

void Differentiator::Smooth(std::span<const double> x, std::span<double> out) const {
  ZMPKIT_DEMAND_MSG(out.size() == x.size(), "output length differs from input");
  if (lowpass_.empty()) {
    std::copy(x.begin(), x.end(), out.begin());
  } else {
    FiltFilt(lowpass_, x, out);
  }
}

void Differentiator::Derivative(std::span<const double> x, int derivative, std::span<double> out) const {
  ZMPKIT_DEMAND_MSG(out.size() == x.size(), "output length differs from input");
  std::span<const double> input = x;
  if (!lowpass_.empty()) {
    scratch_.resize(x.size());
    FiltFilt(lowpass_, x, scratch_);
    input = scratch_;
  }
  DifferentiateSmoothed(input, derivative, out);
}

void Differentiator::SmoothRows(std::span<const std::span<const double>> x,
                                std::span<const std::span<double>> out) const {
  ZMPKIT_DEMAND_MSG(out.size() == x.size(), "one output per input");
  if (lowpass_.empty()) {
    for (std::size_t r = 0; r < x.size(); ++r) Smooth(x[r], out[r]);
  } else {
    FiltFiltRows(lowpass_, x, out);
  }
}

void Differentiator::DerivativeRows(std::span<const std::span<const double>> x, int derivative,
                                    std::span<const std::span<double>> out) const {
  ZMPKIT_DEMAND_MSG(out.size() == x.size(), "one output per input");
  // A few rows at a time through the smoothing space: enough to fill FiltFiltRows' lanes, without
  // holding a smoothed copy of every row. A chunk's inputs are all read (smoothed, or copied when
  // smoothing is off) before its outputs are written, which is what lets out[r] be x[r].
  constexpr std::size_t kRowsAtOnce = 4;
  std::vector<std::span<const double>> smoothed_in;
  std::vector<std::span<double>> smoothed_out;
  for (std::size_t first = 0; first < x.size(); first += kRowsAtOnce) {
    const std::size_t count = std::min(kRowsAtOnce, x.size() - first);
    std::size_t length = 0;
    for (std::size_t r = first; r < first + count; ++r) length += x[r].size();
    scratch_.resize(length);
    smoothed_in.clear();
    smoothed_out.clear();
    std::size_t offset = 0;
    for (std::size_t r = first; r < first + count; ++r) {
      smoothed_out.emplace_back(scratch_.data() + offset, x[r].size());
      smoothed_in.emplace_back(smoothed_out.back());
      offset += x[r].size();
    }
    SmoothRows(x.subspan(first, count), smoothed_out);
    for (std::size_t r = 0; r < count; ++r) DifferentiateSmoothed(smoothed_in[r], derivative, out[first + r]);
  }
}

void Differentiator::DifferentiateSmoothed(std::span<const double> smoothed, int derivative,
                                           std::span<double> out) const {
  ZMPKIT_DEMAND_MSG(out.size() == smoothed.size(), "output length differs from input");
  if (savitzky_golay_) {
    savitzky_golay_->Apply(smoothed, dt_, derivative, out);
  } else {
    FiniteDifference(smoothed, dt_, derivative, out);
  }
}

void Differentiator::RawDerivative(std::span<const double> x, int derivative, std::span<double> out) const {
  FiniteDifference(x, dt_, derivative, out);
}

}  // namespace zmpkit
