// The depth of the region in focus from both eyes' foveal views.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "foveal.h"

namespace somod::runtime::detail {

namespace {

constexpr int kMatchMargin = 3;  // columns beside the silhouette's box that are matched too
constexpr int kBandRows = 16;    // the rows matched: at most this many across the box's middle
// The shifts searched cover depths from half the overview's to twice it: stereo on a few
// pixels of the strips can be that far off.
constexpr double kDepthSearch = 2.0;

}  // namespace

double meanAbsoluteDifference(const RetinaImage& left, const RetinaImage& right, int x0, int x1,
                              int y0, int y1, int s) {
  // The columns whose match x - s is inside the right image, summed row by row.
  const int from = std::max(x0, s), to = std::min(x1, right.width + s);
  double sum = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    const float* const l = left.intensity.data() + static_cast<std::ptrdiff_t>(y) * left.width;
    const float* const r = right.intensity.data() + static_cast<std::ptrdiff_t>(y) * right.width;
    for (int x = from; x < to; ++x) sum += std::abs(l[x] - r[x - s]);
    n += std::max(0, to - from);
  }
  return n < (x1 - x0) * (y1 - y0) / 2 ? std::numeric_limits<double>::infinity() : sum / n;
}

double parabolaOffset(double a, double b, double c) {
  const double curvature = a - 2 * b + c;
  return std::isfinite(curvature) && curvature > 1e-9
             ? std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5)
             : 0.0;
}

double fovealDepth(const RetinaRenderer& renderer, const RetinaRenderer::Scene& scene,
                   const Foveal& f, const RetinaSpec& spec, const Vec3& rightEye, double depth,
                   double range, double noise, Rng& rng, Vec3& position, double& error) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const RetinaImage& left = f.patch;
  int x0 = left.width, x1 = -1, y0 = left.height, y1 = -1;
  for (int y = 0; y < left.height; ++y)
    for (int x = 0; x < left.width; ++x)
      if (f.mask[static_cast<std::size_t>(y * left.width + x)]) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
  if (x1 < 0 || depth <= 0) return nan;
  // The right eye verged on the point the left one fixates at the overview's depth: that
  // point is at disparity 0, nearer ones shift to the left in the right view.
  const Vec3 fixation = f.eye.translation() + depth * f.eye.linear().col(0);
  const Iso3 rightFrame = lookingAlong(rightEye, fixation - rightEye);
  // Only a band of rows across the middle of the silhouette's box is rendered and matched:
  // a third of the rays of the whole view, and about as good a match (the outline's sides).
  const int band = std::min(kBandRows, y1 - y0 + 1);
  y0 = (y0 + y1 + 1 - band) / 2;
  y1 = y0 + band;
  thread_local RetinaImage right;  // kept from look to look: no allocation per look
  renderer.renderWindow(scene, rightFrame, spec, 0, spec.width, y0, y1, range, noise, &rng, right);
  const double baseline = (rightEye - f.eye.translation()).norm();
  // Disparity, in pixels, of a point at depth z: focal * baseline * (1 / z - 1 / depth).
  const int maxShift = std::clamp(
      static_cast<int>(std::ceil(spec.focal() * baseline * (kDepthSearch - 1) / depth)) + 2, 2,
      left.width / 2);
  x0 = std::max(0, x0 - kMatchMargin);
  x1 = std::min(left.width, x1 + 1 + kMatchMargin);
  std::vector<double> cost(static_cast<std::size_t>(2 * maxShift + 1));
  int best = -1;
  for (int k = 0; k <= 2 * maxShift; ++k) {
    cost[static_cast<std::size_t>(k)] =
        meanAbsoluteDifference(left, right, x0, x1, y0, y1, k - maxShift);
    if (best < 0 || cost[static_cast<std::size_t>(k)] < cost[static_cast<std::size_t>(best)])
      best = k;
  }
  // A best match at the end of the search is no match (the overview was far off).
  if (best <= 0 || best >= 2 * maxShift || !std::isfinite(cost[static_cast<std::size_t>(best)]))
    return nan;
  const double d =
      best - maxShift +
      parabolaOffset(cost[static_cast<std::size_t>(best - 1)], cost[static_cast<std::size_t>(best)],
                     cost[static_cast<std::size_t>(best + 1)]);
  const double xc = 0.5 * (x0 + x1), yc = 0.5 * (y0 + y1);
  const Vec3 origin = f.eye.translation();
  const Vec3 ray = f.eye.linear() * pixelDirection(spec, xc, yc);
  const auto at = [&](double shift) {
    return triangulate(origin, ray, rightEye,
                       rightFrame.linear() * pixelDirection(spec, xc - shift, yc));
  };
  const Vec3 point = at(d);
  const double refined = (point - origin).norm();
  if (!std::isfinite(refined) || refined < depth / kDepthSearch || refined > depth * kDepthSearch)
    return nan;
  position = point;
  error = 0.5 * (at(d + 0.5) - at(d - 0.5)).norm();
  return refined;
}

}  // namespace somod::runtime::detail
