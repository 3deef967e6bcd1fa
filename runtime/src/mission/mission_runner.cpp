// The mission runner: the paper's global plan. Tasks run in order; a more important task
// whose object enters the dexterous workspace preempts the current one.
#include <array>
#include <cmath>
#include <sstream>

#include "../agent/agent.h"
#include "../reasoning/reasoning.h"
#include "../state/internal.h"
#include "mission.h"
#include "somod/runtime/perceiver.h"
#include "somod/runtime/queries.h"

namespace somod::runtime::detail {

namespace {

using Kind = formats::MissionStep::Kind;
enum class Result { Done, Blocked, Failed };

constexpr double kSearchRate = 0.5;  // rad/s the gaze sweeps round while searching
// While it sweeps round the gaze also nods between these tilts (radians) once per period
// (seconds), so that a 1D retina's strip crosses objects on the floor, on tables and higher.
// Standing at something (within kStandingAt of its bounds) the nod goes lower, at the same
// tilt speed: an object on a counter 0.3 to 0.5 m beside the agent at it lies below -0.75.
constexpr double kSearchTiltHigh = -0.05, kSearchTiltLow = -0.75, kSearchNod = 1.2;
constexpr double kSearchTiltLowAt = -1.0, kStandingAt = 0.5;  // radians, metres
constexpr double kWorkspaceMargin = 0.5;  // metres beyond the arms' reach and the body
// After each full turn of the sweep with nothing found the searcher walks this far (metres)
// to another vantage point: an object right beside it (on a counter it stands at) can lie
// below the lowest tilt of the nod, or keep being hidden.
constexpr double kVantageStep = 1.0;
// Each round of the four vantage points with nothing found, the next round goes a step
// farther, up to this many steps: an object hidden from every place within a step of where
// the search began (behind another) is seen from nearer or from the side.
constexpr int kRounds = 3;
// After a full turn with nothing found, something the eyes saw but could not classify
// (an unknown percept) farther than kCloserFrom is walked up to, to kCloserTo from it, the
// eyes on it: nearer, it fills more of the fovea and what hid part of it hides less. At most
// kCloserLooks times a search, never twice to within kCloserApart of the same place.
constexpr double kCloserFrom = 1.8, kCloserTo = 1.2, kCloserApart = 0.5;  // metres
constexpr int kCloserLooks = 2;

std::string fixed(double x, int digits = 1) {
  std::ostringstream s;
  s.precision(digits);
  s << std::fixed << x;
  return s.str();
}

std::string where(const Vec3& p) {
  return "(" + fixed(p.x(), 2) + ", " + fixed(p.y(), 2) + ")";
}

double workspace(const AgentModel& am) {
  double reach = 0;
  for (const ArmModel& arm : am.body.arms)
    reach = std::max(reach, arm.reach + arm.shoulder.head<2>().norm());
  return reach + kWorkspaceMargin;
}

// Whether a percept shows an instance of a class: classified as that class, and the smart
// object its place fetches is of that class, whole or by a part (a chair's leg whose view the
// classifier took for the chair). The fetched object's own description has the last word: a
// part classified as another class (a door's handle as a cylinder) is not a cylinder to
// find, nor is an object taken for another (a sphere, or a bottle, seen as a cylinder).
bool shows(const Model& model, const Percept& p, int classIndex) {
  return p.classIndex == classIndex && p.instance >= 0 &&
         model.objectOf(p.instance).classIndex == classIndex;
}

bool hasTag(const Model& model, int instance, const std::string& tag) {
  if (tag.empty()) return true;
  const auto& tags = model
                         .objects[static_cast<std::size_t>(
                             model.instances[static_cast<std::size_t>(instance)].object)]
                         .definition->description.tags;
  return std::find(tags.begin(), tags.end(), tag) != tags.end();
}

std::string describe(const Model& model, const Percept& p) {
  return model.classes[static_cast<std::size_t>(p.classIndex)] + " (" +
         model.instances[static_cast<std::size_t>(p.instance)].name + ") " + fixed(p.distance) +
         " m away, " + (p.whole ? "whole" : "part") + ", confidence " + fixed(p.confidence, 2);
}

struct Runner {
  const Model& model;
  State& state;
  int agent;
  const AgentModel& am;
  AgentState& a;
  MissionState& m;

