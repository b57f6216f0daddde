#include "render/ticks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace zmpkit::render {

namespace {

constexpr int kPreferredCount = 6;

// A step of mantissa × 10^exponent. Ticks are computed as index × mantissa scaled by a power of
// ten (divided for negative exponents), so 0.3 comes out as 0.3 and not 0.30000000000000004.
struct Step {
  int mantissa{1};
  int exponent{0};
  double Value() const { return Scaled(mantissa); }
  double Scaled(double multiple) const {
    return exponent >= 0 ? multiple * std::pow(10.0, exponent) : multiple / std::pow(10.0, -exponent);
  }
};

// The integer indices k with k × step in [lo, hi], with a tolerance of a billionth of a step so a
// bound that is itself a tick (1.0 = 5 × 0.2) is kept despite rounding.
bool IndexRange(double lo, double hi, const Step& step, double& first, double& last) {
  const double value = step.Value();
  if (!(value > 0.0) || !std::isfinite(value)) return false;
  first = std::ceil(lo / value - 1e-9);
  last = std::floor(hi / value + 1e-9);
  // Beyond 2^52 neighbouring ticks would no longer be distinct doubles.
  return std::isfinite(first) && std::isfinite(last) && std::abs(first) < 4e15 && std::abs(last) < 4e15;
}

int CountOf(double lo, double hi, const Step& step) {
  double first = 0.0, last = 0.0;
  if (!IndexRange(lo, hi, step, first, last)) return -1;
  const double count = last - first + 1.0;
  return count > 1e6 ? -1 : static_cast<int>(count);
}

int DecimalExponent(double value) { return static_cast<int>(std::floor(std::log10(std::abs(value)) + 1e-9)); }

}  // namespace

AxisTicks NiceTicks(double lo, double hi, int max_count) {
  AxisTicks ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return ticks;
  if (hi == lo) {
    ticks.values.push_back(lo == 0.0 ? 0.0 : lo);
    return ticks;
  }
  const double span = hi - lo;
  if (!std::isfinite(span)) return ticks;
  max_count = std::max(max_count, 2);
  const int min_count = std::min(4, max_count);

  // Candidates are ranked by: exceeding max_count (a hard limit unless nothing else exists), falling
  // short of min_count, distance from the preferred count, and then the larger step.
  const int preferred = std::min(kPreferredCount, max_count);
  const auto rank = [&](int count) {
    const int over = std::max(0, count - max_count);
    const int under = std::max(0, min_count - count);
    return std::array<int, 3>{over, under, std::abs(count - preferred)};
  };
  const int top = DecimalExponent(span);
  bool found = false;
  Step best;
  std::array<int, 3> best_rank{};
  for (int exponent = top - 2; exponent <= top + 1; ++exponent) {
    for (const int mantissa : {1, 2, 5}) {
      const Step step{mantissa, exponent};
      const int count = CountOf(lo, hi, step);
      if (count < 1) continue;
      // Steps are visited from small to large, so `<=` gives a tie to the larger step.
      if (!found || rank(count) <= best_rank) {
        found = true;
        best = step;
        best_rank = rank(count);
      }
    }
  }
  if (!found) return ticks;
  double first = 0.0, last = 0.0;
  IndexRange(lo, hi, best, first, last);
  for (double k = first; k <= last; k += 1.0) {
    double value = best.Scaled(k * best.mantissa);
    if (value == 0.0) value = 0.0;  // no negative zero
    ticks.values.push_back(value);
  }
  ticks.step = ticks.values.size() > 1 ? best.Value() : 0.0;
  return ticks;
}

std::vector<std::string> TickLabels(const AxisTicks& ticks) {
  std::vector<std::string> labels;
  labels.reserve(ticks.values.size());
  double largest = 0.0;
  for (const double value : ticks.values) largest = std::max(largest, std::abs(value));
  if (!(ticks.step > 0.0)) {  // a lone tick: no step to set the precision, so its shortest form
    for (const double value : ticks.values) labels.push_back(fmt::format("{}", value == 0.0 ? 0.0 : value));
    return labels;
  }
  const double step = ticks.step;
  const int step_exponent = DecimalExponent(step);
  const bool scientific = largest >= 1e6 || step < 1e-4;
  const int shared_exponent = largest > 0.0 ? DecimalExponent(largest) : 0;
  for (const double value : ticks.values) {
    const bool zero = std::abs(value) < step * 1e-6;
    if (!scientific) {
      const int decimals = std::max(0, -step_exponent);
      labels.push_back(fmt::format("{:.{}f}", zero ? 0.0 : value, decimals));
      continue;
    }
    if (zero) {
      labels.emplace_back("0");
      continue;
    }
    const int decimals = std::max(0, shared_exponent - step_exponent);
    const double mantissa = value / std::pow(10.0, shared_exponent);
    labels.push_back(fmt::format("{:.{}f}e{}", mantissa, decimals, shared_exponent));
  }
  return labels;
}

}  // namespace zmpkit::render
