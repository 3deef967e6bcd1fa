// One tick of the runtime (the paper's Figure 2): near objects, sensing, reasoning, acting,
// objects. Agent-local phases run in parallel; everything that touches shared objects runs
// in a fixed order, so a seed gives the same run on any number of threads.
#include <algorithm>
#include <chrono>
#include <numeric>

#include "agent/agent.h"
#include "mission/mission.h"
#include "reasoning/reasoning.h"
#include "somod/runtime/step.h"
#include "state/internal.h"
#include "state/near.h"

namespace somod::runtime {

namespace {

constexpr std::uint64_t kOdometryStream = 1ULL
                                          << 40;  // keeps odometry draws apart from perception's
// Agents' perception is spread over threads when it is costly (rendering retinas) and there
// are at least this many agents. The other per-agent phases cost a few microseconds per
// agent: measured, threads cost them more than they give (BM_Tick, docs/running.md).
constexpr int kParallelAgents = 4;
constexpr int kParallelNear = 64;  // agents with retinas: fewer near lists are not worth it

void advanceObjects(const Model& model, State& state, double dt) {
  for (std::size_t i = 0; i < state.instances.size(); ++i) {
    InstanceState& is = state.instances[i];
    for (Play& p : is.plays) {
      if (p.done) continue;
      bool reached = true;
      for (std::size_t k = 0; k < p.targets.size(); ++k) {
        const auto [action, target] = p.targets[k];
        const int owner = is.actionOwner[static_cast<std::size_t>(action)];
        double& value = is.actions[static_cast<std::size_t>(action)];
        if (owner == p.id) {
          value = detail::approach(value, target, p.speeds[k] * dt);
          is.changed = true;
          if (value == target) is.actionOwner[static_cast<std::size_t>(action)] = -1;
        }
        // A later play toward the same target carries this one along; toward another target
        // (or stopped) it interrupts it: the move counts as over.
        const auto driver = std::find_if(is.plays.begin(), is.plays.end(),
                                         [&](const Play& q) { return q.id == owner; });
        bool sameTarget = false;
        if (owner != p.id && driver != is.plays.end())
          for (const auto& [a2, t2] : driver->targets) sameTarget |= a2 == action && t2 == target;
        if (value != target && (owner == p.id || sameTarget)) reached = false;
      }
      p.done = reached;
    }
    is.plays.erase(
        std::remove_if(is.plays.begin(), is.plays.end(), [](const Play& p) { return p.done; }),
        is.plays.end());
  }
  // Attached parts follow the palms.
  for (std::size_t k = 0; k < state.agents.size(); ++k) {
    AgentState& a = state.agents[k];
    const BodyModel& body = model.agents[k].body;
    for (std::size_t arm = 0; arm < a.arms.size(); ++arm) {
      const ArmState& s = a.arms[arm];
      if (s.attachedPart < 0) continue;
      InstanceState& is = state.instances[static_cast<std::size_t>(s.attachedInstance)];
      is.placed[static_cast<std::size_t>(s.attachedPart)] =
          detail::palmPose(body.arms[arm], detail::bodyPose(a), s.joints) * s.attachOffset;
      is.changed = true;
    }
  }
  for (std::size_t i = 0; i < state.instances.size(); ++i)
    if (state.instances[i].changed) detail::updateInstancePoses(model, state, static_cast<int>(i));
  // Agents standing on a moving position ride with it; haptics.
  for (std::size_t k = 0; k < state.agents.size(); ++k) {
    AgentState& a = state.agents[k];
    if (a.standingInstance >= 0 && !a.walk.active) {
      const Vec3 p =
          detail::positionPose(model, state, a.standingInstance, a.standingPosition, a.standingSlot)
              .translation();
      a.x = p.x();
      a.y = p.y();
      a.z = p.z();
    }
    a.contact = false;
    a.heldMass = 0.0;
    for (const ArmState& s : a.arms) {
      if (s.mode == ArmState::Mode::Holding || s.attachedPart >= 0) a.contact = true;
      if (s.attachedPart < 0) continue;
      const ObjectModel& om = model.objects[static_cast<std::size_t>(
          model.instances[static_cast<std::size_t>(s.attachedInstance)].object)];
      std::vector<int> stack{s.attachedPart};
      while (!stack.empty()) {
        const int part = stack.back();
        stack.pop_back();
        a.heldMass += om.parts[static_cast<std::size_t>(part)].mass;
        for (int child : om.parts[static_cast<std::size_t>(part)].children) stack.push_back(child);
      }
    }
  }
}

void flushNotes(State& state) {
  for (std::size_t k = 0; k < state.agents.size(); ++k) {
    for (std::string& note : state.agents[k].notes)
      detail::emit(state, static_cast<int>(k), "note", std::move(note));
    state.agents[k].notes.clear();
  }
}

// The tick's perception when the world shares out its saccades (saccades_per_tick,
// perception.md "Pacing"): every agent looks without a saccade and says whether it wants one;
// those that last classified something longest ago (among equals, a rota that moves on each
// tick) get one, up to the budget, and look again with it; the others keep their first look.
// Deciding between the two phases, in one thread, keeps a seed's run the same whatever the
// threads.
void perceiveWithinBudget(const Model& model, const State& state, Perceiver& perceiver,
                          bool threads, std::vector<std::vector<Percept>>& percepts) {
  const int n = static_cast<int>(state.agents.size());
  std::vector<Perceiver::Wish> wishes(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(dynamic, 1) if (threads)
  for (int i = 0; i < n; ++i)
    wishes[static_cast<std::size_t>(i)] = perceiver.prepare(
        model, state, i, Rng::stream(state.seed, state.tick, static_cast<std::uint64_t>(i)));
  std::vector<int> wanting;
  for (int i = 0; i < n; ++i)
    if (wishes[static_cast<std::size_t>(i)].saccade) wanting.push_back(i);
  const auto turn = [&](int i) { return ((i - state.tick) % n + n) % n; };
  std::sort(wanting.begin(), wanting.end(), [&](int x, int y) {
    const double a = wishes[static_cast<std::size_t>(x)].lastClassified;
    const double b = wishes[static_cast<std::size_t>(y)].lastClassified;
    return a != b ? a < b : turn(x) < turn(y);
  });
  std::vector<char> granted(static_cast<std::size_t>(n), 0);
  for (std::size_t k = 0; k < wanting.size() && k < static_cast<std::size_t>(model.saccadesPerTick);
       ++k)
    granted[static_cast<std::size_t>(wanting[k])] = 1;
#pragma omp parallel for schedule(dynamic, 1) if (threads)
  for (int i = 0; i < n; ++i) {
    Rng rng = Rng::stream(state.seed, state.tick, static_cast<std::uint64_t>(i));
    perceiver.finish(model, state, i, rng, granted[static_cast<std::size_t>(i)] != 0,
                     percepts[static_cast<std::size_t>(i)]);
  }
}

}  // namespace

void step(const Model& model, State& state, Perceiver& perceiver) {
  step(model, state, perceiver, nullptr);
}

void step(const Model& model, State& state, Perceiver& perceiver, StepTimes* times) {
  using Clock = std::chrono::steady_clock;
  Clock::time_point mark = times ? Clock::now() : Clock::time_point();
  auto lap = [&](double StepTimes::*phase) {
    if (!times) return;
    const Clock::time_point now = Clock::now();
    (*times).*phase += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  state.events.clear();
  const double dt = model.timeStep;
  const int n = static_cast<int>(state.agents.size());
  for (InstanceState& is : state.instances) is.changed = false;

  detail::SpatialGrid grid;
  grid.build(state);
  // Each agent's near list is its own (the grid and the instances are only read). On both
  // threads only when perception keeps them busy anyway: with the oracle, waking the second
  // thread for the near lists alone made them slower (BM_Tick/1000: 0.75 to 0.88 ms).
  const bool threads = perceiver.costly() && n >= kParallelAgents;
#pragma omp parallel for schedule(static) if (threads && n >= kParallelNear)
  for (int i = 0; i < n; ++i) detail::updateNear(model, state, grid, i);
  lap(&StepTimes::near);

  std::vector<std::vector<Percept>> percepts(static_cast<std::size_t>(n));
  if (model.saccadesPerTick > 0 && perceiver.costly()) {
    perceiveWithinBudget(model, state, perceiver, threads, percepts);
  } else {
#pragma omp parallel for schedule(dynamic, 1) if (threads)
    for (int i = 0; i < n; ++i) {
      Rng rng = Rng::stream(state.seed, state.tick, static_cast<std::uint64_t>(i));
      perceiver.perceive(model, state, i, rng, percepts[static_cast<std::size_t>(i)]);
    }
  }
  for (int i = 0; i < n; ++i)
    state.agents[static_cast<std::size_t>(i)].percepts =
        std::move(percepts[static_cast<std::size_t>(i)]);
  lap(&StepTimes::sense);
  if (times) {
    const Perceiver::StageSeconds stages = perceiver.takeStageSeconds();
    times->features += stages.features;
    times->classify += stages.classify;
  }

  // Reasoning touches shared objects: one agent after another, the more important first.
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  auto priority = [&](int i) {
    const AgentState& a = state.agents[static_cast<std::size_t>(i)];
    const auto& tasks = model.agents[static_cast<std::size_t>(i)].tasks;
    return a.mission.task < static_cast<int>(tasks.size())
               ? tasks[static_cast<std::size_t>(a.mission.task)].priority
               : 0;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return priority(x) > priority(y); });
  for (int i : order) {
    detail::replanWalk(model, state, i);
    detail::advanceMission(model, state, i);
    detail::advanceRun(model, state, i);
  }
  lap(&StepTimes::reason);

  for (int i = 0; i < n; ++i) {
    Rng rng = Rng::stream(state.seed, state.tick, kOdometryStream + static_cast<std::uint64_t>(i));
    detail::walkStep(model, state, i, dt, rng);
    detail::gazeStep(model, state, i, dt);
    for (std::size_t arm = 0; arm < state.agents[static_cast<std::size_t>(i)].arms.size(); ++arm)
      detail::armStep(model, state, i, static_cast<int>(arm), dt);
  }
  flushNotes(state);
  lap(&StepTimes::act);
  advanceObjects(model, state, dt);
  lap(&StepTimes::objects);
  ++state.tick;
  state.time = static_cast<double>(state.tick) * dt;
}

bool missionsEnded(const State& state) {
  return std::all_of(state.agents.begin(), state.agents.end(), [](const AgentState& a) {
    return a.mission.status != MissionState::Status::Running;
  });
}

}  // namespace somod::runtime
