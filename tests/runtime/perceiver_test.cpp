// Real perception in whole runs: every sample world's missions complete when its agents
// see with their retinas, runs are reproducible, and a model that does not fit the world
// is refused with the world file and the agent's perception pointer.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "run_util.h"
#include "somod/runtime/classifier.h"
#include "somod/runtime/perceivers.h"

namespace somod::runtime {
namespace {

class EverySampleWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySampleWorld, CompletesEveryMissionSeeingWithRetinas) {
  const test::WorldRun run =
      test::runWorld("worlds/" + GetParam() + ".world.json", 0, 20000, {}, "");
  ASSERT_TRUE(run.model);
  for (const AgentModel& a : run.model->agents) EXPECT_EQ(a.perception.perceiver, "retina");
  for (std::size_t a = 0; a < run.state.agents.size(); ++a)
    EXPECT_EQ(run.state.agents[a].mission.status, MissionState::Status::Completed)
        << run.model->agents[a].name << "\n"
        << run.eventLog();
  EXPECT_TRUE(run.hasEvent("object-found")) << run.eventLog();
}

INSTANTIATE_TEST_SUITE_P(Perception, EverySampleWorld,
                         ::testing::Values("grasp", "door", "chair", "printer", "lift", "preempt"));

TEST(RetinaRuns, FindEachPrimitiveAsAWholeObjectOfItsClass) {
  const test::WorldRun run = test::runWorld("worlds/grasp.world.json", 0, 20000, {}, "retina");
  for (const std::string name : {"cone", "cylinder", "sphere"})
    EXPECT_TRUE(run.hasEvent("object-found", "found " + name + " (" + name + ")"))
        << run.eventLog();
  EXPECT_FALSE(run.hasEvent("object-found", ", part,")) << run.eventLog();
}

// The cone stands 0.27 m behind a box on the line from the agent's start, and is hidden or
// unknown from every place within 1 m of it (perception_measures --occlude, placement 35):
// the search's second round of vantage points, 2 m out, sees it from the side. Before the
// rounds widened the agent turned at the same four places until the time ran out.
TEST(RetinaRuns, ATargetHiddenBehindAnotherObjectIsFoundFromAWiderRound) {
  const test::WorldRun run =
      test::runWorld(std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/occluded_cone.world.json", 0,
                     15000, {}, "retina");
  ASSERT_EQ(run.state.agents.size(), 1u);
  EXPECT_EQ(run.state.agents[0].mission.status, MissionState::Status::Completed) << run.eventLog();
  EXPECT_TRUE(run.hasEvent("object-found", "found cone (cone)")) << run.eventLog();
  EXPECT_TRUE(run.hasEvent("searching", "moving to")) << "found only by moving on";
}

TEST(RetinaRuns, ASeedGivesTheSameTraceByteForByte) {
  const test::WorldRun first = test::runWorld("worlds/grasp.world.json", 5, 3000, {}, "retina");
  const test::WorldRun second = test::runWorld("worlds/grasp.world.json", 5, 3000, {}, "retina");
  ASSERT_FALSE(first.trace.empty());
  EXPECT_EQ(first.trace, second.trace);
}

std::shared_ptr<const Model> compiled(const std::string& world) {
  const CompileResult r = compileWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/" + world);
  EXPECT_TRUE(r.ok());
  return r.model;
}

TEST(RetinaRuns, StepTimesItsPhasesWithoutChangingTheRun) {
  const std::shared_ptr<const Model> model = compiled("grasp.world.json");
  formats::Diagnostics d;
  const auto perceivers = makePerceivers(*model, "retina", d);
  ASSERT_TRUE(perceivers);
  State timed = makeState(*model), plain = makeState(*model);
  StepTimes times;
  for (int t = 0; t < 50; ++t) {
    step(*model, timed, *perceivers, &times);
    step(*model, plain, *perceivers);
  }
  for (double seconds : {times.near, times.sense, times.reason, times.act, times.objects})
    EXPECT_GE(seconds, 0.0);
  EXPECT_GT(times.sense, 0.0) << "retinas take time";
  // One agent perceives on the calling thread: features and classification are parts of
  // its sense phase.
  EXPECT_GT(times.features, 0.0);
  EXPECT_GT(times.classify, 0.0);
  EXPECT_LT(times.features + times.classify, times.sense);
  // The oracle extracts and classifies nothing.
  const auto oracle = makePerceivers(*model, "oracle", d);
  ASSERT_TRUE(oracle);
  State seen = makeState(*model);
  StepTimes oracleTimes;
  for (int t = 0; t < 10; ++t) step(*model, seen, *oracle, &oracleTimes);
  EXPECT_EQ(oracleTimes.features, 0.0);
  EXPECT_EQ(oracleTimes.classify, 0.0);
  EXPECT_EQ(timed.agents[0].x, plain.agents[0].x);
  EXPECT_EQ(timed.agents[0].percepts.size(), plain.agents[0].percepts.size());
}

TEST(RetinaModels, AModelForAnotherRetinaIsRefused) {
  std::shared_ptr<const Model> model = compiled("grasp.world.json");
  ASSERT_TRUE(model);
  Model changed = *model;
  changed.agents[0].perception.width = 64;  // the shipped model is for 128 px strips
  formats::Diagnostics d;
  EXPECT_EQ(makePerceivers(changed, "retina", d), nullptr);
  ASSERT_TRUE(d.hasErrors());
  const formats::Diagnostic& e = d.items()[0];
  EXPECT_EQ(e.file, model->file);
  EXPECT_EQ(e.pointer, "/agents/0/perception/retina");
  EXPECT_NE(e.message.find("1d 64 x 1 px"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("1d 128 px"), std::string::npos) << e.message;
}

TEST(RetinaModels, AMissingModelFileIsNamed) {
  std::shared_ptr<const Model> model = compiled("grasp.world.json");
  ASSERT_TRUE(model);
  Model changed = *model;
  changed.agents[0].perception.model = "no-such-model.yml";
  formats::Diagnostics d;
  EXPECT_EQ(makePerceivers(changed, "", d), nullptr);
  ASSERT_TRUE(d.hasErrors());
  EXPECT_NE(formats::formatDiagnostic(d.items()[0]).find("no-such-model.yml"), std::string::npos);
  EXPECT_NE(formats::formatDiagnostic(d.items()[0]).find("does not exist"), std::string::npos);
}

TEST(RetinaModels, AModelThatKnowsNoneOfTheWorldsClassesIsRefused) {
  std::shared_ptr<const Model> model = compiled("grasp.world.json");
  ASSERT_TRUE(model);
  formats::Diagnostics loading;
  const auto classifier = PerceptionModel::load(perceptionModelFile(*model, 0), loading);
  ASSERT_TRUE(classifier);
  Model changed = *model;
  changed.classes = {"anvil"};
  for (ObjectModel& om : changed.objects) om.classIndex = om.perceptible ? 0 : -1;
  const formats::Diagnostics d = checkPerceptionModel(changed, 0, *classifier, "m.yml");
  ASSERT_TRUE(d.hasErrors());
  EXPECT_EQ(d.items()[0].pointer, "/agents/0/perception/model");
  EXPECT_NE(d.items()[0].message.find("knows none of the world's classes"), std::string::npos);
}

TEST(RetinaModels, AnUnknownPerceiverIsNamed) {
  std::shared_ptr<const Model> model = compiled("grasp.world.json");
  ASSERT_TRUE(model);
  formats::Diagnostics d;
  EXPECT_EQ(makePerceivers(*model, "sonar", d), nullptr);
  ASSERT_TRUE(d.hasErrors());
  EXPECT_NE(d.items()[0].message.find("unknown perceiver 'sonar'"), std::string::npos);
}

}  // namespace
}  // namespace somod::runtime