  void fail(const std::string& why) {
    m.status = MissionState::Status::Failed;
    m.failure = "task '" + am.tasks[static_cast<std::size_t>(m.task)].name + "': " + why;
    stopRun(model, state, agent, "failed", "the mission failed");
    a.walk.active = false;
    emit(state, agent, "mission-failed", "mission " + am.missionName + " failed: " + m.failure);
  }

  void enterStep(int step) {
    m.step = step;
    m.stepBegun = false;
    m.stepStart = state.time;
  }

  // The next step wants this behaviour: prefer candidates that can serve it now.
  std::string nextBehaviour() const {
    const TaskModel& task = am.tasks[static_cast<std::size_t>(m.task)];
    const std::size_t next = static_cast<std::size_t>(m.step) + 1;
    return next < task.steps.size() && task.steps[next].kind == Kind::Use
               ? task.steps[next].behaviour
               : "";
  }

  Result find(const StepModel& s) {
    if (!m.stepBegun) {
      m.stepBegun = true;
      m.searchClock = 0;
      m.searchHeading = a.yaw + a.pan;
      m.searchMoves = 0;
      m.searchTurns = 0;
      m.searchFrom = Vec3(a.x, a.y, 0.0);
      m.searchAway = awayFromNearest();
      m.closerLooks = 0;
      m.goingCloser = false;
      emit(state, agent, "searching",
           "looking for a " + s.className + (s.tag.empty() ? "" : " tagged " + s.tag));
    }
    // The nearest match, preferring one whose behaviour (for the next 'use') is available
    // now; an unavailable one still counts: 'use' then says why and waits its turn.
    const std::string wanted = nextBehaviour();
    const Percept* best = nullptr;
    bool bestAvailable = false;
    for (const Percept& p : a.percepts) {
      if (!shows(model, p, s.classIndex) || p.distance > s.within ||
          !hasTag(model, p.instance, s.tag))
        continue;
      bool available = true;
      if (!wanted.empty()) {
        const ObjectModel& om = model.objects[static_cast<std::size_t>(
            model.instances[static_cast<std::size_t>(p.instance)].object)];
        const int b = om.findBehaviour(wanted);
        if (b < 0) continue;
        available = claimRefusal(model, state, -1, p.instance, b).empty();
      }
      if (best == nullptr || (available && !bestAvailable) ||
          (available == bestAvailable && p.distance < best->distance)) {
        best = &p;
        bestAvailable = available;
      }
    }
    if (best != nullptr) {
      m.target = best->instance;
      a.gazeActive = false;
      stopVantageWalk();  // found on the way to a vantage point
      emit(state, agent, "object-found", "found " + describe(model, *best));
      return Result::Done;
    }
    if (s.timeout && state.time - m.stepStart > *s.timeout) {
      stopVantageWalk();
      m.failure = "did not find a " + s.className + " within " + fixed(*s.timeout) + " s";
      return Result::Failed;
    }
    // Search: the gaze sweeps round; beyond the neck's range the body turns with it.
    m.searchClock += model.timeStep;
    if (m.goingCloser && !a.walk.active) m.goingCloser = false;  // there, or no way there
    goCloserToSomethingUnknown();
    moveOnAfterFullTurns();
    const EyePoses eyes = eyePoses(model, state, agent);
    if (m.goingCloser) {  // the eyes on what it goes to look at
      lookAt(state, agent, m.closerAt);
      return Result::Blocked;
    }
    const double heading = m.searchHeading + kSearchRate * m.searchClock;
    const double low = standingAtSomething() ? kSearchTiltLowAt : kSearchTiltLow;
    const double period = kSearchNod * (kSearchTiltHigh - low) / (kSearchTiltHigh - kSearchTiltLow);
    const double phase = std::fmod(m.searchClock / period, 1.0);
    const double tilt =
        kSearchTiltHigh + (low - kSearchTiltHigh) * (1.0 - std::abs(2.0 * phase - 1.0));
    const Vec3 dir(std::cos(heading) * std::cos(tilt), std::sin(heading) * std::cos(tilt),
                   std::sin(tilt));
    lookAt(state, agent, eyes.center + 3.0 * dir);
    return Result::Blocked;
  }

