#pragma once
/// @file
/// Axis ticks at "nice" numbers (1, 2 or 5 × 10^k) and their labels.

#include <string>
#include <vector>

namespace zmpkit::render {

/// The ticks of one axis.
struct AxisTicks {
  std::vector<double> values;  ///< ascending, each inside [lo, hi]
  double step{0.0};            ///< spacing between ticks; 0 when there is at most one tick
};

/// Ticks at the multiples of a step of 1, 2 or 5 × 10^k that lie in [lo, hi]: never more than
/// max_count (8 by default; at least 2) when any step allows it, at least min(4, max_count) when a
/// step allows that too, and of those the count nearest six (the larger step on a tie). A
/// zero-width range gives its one value; a reversed or non-finite range gives no ticks.
AxisTicks NiceTicks(double lo, double hi, int max_count = 8);

/// One label per tick, all in one style: fixed-point with as many decimals as the step needs
/// ("0.0", "0.2", ... "1.0"), or, when the step is below 1e-4 or a tick reaches 1e6, a mantissa and
/// the exponent of the largest tick ("0", "0.5e9", "1.0e9"). A lone tick is written in its
/// shortest exact form ("2.5"). Never "-0".
std::vector<std::string> TickLabels(const AxisTicks& ticks);

}  // namespace zmpkit::render