namespace somod::runtime {
namespace {

// Odometry integrates each stride with Gaussian drift of odometry_noise x stride (metres per
// metre walked): over many seeds the squared drift matches the sum of the squared strides.
TEST(Sensing, OdometryDriftsInProportionToTheDistanceWalked) {
  const std::string world = std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/odometry.world.json";
  double ratio = 0;
  const int seeds = 24;
  for (int seed = 1; seed <= seeds; ++seed) {
    double expected = 0, px = 0, py = 0;
    bool first = true;
    const test::WorldRun run = test::runWorld(
        world, static_cast<std::uint64_t>(seed), 20000, [&](const test::WorldRun& r) {
          const AgentState& a = r.state.agents[0];
          if (!first) expected += (a.x - px) * (a.x - px) + (a.y - py) * (a.y - py);
          first = false;
          px = a.x;
          py = a.y;
        });
    ASSERT_EQ(run.state.agents[0].mission.status, MissionState::Status::Completed)
        << run.eventLog();
    const double sigma = run.model->agents[0].perception.odometryNoise;
    ASSERT_GT(expected, 0.01) << "the agent walks";
    const AgentState& a = run.state.agents[0];
    const double dx = a.odometry.x() - a.x, dy = a.odometry.y() - a.y;
    ratio += (dx * dx + dy * dy) / (2.0 * sigma * sigma * expected);
  }
  ratio /= seeds;
  EXPECT_GT(ratio, 0.5);  // chi-square with 48 degrees of freedom: 0.5-1.6 holds w.p. > 99.9%
  EXPECT_LT(ratio, 1.6);
}

TEST(Sensing, WithoutNoiseOdometryIsThePoseAndTheHandFeelsTheMassItHolds) {
  double heaviest = 0;
  bool touched = false;
  const test::WorldRun run =
      test::runWorld("worlds/grasp.world.json", 0, 20000, [&](const test::WorldRun& r) {
        const AgentState& a = r.state.agents[0];
        EXPECT_NEAR(a.odometry.x(), a.x, 1e-9);
        EXPECT_NEAR(a.odometry.y(), a.y, 1e-9);
        heaviest = std::max(heaviest, a.heldMass);
        touched |= a.contact;
      });
  EXPECT_TRUE(touched);
  EXPECT_NEAR(heaviest, 0.35, 1e-9) << "the sphere, the heaviest primitive, kilograms";
}

}  // namespace
}  // namespace somod::runtime