  // Whether an object's bounds come within kStandingAt of the agent's centre on the floor.
  bool standingAtSomething() const {
    for (const auto& [instance, distance] : a.near) {
      (void)distance;
      const Aabb& b = state.instances[static_cast<std::size_t>(instance)].bounds;
      if (b.empty()) continue;
      const double dx = std::max({b.min.x() - a.x, 0.0, a.x - b.max.x()});
      const double dy = std::max({b.min.y() - a.y, 0.0, a.y - b.max.y()});
      if (std::hypot(dx, dy) < kStandingAt) return true;
    }
    return false;
  }

  // The unit floor direction from the nearest object to the agent; straight back when
  // nothing is near (or the agent stands at the object's origin).
  Vec3 awayFromNearest() const {
    if (!a.near.empty()) {
      const InstanceState& is = state.instances[static_cast<std::size_t>(a.near[0].first)];
      if (!is.partWorld.empty()) {
        const Vec3 d(a.x - is.partWorld[0].translation().x(),
                     a.y - is.partWorld[0].translation().y(), 0.0);
        if (d.norm() > 1e-6) return d.normalized();
      }
    }
    return Vec3(std::cos(a.yaw + M_PI), std::sin(a.yaw + M_PI), 0.0);
  }

  // A search that ends stops the walk it started, if any.
  void stopVantageWalk() {
    if (m.searchMoves > 0 || m.closerLooks > 0) a.walk.active = false;
    m.goingCloser = false;
  }

  // After the search's first full turn, and with no walk of it under way: the nearest
  // unknown percept farther than kCloserFrom, not near the place of an earlier closer look,
  // is walked up to, to kCloserTo from it on the line from the agent. The full turns count
  // on from there, so that the next vantage point waits for a turn from the nearer place.
  // Full turns of the sweep since the search began.
  int fullTurns() const { return static_cast<int>(m.searchClock * kSearchRate / (2.0 * M_PI)); }

  void goCloserToSomethingUnknown() {
    const int turns = fullTurns();
    if (turns < 1 || a.walk.active || m.closerLooks >= kCloserLooks) return;
    const Vec3 at(a.x, a.y, 0.0);
    const Percept* nearest = nullptr;
    double best = 1e18;
    for (const Percept& p : a.percepts) {
      const double d = (p.position - at).head<2>().norm();  // on the floor
      if (p.classIndex >= 0 || p.evidence.empty() || d <= kCloserFrom || d >= best) continue;
      if (m.closerLooks > 0 && (p.position - m.closerAt).head<2>().norm() < kCloserApart) continue;
      best = d;
      nearest = &p;
    }
    if (nearest == nullptr) return;
    const Vec3 floor(nearest->position.x(), nearest->position.y(), 0.0);
    const Vec3 goal = floor + kCloserTo * (at - floor).normalized();
    ++m.closerLooks;
    m.closerAt = nearest->position;
    startWalk(model, state, agent, goal, std::nullopt, Vec3::Zero(), -1);
    m.goingCloser = a.walk.active;
    if (m.goingCloser) m.searchTurns = std::max(m.searchTurns, turns);
    emit(state, agent, "searching",
         a.walk.active ? "something unknown at " + where(floor) + ", " + fixed(best, 2) +
                             " m away: going nearer to look at it"
                       : "something unknown at " + where(floor) + ", and no way nearer (" +
                             a.walk.failure + ")");
  }

