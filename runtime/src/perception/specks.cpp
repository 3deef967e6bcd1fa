// Specks of noise in the overview strips: regions two pixels wide that stand no more than the
// noise above the threshold, and whether the ticks before showed a narrow region there.
#include "specks.h"

#include <algorithm>
#include <cmath>

#include "grey_smoothing.h"

namespace somod::runtime {

namespace {
// The deviation of noise of deviation 1 smoothed by the regions' [1 2 1] / 4 kernel:
// sqrt(1 + 4 + 1) / 4.
constexpr double kSmoothedNoise = 0.6124;
// Deviations of the smoothed noise above the threshold: what a region must reach not to be a
// speck.
constexpr double kDeviations = 2.0;
constexpr int kWidest = 2;  // pixels: a wider region is never a speck

// The unit world direction of a region's centre from the left eye, of frame `leftEye`.
Vec3 directionOf(const Region& r, const Eigen::Matrix3d& leftEye, const RetinaSpec& retina) {
  return leftEye * pixelDirection(retina, 0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1));
}
}  // namespace

bool mayBeNoise(const RetinaImage& left, const Region& region, const PipelineSettings& settings,
                double noise) {
  if (left.height != 1 || region.inset || region.x1 - region.x0 > kWidest || noise <= 0)
    return false;
  float peak = 0.0f;
  for (int x = std::max(0, region.x0); x < std::min(left.width, region.x1); ++x)
    peak = std::max(peak, detail::smoothedGrey(left, x, 0));
  return peak < settings.threshold + kDeviations * kSmoothedNoise * noise;
}

namespace detail {

NarrowRegions narrowRegions(const Look& look, const EyePoses& eyes, const RetinaSpec& retina,
                            std::int64_t tick) {
  const Eigen::Matrix3d frame = leftEyeFrame(eyes).linear();
  NarrowRegions out;
  out.tick = tick;
  for (const Region& r : look.regions)
    if (r.x1 - r.x0 <= NarrowRegions::kNarrowest)
      out.directions.push_back(directionOf(r, frame, retina));
  return out;
}

std::vector<char> unconfirmedSpecks(const Look& look, const EyePoses& eyes,
                                    const std::vector<NarrowRegions>& before, std::int64_t tick,
                                    const PipelineSettings& settings, double noise) {
  const Eigen::Matrix3d frame = leftEyeFrame(eyes).linear();
  const double near = std::cos(kSeenAgain * settings.retina.fieldOfView / settings.retina.width);
  const auto seenBefore = [&](const Vec3& direction) {
    for (const NarrowRegions& b : before) {
      if (b.tick >= tick || b.tick < tick - kTicksBack) continue;
      for (const Vec3& d : b.directions)
        if (d.dot(direction) > near) return true;
    }
    return false;
  };
  std::vector<char> out(look.regions.size(), 0);
  for (std::size_t i = 0; i < look.regions.size(); ++i) {
    const Region& r = look.regions[i];
    out[i] = mayBeNoise(look.left, r, settings, noise) &&
                     !seenBefore(directionOf(r, frame, settings.retina))
                 ? 1
                 : 0;
  }
  return out;
}

}  // namespace detail
}  // namespace somod::runtime
