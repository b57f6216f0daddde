#include "zmpkit/analysis/filters.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "analysis/vector_clones.h"
#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

std::string ButterworthProblem(int order, double cutoff_hz, double sample_rate_hz) {
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0)) {
    return fmt::format("sample rate {} Hz is out of range: allowed a positive finite rate", sample_rate_hz);
  }
  if (order < 1 || order > kMaxButterworthOrder) {
    return fmt::format("Butterworth order {} is out of range: allowed 1 to {}", order, kMaxButterworthOrder);
  }
  const double nyquist = sample_rate_hz / 2.0;
  if (!(cutoff_hz > 0.0 && cutoff_hz < nyquist)) {  // also rejects NaN
    return fmt::format(
        "Butterworth cutoff {} Hz is out of range: allowed above 0 Hz and below the Nyquist frequency {} Hz "
        "(half the sample rate {} Hz)",
        cutoff_hz, nyquist, sample_rate_hz);
  }
  return {};
}

// A straight line over sample indices: value at index 0 and change per sample.
struct Line {
  double value;
  double slope;
};

// Least squares over the first `length` samples of a series read `stride` apart (negative: from
// its end backwards). Centred sums: indices and values near their means, so a large offset does
// not cancel the slope away.
Line FitLine(const double* first, std::ptrdiff_t stride, std::size_t length) {
  ZMPKIT_DEMAND(length > 0);
  const auto at = [&](std::size_t i) { return first[static_cast<std::ptrdiff_t>(i) * stride]; };
  double mean = 0.0;
  for (std::size_t i = 0; i < length; ++i) mean += at(i);
  mean /= static_cast<double>(length);
  if (length < 2) return {mean, 0.0};
  const double centre = static_cast<double>(length - 1) / 2.0;
  double covariance = 0.0;
  double spread = 0.0;
  for (std::size_t i = 0; i < length; ++i) {
    const double offset = static_cast<double>(i) - centre;
    covariance += offset * (at(i) - mean);
    spread += offset * offset;
  }
  const double slope = covariance / spread;
  return {mean - slope * centre, slope};
}

// A section's response to a line that has run since forever: H(1) times the line, shifted back
// by the section's delay at DC. With H(q) = B(q)/A(q), q = z^-1, an input c + k n gives
// H(1) (c + k n) - k H'(1), since sum_m h[m] (n - m) = n H(1) - H'(1).
struct SteadyLine {
  Line output;
  double z1, z2;  // the transposed direct form II state just before sample 0
};

SteadyLine SteadyResponse(const SecondOrderSection& s, Line input) {
  const double a_at_1 = 1.0 + s.a1 + s.a2;
  const double b_at_1 = s.b0 + s.b1 + s.b2;
  const double gain = b_at_1 / a_at_1;
  const double gain_derivative =  // H'(1)
      ((s.b1 + 2.0 * s.b2) * a_at_1 - b_at_1 * (s.a1 + 2.0 * s.a2)) / (a_at_1 * a_at_1);
  const Line output{gain * input.value - input.slope * gain_derivative, gain * input.slope};
  const auto x = [&](double n) { return input.value + input.slope * n; };
  const auto y = [&](double n) { return output.value + output.slope * n; };
  // The state the recursion below would hold had it seen this input and output at n = -1, -2.
  return {output, s.b1 * x(-1) - s.a1 * y(-1) + s.b2 * x(-2) - s.a2 * y(-2), s.b2 * x(-1) - s.a2 * y(-1)};
}

// `Lanes` padded signals of one length side by side, sample k of lane l at data[k * Lanes + l].
// One signal's recursion is a chain of dependent multiply-adds, each waiting for the last; the
// lanes' chains are independent, so running them together keeps the CPU busy (and each lane
// still sees exactly the operations it would alone).
template <std::size_t Lanes>
struct InterleavedSignals {
  double* data;
  std::size_t length;  // samples per lane
};

