// Stereo: block matching of strips, triangulation of matched rays, the eyes' frames.
#include <cmath>
#include <limits>

#include "perception/omp_simd.h"
#include "somod/runtime/perception.h"

namespace somod::runtime {

// Built twice by GCC, for AVX2 and for the baseline, the one the CPU can run picked when the
// library loads: the sums over all shifts at once then take four doubles an instruction
// instead of two. They have no multiplication to fuse, so both give the same costs.
#if SOMOD_OMP_SIMD
__attribute__((target_clones("avx2", "default")))
#endif
std::vector<float>
stripDisparity(const float* left, const float* right, int width, int window, int maxShift,
               double threshold) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> out(static_cast<std::size_t>(width), nan);
  const int half = window / 2;
  std::vector<double> cost(static_cast<std::size_t>(2 * maxShift + 1));
  const int shifts = 2 * maxShift + 1;
  for (int x = 0; x < width; ++x) {
    if (left[x] <= threshold) continue;
    int best = -1;
    if (x - half - maxShift >= 0 && x + half + maxShift < width) {
      // Every pixel of every shift's window is inside both strips: the sums are formed for
      // all shifts at once, each still adding its window's differences in the same order as
      // below (so the same costs), without the bounds checks.
      for (int s = 0; s < shifts; ++s) cost[static_cast<std::size_t>(s)] = 0.0;
      double* const c = cost.data();
      for (int k = -half; k <= half; ++k) {
        const float l = left[x + k];
        const float* const r = right + (x + k + maxShift);  // r[-s'] is right[x + k - s]
#if SOMOD_OMP_SIMD
#pragma omp simd
#endif
        for (int s = 0; s < shifts; ++s) c[s] += std::abs(l - r[-s]);
      }
      const int n = 2 * half + 1;
#if SOMOD_OMP_SIMD
#pragma omp simd
#endif
      for (int s = 0; s < shifts; ++s) c[s] = c[s] / n;
      for (int s = 0; s < shifts; ++s)
        if (best < 0 || c[s] < c[best]) best = s;
    } else {
      for (int s = -maxShift; s <= maxShift; ++s) {
        double sad = 0;
        int n = 0;
        for (int k = -half; k <= half; ++k) {
          const int xl = x + k, xr = x + k - s;
          if (xl < 0 || xl >= width || xr < 0 || xr >= width) continue;
          sad += std::abs(left[xl] - right[xr]);
          ++n;
        }
        const double c = n > half ? sad / n : std::numeric_limits<double>::infinity();
        cost[static_cast<std::size_t>(s + maxShift)] = c;
        if (best < 0 || c < cost[static_cast<std::size_t>(best)]) best = s + maxShift;
      }
    }
    if (best <= 0 || best >= 2 * maxShift || !std::isfinite(cost[static_cast<std::size_t>(best)]))
      continue;
    const double a = cost[static_cast<std::size_t>(best - 1)],
                 b = cost[static_cast<std::size_t>(best)],
                 c = cost[static_cast<std::size_t>(best + 1)];
    const double curvature = a - 2 * b + c;
    if (!(curvature > 1e-6)) continue;  // a flat cost: no texture to match
    // Unique: every shift two or more away must cost clearly more, or the pixel sits in a
    // uniform face where any shift matches as well.
    double rival = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 2 * maxShift; ++k)
      if (std::abs(k - best) >= 2) rival = std::min(rival, cost[static_cast<std::size_t>(k)]);
    if (!(b < 0.8 * rival)) continue;
    out[static_cast<std::size_t>(x)] =
        static_cast<float>(best - maxShift + 0.5 * (a - c) / curvature);
  }
  return out;
}

bool nearestParameters(const Vec3& oa, const Vec3& da, const Vec3& ob, const Vec3& db, double& s,
                       double& t) {
  // Closest points of two lines: solve for the parameters along each ray.
  const Vec3 w = oa - ob;
  const double a = da.dot(da), b = da.dot(db), c = db.dot(db), d = da.dot(w), e = db.dot(w);
  const double denom = a * c - b * b;
  if (std::abs(denom) < 1e-12) return false;
  s = (b * e - c * d) / denom;
  t = (a * e - b * d) / denom;
  return true;
}

Vec3 triangulate(const Vec3& oa, const Vec3& da, const Vec3& ob, const Vec3& db) {
  double s = 0, t = 0;
  if (!nearestParameters(oa, da, ob, db, s, t)) return oa + 1e3 * da;  // parallel: infinitely far
  return 0.5 * ((oa + s * da) + (ob + t * db));
}

namespace {
Iso3 frameAlong(const Vec3& origin, const Vec3& x, const Vec3& upHint) {
  Vec3 y = upHint.cross(x);
  if (y.norm() < 1e-9) y = Vec3::UnitY();
  y.normalize();
  Iso3 f = Iso3::Identity();
  f.linear().col(0) = x.normalized();
  f.linear().col(1) = y;
  f.linear().col(2) = x.normalized().cross(y);
  f.translation() = origin;
  return f;
}
}  // namespace

Iso3 leftEyeFrame(const EyePoses& eyes) {
  return frameAlong(eyes.left, eyes.leftDir, eyes.head.linear().col(2));
}
Iso3 rightEyeFrame(const EyePoses& eyes) {
  return frameAlong(eyes.right, eyes.rightDir, eyes.head.linear().col(2));
}

}  // namespace somod::runtime
