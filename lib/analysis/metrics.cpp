#include "zmpkit/analysis/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Fewer finite pairs than this at a lag leave its correlation undefined: a handful of samples
/// correlates well with anything.
constexpr std::size_t kMinLagPairs = 10;

/// Running error statistics. Welford's update keeps the standard deviation accurate when the
/// bias is much larger than the spread (an offset between two ZMPs of a few centimetres).
class ErrorAccumulator {
 public:
  void Add(double error, double t) {
    ++samples_;
    sum_sq_ += error * error;
    const double delta = error - mean_;
    mean_ += delta / static_cast<double>(samples_);
    m2_ += delta * (error - mean_);
    const double abs_error = std::abs(error);
    if (samples_ == 1 || abs_error > max_abs_) {
      max_abs_ = abs_error;
      max_abs_time_s_ = t;
    }
  }

  ErrorStats Finish() const {
    ErrorStats stats;
    stats.samples = samples_;
    if (samples_ == 0) return stats;
    const double n = static_cast<double>(samples_);
    stats.rms = std::sqrt(sum_sq_ / n);
    stats.max_abs = max_abs_;
    stats.bias = mean_;
    stats.std = std::sqrt(std::max(0.0, m2_ / n));
    stats.max_abs_time_s = max_abs_time_s_;
    return stats;
  }

 private:
  std::size_t samples_{0};
  double sum_sq_{0.0};
  double mean_{0.0};
  double m2_{0.0};
  double max_abs_{kNaN};
  double max_abs_time_s_{kNaN};
};

bool Used(std::span<const std::uint8_t> use, std::size_t i) { return use.empty() || use[i] != 0; }

/// A signal made zero-mean, with undefined samples set to 0 and flagged in `defined` (1 or 0),
/// so the correlation sums run without branches and a missing sample contributes nothing.
struct CenteredSignal {
  std::vector<double> value;
  std::vector<double> defined;
};

CenteredSignal Center(std::span<const double> x, double mean) {
  CenteredSignal centered{std::vector<double>(x.size(), 0.0), std::vector<double>(x.size(), 0.0)};
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) continue;
    centered.value[i] = x[i] - mean;
    centered.defined[i] = 1.0;
  }
  return centered;
}

/// The normalised correlation of the pairs (a[i], b[i - lag]) where both are defined.
struct LagCorrelation {
  double correlation{kNaN};
  std::size_t pairs{0};
};

LagCorrelation CorrelateAtLag(const CenteredSignal& a, const CenteredSignal& b, std::ptrdiff_t lag) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(a.value.size());
  const std::ptrdiff_t begin = std::max<std::ptrdiff_t>(0, lag);
  const std::ptrdiff_t end = std::min(n, n + lag);
  double sum_ab = 0.0;
  double sum_aa = 0.0;
  double sum_bb = 0.0;
  double pairs = 0.0;
  for (std::ptrdiff_t i = begin; i < end; ++i) {
    const std::size_t ia = static_cast<std::size_t>(i);
    const std::size_t ib = static_cast<std::size_t>(i - lag);
    const double va = a.value[ia];
    const double vb = b.value[ib];
    sum_ab += va * vb;  // 0 unless both are defined
    sum_aa += va * va * b.defined[ib];
    sum_bb += vb * vb * a.defined[ia];
    pairs += a.defined[ia] * b.defined[ib];
  }
  LagCorrelation result;
  result.pairs = static_cast<std::size_t>(pairs);
  if (result.pairs >= kMinLagPairs && sum_aa > 0 && sum_bb > 0) {
    result.correlation = std::clamp(sum_ab / std::sqrt(sum_aa * sum_bb), -1.0, 1.0);
  }
  return result;
}

}  // namespace

ErrorStats CompareSeries(std::span<const double> a, std::span<const double> b, std::span<const double> t,
                         std::span<const std::uint8_t> use) {
  ZMPKIT_DEMAND(a.size() == b.size() && a.size() == t.size());
  ZMPKIT_DEMAND(use.empty() || use.size() == a.size());
  ErrorAccumulator accumulator;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!Used(use, i) || !std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
    accumulator.Add(a[i] - b[i], t[i]);
  }
  return accumulator.Finish();
}

