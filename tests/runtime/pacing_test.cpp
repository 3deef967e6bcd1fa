// The pacing of an agent's looks (perception.md, "Pacing"): how long percepts are remembered
// (`memory`), when a region is classified again (`refresh`), and saccades only on the agent's
// turns (`saccade_interval`), agents taking turns.
#include <gtest/gtest.h>

#include <set>

#include "somod/runtime/compile.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/step.h"

namespace somod::runtime {
namespace {

Model grasp() {
  const CompileResult r =
      compileWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/grasp.world.json");
  EXPECT_TRUE(r.ok());
  return r.ok() ? *r.model : Model{};
}

// What a run of the grasp world with these settings did, tick by tick.
struct Paced {
  std::set<long> classifiedOn;  // ticks on which the agent extracted and classified a region
  double oldestPercept = 0.0;   // seconds: the longest a percept went unseen and was kept
  MissionState::Status status = MissionState::Status::Running;
};

Paced run(const Model& model, std::int64_t ticks) {
  Paced out;
  formats::Diagnostics d;
  const auto perceivers = makePerceivers(model, "retina", d);
  EXPECT_TRUE(perceivers);
  if (!perceivers) return out;
  State state = makeState(model);
  StepTimes times;
  while (state.tick < ticks && !missionsEnded(state)) {
    const std::int64_t tick = state.tick;
    const double extracting = times.features;
    step(model, state, *perceivers, &times);
    // A look that classified a region spent time extracting its features; the others did not.
    if (times.features > extracting) out.classifiedOn.insert(static_cast<long>(tick));
    const double perceivedAt = static_cast<double>(tick) * model.timeStep;
    for (const Percept& p : state.agents[0].percepts)
      out.oldestPercept = std::max(out.oldestPercept, perceivedAt - p.seenAt);
  }
  out.status = state.agents[0].mission.status;
  return out;
}

TEST(Pacing, AnAgentSaccadesOnlyOnItsTurnsAndStillCompletesItsMission) {
  Model model = grasp();
  ASSERT_FALSE(model.agents.empty());
  const Paced every = run(model, 400);
  std::set<long> residues;
  for (long t : every.classifiedOn) residues.insert(t % 4);
  EXPECT_GT(residues.size(), 1u) << "unpaced, it classifies on any tick";

  model.agents[0].perception.saccadeInterval = 4 * model.timeStep;  // 0.08 s: every 4th tick
  const Paced paced = run(model, 20000);
  ASSERT_GT(paced.classifiedOn.size(), 5u);
  residues.clear();
  for (long t : paced.classifiedOn) residues.insert(t % 4);
  EXPECT_EQ(residues.size(), 1u) << "every classification on a tick of its turn";
  EXPECT_EQ(paced.status, MissionState::Status::Completed);
}

TEST(Pacing, AgentsTakeTheirTurnsStaggered) {
  Model model = grasp();
  ASSERT_FALSE(model.agents.empty());
  model.agents.resize(3, model.agents[0]);
  State state = makeState(model);
  for (AgentModel& a : model.agents) a.perception.saccadeInterval = 0.06;  // 3 ticks
  for (int agent = 0; agent < 3; ++agent) {
    std::vector<int> turns;
    for (state.tick = 0; state.tick < 9; ++state.tick)
      if (saccadeTurn(model, state, agent)) turns.push_back(static_cast<int>(state.tick));
    ASSERT_EQ(turns.size(), 3u) << "agent " << agent;
    EXPECT_EQ(turns[1] - turns[0], 3);
    EXPECT_EQ((turns[0] + agent) % 3, 0) << "agent " << agent << " a tick after the one before";
  }
  for (AgentModel& a : model.agents) a.perception.saccadeInterval = 0.001;  // under a tick
  for (state.tick = 0; state.tick < 3; ++state.tick) EXPECT_TRUE(saccadeTurn(model, state, 1));
  for (AgentModel& a : model.agents) a.perception.saccadeInterval = 0.0;
  for (state.tick = 0; state.tick < 3; ++state.tick) EXPECT_TRUE(saccadeTurn(model, state, 2));
}

TEST(Pacing, RefreshSaysWhenARegionSeenBeforeIsLookedAtAgain) {
  Model model = grasp();
  ASSERT_FALSE(model.agents.empty());
  formats::Diagnostics d;
  const auto perceivers = makePerceivers(model, "retina", d);
  ASSERT_TRUE(perceivers);
  const auto& eyes = dynamic_cast<const RetinaPerceiver&>(perceivers->of(0));
  State state = makeState(model);
  state.agents[0].tilt = -0.26;  // radians: onto the primitives on the counter
  step(model, state, *perceivers);
  const Rng rng = Rng::stream(state.seed, state.tick, 0);
  // The look's own regions, each remembered as classified half a second ago.
  Rng copy = rng;
  const RetinaPerceiver::Glance first = eyes.glance(model, state, 0, copy, {});
  ASSERT_FALSE(first.look.regions.empty());
  EXPECT_GE(first.look.focus, 0) << "nothing remembered: a region is looked at";
  std::vector<Percept> memory;
  for (const Region& r : first.look.regions) {
    Percept p;
    p.classIndex = 0;
    p.position = r.position;
    p.error = 0.01;
    p.seenAt = p.classifiedAt = state.time - 0.5;
    memory.push_back(p);
  }
  const auto focus = [&](double refresh, bool turn) {
    model.agents[0].perception.refresh = refresh;
    Rng same = rng;  // the same noise, so the same regions
    return eyes.glance(model, state, 0, same, memory, turn).look.focus;
  };
  EXPECT_EQ(focus(1.0, true), -1) << "all seen 0.5 s ago: fresh for a refresh of 1 s";
  EXPECT_GE(focus(0.25, true), 0) << "stale after 0.25 s";
  EXPECT_EQ(focus(0.25, false), -1) << "not its turn: no saccade";
}

TEST(Pacing, APerceptUnseenForLongerThanTheMemoryIsForgotten) {
  Model model = grasp();
  ASSERT_FALSE(model.agents.empty());
  const double kept = run(model, 3000).oldestPercept;
  ASSERT_GT(kept, 0.5) << "with the default 2.5 s, some percept goes unseen a while";
  model.agents[0].perception.memory = 0.5;
  EXPECT_LT(run(model, 3000).oldestPercept, 0.5);
}

}  // namespace
}  // namespace somod::runtime
