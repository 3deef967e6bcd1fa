// Internal: a row of unit ray directions in an eye's frame, Eigen's normalized() bit for bit,
// with the square roots vectorised. Shared by the retinas' pixel directions (retina_render.cpp)
// and the overview stereo's shifted right pixels (attention.cpp).
#pragma once

#include <cmath>

#include "omp_simd.h"
#include "somod/runtime/geometry.h"

namespace somod::runtime::detail {

/// out[i] = Vec3(1, across[i], up).normalized() for i in [0, n): the squared norm summed in
/// Eigen's order, (1 + a²) + b², and each component divided by the norm (so the very values
/// normalized() gives). norms[i] receives the norm.
inline void unitDirections(const double* across, int n, double up, double* norms, Vec3* out) {
  const double up2 = up * up;
#if SOMOD_OMP_SIMD
#pragma omp simd
#endif
  for (int i = 0; i < n; ++i) norms[i] = std::sqrt((1.0 + across[i] * across[i]) + up2);
  for (int i = 0; i < n; ++i) out[i] = Vec3(1.0 / norms[i], across[i] / norms[i], up / norms[i]);
}

}  // namespace somod::runtime::detail
