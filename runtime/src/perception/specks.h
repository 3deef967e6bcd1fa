// Internal: specks of noise in the overview strips, and whether the ticks before showed them
// (perception.md, "Specks of noise"). The retina perceiver attends a region that may be noise
// only once an overview of one of the two ticks before showed it too.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "somod/runtime/perception.h"

namespace somod::runtime::detail {

/// The narrow regions of one tick's overview (at most kNarrowest pixels wide), by the world
/// directions of their centres from the left eye: what the next tick's specks are checked
/// against.
struct NarrowRegions {
  static constexpr int kNarrowest = 4;  ///< pixels
  std::int64_t tick = std::numeric_limits<std::int64_t>::min();
  std::vector<Vec3> directions;  ///< unit, world
};

/// The look's narrow regions, seen at `tick` from `eyes`.
NarrowRegions narrowRegions(const Look& look, const EyePoses& eyes, const RetinaSpec& retina,
                            std::int64_t tick);

/// Ticks: how far back a speck may have been seen for it to count as seen again.
constexpr int kTicksBack = 2;

/// For each region of the look seen from `eyes`, 1 when it may be noise (mayBeNoise()) and no
/// narrow region of the overviews `before` of the kTicksBack ticks before `tick` lies within
/// kSeenAgain pixels' angle of its direction; 0 otherwise. Overviews of other ticks in
/// `before` are passed over.
std::vector<char> unconfirmedSpecks(const Look& look, const EyePoses& eyes,
                                    const std::vector<NarrowRegions>& before, std::int64_t tick,
                                    const PipelineSettings& settings, double noise);

/// Pixels: how far apart, as seen from the left eye, a speck and a narrow region of the tick
/// before may be for the speck to count as seen again (the agent walks and its gaze sweeps:
/// a pixel or two a tick).
constexpr double kSeenAgain = 3.0;

}  // namespace somod::runtime::detail
