#pragma once
// lib/analysis only. The build targets baseline x86-64 (SSE2: two doubles per vector register).
// The hot loops that the compiler vectorises across independent samples or rows are also compiled
// for AVX2 (four doubles) and for x86-64-v4 (AVX-512: the same four-double vectors, with 32 vector
// registers instead of 16, which the kinematics' passes fill), and the loader picks the best copy
// the CPU has. Each vector lane does the same IEEE operations in the same order in every copy: the
// AVX2 copy has no fused multiply-add, and lib/analysis' numeric files are built with
// -ffp-contract=off so that the AVX-512 copy, which has one, does not contract either
// (lib/analysis/CMakeLists.txt); so all copies give the same results to the bit. GCC only: Clang
// (14) does not clone function templates, and builds the baseline copy alone.

#include <cstddef>
#include <cstring>
#include <limits>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(ZMPKIT_NO_VECTOR_CLONES)
#define ZMPKIT_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define ZMPKIT_VECTOR_CLONES
#endif

namespace zmpkit {

/// Four doubles in one vector (the vector extension GCC and Clang share): one AVX2 register in a
/// ZMPKIT_VECTOR_CLONES function's AVX2 copy, two SSE2 registers in its baseline copy. For the
/// loops that hold several vectors of sums in registers, which the vectoriser does not do (and
/// Eigen's fixed arrays cannot: it picks its packet size when a file is compiled, so inside an
/// AVX2 copy they stay two wide). Load and store with std::memcpy (unaligned); never return one
/// from a helper, whose ABI would differ between the copies.
using Double4 = double __attribute__((vector_size(32)));

// The helpers below are inlined into each clone of their caller, so they run in its vector width.
#define ZMPKIT_LANES_INLINE inline __attribute__((always_inline))

/// All ones or all zeros per lane: what comparing two Double4 gives, and what `mask ? a : b` takes.
using Mask4 = long long __attribute__((vector_size(32)));

/// v = p[0..3], unaligned.
ZMPKIT_LANES_INLINE void Load4(Double4& v, const double* p) { std::memcpy(&v, p, sizeof v); }

/// The `count` (1..4) values from p on, the lanes past them NaN: the last, short block of a series.
ZMPKIT_LANES_INLINE void LoadLanes(Double4& v, const double* p, std::size_t count) {
  if (count == 4) {
    Load4(v, p);
    return;
  }
  for (std::size_t l = 0; l < 4; ++l) v[l] = l < count ? p[l] : std::numeric_limits<double>::quiet_NaN();
}

/// Every `stride`-th value from p on (one component of a sample-major matrix), as LoadLanes.
ZMPKIT_LANES_INLINE void LoadStridedLanes(Double4& v, const double* p, std::size_t stride, std::size_t count) {
  if (count == 4) {
    v = Double4{p[0], p[stride], p[2 * stride], p[3 * stride]};
    return;
  }
  for (std::size_t l = 0; l < 4; ++l) v[l] = l < count ? p[l * stride] : std::numeric_limits<double>::quiet_NaN();
}

/// p[0 .. count) = the first `count` lanes of v.
ZMPKIT_LANES_INLINE void StoreLanes(const Double4& v, double* p, std::size_t count) {
  if (count == 4) {
    std::memcpy(p, &v, sizeof v);  // one vector store (a copy of variable length is a call)
    return;
  }
  for (std::size_t l = 0; l < count; ++l) p[l] = v[l];
}

/// How far ahead of the values in hand PrefetchAhead asks for a row: 32 doubles, four cache lines
/// (eight iterations of a loop taking four samples at a time).
inline constexpr std::size_t kPrefetchValues = 32;

/// A hint to bring the row's values kPrefetchValues past p into the cache (one cache line): for the
/// loops that walk more rows side by side than the hardware prefetcher follows, each row a stream
/// of its own. A hint past the end of a row is harmless (a prefetch never faults).
ZMPKIT_LANES_INLINE void PrefetchAhead(const double* p) { __builtin_prefetch(p + kPrefetchValues); }

/// The same hint for the `count` values from p on, a cache line (8 doubles) at a time: the next
/// block of a row while a loop copies this one.
inline void PrefetchRange(const double* p, std::size_t count) {
  for (std::size_t i = 0; i < count; i += 8) __builtin_prefetch(p + i);
}

/// known &= the lanes of v that hold a finite value (x − x is NaN for NaN and ±∞): what stays known
/// once v takes part.
ZMPKIT_LANES_INLINE void AndFinite(Mask4& known, const Double4& v) {
  known &= (v - v) == Double4{0.0, 0.0, 0.0, 0.0};
}

}  // namespace zmpkit