  // After each full turn of the sweep with nothing found (and no walk of the search under
  // way), walks to the next vantage point, kVantageStep metres from where the search began:
  // away from what was nearest then, a quarter turn left of that, right, behind, and round
  // again, each round a step farther out, kRounds steps at most. The searcher so stays near
  // where it began: far from everything a noisy eye recognises nothing; but what every place
  // of the first round sees hidden behind something is seen from the side in the next. (It
  // went back to where it began between two vantage points until 22 December: a full turn
  // more each time, from a place it had already looked from.) A vantage point with no path
  // is skipped (the next turn tries the next). The gaze goes on sweeping meanwhile.
  void moveOnAfterFullTurns() {
    const int turns = fullTurns();
    if (turns <= m.searchTurns || a.walk.active) return;
    m.searchTurns = turns;
    static constexpr std::array<double, 4> kTurns = {0.0, 0.5 * M_PI, -0.5 * M_PI, M_PI};
    const double turn = kTurns[static_cast<std::size_t>(m.searchMoves) % kTurns.size()];
    const double radius =
        kVantageStep * std::min(1 + m.searchMoves / static_cast<int>(kTurns.size()), kRounds);
    const Vec3 goal =
        m.searchFrom + radius * (Eigen::AngleAxisd(turn, Vec3::UnitZ()) * m.searchAway);
    ++m.searchMoves;
    startWalk(model, state, agent, goal, std::nullopt, Vec3::Zero(), -1);
    emit(state, agent, "searching",
         a.walk.active ? "nothing after a full turn: moving to " + where(goal) + " to look again"
                       : "nothing after a full turn, and no way to " + where(goal) + " (" +
                             a.walk.failure + "): turning on");
  }

  Result use(const StepModel& s) {
    if (m.target < 0) {
      m.failure = "'use " + s.behaviour + "' has no object: no find before it found one";
      return Result::Failed;
    }
    const ObjectModel& om = model.objects[static_cast<std::size_t>(
        model.instances[static_cast<std::size_t>(m.target)].object)];
    const int b = om.findBehaviour(s.behaviour);
    if (!m.stepBegun) {
      if (b < 0) {
        m.failure = model.instances[static_cast<std::size_t>(m.target)].name +
                    " has no behaviour '" + s.behaviour + "'";
        return Result::Failed;
      }
      const std::string refusal = startBehaviour(model, state, agent, m.target, b);
      if (!refusal.empty()) {
        if (refusal != m.lastRefusal)
          emit(state, agent, "claim-refused", "claim refused: " + refusal);
        m.lastRefusal = refusal;
        if (s.timeout && state.time - m.stepStart > *s.timeout) {
          m.failure = "could not use " + behaviourName(model, m.target, b) + " within " +
                      fixed(*s.timeout) + " s: " + refusal;
          return Result::Failed;
        }
        return Result::Blocked;
      }
      m.lastRefusal.clear();
      m.stepBegun = true;
      return Result::Blocked;
    }
    if (a.run.active) {
      if (s.timeout && state.time - m.stepStart > *s.timeout) {
        stopRun(model, state, agent, "failed", "timed out");
        m.failure =
            behaviourName(model, m.target, b) + " took longer than " + fixed(*s.timeout) + " s";
        return Result::Failed;
      }
      return Result::Blocked;
    }
    if (a.run.outcome == "completed") return Result::Done;
    m.failure = behaviourName(model, m.target, b) + " " + a.run.outcome + ": " + a.run.reason;
    return Result::Failed;
  }

  Result go(const StepModel& s) {
    if (!m.stepBegun) {
      m.stepBegun = true;
      startWalk(model, state, agent, s.point, s.heading, Vec3::Zero(), -1);
    }
    if (a.walk.arrived) return Result::Done;
    if (!a.walk.failure.empty()) {
      m.failure =
          "cannot go to " +
          (s.place.empty() ? "(" + fixed(s.point.x(), 2) + ", " + fixed(s.point.y(), 2) + ")"
                           : s.place) +
          ": " + a.walk.failure;
      return Result::Failed;
    }
    if (s.timeout && state.time - m.stepStart > *s.timeout) {
      a.walk.active = false;
      m.failure = "did not arrive within " + fixed(*s.timeout) + " s";
      return Result::Failed;
    }
    return Result::Blocked;
  }

