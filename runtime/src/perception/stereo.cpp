// Stereo: block matching of strips, triangulation of matched rays, the eyes' frames.
#include <algorithm>
#include <cmath>
#include <limits>

#include "perception/omp_simd.h"
#include "somod/runtime/perception.h"

namespace somod::runtime {

namespace {
// Whether a grey level is 0 or a multiple of 2^-49 (every float from 2^-26 up is): then the
// float difference of two of them is one too (exact when below 2^-26), and any sum of up to
// 8 such differences (each below 1) is exact in a double, whatever the order it is added in.
bool onExactGrid(float v) {
  return v == 0.0f || v >= 0x1p-26f;
}
}  // namespace

// Built twice by GCC, for AVX2 and for the baseline, the one the CPU can run picked when the
// library loads: the sums over all shifts at once then take four doubles an instruction
// instead of two. They have no multiplication to fuse, so both give the same costs.
#if SOMOD_OMP_SIMD
__attribute__((target_clones("avx2", "default")))
#endif
void stripDisparity(const float* left, const float* right, int width, int window, int maxShift,
                    double threshold, float* out, std::vector<double>& cost) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::fill(out, out + width, nan);
  const int half = window / 2;
  const int shifts = 2 * maxShift + 1;
  cost.resize(static_cast<std::size_t>(3 * shifts));
  // Window sums of the pixel `summedAt`, for every shift; slid along the strip to the next
  // pixel (one difference in, one out) when every grey level is on the exact grid, so that
  // sliding gives the very sums that adding the window afresh gives.
  double* const sum = cost.data() + shifts;
  double* const counts = cost.data() + 2 * shifts;  // pixels in a shift's window (whole numbers)
  int summedAt = -1;
  int exact = -1;  // whether both strips are on the exact grid; -1 until first asked
  const auto onGrid = [&] {
    if (exact < 0) {
      exact = 1;
      for (int x = 0; x < width && exact == 1; ++x)
        exact = onExactGrid(left[x]) && onExactGrid(right[x]) ? 1 : 0;
    }
    return exact == 1;
  };
  for (int x = 0; x < width; ++x) {
    if (left[x] <= threshold) continue;
    // Inner: every pixel of every shift's window is inside both strips.
    const bool inner = x - half - maxShift >= 0 && x + half + maxShift < width;
    if (inner && summedAt >= 0 && x - summedAt <= half && onGrid()) {
      // The window sums of the inner pixel summedAt, one pixel in and one out per step.
      // r[-s] is right[x' + maxShift - s] for the left pixel x'.
      for (int from = summedAt; from < x; ++from) {
        const float in = left[from + 1 + half], gone = left[from - half];
        const float* const rin = right + (from + 1 + half + maxShift);
        const float* const rgone = right + (from - half + maxShift);
#if SOMOD_OMP_SIMD
#pragma omp simd
#endif
        for (int s = 0; s < shifts; ++s)
          sum[s] += static_cast<double>(std::abs(in - rin[-s])) -
                    static_cast<double>(std::abs(gone - rgone[-s]));
      }
    } else {
      // Each shift adds the differences of its window's pixels inside both strips, x + k
      // and x + k - s in [0, width), in the order of k. Taken k by k, the shifts the pixel
      // x + k pairs with are one run of s, all summed at once (all of them for an inner x).
      for (int s = 0; s < shifts; ++s) {
        sum[s] = 0.0;
        counts[s] = 0.0;
      }
      for (int k = std::max(-half, -x); k <= std::min(half, width - 1 - x); ++k) {
        const int xl = x + k;
        // right[xl - s] for s in [-maxShift, maxShift] with 0 <= xl - s < width.
        const int from = std::max(-maxShift, xl - (width - 1)), to = std::min(maxShift, xl);
        const float l = left[xl];
#if SOMOD_OMP_SIMD
#pragma omp simd
#endif
        for (int s = from; s <= to; ++s) {
          sum[s + maxShift] += std::abs(l - right[xl - s]);
          counts[s + maxShift] += 1.0;
        }
      }
    }
    summedAt = inner ? x : -1;  // only an inner pixel's full windows slide on
    // Each shift's mean difference, then the first shift of the least: in passes that
    // vectorise (the same costs, the same shift as one pass with a running best). A shift
    // with too few pixels gets infinity added rather than chosen (GCC vectorises only that);
    // with none it is 0 / 0 + infinity, not a number, which every test below treats as the
    // infinity it was: never the least nor a rival, and a neighbour of the best that makes its
    // curvature or its offset not finite.
    double* const mean = cost.data();
    const double fewest = half;
#if SOMOD_OMP_SIMD
#pragma omp simd
#endif
    for (int s = 0; s < shifts; ++s)
      mean[s] =
          sum[s] / counts[s] + (counts[s] > fewest ? 0.0 : std::numeric_limits<double>::infinity());
    double least = std::numeric_limits<double>::infinity();
#if SOMOD_OMP_SIMD
#pragma omp simd reduction(min : least)
#endif
    for (int s = 0; s < shifts; ++s) least = mean[s] < least ? mean[s] : least;
    int best = 0;
    while (best < shifts - 1 && mean[best] != least) ++best;
    if (best <= 0 || best >= 2 * maxShift || !std::isfinite(cost[static_cast<std::size_t>(best)]))
      continue;
    const double a = cost[static_cast<std::size_t>(best - 1)],
                 b = cost[static_cast<std::size_t>(best)],
                 c = cost[static_cast<std::size_t>(best + 1)];
    const double curvature = a - 2 * b + c;
    if (!(curvature > 1e-6)) continue;  // a flat cost: no texture to match
    // Unique: every shift two or more away must cost clearly more, or the pixel sits in a
    // uniform face where any shift matches as well. The shifts below best - 1 and above
    // best + 1 are two runs with no branch, which vectorise (a minimum is exact in any order).
    double rival = std::numeric_limits<double>::infinity();
#if SOMOD_OMP_SIMD
#pragma omp simd reduction(min : rival)
#endif
    for (int k = 0; k < best - 1; ++k) rival = mean[k] < rival ? mean[k] : rival;
#if SOMOD_OMP_SIMD
#pragma omp simd reduction(min : rival)
#endif
    for (int k = best + 2; k < shifts; ++k) rival = mean[k] < rival ? mean[k] : rival;
    if (!(b < 0.8 * rival)) continue;
    out[x] = static_cast<float>(best - maxShift + 0.5 * (a - c) / curvature);
  }
}

std::vector<float> stripDisparity(const float* left, const float* right, int width, int window,
                                  int maxShift, double threshold) {
  std::vector<float> out(static_cast<std::size_t>(width));
  std::vector<double> cost;
  stripDisparity(left, right, width, window, maxShift, threshold, out.data(), cost);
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
