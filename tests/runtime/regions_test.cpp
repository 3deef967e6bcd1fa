// The overview's regions: what of a strip is taken for an object and what for noise.
#include <gtest/gtest.h>

#include "retina_util.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/perception.h"
#include "somod/runtime/random.h"
#include "somod/runtime/retina.h"
#include "somod/runtime/step.h"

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

// A strip of 128 px, dark but for `grey` at columns [x0, x1).
RetinaImage stripWith(int x0, int x1, float grey) {
  RetinaImage img;
  img.resize(128, 1);
  for (int x = x0; x < x1; ++x) img.intensity[static_cast<std::size_t>(x)] = grey;
  return img;
}

TEST(Regions, ARegionTwoPixelsWideNoBrighterThanTheNoiseMayBeNoise) {
  const PipelineSettings s;  // threshold 0.04
  Region two;
  two.x0 = 60;
  two.x1 = 62;
  // Smoothed [1 2 1] / 4, two pixels of grey v peak at 0.75 v; the bar under noise 0.02 is
  // 0.04 + 2 x 0.612 x 0.02 = 0.0645.
  EXPECT_TRUE(mayBeNoise(stripWith(60, 62, 0.08f), two, s, 0.02)) << "peak 0.06";
  EXPECT_FALSE(mayBeNoise(stripWith(60, 62, 0.09f), two, s, 0.02)) << "peak 0.0675";
  EXPECT_FALSE(mayBeNoise(stripWith(60, 62, 0.08f), two, s, 0.0)) << "no noise, no specks";
  EXPECT_TRUE(mayBeNoise(stripWith(60, 62, 0.09f), two, s, 0.03)) << "the bar rises with noise";
  Region three = two;
  three.x1 = 63;
  EXPECT_FALSE(mayBeNoise(stripWith(60, 63, 0.06f), three, s, 0.02)) << "three pixels wide";
  Region inset = two;
  inset.inset = true;
  EXPECT_FALSE(mayBeNoise(stripWith(60, 62, 0.08f), inset, s, 0.02)) << "a handle's highlight";
  RetinaImage image = stripWith(60, 62, 0.08f);
  image.resize(8, 8);
  EXPECT_FALSE(mayBeNoise(image, two, s, 0.02)) << "2D retinas have no strips' specks";
}

// The agent of the grasp world looks down at the counter with every object on it classified
// half a second ago (fresh for its refresh of 1 s), so that a speck of noise is all it could
// look at. A speck is looked at only when an overview of one of the two ticks before showed
// it too.
TEST(Attention, ASpeckOfNoiseIsAttendedOnlyWhenATickBeforeShowedIt) {
  const CompileResult compiled =
      compileWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/grasp.world.json");
  ASSERT_TRUE(compiled.ok());
  Model model = *compiled.model;
  formats::Diagnostics d;
  const auto perceivers = makePerceivers(model, "retina", d);
  ASSERT_TRUE(perceivers);
  const auto& eyes = dynamic_cast<const RetinaPerceiver&>(perceivers->of(0));
  State state = makeState(model);
  state.agents[0].tilt = -0.26;     // radians: onto the counter
  step(model, state, *perceivers);  // the agent's near objects
  const double noise = model.agents[0].perception.noise;
  ASSERT_GT(noise, 0.0);
  // What is on the counter, from an overview without noise.
  model.agents[0].perception.noise = 0.0;
  Rng clear(1);
  const RetinaPerceiver::Glance objects = eyes.glance(model, state, 0, clear, {}, false);
  ASSERT_FALSE(objects.look.regions.empty());
  model.agents[0].perception.noise = noise;
  int specks = 0, attendedAtOnce = 0, attendedAfterAGap = 0;
  for (std::int64_t k = 0; k < 4000; ++k) {
    std::vector<Percept> memory;
    const auto glanceAt = [&](std::int64_t tick) {
      state.tick = tick;
      state.time = static_cast<double>(tick) * model.timeStep;
      memory.clear();
      for (const Region& r : objects.look.regions) {
        Percept p;
        p.classIndex = 0;
        p.position = r.position;
        p.error = 0.05;
        p.covariance = Eigen::Matrix3d::Identity() * 0.05 * 0.05;
        p.seenAt = p.classifiedAt = state.time - 0.5;
        memory.push_back(p);
      }
      Rng rng(static_cast<std::uint64_t>(k));  // the same noise on every tick: the same specks
      return eyes.glance(model, state, 0, rng, memory);
    };
    const std::int64_t tick = 1000 + 10 * k;  // no overview on the tick before
    const RetinaPerceiver::Glance first = glanceAt(tick);
    const RetinaPerceiver::Glance again = glanceAt(tick + 1);
    if (again.look.focus < 0) continue;
    const Region& r = again.look.regions[static_cast<std::size_t>(again.look.focus)];
    if (!mayBeNoise(again.look.left, r, eyes.classifier().pipeline(), noise)) continue;
    ++specks;  // a speck, looked at once it was seen twice
    attendedAtOnce += first.look.focus >= 0 ? 1 : 0;
    attendedAfterAGap += glanceAt(tick + 4).look.focus >= 0 ? 1 : 0;
  }
  EXPECT_GE(specks, 15) << "overviews with a speck the agent would look at";  // 27
  EXPECT_EQ(attendedAtOnce, 0) << "a speck seen for the first time";
  EXPECT_EQ(attendedAfterAGap, 0) << "a speck last seen three ticks before";
}

}  // namespace
}  // namespace somod::runtime
