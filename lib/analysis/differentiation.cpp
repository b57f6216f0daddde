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