#include "look_util.h"

namespace somod::runtime {
namespace {

// The chair world seen by its agent's retinas: `perLeg` looks at each of the chair's four
// legs, look j at a leg from `place(j)` off its centre (metres), the eyes verged on it; the
// noise of the k-th look of all from the stream (seed, k). `visit` gets the glance, the
// leg's part index and its centre.
struct ChairLook {
  const Model& model;
  const State& state;
  int chair;
  const ObjectModel& object;
  const RetinaPerceiver::Glance& glance;
  int leg;
  Vec3 centre;
  bool foundTheLegAsAPart() const {
    const auto& p = glance.percept;
    return p && !p->whole && p->instance == chair && p->part >= 0 &&
           object.parts[static_cast<std::size_t>(p->part)].name.rfind("leg", 0) == 0;
  }
};
void lookAtChairLegs(int perLeg, std::uint64_t seed, const std::function<Vec3(int)>& place,
                     const std::function<void(const ChairLook&)>& visit) {
  const CompileResult r =
      compileWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/chair.world.json");
  ASSERT_TRUE(r.ok());
  formats::Diagnostics d;
  const auto perceivers = makePerceivers(*r.model, "retina", d);
  ASSERT_TRUE(perceivers);
  const auto& retina = static_cast<const RetinaPerceiver&>(perceivers->of(0));
  State state = makeState(*r.model);
  const int chair = r.model->findInstance("chair");
  const ObjectModel& om = r.model->objects[static_cast<std::size_t>(
      r.model->instances[static_cast<std::size_t>(chair)].object)];
  std::vector<int> legs;
  for (std::size_t p = 0; p < om.parts.size(); ++p)
    if (om.parts[p].name.rfind("leg", 0) == 0) legs.push_back(static_cast<int>(p));
  ASSERT_EQ(legs.size(), 4u);
  for (int k = 0; k < 4 * perLeg; ++k) {
    const int leg = legs[static_cast<std::size_t>(k / perLeg)];
    const Vec3 centre = om.parts[static_cast<std::size_t>(leg)]
                            .bounds
                            .transformed(state.instances[static_cast<std::size_t>(chair)]
                                             .partWorld[static_cast<std::size_t>(leg)])
                            .center();
    test::aim(*r.model, state, centre + place(k % perLeg), centre);
    // The agent saw the same view on the tick before, as it would in a run: a leg far off is
    // as dim and narrow as a speck of noise, which attention takes only once a tick before
    // showed it too (perception.md, "Specks of noise"; tested in regions_test.cpp). The view
    // before is drawn with the same noise, so that the look measured is the one these tests
    // have always made, and what they measure is the part and the stereo, not attention.
    state.tick = 3 * k;  // the aim before looked three ticks before this one: too long ago
    Rng before = Rng::stream(seed, static_cast<std::uint64_t>(k), 1);
    retina.glance(*r.model, state, 0, before, {});
    state.tick = 3 * k + 1;
    Rng rng = Rng::stream(seed, static_cast<std::uint64_t>(k), 1);
    const RetinaPerceiver::Glance g = retina.glance(*r.model, state, 0, rng, {});
    visit({*r.model, state, chair, om, g, leg, centre});
  }
}

Vec3 around(double angle, double range) {
  return range * Vec3(std::cos(angle), std::sin(angle), 0);
}

// Looks at a chair's legs from places around it: the strip crosses a leg under the much
// wider seat, so what is seen is a part of the chair (a leg), not the chair whole.
TEST(PartDetection, AChairsLegIsSeenAsAPartOfTheChair) {
  int legs = 0, looks = 0;
  lookAtChairLegs(
      10, 3, [](int j) { return around(-2.6 + 0.12 * j, 0.8 + 0.24 * j); },  // the robot's side
      [&](const ChairLook& look) {
        ++looks;
        legs += look.foundTheLegAsAPart() ? 1 : 0;
      });
  EXPECT_EQ(looks, 40);
  EXPECT_GE(legs, 30) << "of " << looks << " looks at the legs";
}

// Of the looks at the chair's legs (as lookAtChairLegs) that attend the leg aimed at
// (`focused`), how many stereo places at its own depth, within 15%.
int legsAtTheirDepth(int perLeg, std::uint64_t seed, const std::function<Vec3(int)>& place,
                     int& focused) {
  int right = 0;
  focused = 0;
  lookAtChairLegs(perLeg, seed, place, [&](const ChairLook& look) {
    const auto& obs = look.glance.look.observation;
    if (!obs || obs->truthInstance != look.chair || obs->truthPart != look.leg) return;
    ++focused;
    const double truth = (look.centre - eyePoses(look.model, look.state, 0).left).norm();
    if (std::abs(obs->region.depth - truth) < 0.15 * truth) ++right;
  });
  return right;
}

// The chair's four legs look alike in both strips: a leg's few dark pixels match another
// leg's about as well as its own. With the eyes verged on a leg, the leg in focus is placed
// by stereo at its own depth (within 15%), not at another leg's: 100 looks from the chair's
// front and left side, 1.5 to 3 m away.
TEST(PartDetection, StereoPlacesALegAtItsOwnDepthNotAtAnotherLegs) {
  int focused = 0;
  const int right = legsAtTheirDepth(
      25, 11, [](int j) { return around(-M_PI + 0.065 * j, 1.5 + 0.06 * j); }, focused);
  ASSERT_GE(focused, 20) << "looks that attended the leg aimed at";
  // 72 of 75 (with the ziggurat's noise; streams 11 to 16 give 431 of 440, 98.0%); with
  // Box–Muller's 74 of 74, 73 before two regions could not match one place of the right
  // strip, 71 before a lean of the wider window to another leg meant the vergence, 65 when
  // the region's best shift was taken without the wider context.
  EXPECT_GE(right, 0.95 * focused) << "of " << focused << " looks at a leg";
}

// Across the strip a leg is a few centimetres wide, the chair nearly half a metre: a region
// that narrow is a part of the chair even when the foveal view took in enough of the chair
// for the classifier to say "chair". 300 looks at the legs from all around, 0.8 to 3 m away.
TEST(PartDetection, ALegTheClassifierTakesForTheChairIsStillAPart) {
  int legs = 0, looks = 0;
  lookAtChairLegs(
      75, 23, [](int j) { return around(-M_PI + 0.083 * j, 0.8 + 0.03 * j); },
      [&](const ChairLook& look) {
        ++looks;
        legs += look.foundTheLegAsAPart() ? 1 : 0;
      });
  EXPECT_EQ(looks, 300);
  // 202 (194 on 18 December); 150 when the class alone decided (many looks see the seat
  // hide the leg).
  EXPECT_GE(legs, 185) << "of " << looks << " looks at the legs";
}

// A leg's few dark pixels can match another leg's in the right strip better than its own,
// but that place of the right strip already shows the other leg, matched there with a
// disparity near the vergence's: two regions are not both that place. 300 looks from all
// around the chair, 0.8 to 3 m away: the leg in focus is placed at its own depth (within
// 15%) in nearly every look that attends it.
TEST(PartDetection, TwoRegionsAreNotMatchedToTheSamePlaceOfTheRightStrip) {
  int focused = 0;
  const int right = legsAtTheirDepth(
      75, 31, [](int j) { return around(-M_PI + 0.083 * j, 0.8 + 0.03 * j); }, focused);
  ASSERT_GE(focused, 120) << "looks that attended the leg aimed at";
  // 136 of 143 (134 of 139 on 18 December); 129 when each region's best match was taken
  // alone.
  EXPECT_GE(right, 132) << "of " << focused << " looks at a leg";
}

// Stereo never puts a region behind the eyes: a shift whose two rays diverge meets them
// behind the head (above it, when the eyes look down at a leg), and among four alike legs
// such a shift can match about as well as the right one. 200 looks at the legs from all
// around the chair, 0.8 to 3 m away: every region of every look lies in front of the left
// eye and within the agent's range (6 m in the chair world).
TEST(PartDetection, NoRegionIsPlacedBehindTheEyes) {
  int regions = 0, behind = 0;
  lookAtChairLegs(
      50, 99, [](int j) { return around(-M_PI + 0.125 * j, 0.8 + 0.045 * j); },
      [&](const ChairLook& look) {
        const EyePoses eyes = eyePoses(look.model, look.state, 0);
        for (const Region& reg : look.glance.look.regions) {
          ++regions;
          const Vec3 offset = reg.position - eyes.left;
          if (offset.dot(eyes.leftDir) <= 0 || offset.norm() > 6.0) ++behind;  // the world's range
        }
      });
  ASSERT_GE(regions, 200);
  EXPECT_EQ(behind, 0) << "of " << regions << " regions";
}

}  // namespace
}  // namespace somod::runtime

