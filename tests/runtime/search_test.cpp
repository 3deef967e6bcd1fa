// How a find searches when what it looks for is not recognised where the agent stands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "run_util.h"
#include "somod/runtime/perceivers.h"

namespace somod::runtime {
namespace {

// The oracle's percepts, but an object farther than 1.6 m from the eyes is seen and not
// recognised: an unknown percept with class evidence, as a retina's look at something too
// small in the fovea gives.
void nearsighted(const Model& model, const State&, std::vector<Percept>& out) {
  for (Percept& p : out) {
    p.evidence.assign(model.classes.size(), 0.0);
    if (p.distance > 1.6) p.classIndex = -1;
  }
}

// The sphere stands on a counter 3.35 m ahead; the agent recognises nothing farther than
// 1.6 m. After a full turn with nothing found it walks up to the unknown thing, to 1.2 m
// from it, and recognises the sphere there, where the vantage points 1 m from its start
// would have left it 2.3 m away or more.
TEST(Search, SomethingUnknownIsLookedAtFromNearer) {
  std::vector<double> eyesOff;  // degrees between the gaze and the sphere while going nearer
  const test::WorldRun run = test::runWorldWith(
      std::string(SOMOD_TESTS_DIR) + "/runtime/worlds/closer_look.world.json", 0, 6000,
      [&](const test::WorldRun& r) {
        const MissionState& m = r.state.agents[0].mission;
        if (!m.goingCloser) return;
        const EyePoses eyes = eyePoses(*r.model, r.state, 0);
        const Vec3 gaze = eyes.gaze.normalized();
        const Vec3 to = (m.closerAt - eyes.center).normalized();
        eyesOff.push_back(std::acos(std::clamp(gaze.dot(to), -1.0, 1.0)) * 180.0 / M_PI);
      },
      [](const Model&, std::string&) { return std::make_unique<test::EditedOracle>(nearsighted); });
  ASSERT_EQ(run.state.agents.size(), 1u);
  EXPECT_EQ(run.state.agents[0].mission.status, MissionState::Status::Completed) << run.eventLog();
  EXPECT_TRUE(run.hasEvent("searching", "going nearer to look at it")) << run.eventLog();
  EXPECT_FALSE(run.hasEvent("searching", "moving to")) << "no vantage point was needed";
  EXPECT_LT(run.state.time, 25.0) << "found on the first walk, after one full turn (12.6 s)";
  ASSERT_FALSE(eyesOff.empty());
  EXPECT_LT(eyesOff.back(), 5.0) << "the eyes on the unknown thing while going nearer";
}

}  // namespace
}  // namespace somod::runtime
