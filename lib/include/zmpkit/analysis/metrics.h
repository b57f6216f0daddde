#pragma once
/// @file
/// How two series of one trial compare: error statistics (ZMP from motion against ZMP from the
/// force sensors, a filtered signal against the raw one) and the time lag between them.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace zmpkit {

/// Statistics of an error e = a - b over the samples used; NaN (and samples 0) when none is.
/// The standard deviation is the population one (divided by samples), so rms² = bias² + std².
struct ErrorStats {
  // `::std` because the member `std` hides the namespace inside the struct.
  ::std::size_t samples{0};                                        ///< samples used
  double rms{::std::numeric_limits<double>::quiet_NaN()};          ///< root mean square of e
  double max_abs{::std::numeric_limits<double>::quiet_NaN()};      ///< largest |e|
  double bias{::std::numeric_limits<double>::quiet_NaN()};         ///< mean of e
  double std{::std::numeric_limits<double>::quiet_NaN()};          ///< standard deviation of e
  double max_abs_time_s{::std::numeric_limits<double>::quiet_NaN()};  ///< t where |e| was largest (first such)
};

/// Error statistics of a - b over the samples where both are finite and, when `use` is not
/// empty, `use[i] != 0`. `a`, `b`, `t` (and a non-empty `use`) must have the same length.
/// The running sums (Welford's, for the mean and spread) are kept in four stripes, sample i in
/// stripe i mod 4, merged at the end (Chan et al.): the same statistics to rounding as one running
/// sum, with four updates in flight instead of one.
ErrorStats CompareSeries(std::span<const double> a, std::span<const double> b, std::span<const double> t,
                         std::span<const std::uint8_t> use = {});

/// Error statistics of the 2-D distance e = |(ax, ay) - (bx, by)| >= 0 over the samples where
/// all four are finite (and `use` is set): rms is the RMS of the Euclidean error, bias the mean
/// distance and std its spread. All spans must have the same length (`use` may be empty).
ErrorStats CompareSeries2(std::span<const double> ax, std::span<const double> ay, std::span<const double> bx,
                          std::span<const double> by, std::span<const double> t,
                          std::span<const std::uint8_t> use = {});

/// The error statistics of two planar series per axis and in the plane.
struct PlanarErrorStats {
  ErrorStats x;       ///< CompareSeries of the x components
  ErrorStats y;       ///< CompareSeries of the y components
  ErrorStats planar;  ///< CompareSeries2
};

/// PlanarErrorStats of (ax, ay) - (bx, by) over every sample (entry 0) and, in the same pass, over
/// each group of samples: entry g + 1 covers the samples with group[i] == g, for g < groups (a
/// sample of any other group value counts in entry 0 only). One pass instead of 1 + groups, each
/// sample updating one set of running sums (its group's, or those of the samples in no group),
/// which then merge into entry 0. The groups' numbers are those of CompareSeries and
/// CompareSeries2 with the matching masks, to the last bit; entry 0's are theirs over every
/// sample to rounding (its sums merge in another order), its counts and maximum exactly.
/// @pre ax, ay, bx, by, t and group of one length (ZMPKIT_DEMAND)
std::vector<PlanarErrorStats> ComparePlanarByGroup(std::span<const double> ax, std::span<const double> ay,
                                                   std::span<const double> bx, std::span<const double> by,
                                                   std::span<const double> t, std::span<const std::uint8_t> group,
                                                   std::size_t groups);

/// The time lag of one signal behind another, from their cross-correlation.
struct LagEstimate {
  double lag_s{std::numeric_limits<double>::quiet_NaN()};        ///< positive: a lags b, a(t) ≈ b(t - lag)
  double correlation{std::numeric_limits<double>::quiet_NaN()};  ///< normalised correlation at the peak, -1..1
  std::size_t samples{0};  ///< sample pairs at the peak (without a peak: the largest overlap of any lag)
};

/// Estimates the lag of `a` behind `b`, both sampled with the uniform step `dt` [s] on the same
/// time base. Both are made zero-mean over the samples where both are finite; for every lag of
/// k samples, |k| <= max_lag_s / dt, the correlation of the pairs (a[i], b[i - k]) that are both
/// finite is normalised by the norms of exactly those pairs (so gaps cost nothing but samples).
/// The largest correlation is refined by a parabola through it and its neighbours for
/// sub-sample resolution. O(samples x lags).
///
/// lag_s is NaN when the best lag lies on the edge of the searched range (the true lag may lie
/// beyond it), when a neighbour of it is undefined, or when no lag has at least 10 finite pairs
/// with non-zero variance; also for a non-positive or non-finite `dt` or `max_lag_s`, or when the
/// range holds less than one sample either side. An edge or a missing neighbour still reports
/// the best lag's correlation and pairs. `a` and `b` must have the same length.
LagEstimate EstimateLag(std::span<const double> a, std::span<const double> b, double dt, double max_lag_s);

/// EstimateLag of `a` against b shifted by `shift` samples, b(t − shift dt), without making the
/// shifted copy: the pairs (a[i], b[i − shift − k]) wherever both samples exist, their means over
/// the pairs of k = 0, and a lag_s that includes the shift. The fine step of a coarse-to-fine
/// search.
LagEstimate EstimateLagAround(std::span<const double> a, std::span<const double> b, std::ptrdiff_t shift, double dt,
                              double max_lag_s);

}  // namespace zmpkit
