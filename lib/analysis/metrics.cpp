#include "zmpkit/analysis/metrics.h"

#include <algorithm>
#include <array>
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

/// The mean of two disjoint sets of samples from theirs: m1 + (m2 − m1) n2 / (n1 + n2), which keeps
/// a constant exact (m2 − m1 is then 0). @pre n1 + n2 > 0
double MergedMean(double mean, double count, double other_mean, double other_count) {
  return mean + (other_mean - mean) * (other_count / (count + other_count));
}

/// Running error statistics of one set of samples: Welford's update keeps the standard deviation
/// accurate when the bias is much larger than the spread (an offset between two ZMPs of a few
/// centimetres).
struct RunningError {
  double count{0.0};
  double sum_sq{0.0};
  double mean{0.0};
  double m2{0.0};
  double max_abs{kNaN};
  double max_abs_time_s{kNaN};

  void Add(double error, double t) {
    count += 1.0;
    sum_sq += error * error;
    const double delta = error - mean;
    mean += delta / count;
    m2 += delta * (error - mean);
    const double abs_error = std::abs(error);
    if (count == 1.0 || abs_error > max_abs) {
      max_abs = abs_error;
      max_abs_time_s = t;
    }
  }

  /// Adds the statistics of other samples (Chan, Golub and LeVeque's pairwise update): the mean
  /// moves by its share of the difference of the means, which keeps a constant exact. The larger
  /// maximum wins, the earlier one on a tie (as one pass over the samples in time order would).
  void Merge(const RunningError& other) {
    if (other.count == 0.0) return;
    if (count == 0.0) {
      *this = other;
      return;
    }
    const double total = count + other.count;
    const double delta = other.mean - mean;
    sum_sq += other.sum_sq;
    mean = MergedMean(mean, count, other.mean, other.count);
    m2 += other.m2 + delta * delta * (count * other.count / total);
    if (other.max_abs > max_abs || (other.max_abs == max_abs && other.max_abs_time_s < max_abs_time_s)) {
      max_abs = other.max_abs;
      max_abs_time_s = other.max_abs_time_s;
    }
    count = total;
  }

  ErrorStats Finish() const {
    ErrorStats stats;
    stats.samples = static_cast<std::size_t>(count);
    if (stats.samples == 0) return stats;
    stats.rms = std::sqrt(sum_sq / count);
    stats.max_abs = max_abs;
    stats.bias = mean;
    stats.std = std::sqrt(std::max(0.0, m2 / count));
    stats.max_abs_time_s = max_abs_time_s;
    return stats;
  }
};

/// How many running statistics one comparison keeps: sample i goes into stripe i mod kStripes, and
/// the stripes merge at the end (MergeStripes). Each update waits on the last one of its own
/// stripe only (a division in Welford's chain), so the stripes' updates overlap instead of
/// waiting on each other. Every form below stripes by the sample's index, so a masked comparison
/// and the same samples in a group give the same bits.
constexpr std::size_t kStripes = 4;

/// The stripes merged in one fixed order: (0 + 1) + (2 + 3).
RunningError MergeStripes(std::span<const RunningError, kStripes> stripes) {
  RunningError low = stripes[0], high = stripes[2];
  low.Merge(stripes[1]);
  high.Merge(stripes[3]);
  low.Merge(high);
  return low;
}

/// Striped RunningErrors of one series of errors.
class ErrorAccumulator {
 public:
  /// The error of sample `index`.
  void Add(std::size_t index, double error, double t) { stripes_[index % kStripes].Add(error, t); }
  ErrorStats Finish() const { return MergeStripes(stripes_).Finish(); }

 private:
  std::array<RunningError, kStripes> stripes_{};
};

/// Three RunningErrors side by side, one per vector lane (x, y and planar; the fourth lane is
/// idle): lane l makes exactly the operations RunningError::Add would make on its own errors, the
/// samples a lane does not use leaving it as it was. One vector division serves the three running
/// means. Stored as plain arrays and loaded into vectors by AddToLanes: a std::vector of vectors
/// need not be 32-byte aligned.
struct ErrorLanes {
  double count[4] = {}, sum_sq[4] = {}, mean[4] = {}, m2[4] = {};
  double max_abs[4] = {kNaN, kNaN, kNaN, kNaN}, max_abs_time_s[4] = {kNaN, kNaN, kNaN, kNaN};

  RunningError Lane(std::size_t lane) const {
    return {count[lane], sum_sq[lane], mean[lane], m2[lane], max_abs[lane], max_abs_time_s[lane]};
  }
};

