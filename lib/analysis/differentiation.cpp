#include "zmpkit/analysis/differentiation.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "zmpkit/core/assert.h"

namespace zmpkit {

std::string CheckDerivativeOptions(const DerivativeOptions& options, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return fmt::format("the sample step {} s is not a positive number", dt);
  if (options.lowpass.enabled) {
    std::string lowpass_problem = CheckButterworth(options.lowpass, 1.0 / dt);
    if (!lowpass_problem.empty()) return lowpass_problem;
  }
  // Accelerations need a polynomial of at least order 2.
  std::string problem = CheckSavitzkyGolay(options.savitzky_golay, dt, 2);
  if (!problem.empty()) return problem;
  return {};
}

Differentiator::Differentiator(const DerivativeOptions& options, double dt) : dt_(dt) {
  ZMPKIT_DEMAND_MSG(CheckDerivativeOptions(options, dt).empty(), "derivative options were not checked");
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
