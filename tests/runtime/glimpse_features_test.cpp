// glimpse_profile: the silhouette in focus read from a small foveal view, no image filtering.
#include <gtest/gtest.h>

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

// Sizes 5, the width profile 2 x 8, grey-level profiles 4 x 6, side faces 8 + 3, the top and
// bottom outlines 2 x 8, the lit top 1, and the face cues (7 + 2 x 12 + 9).
constexpr int kFeatures = 5 + 16 + 24 + 11 + 16 + 1 + 40;

// A look at `object` standing on nothing `distance` ahead, its centre at the eyes' height,
// through a glimpse_profile pipeline with its own 16 x 16 fovea.
Look glimpseLook(const std::string& object, double distance, double height, std::uint64_t seed,
                 const std::string& extractor = "glimpse_profile", bool widen = true) {
  // Lit from just above the eyes, so that all the eyes see of it is lit.
  const auto model = world(object, Vec3(distance, 0, -0.5 * height), Vec3(0, 0, 0.3));
  RetinaRenderer renderer(*model);
  const auto scene = renderer.scene(makeState(*model), {0});
  PipelineSettings settings;
  settings.extractor = extractor;
  settings.fovealColumns = 16;
  settings.fovealRows = 16;
  settings.widenFovea = widen;
  Rng rng(seed);
  return look(renderer, *scene, eyesOn(Vec3(distance, 0, 0)), settings, 10.0, 0.02, rng,
              [](const std::vector<Region>& r) { return r.empty() ? -1 : 0; });
}

TEST(GlimpseProfile, IsListedWithTheSmallFoveaItIsMadeFor) {
  int found = 0;
  for (const ExtractorManifest& m : extractorManifests())
    if (m.name == "glimpse_profile") {
      ++found;
      EXPECT_TRUE(m.foveal);
      EXPECT_EQ(m.fovealColumns, 16);
      EXPECT_EQ(m.fovealRows, 16);
      EXPECT_EQ(m.outputSize, kFeatures);
    } else {
      EXPECT_EQ(m.fovealColumns, 0) << m.name << " takes the pipeline's fovea";
    }
  EXPECT_EQ(found, 1);
}

// What a user relies on: the sizes in metres come out of a 16 x 16 view of a sphere (0.12 m
// across) and a cone (0.12 m across its base, 0.16 m high), and the cone's outline tapers
// where the sphere's rounds.
TEST(GlimpseProfile, MeasuresSizesAndOutlinesFromASmallFovea) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Look sphere = glimpseLook("sphere", 1.2, 0.12, seed);
    const Look cone = glimpseLook("cone", 1.2, 0.16, seed);
    for (const Look* l : {&sphere, &cone}) {
      ASSERT_TRUE(l->observation.has_value()) << "seed " << seed;
      const Observation& o = *l->observation;
      EXPECT_TRUE(o.fovea.saccade);
      EXPECT_EQ(o.fovea.patch.width, 16);
      EXPECT_EQ(o.fovea.patch.height, 16);
      ASSERT_EQ(o.features.size(), static_cast<std::size_t>(kFeatures));
      for (float v : o.features) EXPECT_TRUE(std::isfinite(v)) << "seed " << seed;
    }
    const std::vector<float>& s = sphere.observation->features;
    const std::vector<float>& c = cone.observation->features;
    // A pixel of a 16-row view is about a sixteenth of the height: within 20%.
    EXPECT_NEAR(std::exp(s[0]), 0.12, 0.024) << "sphere height, seed " << seed;
    EXPECT_NEAR(std::exp(s[1]), 0.12, 0.024) << "sphere width, seed " << seed;
    EXPECT_NEAR(std::exp(c[0]), 0.16, 0.032) << "cone height, seed " << seed;
    EXPECT_NEAR(std::exp(c[1]), 0.12, 0.024) << "cone width, seed " << seed;
    // The width profile (the row's width relative to the widest at 8 heights, bottom first;
    // the first and last are the silhouette's edge rows, a few pixels): the cone a seventh of
    // the way down from its apex is less than half as wide as a seventh of the way up from its
    // base; the sphere is widest about its middle.
    const auto halfWidth = [](const std::vector<float>& f, int i) {
      return f[static_cast<std::size_t>(5 + 2 * i)] + f[static_cast<std::size_t>(6 + 2 * i)];
    };
    EXPECT_LT(halfWidth(c, 6), 0.5f * halfWidth(c, 1)) << "the cone tapers, seed " << seed;
    EXPECT_GT(halfWidth(s, 4), halfWidth(s, 0)) << "the sphere rounds, seed " << seed;
    EXPECT_GT(halfWidth(s, 4), halfWidth(s, 7)) << "the sphere rounds, seed " << seed;
  }
}

// A cone seen level: the coarse rows fall above and below its base, the widest part, so the
// fine view they frame cuts it off at both sides; the fine view widens until the whole base is
// in it (any foveal extractor: a property of the pipeline, recorded in models as widen_fovea).
TEST(FovealView, WidensUntilTheWidestPartOfTheSilhouetteIsInIt) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto sidesOf = [&](bool widen) {
      const Look l = glimpseLook("cone", 1.2, 0.16, seed, "shape_profile", widen);
      EXPECT_TRUE(l.observation.has_value());
      const Foveal& f = l.observation->fovea;
      int touching = 0;
      for (int y = 0; y < f.patch.height; ++y)
        touching += f.mask[static_cast<std::size_t>(y * f.patch.width)] +
                    f.mask[static_cast<std::size_t>(y * f.patch.width + f.patch.width - 1)];
      return touching;
    };
    EXPECT_GT(sidesOf(false), 0) << "the base cut off without widening, seed " << seed;
    EXPECT_EQ(sidesOf(true), 0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace somod::runtime