ErrorStats CompareSeries2(std::span<const double> ax, std::span<const double> ay, std::span<const double> bx,
                          std::span<const double> by, std::span<const double> t, std::span<const std::uint8_t> use) {
  const std::size_t n = t.size();
  ZMPKIT_DEMAND(ax.size() == n && ay.size() == n && bx.size() == n && by.size() == n);
  ZMPKIT_DEMAND(use.empty() || use.size() == n);
  ErrorAccumulator accumulator;
  for (std::size_t i = 0; i < n; ++i) {
    if (!Used(use, i)) continue;
    const double dx = ax[i] - bx[i];
    const double dy = ay[i] - by[i];
    if (!std::isfinite(ax[i]) || !std::isfinite(ay[i]) || !std::isfinite(bx[i]) || !std::isfinite(by[i])) continue;
    accumulator.Add(std::sqrt(dx * dx + dy * dy), t[i]);
  }
  return accumulator.Finish();
}

LagEstimate EstimateLag(std::span<const double> a, std::span<const double> b, double dt, double max_lag_s) {
  ZMPKIT_DEMAND(a.size() == b.size());
  LagEstimate estimate;
  if (!(dt > 0) || !std::isfinite(dt) || !(max_lag_s > 0) || !std::isfinite(max_lag_s)) return estimate;

  // Means over the samples where both are defined. Welford's running mean stays exactly c for a
  // constant c, so a constant signal centres to exact zeros and is caught as zero variance.
  double mean_a = 0.0;
  double mean_b = 0.0;
  std::size_t both = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
    ++both;
    mean_a += (a[i] - mean_a) / static_cast<double>(both);
    mean_b += (b[i] - mean_b) / static_cast<double>(both);
  }
  estimate.samples = both;
  // The small addend keeps 0.05 s / 0.001 s at 50 lags when the quotient rounds to 49.999...
  const double lag_range = std::floor(max_lag_s / dt + 1e-9);
  const double longest_lag = a.empty() ? 0.0 : static_cast<double>(a.size() - 1);
  const std::ptrdiff_t max_lag = static_cast<std::ptrdiff_t>(std::min(lag_range, longest_lag));
  if (both == 0 || max_lag < 1) return estimate;

  const CenteredSignal centered_a = Center(a, mean_a);
  const CenteredSignal centered_b = Center(b, mean_b);
  std::vector<LagCorrelation> by_lag(static_cast<std::size_t>(2 * max_lag + 1));
  std::size_t best = by_lag.size();
  std::size_t largest_overlap = 0;
  for (std::size_t j = 0; j < by_lag.size(); ++j) {
    by_lag[j] = CorrelateAtLag(centered_a, centered_b, static_cast<std::ptrdiff_t>(j) - max_lag);
    largest_overlap = std::max(largest_overlap, by_lag[j].pairs);
    if (std::isnan(by_lag[j].correlation)) continue;
    if (best == by_lag.size() || by_lag[j].correlation > by_lag[best].correlation) best = j;
  }
  if (best == by_lag.size()) {
    estimate.samples = largest_overlap;
    return estimate;
  }
  estimate.correlation = by_lag[best].correlation;
  estimate.samples = by_lag[best].pairs;
  // A maximum on the edge of the range is no peak: the correlation may still rise beyond it.
  if (best == 0 || best + 1 == by_lag.size()) return estimate;
  const double before = by_lag[best - 1].correlation;
  const double peak = by_lag[best].correlation;
  const double after = by_lag[best + 1].correlation;
  if (std::isnan(before) || std::isnan(after)) return estimate;
  // The vertex of the parabola through the peak and its neighbours, within half a sample.
  const double curvature = before - 2.0 * peak + after;
  const double offset = curvature < 0 ? 0.5 * (before - after) / curvature : 0.0;
  const double lag_samples = static_cast<double>(static_cast<std::ptrdiff_t>(best) - max_lag) + offset;
  estimate.lag_s = lag_samples * dt;
  return estimate;
}

}  // namespace zmpkit
