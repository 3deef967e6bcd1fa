// The overview's regions: what of a strip is taken for an object and what for noise.
#include <gtest/gtest.h>

#include "retina_util.h"
#include "somod/runtime/perception.h"
#include "somod/runtime/random.h"
#include "somod/runtime/retina.h"

namespace somod::runtime {
namespace {

// A small object far away, two pixels wide but lit, is a region on every look.
TEST(Regions, ALitObjectTwoPixelsWideIsARegion) {
  // The sample sphere (radius 0.06 m) 7.5 m ahead: 2.0 pixels of a 128 px strip over 1 rad.
  const auto model = test::world("sphere", Vec3(7.5, 0, -0.06), Vec3(4, 2, 3));
  const RetinaRenderer renderer(*model);
  const State state = makeState(*model);
  const auto scene = renderer.scene(state, {0});
  const EyePoses eyes = test::eyesOn(Vec3(7.5, 0.0, 0.0));
  const PipelineSettings settings;
  int seen = 0, narrowest = 128;
  for (int k = 1; k <= 200; ++k) {
    Rng rng(static_cast<std::uint64_t>(k));
    for (const Region& g : overview(renderer, *scene, eyes, settings, 10.0, 0.02, rng).regions)
      if (g.x0 <= 64 && g.x1 >= 64) {  // at the centre, where both eyes are verged
        ++seen;
        narrowest = std::min(narrowest, g.x1 - g.x0);
      }
  }
  EXPECT_EQ(seen, 200) << "looks with the sphere a region";
  EXPECT_EQ(narrowest, 2) << "pixels";
}

}  // namespace
}  // namespace somod::runtime
