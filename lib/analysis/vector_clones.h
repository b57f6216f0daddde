#pragma once
// lib/analysis only. The build targets baseline x86-64 (SSE2: two doubles per vector register).
// The hot loops that the compiler vectorises across independent samples or rows are also compiled
// for AVX2 (four doubles), and the loader picks that copy where the CPU has it. Each vector lane
// does the same IEEE operations in the same order either way, and AVX2 alone enables no fused
// multiply-add, so both copies give the same results to the bit. GCC only: Clang (14) does not
// clone function templates, and builds the baseline copy alone.

#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(ZMPKIT_NO_VECTOR_CLONES)
#define ZMPKIT_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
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

/// v = p[0..3], unaligned.
inline void Load4(Double4& v, const double* p) { std::memcpy(&v, p, sizeof v); }

}  // namespace zmpkit