// RunningError::Add on the lanes where `use` is set. Vectors go by reference (never by value:
// the ABI of a vector argument differs between the AVX2 and the baseline copies of the caller).
ZMPKIT_LANES_INLINE void AddToLanes(ErrorLanes& lanes, const Double4& error, const Mask4& use, double t) {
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

/// Running means over the pairs (a[i], b[i − shift]) where both are finite.
struct PairMeans {
  double mean_a{0.0};
  double mean_b{0.0};
  std::size_t pairs{0};
};

/// Two running means of disjoint samples as one (MergedMean).
ZMPKIT_LANES_INLINE void MergeMeans(PairMeans& into, const PairMeans& other) {
  if (other.pairs == 0) return;
  if (into.pairs == 0) {
    into = other;
    return;
  }
  const auto n = static_cast<double>(into.pairs), other_n = static_cast<double>(other.pairs);
  into.mean_a = MergedMean(into.mean_a, n, other.mean_a, other_n);
  into.mean_b = MergedMean(into.mean_b, n, other.mean_b, other_n);
  into.pairs += other.pairs;
}

/// The means of the pairs (a[i], b[i − shift]) with both inside and finite, i in [first, end).
/// Welford's running mean, which stays exactly c for a constant c (so a constant signal centres
/// to exact zeros and is caught as zero variance), in four lanes that take every fourth pair: a
/// lane's step waits on its own last step only, so the four run side by side instead of one
/// after another; the lanes then merge (MergeMeans, exact for a constant too).
ZMPKIT_VECTOR_CLONES PairMeans MeansOfPairs(std::span<const double> a, std::span<const double> b, std::ptrdiff_t shift,
                                           std::ptrdiff_t first, std::ptrdiff_t end) {
  const Double4 one = {1.0, 1.0, 1.0, 1.0};
  Double4 mean_a = {0.0, 0.0, 0.0, 0.0}, mean_b = mean_a, count = mean_a;
  for (std::ptrdiff_t i = first; i < end; i += 4) {
    const auto lanes = static_cast<std::size_t>(std::min<std::ptrdiff_t>(4, end - i));
    Double4 x, y;
    LoadLanes(x, a.data() + i, lanes);
    LoadLanes(y, b.data() + (i - shift), lanes);
    Mask4 known = {-1, -1, -1, -1};
    AndFinite(known, x);
    AndFinite(known, y);
    count = known ? count + one : count;
    const Double4 weight = one / count;  // off the means' chain; inf where a lane has no pair yet (unused)
    mean_a = known ? mean_a + (x - mean_a) * weight : mean_a;
    mean_b = known ? mean_b + (y - mean_b) * weight : mean_b;
  }
  PairMeans lane[4];
  for (std::size_t l = 0; l < 4; ++l) lane[l] = {mean_a[l], mean_b[l], static_cast<std::size_t>(count[l])};
  MergeMeans(lane[0], lane[1]);
  MergeMeans(lane[2], lane[3]);
  MergeMeans(lane[0], lane[2]);
  return lane[0];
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
    accumulator.Add(i, a[i] - b[i], t[i]);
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
    accumulator.Add(i, std::sqrt(dx * dx + dy * dy), t[i]);
  }
  return accumulator.Finish();
}

ZMPKIT_VECTOR_CLONES std::vector<PlanarErrorStats> ComparePlanarByGroup(
    std::span<const double> ax, std::span<const double> ay, std::span<const double> bx, std::span<const double> by,
    std::span<const double> t, std::span<const std::uint8_t> group, std::size_t groups) {
  const std::size_t n = t.size();
  ZMPKIT_DEMAND(ax.size() == n && ay.size() == n && bx.size() == n && by.size() == n && group.size() == n);
  // Lanes x, y, planar of the samples in no group, then of each group, kStripes each: entry e's
  // stripe s at [kStripes e + s]. A sample goes to one entry (one division per sample: the divider
  // bounds this loop, and it also takes the square roots); "all" is their merge.
  std::vector<ErrorLanes> lanes(kStripes * (groups + 1));
  for (std::size_t i = 0; i < n; ++i) {
    const bool x_known = std::isfinite(ax[i]) && std::isfinite(bx[i]);
    const bool y_known = std::isfinite(ay[i]) && std::isfinite(by[i]);
    const double dx = ax[i] - bx[i];
    const double dy = ay[i] - by[i];
    // The distance only where both are known: elsewhere its lane is not used.
    const double distance = x_known && y_known ? std::sqrt(dx * dx + dy * dy) : 0.0;
    const Double4 error = {dx, dy, distance, 0.0};
    const Mask4 use = {x_known ? -1LL : 0LL, y_known ? -1LL : 0LL, x_known && y_known ? -1LL : 0LL, 0LL};
    const std::size_t entry = group[i] < groups ? group[i] + 1u : 0u;
    AddToLanes(lanes[kStripes * entry + i % kStripes], error, use, t[i]);
  }
  // Per entry and lane, its stripes merged; "all" then merges the entries in order.
  std::vector<std::array<RunningError, 3>> merged(groups + 1);
  for (std::size_t e = 0; e <= groups; ++e) {
    for (std::size_t lane = 0; lane < 3; ++lane) {
      std::array<RunningError, kStripes> stripes;
      for (std::size_t s = 0; s < kStripes; ++s) stripes[s] = lanes[kStripes * e + s].Lane(lane);
      merged[e][lane] = MergeStripes(stripes);
    }
  }
  std::vector<PlanarErrorStats> stats(groups + 1);
  std::array<RunningError, 3> all = merged[0];
  for (std::size_t e = 1; e <= groups; ++e) {
    for (std::size_t lane = 0; lane < 3; ++lane) all[lane].Merge(merged[e][lane]);
    stats[e] = {merged[e][0].Finish(), merged[e][1].Finish(), merged[e][2].Finish()};
  }
  stats[0] = {all[0].Finish(), all[1].Finish(), all[2].Finish()};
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

  // Means over the pairs (a[i], b[i − shift]) with both inside and defined.
  const auto n = static_cast<std::ptrdiff_t>(a.size());
  const PairMeans means = MeansOfPairs(a, b, shift, std::max<std::ptrdiff_t>(0, shift), std::min(n, n + shift));
  const double mean_a = means.mean_a, mean_b = means.mean_b;
  const std::size_t both = means.pairs;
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
