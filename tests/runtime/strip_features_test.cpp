// strip_profile: the region in focus read from the overview strips, with no saccade.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "retina_util.h"
#include "somod/runtime/features.h"
#include "somod/runtime/perception.h"
#include "somod/runtime/random.h"
#include "somod/runtime/retina.h"

namespace somod::runtime {
namespace {

using test::eyesOn;
using test::world;

// The features: width, 16 grey levels, their mean and spread, 3 levels x 2 orders x 6
// derivative responses, 8 depth bins, the matched share, the depth parabola's slope, bulge and
// residual, 3 of inner edges, 2 of contrast beside, 2 flags.
constexpr std::size_t kFeatures = 1 + 16 + 2 + 36 + 8 + 1 + 3 + 3 + 2 + 2;

Look stripLook(const std::string& object, double distance, std::uint64_t seed) {
  const auto model = world(object, Vec3(distance, 0, -0.06), Vec3(0, 0, 3));
  RetinaRenderer renderer(*model);
  const auto scene = renderer.scene(makeState(*model), {0});
  PipelineSettings settings;
  settings.extractor = "strip_profile";
  Rng rng(seed);
  return look(renderer, *scene, eyesOn(Vec3(distance, 0, 0)), settings, 10.0, 0.02, rng,
              [](const std::vector<Region>& r) { return r.empty() ? -1 : 0; });
}

TEST(StripProfile, IsListedAsReadingTheOverview) {
  bool found = false;
  for (const ExtractorManifest& m : extractorManifests()) {
    EXPECT_EQ(m.foveal, m.name != "strip_profile") << m.name;
    if (m.name == "strip_profile") {
      found = true;
      EXPECT_EQ(m.outputSize, static_cast<int>(kFeatures));
    }
  }
  EXPECT_TRUE(found);
  PipelineSettings s;
  s.extractor = "strip_profile";
  EXPECT_EQ(s.describe(), "1d 128 px, 1 rad, strip_profile, no saccade");
}

// The look casts no foveal view: what is in focus is the left strip itself, the region's
// columns of it, each pixel's depth from the two strips' disparity.
TEST(StripProfile, ReadsTheRegionFromTheStripsWithoutASaccade) {
  int matched = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Look l = stripLook("sphere", 1.5, seed);
    ASSERT_TRUE(l.observation.has_value()) << "seed " << seed;
    const Observation& o = *l.observation;
    const Foveal& f = o.fovea;
    EXPECT_FALSE(f.saccade);
    ASSERT_EQ(f.patch.width, 128);
    ASSERT_EQ(f.patch.height, 1);
    EXPECT_EQ(f.patch.intensity, l.left.intensity) << "the left strip as it is";
    EXPECT_EQ(std::count(f.mask.begin(), f.mask.end(), 1), o.region.x1 - o.region.x0);
    // Each region pixel's depth is the triangulation of the strips' disparity there, along
    // the left eye's ray (eyes verged on the sphere, as stripLook places them).
    const EyePoses eyes = eyesOn(Vec3(1.5, 0, 0));
    const Iso3 left = leftEyeFrame(eyes), right = rightEyeFrame(eyes);
    const RetinaSpec spec;
    for (int x = 0; x < f.patch.width; ++x) {
      const float d = l.disparity[static_cast<std::size_t>(x)];
      const float depth = f.pixelDepth[static_cast<std::size_t>(x)];
      if (x < o.region.x0 || x >= o.region.x1 || std::isnan(d)) {
        EXPECT_TRUE(std::isnan(depth)) << "seed " << seed << ", pixel " << x;
        continue;
      }
      const Vec3 p =
          triangulate(left.translation(), left.linear() * pixelDirection(spec, x + 0.5, 0.5),
                      right.translation(), right.linear() * pixelDirection(spec, x + 0.5 - d, 0.5));
      EXPECT_NEAR(depth, (p - left.translation()).norm(), 1e-4) << "seed " << seed << ", " << x;
      ++matched;
    }
    ASSERT_EQ(o.features.size(), kFeatures);
    for (float v : o.features) EXPECT_TRUE(std::isfinite(v)) << "seed " << seed;
    // The region's width in metres: its columns at its depth.
    EXPECT_NEAR(std::exp(o.features[0]), (o.region.x1 - o.region.x0) * f.metresPerColumn, 1e-4);
    EXPECT_DOUBLE_EQ(f.metresPerColumn, o.region.depth * spec.fieldOfView / spec.width);
  }
  EXPECT_GT(matched, 30) << "pixels of the sphere matched in ten looks";
}

}  // namespace
}  // namespace somod::runtime
