#include "zmpkit/analysis/residual_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "zmpkit/analysis/filters.h"
#include "zmpkit/core/assert.h"

namespace zmpkit {

double PooledResidual(std::span<const std::span<const double>> signals, double cutoff_hz, double rate_hz, int order) {
  ZMPKIT_DEMAND(cutoff_hz > 0.0 && cutoff_hz < 0.5 * rate_hz);
  const std::vector<SecondOrderSection> sections = DesignButterworthLowPass(order, cutoff_hz, rate_hz);
  std::vector<std::vector<double>> filtered(signals.size());
  std::vector<std::span<double>> out;
  for (std::size_t r = 0; r < signals.size(); ++r) {
    filtered[r].resize(signals[r].size());
    out.emplace_back(filtered[r]);
  }
  FiltFiltRows(sections, signals, out);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t r = 0; r < signals.size(); ++r) {
    for (std::size_t k = 0; k < signals[r].size(); ++k) {
      const double d = signals[r][k] - filtered[r][k];
      if (std::isfinite(d)) {
        sum += d * d;
        ++count;
      }
    }
  }
  return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : std::numeric_limits<double>::quiet_NaN();
}

ResidualAnalysis AnalyzeResiduals(std::span<const std::span<const double>> signals, double rate_hz,
                                  const ResidualAnalysisOptions& o) {
  ResidualAnalysis out;
  out.signals = signals.size();
  const double nyquist = 0.5 * rate_hz;
  out.tail_low_hz = o.tail_low_share * nyquist;
  out.tail_high_hz = o.tail_high_share * nyquist;
  if (signals.empty()) {
    out.problem = "no signals";
    return out;
  }
  const auto residual = [&](double fc) { return PooledResidual(signals, fc, rate_hz, o.order); };
  // The line R(fc) = a + b fc, least squares over the tail.
  double sf = 0.0, sy = 0.0, sff = 0.0, sfy = 0.0;
  const int m = std::max(o.tail_points, 2);
  for (int i = 0; i < m; ++i) {
    const double fc = out.tail_low_hz + (out.tail_high_hz - out.tail_low_hz) * i / (m - 1);
    const double r = residual(fc);
    if (!std::isfinite(r)) {
      out.problem = "no finite samples";
      return out;
    }
    sf += fc, sy += r, sff += fc * fc, sfy += fc * r;
  }
  const double slope = (m * sfy - sf * sy) / (m * sff - sf * sf);
  const double intercept = (sy - slope * sf) / m;
  // Noise-free signals (a simulation's exact values) leave nothing in the tail: no noise floor to
  // cut at, and a cut-off from rounding errors would mean nothing.
  const double low = residual(std::max(o.lowest_cutoff_hz, 1e-3 * nyquist));
  if (!(intercept > 0.0) || !(intercept > 1e-6 * low)) {
    out.problem = fmt::format("no noise floor: the residual's line over {:g}-{:g} Hz meets fc = 0 at {:.3g} (≤ 0)",
                              out.tail_low_hz, out.tail_high_hz, intercept);
    return out;
  }
  out.noise_rms = intercept;
  // R falls with fc; find where it crosses the noise RMS between the lowest cut-off and the tail.
  double lo = std::max(o.lowest_cutoff_hz, 1e-3 * nyquist), hi = out.tail_low_hz;
  if (!(lo < hi)) {
    out.problem = fmt::format("the rate {:g} Hz leaves no band below the noise region", rate_hz);
    return out;
  }
  const double r_lo = residual(lo), r_hi = residual(hi);
  if (!(r_lo > out.noise_rms)) {
    out.problem = fmt::format("the residual at {:g} Hz ({:.3g}) is already below the noise RMS {:.3g}: the signals "
                              "hold nothing the analysis could tell from noise", lo, r_lo, out.noise_rms);
    return out;
  }
  if (r_hi > out.noise_rms) {
    out.problem = fmt::format("the residual at {:g} Hz ({:.3g}) is still above the noise RMS {:.3g}: the signals "
                              "have content up to the noise region", hi, r_hi, out.noise_rms);
    return out;
  }
  // Bisection on a log scale (the cut-offs span decades): 0.1 % of the cut-off.
  while (hi / lo > 1.001) {
    const double mid = std::sqrt(lo * hi);
    (residual(mid) > out.noise_rms ? lo : hi) = mid;
  }
  out.cutoff_hz = std::sqrt(lo * hi);
  out.found = true;
  return out;
}

}  // namespace zmpkit
