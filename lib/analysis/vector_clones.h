#pragma once
// lib/analysis only. The build targets baseline x86-64 (SSE2: two doubles per vector register).
// The hot loops that the compiler vectorises across independent samples or rows are also compiled
// for AVX2 (four doubles), and the loader picks that copy where the CPU has it. Each vector lane
// does the same IEEE operations in the same order either way, and AVX2 alone enables no fused
// multiply-add, so both copies give the same results to the bit. GCC only: Clang (14) does not
// clone function templates, and builds the baseline copy alone.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(ZMPKIT_NO_VECTOR_CLONES)
#define ZMPKIT_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ZMPKIT_VECTOR_CLONES
#endif
