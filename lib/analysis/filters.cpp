#include "zmpkit/analysis/filters.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include "analysis/vector_clones.h"
#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool Overlap(std::span<const double> a, std::span<const double> b) {
  if (a.empty() || b.empty()) return false;
  // std::less gives a total order even on pointers into different arrays, where < does not.
  const std::less<const double*> before;
  return before(a.data(), b.data() + b.size()) && before(b.data(), a.data() + a.size());
}

ZMPKIT_VECTOR_CLONES void FirstDerivative(std::span<const double> x, double dt, std::span<double> out) {
  const std::size_t n = x.size();
  for (std::size_t i = 1; i + 1 < n; ++i) out[i] = (x[i + 1] - x[i - 1]) / (2.0 * dt);
  out[0] = (-3.0 * x[0] + 4.0 * x[1] - x[2]) / (2.0 * dt);
  out[n - 1] = (3.0 * x[n - 1] - 4.0 * x[n - 2] + x[n - 3]) / (2.0 * dt);
}

ZMPKIT_VECTOR_CLONES void SecondDerivative(std::span<const double> x, double dt, std::span<double> out) {
  const std::size_t n = x.size();
  const double dt2 = dt * dt;
  for (std::size_t i = 1; i + 1 < n; ++i) out[i] = (x[i + 1] - 2.0 * x[i] + x[i - 1]) / dt2;
  if (n == 3) {
    out[0] = out[2] = out[1];  // three samples hold one parabola: its curvature is all there is
    return;
  }
  // The three-point stencil at an end is only first-order accurate there; four points make it
  // second order, like the central formula inside.
  out[0] = (2.0 * x[0] - 5.0 * x[1] + 4.0 * x[2] - x[3]) / dt2;
  out[n - 1] = (2.0 * x[n - 1] - 5.0 * x[n - 2] + 4.0 * x[n - 3] - x[n - 4]) / dt2;
}

}  // namespace

ZMPKIT_VECTOR_CLONES bool AllFinite(std::span<const double> x) {
  // v - v is 0 for a finite v and NaN for NaN or ±Inf, and a NaN stays in a sum. Eight sums side
  // by side, which the compiler vectorises (a test per sample does not): every filter call starts
  // with this check.
  constexpr std::size_t kWays = 8;
  double sums[kWays] = {};
  std::size_t i = 0;
  for (; i + kWays <= x.size(); i += kWays) {
    for (std::size_t w = 0; w < kWays; ++w) sums[w] += x[i + w] - x[i + w];
  }
  double total = 0.0;
  for (; i < x.size(); ++i) total += x[i] - x[i];
  for (const double sum : sums) total += sum;
  return total == 0.0;
}

std::vector<SampleInterval> FiniteRuns(std::span<const double> x) {
  // A series without masked samples, the usual case, is one run.
  if (AllFinite(x)) return x.empty() ? std::vector<SampleInterval>{} : std::vector<SampleInterval>{{0, x.size()}};
  std::vector<std::uint8_t> finite(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) finite[i] = std::isfinite(x[i]) ? 1 : 0;
  return RunsOf(finite);
}

void ApplyPerFiniteRun(std::span<const double> x, std::span<double> out, std::size_t min_run,
                       const std::function<void(std::span<const double>, std::span<double>)>& filter) {
  ZMPKIT_DEMAND(out.size() == x.size());
  ZMPKIT_DEMAND_MSG(!Overlap(x, out), "filters read neighbours of the sample they write");
  // NaN everywhere but the runs filtered, which the filter writes in full.
  std::size_t settled = 0;  // outputs before this one are written
  for (const SampleInterval& run : FiniteRuns(x)) {
    if (run.size() < min_run) continue;
    std::fill(out.begin() + static_cast<std::ptrdiff_t>(settled), out.begin() + static_cast<std::ptrdiff_t>(run.begin),
              kNaN);
    filter(x.subspan(run.begin, run.size()), out.subspan(run.begin, run.size()));
    settled = run.end;
  }
  std::fill(out.begin() + static_cast<std::ptrdiff_t>(settled), out.end(), kNaN);
}

void FiniteDifference(std::span<const double> x, double dt, int derivative, std::span<double> out) {
  ZMPKIT_DEMAND(std::isfinite(dt) && dt > 0.0);
  ZMPKIT_DEMAND(derivative >= 0 && derivative <= 2);
  switch (derivative) {
    case 0:
      ApplyPerFiniteRun(x, out, 1, [](std::span<const double> run, std::span<double> run_out) {
        std::copy(run.begin(), run.end(), run_out.begin());
      });
      return;
    case 1:
      ApplyPerFiniteRun(x, out, 3, [dt](std::span<const double> run, std::span<double> run_out) {
        FirstDerivative(run, dt, run_out);
      });
      return;
    default:
      ApplyPerFiniteRun(x, out, 3, [dt](std::span<const double> run, std::span<double> run_out) {
        SecondDerivative(run, dt, run_out);
      });
      return;
  }
}

}  // namespace zmpkit
