#include "zmpkit/analysis/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <span>
#include <vector>

#include "analysis/vector_clones.h"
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

  ErrorStats Finish() const { return FinishStats(samples_, sum_sq_, mean_, m2_, max_abs_, max_abs_time_s_); }

  /// The statistics from the running sums (shared with the lanes of ErrorLanes).
  static ErrorStats FinishStats(std::size_t samples, double sum_sq, double mean, double m2, double max_abs,
                                double max_abs_time_s) {
    ErrorStats stats;
    stats.samples = samples;
    if (samples == 0) return stats;
    const double n = static_cast<double>(samples);
    stats.rms = std::sqrt(sum_sq / n);
    stats.max_abs = max_abs;
    stats.bias = mean;
    stats.std = std::sqrt(std::max(0.0, m2 / n));
    stats.max_abs_time_s = max_abs_time_s;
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

/// Three ErrorAccumulators side by side, one per vector lane (x, y and planar; the fourth lane is
/// idle): lane l makes exactly the operations ErrorAccumulator::Add would make on its own errors,
/// the samples a lane does not use leaving it as it was. One vector division serves the three
/// running means (the divisions, not the adds, bound the scalar update). Stored as plain arrays
/// and loaded into vectors by AddToLanes: a std::vector of vectors need not be 32-byte aligned.
struct ErrorLanes {
  double count[4] = {}, sum_sq[4] = {}, mean[4] = {}, m2[4] = {};
  double max_abs[4] = {kNaN, kNaN, kNaN, kNaN}, max_abs_time_s[4] = {kNaN, kNaN, kNaN, kNaN};

  ErrorStats Finish(std::size_t lane) const {
    return ErrorAccumulator::FinishStats(static_cast<std::size_t>(count[lane]), sum_sq[lane], mean[lane], m2[lane],
                                         max_abs[lane], max_abs_time_s[lane]);
  }
};

// ErrorAccumulator::Add on the lanes where `use` is set. Vectors go by reference (never by value:
// the ABI of a vector argument differs between the AVX2 and the baseline copies of the caller).
inline void AddToLanes(ErrorLanes& lanes, const Double4& error, const Mask4& use, double t) {
  Double4 old_count, old_sum_sq, old_mean, old_m2, old_max_abs, old_time;
  Load4(old_count, lanes.count);
  Load4(old_sum_sq, lanes.sum_sq);
  Load4(old_mean, lanes.mean);
  Load4(old_m2, lanes.m2);
  Load4(old_max_abs, lanes.max_abs);
  Load4(old_time, lanes.max_abs_time_s);
  const Double4 one = {1.0, 1.0, 1.0, 1.0};
  const Double4 count = use ? old_count + one : old_count;
  const Double4 sum_sq = old_sum_sq + error * error;
  const Double4 delta = error - old_mean;
  const Double4 mean = old_mean + delta / count;
  const Double4 m2 = old_m2 + delta * (error - mean);
  const Mask4 magnitude_bits = (Mask4)error & Mask4{~(1LL << 63), ~(1LL << 63), ~(1LL << 63), ~(1LL << 63)};
  const Double4 abs_error = (Double4)magnitude_bits;  // |error| (std::abs clears the sign bit)
  const Mask4 first = count == one;
  const Mask4 larger = abs_error > old_max_abs;
  const Mask4 new_max = use & (first | larger);
  const Double4 time = {t, t, t, t};
  const Double4 new_sum_sq = use ? sum_sq : old_sum_sq;
  const Double4 new_mean = use ? mean : old_mean;
  const Double4 new_m2 = use ? m2 : old_m2;
  const Double4 new_max_abs = new_max ? abs_error : old_max_abs;
  const Double4 new_time = new_max ? time : old_time;
  std::memcpy(lanes.count, &count, sizeof count);
  std::memcpy(lanes.sum_sq, &new_sum_sq, sizeof new_sum_sq);
  std::memcpy(lanes.mean, &new_mean, sizeof new_mean);
  std::memcpy(lanes.m2, &new_m2, sizeof new_m2);
  std::memcpy(lanes.max_abs, &new_max_abs, sizeof new_max_abs);
  std::memcpy(lanes.max_abs_time_s, &new_time, sizeof new_time);
}

bool Used(std::span<const std::uint8_t> use, std::size_t i) { return use.empty() || use[i] != 0; }

/// 1.0 / k for k = 0 .. count (entry 0 is unused), kept per thread between calls: the lag search's
/// running means take one per sample, and a division costs as much as the rest of the step.
std::span<const double> Reciprocals(std::size_t count) {
  thread_local std::vector<double> table;
  while (table.size() <= count) table.push_back(1.0 / static_cast<double>(table.size()));
  return {table.data(), count + 1};
}

/// The normalised correlation of the pairs (a[i], b[i - lag]) where both are defined.
struct LagCorrelation {
  double correlation{kNaN};
  std::size_t pairs{0};
};

/// A signal made zero-mean for the correlation sums, with `pad` zeros on either side: `value` is
/// x − mean where x is finite and 0 elsewhere (and outside x), `defined` 1 or 0, so the sums run
/// without branches and a missing sample contributes nothing. Kept per thread between calls, so
/// the searches of a long trial fault in its pages once.
struct CentredSignal {
  std::vector<double> value, defined;
  std::size_t pad{0};

  void Assign(std::span<const double> x, double mean, std::size_t padding) {
    pad = padding;
    // Grown, never shrunk: the coarse and the fine searches take turns, and a vector grown again
    // would zero what the loop below overwrites.
    const std::size_t size = x.size() + 2 * pad;
    if (value.size() < size) {
      value.resize(size);
      defined.resize(size);
    }
    for (std::vector<double>* v : {&value, &defined}) {
      std::fill_n(v->begin(), pad, 0.0);
      std::fill_n(v->begin() + static_cast<std::ptrdiff_t>(pad + x.size()), pad, 0.0);
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      const bool known = std::isfinite(x[i]);
      value[pad + i] = known ? x[i] - mean : 0.0;
      defined[pad + i] = known ? 1.0 : 0.0;
    }
  }
};

/// The correlation of the pairs (a[i], b[i - shift - lag]) for every lag -max_lag..max_lag (entry
/// max_lag + lag). Eight lags per pass over a: each lag's sums are a chain of dependent adds, and
/// side by side, in registers, they overlap (and vectorise) instead of waiting on each other;
/// eight is the ±3 samples of the fine search in one pass. For one sample of a, the eight lags'
/// partners are eight neighbouring samples of b, read from b centred once (CentredSignal); each
/// lag's sums add their terms in the order of a's samples.
ZMPKIT_VECTOR_CLONES std::vector<LagCorrelation> CorrelateAtLags(std::span<const double> a, double mean_a,
                                                                 std::span<const double> b, double mean_b,
                                                                 std::ptrdiff_t shift, std::size_t max_lag) {
  const std::size_t n = a.size();
  const std::size_t lags = 2 * max_lag + 1;
  constexpr std::size_t kGroup = 8;
  std::vector<double> sum_ab(lags, 0.0), sum_aa(lags, 0.0), sum_bb(lags, 0.0), pairs(lags, 0.0);
  const auto top = static_cast<std::ptrdiff_t>(max_lag);
  // Partners run from b[-shift - (lags - 1 + kGroup - 1 - top)] to b[n - 1 - shift + top]: the
  // padding covers both ends (a partner outside b is a missing sample).
  thread_local CentredSignal centred_b;
  const std::size_t pad = static_cast<std::size_t>(std::abs(shift)) + max_lag + 2 * kGroup;
  centred_b.Assign(b, mean_b, pad);
  const double* const b_value = centred_b.value.data() + pad;
  const double* const b_defined = centred_b.defined.data() + pad;
  for (std::size_t first = 0; first < lags; first += kGroup) {
    // Lane g of the *0 vectors holds lag `highest` − g, of the *1 vectors `highest` − 4 − g: the
    // partners b[i − shift − lag] then run forward through b.
    const std::ptrdiff_t highest = static_cast<std::ptrdiff_t>(first + kGroup - 1) - top;
    Double4 ab0{}, ab1{}, aa0{}, aa1{}, bb0{}, bb1{}, both0{}, both1{};
    for (std::size_t i = 0; i < n; ++i) {
      const bool known = std::isfinite(a[i]);
      const double value = known ? a[i] - mean_a : 0.0;
      const double defined = known ? 1.0 : 0.0;
      const Double4 va = {value, value, value, value};
      const Double4 va_square = va * va;
      const Double4 a_defined = {defined, defined, defined, defined};
      const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(i) - shift - highest;
      Double4 vb0, vb1, b_known0, b_known1;
      Load4(vb0, b_value + at);
      Load4(vb1, b_value + at + 4);
      Load4(b_known0, b_defined + at);
      Load4(b_known1, b_defined + at + 4);
      ab0 += va * vb0;  // 0 unless both are defined
      ab1 += va * vb1;
      aa0 += va_square * b_known0;
      aa1 += va_square * b_known1;
      bb0 += (vb0 * vb0) * a_defined;
      bb1 += (vb1 * vb1) * a_defined;
      both0 += a_defined * b_known0;
      both1 += a_defined * b_known1;
    }
    for (std::size_t g = 0; g < kGroup; ++g) {
      // Lane g counted from the highest lag of the group down.
      const std::ptrdiff_t lag = highest - static_cast<std::ptrdiff_t>(g);
      const std::ptrdiff_t j = lag + top;
      if (j < 0 || j >= static_cast<std::ptrdiff_t>(lags)) continue;
      const std::size_t lane = g % 4;
      const bool low = g < 4;
      const auto J = static_cast<std::size_t>(j);
      sum_ab[J] = low ? ab0[lane] : ab1[lane];
      sum_aa[J] = low ? aa0[lane] : aa1[lane];
      sum_bb[J] = low ? bb0[lane] : bb1[lane];
      pairs[J] = low ? both0[lane] : both1[lane];
    }
  }
  std::vector<LagCorrelation> by_lag(lags);
  for (std::size_t j = 0; j < lags; ++j) {
    by_lag[j].pairs = static_cast<std::size_t>(pairs[j]);
    if (by_lag[j].pairs >= kMinLagPairs && sum_aa[j] > 0 && sum_bb[j] > 0) {
      by_lag[j].correlation = std::clamp(sum_ab[j] / std::sqrt(sum_aa[j] * sum_bb[j]), -1.0, 1.0);
    }
  }
  return by_lag;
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

ZMPKIT_VECTOR_CLONES std::vector<PlanarErrorStats> ComparePlanarByGroup(
    std::span<const double> ax, std::span<const double> ay, std::span<const double> bx, std::span<const double> by,
    std::span<const double> t, std::span<const std::uint8_t> group, std::size_t groups) {
  const std::size_t n = t.size();
  ZMPKIT_DEMAND(ax.size() == n && ay.size() == n && bx.size() == n && by.size() == n && group.size() == n);
  std::vector<ErrorLanes> lanes(groups + 1);  // lanes x, y, planar of every sample, then of each group
  for (std::size_t i = 0; i < n; ++i) {
    const bool x_known = std::isfinite(ax[i]) && std::isfinite(bx[i]);
    const bool y_known = std::isfinite(ay[i]) && std::isfinite(by[i]);
    const double dx = ax[i] - bx[i];
    const double dy = ay[i] - by[i];
    // The distance only where both are known: elsewhere its lane is not used.
    const double distance = x_known && y_known ? std::sqrt(dx * dx + dy * dy) : 0.0;
    const Double4 error = {dx, dy, distance, 0.0};
    const Mask4 use = {x_known ? -1LL : 0LL, y_known ? -1LL : 0LL, x_known && y_known ? -1LL : 0LL, 0LL};
    AddToLanes(lanes[0], error, use, t[i]);
    if (group[i] < groups) AddToLanes(lanes[group[i] + 1u], error, use, t[i]);
  }
  std::vector<PlanarErrorStats> stats;
  stats.reserve(lanes.size());
  for (const ErrorLanes& l : lanes) stats.push_back({l.Finish(0), l.Finish(1), l.Finish(2)});
  return stats;
}

LagEstimate EstimateLag(std::span<const double> a, std::span<const double> b, double dt, double max_lag_s) {
  return EstimateLagAround(a, b, 0, dt, max_lag_s);
}

LagEstimate EstimateLagAround(std::span<const double> a, std::span<const double> b, std::ptrdiff_t shift, double dt,
                              double max_lag_s) {
  ZMPKIT_DEMAND(a.size() == b.size());
  LagEstimate estimate;
  if (!(dt > 0) || !std::isfinite(dt) || !(max_lag_s > 0) || !std::isfinite(max_lag_s)) return estimate;

  // Means over the samples where both are defined. Welford's running mean stays exactly c for a
  // constant c, so a constant signal centres to exact zeros and is caught as zero variance. Its
  // step is multiplied by 1/count rather than divided by count: the reciprocal does not wait for
  // the mean, so the division leaves the chain of dependent operations (constants stay exact:
  // the first step is c·1, every later one 0).
  double mean_a = 0.0;
  double mean_b = 0.0;
  std::size_t both = 0;
  const std::span<const double> reciprocal = Reciprocals(a.size());
  // The pairs (a[i], b[i − shift]) with both inside.
  const auto n = static_cast<std::ptrdiff_t>(a.size());
  for (std::ptrdiff_t i = std::max<std::ptrdiff_t>(0, shift); i < std::min(n, n + shift); ++i) {
    const double x = a[static_cast<std::size_t>(i)], y = b[static_cast<std::size_t>(i - shift)];
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    ++both;
    const double weight = reciprocal[both];  // 1.0 / both, the same double
    mean_a += (x - mean_a) * weight;
    mean_b += (y - mean_b) * weight;
  }
  estimate.samples = both;
  // The small addend keeps 0.05 s / 0.001 s at 50 lags when the quotient rounds to 49.999...
  const double lag_range = std::floor(max_lag_s / dt + 1e-9);
  const double longest_lag = a.empty() ? 0.0 : static_cast<double>(a.size() - 1);
  const std::ptrdiff_t max_lag = static_cast<std::ptrdiff_t>(std::min(lag_range, longest_lag));
  if (both == 0 || max_lag < 1) return estimate;

  const std::vector<LagCorrelation> by_lag =
      CorrelateAtLags(a, mean_a, b, mean_b, shift, static_cast<std::size_t>(max_lag));
  std::size_t best = by_lag.size();
  std::size_t largest_overlap = 0;
  for (std::size_t j = 0; j < by_lag.size(); ++j) {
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
  estimate.lag_s = lag_samples * dt + static_cast<double>(shift) * dt;
  return estimate;
}

}  // namespace zmpkit
