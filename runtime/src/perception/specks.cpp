// Specks of noise in the overview strips: regions two pixels wide that stand no more than the
// noise above the threshold, and whether the ticks before showed a narrow region there.
#include "specks.h"

#include <algorithm>
#include <cmath>

namespace somod::runtime {

namespace {
// The deviation of noise of deviation 1 smoothed by the regions' [1 2 1] / 4 kernel:
// sqrt(1 + 4 + 1) / 4.
constexpr double kSmoothedNoise = 0.6124;
// Deviations of the smoothed noise above the threshold: what a region must reach not to be a
// speck.
constexpr double kDeviations = 2.0;
constexpr int kWidest = 2;  // pixels: a wider region is never a speck
}  // namespace

bool mayBeNoise(const RetinaImage& left, const Region& region, const PipelineSettings& settings,
                double noise) {
  if (left.height != 1 || region.inset || region.x1 - region.x0 > kWidest || noise <= 0)
    return false;
  const int w = left.width;
  float peak = 0.0f;
  for (int x = std::max(0, region.x0); x < std::min(w, region.x1); ++x) {
    const int l = std::max(0, x - 1), r = std::min(w - 1, x + 1);
    peak = std::max(peak, 0.25f * left.at(l, 0) + 0.5f * left.at(x, 0) + 0.25f * left.at(r, 0));
  }
  return peak < settings.threshold + kDeviations * kSmoothedNoise * noise;
}

namespace detail {

std::vector<Vec3> regionDirections(const Look& look, const EyePoses& eyes,
                                   const RetinaSpec& retina) {
  const Eigen::Matrix3d frame = leftEyeFrame(eyes).linear();
  std::vector<Vec3> out;
  out.reserve(look.regions.size());
  for (const Region& r : look.regions)
    out.push_back(frame * pixelDirection(retina, 0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)));
  return out;
}

NarrowRegions narrowRegions(const Look& look, const std::vector<Vec3>& directions,
                            std::int64_t tick) {
  NarrowRegions out;
  out.tick = tick;
  for (std::size_t i = 0; i < look.regions.size() && i < directions.size(); ++i)
    if (look.regions[i].x1 - look.regions[i].x0 <= NarrowRegions::kNarrowest)
      out.directions.push_back(directions[i]);
  return out;
}

std::vector<char> unconfirmedSpecks(const Look& look, const std::vector<Vec3>& directions,
                                    const std::vector<NarrowRegions>& before, std::int64_t tick,
                                    const PipelineSettings& settings, double noise) {
  std::vector<char> out(look.regions.size(), 0);
  const double near = std::cos(kSeenAgain * settings.retina.fieldOfView / settings.retina.width);
  const auto seenBefore = [&](const Vec3& direction) {
    for (const NarrowRegions& b : before) {
      if (b.tick == std::numeric_limits<std::int64_t>::min() || b.tick >= tick ||
          b.tick < tick - kTicksBack)
        continue;
      for (const Vec3& d : b.directions)
        if (d.dot(direction) > near) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < look.regions.size() && i < directions.size(); ++i)
    out[i] = mayBeNoise(look.left, look.regions[i], settings, noise) && !seenBefore(directions[i])
                 ? 1
                 : 0;
  return out;
}

}  // namespace detail
}  // namespace somod::runtime
