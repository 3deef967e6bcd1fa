// The pacing of an agent's looks (perception.md, "Pacing"): how long percepts are remembered
// (`memory`), when a region is classified again (`refresh`), and how long an agent waits after
// a look that classified a region before its next saccade (`saccade_interval`).
#include <gtest/gtest.h>

#include <functional>
#include <set>

#include <sstream>

#include "somod/runtime/compile.h"
#include "somod/runtime/output.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/step.h"

namespace somod::runtime {
namespace {

Model sample(const std::string& world) {
  const CompileResult r = compileWorldFile(std::string(SOMOD_SAMPLES_DIR) + "/worlds/" + world);
  EXPECT_TRUE(r.ok()) << world;
  return r.ok() ? *r.model : Model{};
}

Model grasp() {
  return sample("grasp.world.json");
}

// What a run of the grasp world with these settings did, tick by tick.
struct Paced {
  std::set<long> classifiedOn;  // ticks on which the agent extracted and classified a region
  std::set<long> recognisedOn;  // of those, the ones whose percept it kept (a known class)
  double oldestPercept = 0.0;   // seconds: the longest a percept went unseen and was kept
  MissionState::Status status = MissionState::Status::Running;
};

// Runs the model's agents with their retinas until their missions end or `ticks`; `watch`
// sees the state after each tick, the tick it was and the step's phase times so far.
State runTicks(const Model& model, std::int64_t ticks,
               const std::function<void(const State&, std::int64_t, const StepTimes&)>& watch) {
  formats::Diagnostics d;
  const auto perceivers = makePerceivers(model, "retina", d);
  EXPECT_TRUE(perceivers);
  State state = makeState(model);
  StepTimes times;
  while (perceivers && state.tick < ticks && !missionsEnded(state)) {
    const std::int64_t tick = state.tick;
    step(model, state, *perceivers, &times);
    watch(state, tick, times);
  }
  return state;
}

Paced run(const Model& model, std::int64_t ticks) {
  Paced out;
  double extracting = 0.0;
  const State end =
      runTicks(model, ticks, [&](const State& state, std::int64_t tick, const StepTimes& times) {
        // A look that classified a region spent time extracting its features; the others did not.
        if (times.features > extracting) out.classifiedOn.insert(static_cast<long>(tick));
        extracting = times.features;
        const double perceivedAt = static_cast<double>(tick) * model.timeStep;
        for (const Percept& p : state.agents[0].percepts) {
          out.oldestPercept = std::max(out.oldestPercept, perceivedAt - p.seenAt);
          if (p.classifiedAt == perceivedAt && p.classIndex >= 0)
            out.recognisedOn.insert(static_cast<long>(tick));
        }
      });
  out.status = end.agents[0].mission.status;
  return out;
}

// Ticks of `paced.classifiedOn` fewer than `ticks` after one of `paced.recognisedOn`.
int tooSoon(const Paced& paced, long ticks) {
  int n = 0;
  for (long t : paced.recognisedOn)
    for (long u = t + 1; u < t + ticks; ++u) n += static_cast<int>(paced.classifiedOn.count(u));
  return n;
}

TEST(Pacing, AnAgentWaitsAfterALookThatRecognisedAndStillCompletesItsMission) {
  Model model = grasp();
  ASSERT_FALSE(model.agents.empty());
  // A refresh shorter than a tick: what was classified a tick ago is stale, so an unpaced
  // agent looks again at once (with the default 1 s its memory, fused over ticks, keeps what
  // it saw fresh, and it seldom would).
  model.agents[0].perception.refresh = 0.5 * model.timeStep;
  const Paced every = run(model, 1000);
  EXPECT_GT(tooSoon(every, 4), 0) << "unpaced, it may look again on the next tick";

  model.agents[0].perception.saccadeInterval = 4 * model.timeStep;  // 0.08 s: 4 ticks
  const Paced paced = run(model, 20000);
  ASSERT_GT(paced.recognisedOn.size(), 5u);
  EXPECT_EQ(tooSoon(paced, 4), 0) << "no look within 4 ticks of one that recognised";
  EXPECT_EQ(paced.status, MissionState::Status::Completed);
}

TEST(Pacing, TheIntervalCountsFromTheLastClassificationRemembered) {
  Model model = grasp();
  ASSERT_FALSE(model.agents.empty());
  State state = makeState(model);
  state.tick = 100;
  state.time = 2.0;  // seconds
  Percept p;
  p.classIndex = 0;
  p.classifiedAt = 1.94;  // three ticks ago
  const std::vector<Percept> memory{p};
  model.agents[0].perception.saccadeInterval = 0.08;
  EXPECT_FALSE(saccadeAllowed(model, state, 0, memory));
  EXPECT_TRUE(saccadeAllowed(model, state, 0, {})) << "nothing classified: it may look";
  p.classifiedAt = 1.92;  // four ticks ago
  EXPECT_TRUE(saccadeAllowed(model, state, 0, {p}));
  model.agents[0].perception.saccadeInterval = 0.0;
  EXPECT_TRUE(saccadeAllowed(model, state, 0, memory));
  model.agents[0].perception.saccadeInterval = 0.009;  // under half a tick
  EXPECT_TRUE(saccadeAllowed(model, state, 0, memory));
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
  EXPECT_EQ(focus(0.25, false), -1) << "not allowed a saccade: none";
}

TEST(Pacing, APerceptUnseenForLongerThanTheMemoryIsForgotten) {
  Model model = grasp();
  ASSERT_FALSE(model.agents.empty());
  const double kept = run(model, 3000).oldestPercept;
  ASSERT_GT(kept, 0.5) << "with the default 2.5 s, some percept goes unseen a while";
  model.agents[0].perception.memory = 0.5;
  EXPECT_LT(run(model, 3000).oldestPercept, 0.5);
}

Model lift() {
  return sample("lift.world.json");
}

// A run of every agent: its trace, and on each tick how many agents classified a region
// they then remembered.
struct Shared {
  std::string trace;
  int mostAtOnce = 0;
  bool completed = false;
};

Shared runAll(const Model& model, std::int64_t ticks) {
  Shared out;
  std::ostringstream trace;
  TraceWriter writer(trace);
  const State end =
      runTicks(model, ticks, [&](const State& state, std::int64_t tick, const StepTimes&) {
        writer.write(model, state);
        const double perceivedAt = static_cast<double>(tick) * model.timeStep;
        int classified = 0;
        for (const AgentState& a : state.agents)
          classified += std::any_of(a.percepts.begin(), a.percepts.end(), [&](const Percept& p) {
            return p.classifiedAt == perceivedAt;
          });
        out.mostAtOnce = std::max(out.mostAtOnce, classified);
      });
  out.trace = trace.str();
  out.completed = !end.agents.empty();
  for (const AgentState& a : end.agents)
    out.completed &= a.mission.status == MissionState::Status::Completed;
  return out;
}

TEST(Pacing, ABudgetOfSaccadesPerTickIsSharedByTheAgents) {
  Model model = lift();
  ASSERT_EQ(model.agents.size(), 3u);
  const Shared free = runAll(model, 20000);
  EXPECT_GE(free.mostAtOnce, 2) << "without a budget, agents classify on the same tick";
  EXPECT_TRUE(free.completed);
  model.saccadesPerTick = 1;
  const Shared one = runAll(model, 20000);
  EXPECT_EQ(one.mostAtOnce, 1) << "one saccade a tick for the three";
  EXPECT_TRUE(one.completed) << "every rider still rides";
  EXPECT_NE(one.trace, free.trace);
}

TEST(Pacing, ABudgetNoSmallerThanTheCrowdChangesNothing) {
  Model model = lift();
  ASSERT_EQ(model.agents.size(), 3u);
  const Shared free = runAll(model, 600);
  model.saccadesPerTick = 3;
  const Shared budgeted = runAll(model, 600);
  ASSERT_FALSE(free.trace.empty());
  EXPECT_EQ(budgeted.trace, free.trace) << "every agent that wants a saccade gets it";
}

}  // namespace
}  // namespace somod::runtime