  Result run(const StepModel& s) {
    switch (s.kind) {
      case Kind::Find:
        return find(s);
      case Kind::Use:
        return use(s);
      case Kind::Goto:
        return go(s);
      case Kind::Wait:
        m.stepBegun = true;
        return state.time - m.stepStart >= s.seconds - 1e-9 ? Result::Done : Result::Blocked;
      case Kind::Comment:
        return Result::Done;
    }
    return Result::Done;
  }

  void preempt() {
    const TaskModel& current = am.tasks[static_cast<std::size_t>(m.task)];
    const double radius = workspace(am);
    for (std::size_t j = 0; j < am.tasks.size(); ++j) {
      const TaskModel& t = am.tasks[j];
      if (static_cast<int>(j) == m.task || m.taskDone[j] != 0 || t.priority <= current.priority)
        continue;
      if (t.steps.empty() || t.steps[0].kind != Kind::Find) continue;
      for (const Percept& p : a.percepts) {
        if (!shows(model, p, t.steps[0].classIndex) || p.distance > radius ||
            !hasTag(model, p.instance, t.steps[0].tag))
          continue;
        emit(state, agent, "task-preempted",
             "task '" + t.name + "' (priority " + std::to_string(t.priority) + ") preempts '" +
                 current.name + "': " + describe(model, p) + " entered the workspace");
        stopRun(model, state, agent, "preempted", "preempted by task '" + t.name + "'");
        a.walk.active = false;
        if (current.onPreempt == formats::PreemptPolicy::Resume && m.suspended < 0) {
          m.suspended = m.task;
        } else {
          m.taskDone[static_cast<std::size_t>(m.task)] = 2;
          emit(state, agent, "task-abandoned", "task '" + current.name + "' abandoned");
        }
        m.task = static_cast<int>(j);
        m.target = p.instance;
        emit(state, agent, "task-started", "task '" + t.name + "' started");
        emit(state, agent, "object-found", "found " + describe(model, p));
        enterStep(1);
        return;
      }
    }
  }

  void advance() {
    if (m.status != MissionState::Status::Running) return;
    preempt();
    for (int guard = 0; guard < 64 && m.status == MissionState::Status::Running; ++guard) {
      if (m.task >= static_cast<int>(am.tasks.size())) {
        m.status = MissionState::Status::Completed;
        emit(state, agent, "mission-completed", "mission " + am.missionName + " completed");
        return;
      }
      const TaskModel& task = am.tasks[static_cast<std::size_t>(m.task)];
      if (m.taskDone[static_cast<std::size_t>(m.task)] != 0) {
        ++m.task;
        enterStep(0);
        continue;
      }
      if (m.step >= static_cast<int>(task.steps.size())) {
        emit(state, agent, "task-completed", "task '" + task.name + "' completed");
        const int runs = ++m.taskRuns[static_cast<std::size_t>(m.task)];
        if (task.repeat == formats::kRepeatForever || runs < task.repeat) {
          emit(state, agent, "task-repeated",
               "task '" + task.name + "' starts run " + std::to_string(runs + 1));
          m.target = -1;
          enterStep(0);
          continue;
        }
        m.taskDone[static_cast<std::size_t>(m.task)] = 1;
        if (m.suspended >= 0) {
          m.task = m.suspended;
          m.suspended = -1;
          emit(state, agent, "task-resumed",
               "task '" + am.tasks[static_cast<std::size_t>(m.task)].name + "' resumed");
        } else {
          ++m.task;
        }
        m.target = -1;
        enterStep(0);
        continue;
      }
      if (m.step == 0 && !m.stepBegun)
        emit(state, agent, "task-started", "task '" + task.name + "' started");
      const Result r = run(task.steps[static_cast<std::size_t>(m.step)]);
      if (r == Result::Blocked) return;
      if (r == Result::Failed) {
        const std::string why = m.failure;
        fail(why);
        return;
      }
      enterStep(m.step + 1);
    }
  }
};

}  // namespace

void advanceMission(const Model& model, State& state, int agent) {
  Runner r{model,
           state,
           agent,
           model.agents[static_cast<std::size_t>(agent)],
           state.agents[static_cast<std::size_t>(agent)],
           state.agents[static_cast<std::size_t>(agent)].mission};
  r.advance();
}

}  // namespace somod::runtime::detail