namespace somod::runtime {
namespace {

// Looks at the door's handle `looks` times, from where `place(k)` says (an angle about the
// handle in radians, -pi/2 straight in front of the leaf, and a range in metres); counts
// the looks that report the handle, a part of the door, within 0.1 m of its centre.
int handleFound(int looks, std::uint64_t seed,
                const std::function<std::pair<double, double>(int)>& place) {
  const CompileResult r =
      compileWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/door.world.json");
  EXPECT_TRUE(r.ok());
  formats::Diagnostics d;
  const auto perceivers = makePerceivers(*r.model, "retina", d);
  EXPECT_TRUE(perceivers);
  if (!r.ok() || !perceivers) return 0;
  const auto& retina = static_cast<const RetinaPerceiver&>(perceivers->of(0));
  State state = makeState(*r.model);
  const int door = r.model->findInstance("door");
  const ObjectModel& om = r.model->objects[static_cast<std::size_t>(
      r.model->instances[static_cast<std::size_t>(door)].object)];
  const int handle = om.findPart("handle");
  EXPECT_GE(handle, 0);
  if (handle < 0) return 0;
  const Vec3 centre = om.parts[static_cast<std::size_t>(handle)]
                          .bounds
                          .transformed(state.instances[static_cast<std::size_t>(door)]
                                           .partWorld[static_cast<std::size_t>(handle)])
                          .center();
  int found = 0;
  for (int k = 0; k < looks; ++k) {
    const auto [angle, range] = place(k);
    test::aim(*r.model, state, centre + range * Vec3(std::cos(angle), std::sin(angle), 0), centre);
    Rng rng = Rng::stream(seed, static_cast<std::uint64_t>(k), 1);
    const RetinaPerceiver::Glance g = retina.glance(*r.model, state, 0, rng, {});
    if (g.percept && !g.percept->whole && g.percept->instance == door &&
        g.percept->part == handle && (g.percept->position - centre).norm() < 0.1)
      ++found;
  }
  return found;
}

// Looks at the door's handle from in front of the door: the handle is as bright as the leaf
// and only a few centimetres before it, so the strip does not cut it off by level or depth;
// its shading (a lit side, a shaded side) stands out of the leaf as an inset, whose edges
// close it off in the foveal view. It is reported as the handle, a part of the door, where
// it is; the strip's inset is not the handle's ground truth (perception never reads it).
TEST(PartDetection, ADoorsHandleIsSeenAsAPartOfTheDoor) {
  const int found = handleFound(
      20, 5, [](int k) { return std::make_pair(-M_PI / 2 + 0.07 * (k - 10), 0.7 + 0.08 * k); });
  EXPECT_GE(found, 14) << "of 20 looks at the handle";
}

// From near, or at a slant, the handle spans more pixels of the strip than an inset: its
// own edges cut it out of the leaf's run as a region of its own, which holds its lit side
// as an inset. That region is the handle too (an inset of the leaf), not a piece of leaf to
// look at whole: 300 looks 0.6 to 2.5 m away, up to 0.8 rad either side of straight on.
TEST(PartDetection, AHandleSeenFromNearOrAtASlantIsAPartToo) {
  const int found = handleFound(300, 17, [](int k) {
    // Spread evenly over the ranges and angles (golden-ratio steps).
    const double a = std::fmod(0.618034 * k, 1.0), b = std::fmod(0.381966 * k + 0.5, 1.0);
    return std::make_pair(-M_PI / 2 + 0.8 * (2 * b - 1), 0.6 + 1.9 * a);
  });
  // 273; 264 before such a region was an inset and before narrow regions were parts.
  EXPECT_GE(found, 268) << "of 300 looks at the handle";
}

// Each agent's scene is kept from look to look while nothing near it moves: a look after an
// object moved sees it where it is now, exactly as a perceiver that never looked before.
TEST(RetinaRuns, AKeptSceneFollowsWhatMoves) {
  const std::shared_ptr<const Model> model = compiled("grasp.world.json");
  const int cone = model->findInstance("cone");
  ASSERT_GE(cone, 0);
  formats::Diagnostics d;
  const auto kept = makePerceivers(*model, "retina", d);
  ASSERT_TRUE(kept);
  const auto& retina = static_cast<const RetinaPerceiver&>(kept->of(0));
  State state = makeState(*model);
  test::aim(*model, state, Vec3::Zero(),
            state.instances[static_cast<std::size_t>(cone)].bounds.center());
  auto glance = [&](const RetinaPerceiver& p) {
    Rng rng(3);
    return p.glance(*model, state, 0, rng, {}).look.left;
  };
  const RetinaImage before = glance(retina);
  EXPECT_EQ(glance(retina).intensity, before.intensity) << "the same scene, the same look";
  ASSERT_GT(std::count(before.instance.begin(), before.instance.end(), cone), 0);
  // The cone 0.3 m to the side (metres, in the world's frame), the rest where it was.
  for (Iso3& pose : state.instances[static_cast<std::size_t>(cone)].partWorld)
    pose.pretranslate(Vec3(0, 0.3, 0));
  const RetinaImage after = glance(retina);
  EXPECT_NE(after.instance, before.instance) << "the kept scene was not rebuilt";
  const auto fresh = makePerceivers(*model, "retina", d);
  ASSERT_TRUE(fresh);
  const RetinaImage first = glance(static_cast<const RetinaPerceiver&>(fresh->of(0)));
  EXPECT_EQ(after.intensity, first.intensity);
  EXPECT_EQ(after.instance, first.instance);
}

// A region matches every percept within three of its position errors, and strips' errors are
// tens of centimetres, so several percepts could be moved onto one region's place; the memory
// holds one percept per place (the printer world once held 57, most of them the same).
TEST(RetinaRuns, TheMemoryHoldsOnePerceptPerPlace) {
  std::size_t most = 0;
  const somod::test::WorldRun run = somod::test::runWorld(
      "worlds/printer.world.json", 0, 1000,
      [&](const somod::test::WorldRun& r) {
        const std::vector<Percept>& percepts = r.state.agents[0].percepts;
        most = std::max(most, percepts.size());
        for (std::size_t i = 0; i < percepts.size(); ++i)
          for (std::size_t j = i + 1; j < percepts.size(); ++j)
            ASSERT_GT((percepts[i].position - percepts[j].position).norm(), 0.01)
                << "tick " << r.state.tick << ": percepts " << i << " and " << j;
      },
      "retina");
  EXPECT_GE(most, 2u) << "more than one thing perceived at once";
  EXPECT_LE(most, 10u);
}

// With the eyes parallel (vergence 0) a region whose disparity falls back to the vergence's
// was placed 1,000 m away; that fallback now has to meet within the range as any shift does,
// so no region is kept far beyond it.
TEST(RetinaRuns, NoRegionIsPlacedFarBeyondTheRange) {
  std::shared_ptr<const Model> model = compiled("door.world.json");
  ASSERT_TRUE(model);
  formats::Diagnostics d;
  const auto perceivers = makePerceivers(*model, "retina", d);
  ASSERT_TRUE(perceivers);
  const auto& retina = static_cast<const RetinaPerceiver&>(perceivers->of(0));
  State state = makeState(*model);
  int regions = 0;
  for (int tick = 0; tick < 40; ++tick) {
    EXPECT_EQ(state.agents[0].vergence, 0.0) << "the eyes parallel while it walks off";
    Rng rng = Rng::stream(state.seed, state.tick, 0);
    for (const Region& r : retina.glance(*model, state, 0, rng, {}).look.regions) {
      ++regions;
      EXPECT_LE(r.depth, 2.0 * model->agents[0].perception.range) << "tick " << tick;
    }
    step(*model, state, *perceivers);
  }
  EXPECT_GT(regions, 40) << "the door in view";
}

}  // namespace
}  // namespace somod::runtime