// One causal pass through every section, in place, forward or (backward) from the last sample
// to the first, each lane started in its steady state for the line fitted to the first
// `fit_length` inputs that pass sees.
template <std::size_t Lanes>
ZMPKIT_VECTOR_CLONES void FilterPass(std::span<const SecondOrderSection> sections, InterleavedSignals<Lanes> signals,
                                     std::size_t fit_length, bool backward) {
  const std::size_t n = signals.length;
  const auto step = static_cast<std::ptrdiff_t>(Lanes) * (backward ? -1 : 1);
  double* const first = backward ? signals.data + (n - 1) * Lanes : signals.data;
  Line input[Lanes];
  for (std::size_t l = 0; l < Lanes; ++l) input[l] = FitLine(first + l, step, std::min(fit_length, n));
  for (const SecondOrderSection& s : sections) {
    double z1[Lanes], z2[Lanes];
    for (std::size_t l = 0; l < Lanes; ++l) {
      const SteadyLine start = SteadyResponse(s, input[l]);
      z1[l] = start.z1;
      z2[l] = start.z2;
      input[l] = start.output;
    }
    // The coefficients as locals: the compiler cannot tell that writing the samples leaves the
    // section alone, and would load them again for every sample.
    const double b0 = s.b0, b1 = s.b1, b2 = s.b2, a1 = s.a1, a2 = s.a2;
    double* sample = first;
    for (std::size_t k = 0; k < n; ++k, sample += step) {
      for (std::size_t l = 0; l < Lanes; ++l) {
        const double in = sample[l];
        const double out = b0 * in + z1[l];
        z1[l] = b1 * in - a1 * out + z2[l];
        z2[l] = b2 * in - a2 * out;
        sample[l] = out;
      }
    }
  }
}

// The odd reflection about a run's end samples that FiltFilt pads with, clipped to the run.
std::size_t PadLength(std::span<const SecondOrderSection> sections, std::size_t run_length) {
  return std::min(3 * (2 * sections.size() + 1), run_length - 1);
}

// Zero-phase filtering of `Lanes` finite runs of one length n >= 2 (FiltFilt's documented
// edges), through the interleaved `work` space.
template <std::size_t Lanes>
void FiltFiltLanes(std::span<const SecondOrderSection> sections, const std::span<const double> (&runs)[Lanes],
                   const std::span<double> (&outs)[Lanes], std::vector<double>& work) {
  const std::size_t n = runs[0].size();
  const std::size_t pad = PadLength(sections, n);
  const std::size_t padded = n + 2 * pad;
  work.resize(padded * Lanes);
  for (std::size_t l = 0; l < Lanes; ++l) {
    // Odd reflection about the end samples continues a line as that line, which is what lets the
    // steady-state start below see the signal's own trend.
    const std::span<const double> run = runs[l];
    double* const lane = work.data() + l;
    for (std::size_t k = 0; k < pad; ++k) lane[k * Lanes] = 2.0 * run[0] - run[pad - k];
    for (std::size_t k = 0; k < n; ++k) lane[(pad + k) * Lanes] = run[k];
    for (std::size_t k = 1; k <= pad; ++k) lane[(pad + n - 1 + k) * Lanes] = 2.0 * run[n - 1] - run[n - 1 - k];
  }
  // The pad alone (forward: 2 x[0] - x[pad..1]): it lies on one line whenever the run's first
  // samples do, whatever the noise on x[0], which only shifts it. The end sample itself sits off
  // that line by its noise, so fitting through it (or across it into the run) would turn that
  // noise into a slope, and the slope times the group delay into an edge transient. Two samples
  // at least, so that a run of two still has a slope.
  const std::size_t fit_length = std::max<std::size_t>(pad, 2);
  const InterleavedSignals<Lanes> signals{work.data(), padded};
  FilterPass<Lanes>(sections, signals, fit_length, false);
  FilterPass<Lanes>(sections, signals, fit_length, true);
  for (std::size_t l = 0; l < Lanes; ++l) {
    for (std::size_t k = 0; k < n; ++k) outs[l][k] = work[(pad + k) * Lanes + l];
  }
}

// How many rows FiltFiltRows filters together.
constexpr std::size_t kFiltFiltLanes = 4;

// Rows x[batch[l]] into out[batch[l]], finite throughout and of one length, as lanes: as many
// lanes as the batch has rows, up to MaxLanes.
template <std::size_t MaxLanes>
void FiltFiltBatch(std::span<const SecondOrderSection> sections, std::span<const std::span<const double>> x,
                   std::span<const std::span<double>> out, std::span<const std::size_t> batch,
                   std::vector<double>& work) {
  if constexpr (MaxLanes > 0) {
    if (batch.size() < MaxLanes) return FiltFiltBatch<MaxLanes - 1>(sections, x, out, batch, work);
    std::span<const double> runs[MaxLanes];
    std::span<double> outs[MaxLanes];
    for (std::size_t l = 0; l < MaxLanes; ++l) {
      runs[l] = x[batch[l]];
      outs[l] = out[batch[l]];
    }
    FiltFiltLanes<MaxLanes>(sections, runs, outs, work);
  }
}

}  // namespace

std::string CheckButterworth(const ButterworthOptions& options, double sample_rate_hz) {
  if (!options.enabled) return {};
  return ButterworthProblem(options.order, options.cutoff_hz, sample_rate_hz);
}

