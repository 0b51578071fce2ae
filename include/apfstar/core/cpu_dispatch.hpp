// Hot kernels built twice, for plain x86-64 and for AVX2, the loader choosing one per CPU: the
// portable release binary runs the wide instructions where they exist. Sanitizer builds, clang
// (the fuzz build) and -march builds compile such a kernel once. Both builds give the same
// values because the "avx2" target does not include FMA, so g++ cannot fuse a * b + c (it
// would in C++ even under -std=c++20, given -mfma: a -march=native build may differ in the
// last bits).
#pragma once

#if defined(__x86_64__) && !defined(__AVX2__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define APFSTAR_CPU_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define APFSTAR_CPU_CLONES
#endif
