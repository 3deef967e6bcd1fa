// SOMOD_OMP_SIMD: whether to put "#pragma omp simd" on element-wise loops. The pragma is a
// hint; clang at -O1 (the sanitizer builds) cannot vectorise and warns that it did not, which
// -Werror turns into an error, so only GCC's optimised builds get it. The loops it marks have
// no reductions across iterations but minima (exact in any order): results are the same
// either way.
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#define SOMOD_OMP_SIMD 1
#else
#define SOMOD_OMP_SIMD 0
#endif