std::vector<SecondOrderSection> DesignButterworthLowPass(int order, double cutoff_hz, double sample_rate_hz) {
  const std::string problem = ButterworthProblem(order, cutoff_hz, sample_rate_hz);
  ZMPKIT_DEMAND_MSG(problem.empty(), problem);
  // The bilinear transform maps the analog frequency 2 fs tan(pi f / fs) to f. Normalising the
  // prototype (cutoff 1 rad/s) there puts s = (1/k) (1 - z^-1) / (1 + z^-1), with k below.
  const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
  const double k2 = k * k;
  std::vector<SecondOrderSection> sections;
  // The prototype's poles lie on the unit circle at pi/2 + pi (2j + 1) / (2 order); the pair j,
  // order-1-j gives s^2 + d s + 1 with d = 2 sin(pi (2j + 1) / (2 order)). Substituting s and
  // multiplying by k^2 (1 + z^-1)^2: numerator k^2 (1 + 2 z^-1 + z^-2), denominator
  // (1 + d k + k^2) + 2 (k^2 - 1) z^-1 + (1 - d k + k^2) z^-2.
  //
  // The numerator is then taken from the rounded denominator: b = A(1) [1/4, 1/2, 1/4] equals
  // k^2 [1, 2, 1] / a0 in exact arithmetic, but keeps the DC gain B(1)/A(1) at 1 to the last bit.
  // At low cutoffs A(1) = 4 k^2 / a0 is small and the quotient of separately rounded sums would
  // be off by ~1e-16 / k^2 (1e-11 at 0.5 Hz in 1 kHz), enough to bend a long constant.
  for (int j = 0; j < order / 2; ++j) {
    const double d = 2.0 * std::sin(std::numbers::pi * (2 * j + 1) / (2.0 * order));
    const double a0 = 1.0 + d * k + k2;
    const double a1 = 2.0 * (k2 - 1.0) / a0;
    const double a2 = (1.0 - d * k + k2) / a0;
    const double dc = 1.0 + (a1 + a2);
    sections.push_back({dc / 4.0, dc / 2.0, dc / 4.0, a1, a2});
  }
  // An odd order's real pole -1: 1 / (s + 1) -> k (1 + z^-1) / ((1 + k) + (k - 1) z^-1); its
  // numerator likewise from 1 + a1 = 2 k / (1 + k).
  if (order % 2 == 1) {
    const double a1 = (k - 1.0) / (k + 1.0);
    const double dc = 1.0 + a1;
    sections.push_back({dc / 2.0, dc / 2.0, 0.0, a1, 0.0});
  }
  return sections;
}

void FiltFilt(std::span<const SecondOrderSection> sections, std::span<const double> x, std::span<double> out) {
  std::vector<double> work;
  ApplyPerFiniteRun(x, out, 2, [&](std::span<const double> run, std::span<double> run_out) {
    FiltFiltLanes<1>(sections, {run}, {run_out}, work);
  });
}

void FiltFiltRows(std::span<const SecondOrderSection> sections, std::span<const std::span<const double>> x,
                  std::span<const std::span<double>> out) {
  ZMPKIT_DEMAND_MSG(x.size() == out.size(), "one output row per input row");
  std::vector<double> work;
  // Rows finite throughout are one run each: they go kFiltFiltLanes at a time. Any other row (a
  // masked sample, too short) takes FiltFilt's run-by-run path.
  std::vector<std::size_t> batch;
  const auto flush = [&] {
    FiltFiltBatch<kFiltFiltLanes>(sections, x, out, batch, work);
    batch.clear();
  };
  for (std::size_t r = 0; r < x.size(); ++r) {
    ZMPKIT_DEMAND_MSG(out[r].size() == x[r].size(), "output length differs from input");
    if (sections.empty() || x[r].size() < 2 || !AllFinite(x[r])) {
      FiltFilt(sections, x[r], out[r]);
      continue;
    }
    if (!batch.empty() && x[batch[0]].size() != x[r].size()) flush();
    batch.push_back(r);
    if (batch.size() == kFiltFiltLanes) flush();
  }
  flush();
}

double ButterworthMagnitude(std::span<const SecondOrderSection> sections, double f_hz, double sample_rate_hz) {
  ZMPKIT_DEMAND(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0);
  const std::complex<double> q = std::polar(1.0, -2.0 * std::numbers::pi * f_hz / sample_rate_hz);  // z^-1
  std::complex<double> response = 1.0;
  for (const SecondOrderSection& s : sections) {
    response *= (s.b0 + q * (s.b1 + q * s.b2)) / (1.0 + q * (s.a1 + q * s.a2));
  }
  return std::abs(response);
}

}  // namespace zmpkit
