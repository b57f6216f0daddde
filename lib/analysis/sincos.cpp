#include "analysis/sincos.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstddef>

#include "analysis/vector_clones.h"
#include "zmpkit/core/assert.h"

namespace zmpkit {
namespace {

// π/2 in three parts: the first two of 33 significant bits, so n · part is exact for |n| < 2^20,
// the third the rest rounded (Cody and Waite's reduction).
constexpr double kPiOver2A = 0x1.921fb54400000p+0;
constexpr double kPiOver2B = 0x1.0b4611a600000p-34;
constexpr double kPiOver2C = 0x1.3198a2e037073p-69;
constexpr double kTwoOverPi = 0.63661977236758134308;
constexpr double kLargest = 1e5;  // beyond it, n · kPiOver2A is no longer exact
// Adding and subtracting 1.5 · 2^52 rounds a double below 2^51 to the nearest integer (ties to even)
// in two additions that vectorise on any x86-64, which std::nearbyint does not without SSE4.1.
constexpr double kRoundMagic = 0x1.8p52;

// Taylor coefficients: (−1)^k / (2k+1)! for sin, (−1)^k / (2k)! for cos.
constexpr double kSin3 = -1.0 / 6.0, kSin5 = 1.0 / 120.0, kSin7 = -1.0 / 5040.0, kSin9 = 1.0 / 362880.0,
                 kSin11 = -1.0 / 39916800.0, kSin13 = 1.0 / 6227020800.0, kSin15 = -1.0 / 1307674368000.0;
constexpr double kCos4 = 1.0 / 24.0, kCos6 = -1.0 / 720.0, kCos8 = 1.0 / 40320.0, kCos10 = -1.0 / 3628800.0,
                 kCos12 = 1.0 / 479001600.0, kCos14 = -1.0 / 87178291200.0, kCos16 = 1.0 / 20922789888000.0;

// Four angles at once in Double4 lanes (vector_clones.h: one AVX2 register in the AVX2 copy): the
// vectoriser would not take this loop (it sees the selects as branches). Every lane does the same
// operations; the quadrant's choices are lane selects.
// Inlined into SinCosLoop's copies, so its vectors are AVX2's in the AVX2 copy.
inline __attribute__((always_inline)) void SinCos4(const double* x, double* s, double* c) {
  Double4 v;
  Load4(v, x);
  const Double4 n_quarter = (v * kTwoOverPi + kRoundMagic) - kRoundMagic;
  const Double4 r = ((v - n_quarter * kPiOver2A) - n_quarter * kPiOver2B) - n_quarter * kPiOver2C;
  const Double4 w = r * r;
  const Double4 sin_poly =
      r + r * w * (kSin3 + w * (kSin5 + w * (kSin7 + w * (kSin9 + w * (kSin11 + w * (kSin13 + w * kSin15))))));
  const Double4 sin_r = w == 0.0 ? r : sin_poly;  // keeps the sign of r = ±0 (−0 + 0 would be +0)
  const Double4 cos_r =
      1.0 - 0.5 * w + w * w * (kCos4 + w * (kCos6 + w * (kCos8 + w * (kCos10 + w * (kCos12 + w * (kCos14 + w * kCos16))))));
  // The quadrant n mod 4 and its halves by the same rounding: floor(m / k) for an integer m is
  // round((m − (k − 1) / 2) / k), whose fraction is never a tie. Odd quadrants swap sin and cos;
  // 2-3 (half) negate the sine, 1-2 (odd xor half) the cosine.
  const Double4 quadrant = n_quarter - 4.0 * ((0.25 * (n_quarter - 1.5) + kRoundMagic) - kRoundMagic);
  const Double4 half = (0.5 * (quadrant - 0.5) + kRoundMagic) - kRoundMagic;
  const Double4 odd = quadrant - 2.0 * half;
  const Double4 cos_negated = odd + half - 2.0 * odd * half;
  const Double4 sin_x = odd != 0.0 ? cos_r : sin_r, cos_x = odd != 0.0 ? sin_r : cos_r;
  const Double4 sin_out = half != 0.0 ? -sin_x : sin_x;  // selects, not products: sin(−0) stays −0
  const Double4 cos_out = cos_negated != 0.0 ? -cos_x : cos_x;
  std::memcpy(s, &sin_out, sizeof sin_out);
  std::memcpy(c, &cos_out, sizeof cos_out);
}

ZMPKIT_VECTOR_CLONES void SinCosLoop(const double* x, double* s, double* c, std::size_t n) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) SinCos4(x + i, s + i, c + i);
  if (i < n) {  // the last one to three, through a padded copy
    double x4[4] = {0.0, 0.0, 0.0, 0.0}, s4[4], c4[4];
    std::copy(x + i, x + n, x4);
    SinCos4(x4, s4, c4);
    std::copy(s4, s4 + (n - i), s + i);
    std::copy(c4, c4 + (n - i), c + i);
  }
}

}  // namespace

void SinCos(std::span<const double> x, std::span<double> s, std::span<double> c) {
  ZMPKIT_DEMAND(s.size() == x.size() && c.size() == x.size());
  SinCosLoop(x.data(), s.data(), c.data(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::abs(x[i]) > kLargest) {  // rare: the exact library values (NaN stays NaN from the loop)
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
  }
}

}  // namespace zmpkit
