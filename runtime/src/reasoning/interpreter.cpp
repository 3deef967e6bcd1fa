// The behaviour interpreter: object-side and agent-side instructions advance in one sequence
// per agent; an instruction completes when its motion has (docs/behaviour-language.md).
#include <cmath>

#include "../agent/agent.h"
#include "../state/internal.h"
#include "reasoning.h"
#include "somod/runtime/queries.h"

namespace somod::runtime::detail {

namespace {

using formats::Op;

enum class Step { Done, Blocked, Failed };

constexpr int kInstructionsPerTick = 64;  // a bound, not a limit plans meet: no loops exist

struct Context {
  const Model& model;
  State& state;
  int agent;
  AgentState& a;
  RunState& run;
  const InstanceModel& im;
  const ObjectModel& om;
  InstanceState& is;
  std::string failure;
};

int startPlay(Context& c, const InstrModel& in) {
  const CommandModel& cmd = c.om.commands[static_cast<std::size_t>(in.target)];
  Play play;
  play.id = c.state.nextPlayId++;
  play.command = in.target;
  play.agent = c.agent;
  for (const MoveModel& m : cmd.moves) {
    double to = m.to;
    if (m.parameter >= 0) {
      to = cmd.parameters[static_cast<std::size_t>(m.parameter)].defaultValue;
      for (const auto& [param, value] : in.arguments)
        if (param == m.parameter) to = value;
    }
    const ActionModel& action = c.om.actions[static_cast<std::size_t>(m.action)];
    play.targets.emplace_back(m.action, std::clamp(to, action.min, action.max));
    play.speeds.push_back(m.speed);
    c.is.actionOwner[static_cast<std::size_t>(m.action)] =
        play.id;  // the latest play drives an action
  }
  c.is.plays.push_back(play);
  c.is.changed = true;
  return play.id;
}

// Release puts a carried part down: straight down onto the highest surface under its
// centre (the top of another object's part, or the floor).
void putDown(Context& c, int part) {
  updateInstancePoses(c.model, c.state, c.run.instance);
  Aabb carried;
  std::vector<int> stack{part};
  while (!stack.empty()) {
    const int p = stack.back();
    stack.pop_back();
    carried.add(c.om.parts[static_cast<std::size_t>(p)].bounds.transformed(
        c.is.partWorld[static_cast<std::size_t>(p)]));
    for (int child : c.om.parts[static_cast<std::size_t>(p)].children) stack.push_back(child);
  }
  if (carried.empty()) return;
  const Vec3 centre = carried.center();
  double support = 0.0;  // the floor
  for (std::size_t i = 0; i < c.model.instances.size(); ++i) {
    if (static_cast<int>(i) == c.run.instance) continue;
    const ObjectModel& om = c.model.objects[static_cast<std::size_t>(c.model.instances[i].object)];
    for (std::size_t p = 0; p < om.parts.size(); ++p) {
      const Aabb b = om.parts[p].bounds.transformed(c.state.instances[i].partWorld[p]);
      if (centre.x() < b.min.x() || centre.x() > b.max.x() || centre.y() < b.min.y() ||
          centre.y() > b.max.y())
        continue;
      if (b.max.z() <= carried.min.z() + 0.02) support = std::max(support, b.max.z());
    }
  }
  Iso3& placed = *c.is.placed[static_cast<std::size_t>(part)];
  placed.pretranslate(Vec3(0, 0, support - carried.min.z()));
  c.is.changed = true;
}

bool playDone(const InstanceState& is, int id) {
  for (const Play& p : is.plays)
    if (p.id == id) return p.done;
  return true;  // finished and removed
}

int armFor(Context& c, Hand hand) {
  const BodyModel& body = c.model.agents[static_cast<std::size_t>(c.agent)].body;
  if (hand != Hand::Any) return body.arm(hand);
  if (c.run.hand >= 0) return c.run.hand;
  return body.arms.empty() ? -1 : static_cast<int>(body.arms.size()) - 1;
}

Vec3 partCenter(Context& c, int part) {
  const PartModel& p = c.om.parts[static_cast<std::size_t>(part)];
  return c.is.partWorld[static_cast<std::size_t>(part)] * p.bounds.center();
}

void setVariable(Context& c, const InstrModel& in) {
  Value& v = c.is.variables[static_cast<std::size_t>(in.target)];
  const formats::Variable& def = c.om.variables[static_cast<std::size_t>(in.target)];
  if (in.mode == formats::SetMode::Assign) {
    v = (def.type == formats::VarType::Float && std::holds_alternative<std::int64_t>(in.value))
            ? Value(static_cast<double>(std::get<std::int64_t>(in.value)))
            : in.value;
  } else {
    const double sign = in.mode == formats::SetMode::Add ? 1.0 : -1.0;
    if (auto* i = std::get_if<std::int64_t>(&v)) {
      const std::int64_t delta = std::holds_alternative<std::int64_t>(in.value)
                                     ? std::get<std::int64_t>(in.value)
                                     : static_cast<std::int64_t>(std::get<double>(in.value));
      std::int64_t next = *i + (sign > 0 ? delta : -delta);
      if (def.min)
        next = std::max<std::int64_t>(next, static_cast<std::int64_t>(std::ceil(*def.min)));
      if (def.max)
        next = std::min<std::int64_t>(next, static_cast<std::int64_t>(std::floor(*def.max)));
      *i = next;
    } else if (auto* d = std::get_if<double>(&v)) {
      const double delta = std::holds_alternative<double>(in.value)
                               ? std::get<double>(in.value)
                               : static_cast<double>(std::get<std::int64_t>(in.value));
      *d = std::clamp(*d + sign * delta, def.min.value_or(-INFINITY), def.max.value_or(INFINITY));
    }
  }
  c.is.changed = true;
}

// Starts (first call) or polls an instruction.
Step execute(Context& c, const InstrModel& in) {
  const bool first = !c.run.begun;
  if (first) {
    c.run.begun = true;
    c.run.started = c.state.time;
  }
  const double elapsed = c.state.time - c.run.started;
  switch (in.op) {
    case Op::Check:
      if (evaluate(*in.condition, c.is.variables)) return Step::Done;
      c.failure = "check failed: " + in.conditionText + " does not hold";
      return Step::Failed;
    case Op::WaitUntil:
      if (evaluate(*in.condition, c.is.variables)) return Step::Done;
      if (in.timeout && elapsed >= *in.timeout) {
        c.failure = "waited " + formats::formatReal(*in.timeout) + " s for " + in.conditionText;
        return Step::Failed;
      }
      return Step::Blocked;
    case Op::Set:
      setVariable(c, in);
      return Step::Done;
    case Op::Play:
      if (first) {
        const int id = startPlay(c, in);
        if (!in.wait) {
          c.run.nowaitPlays.push_back(id);
          return Step::Done;
        }
        c.run.waitingPlay = id;
      }
      return playDone(c.is, c.run.waitingPlay) ? Step::Done : Step::Blocked;
    case Op::Join:
      for (int id : c.run.nowaitPlays)
        if (!playDone(c.is, id)) return Step::Blocked;
      c.run.nowaitPlays.clear();
      return Step::Done;
    case Op::Wait:
      return elapsed >= in.seconds ? Step::Done : Step::Blocked;
    case Op::Call:
      return Step::Done;  // handled by the caller (pushes a frame)
    case Op::Goto: {
      if (c.run.positionInstance < 0 || c.run.position != in.target) {
        std::vector<int>& slots = c.is.positionSlots[static_cast<std::size_t>(in.target)];
        // Leave a position held from earlier in this run before taking another.
        if (c.run.positionInstance >= 0) {
          auto& old = c.state.instances[static_cast<std::size_t>(c.run.positionInstance)]
                          .positionSlots[static_cast<std::size_t>(c.run.position)];
          old[static_cast<std::size_t>(c.run.slot)] = -1;
          c.run.positionInstance = -1;
        }
        const auto freeSlot = std::find(slots.begin(), slots.end(), -1);
        if (freeSlot == slots.end()) {
          std::string holders;
          for (int h : slots)
            holders +=
                (holders.empty() ? "" : ", ") + c.model.agents[static_cast<std::size_t>(h)].name;
          const std::string reason = "position '" +
                                     c.om.positions[static_cast<std::size_t>(in.target)].name +
                                     "' of " + c.im.name + " is full (" + holders + "); waiting";
          if (reason != c.run.refusal) emit(c.state, c.agent, "position-full", reason);
          c.run.refusal = reason;
          c.run.begun = false;  // try again next tick
          return Step::Blocked;
        }
        c.run.refusal.clear();
        *freeSlot = c.agent;
        c.run.positionInstance = c.run.instance;
        c.run.position = in.target;
        c.run.slot = static_cast<int>(freeSlot - slots.begin());
        const Iso3 pose = positionPose(c.model, c.state, c.run.instance, in.target, c.run.slot);
        const PositionModel& p = c.om.positions[static_cast<std::size_t>(in.target)];
        const Iso3 frame =
            p.part >= 0 ? c.is.partWorld[static_cast<std::size_t>(p.part)] : c.im.pose;
        const Vec3 approachWorld = frame.linear() * p.approach;
        const Vec3 heading = pose.linear() * Vec3::UnitX();
        startWalk(c.model, c.state, c.agent, pose.translation(),
                  std::atan2(heading.y(), heading.x()), approachWorld,
                  p.part >= 0 ? c.run.instance : -1);
      }
      if (c.a.walk.arrived) {
        const PositionModel& p = c.om.positions[static_cast<std::size_t>(in.target)];
        if (p.part >= 0) {
          c.a.standingInstance = c.run.instance;
          c.a.standingPosition = in.target;
          c.a.standingSlot = c.run.slot;
        }
        return Step::Done;
      }
      if (!c.a.walk.failure.empty()) {
        c.failure = "cannot get to " + c.im.name + "." +
                    c.om.positions[static_cast<std::size_t>(in.target)].name + ": " +
                    c.a.walk.failure;
        return Step::Failed;
      }
      return Step::Blocked;
    }
    case Op::Look:
      if (first) {
        const Vec3 point =
            in.lookAtPart
                ? partCenter(c, in.target)
                : positionPose(c.model, c.state, c.run.instance, in.target, -1).translation();
        lookAt(c.state, c.agent, point);
      }
      return c.a.gazeOnTarget ? Step::Done : Step::Blocked;
    case Op::Gesture: {
      if (first) {
        std::string why;
        const int arm =
            chooseArm(c.model, c.state, c.agent, in.hand, c.run.instance, in.target, why);
        if (arm < 0) {
          c.failure =
              "gesture '" + c.om.gestures[static_cast<std::size_t>(in.target)].name + "': " + why;
          return Step::Failed;
        }
        c.run.hand = arm;
        why = startGesture(c.model, c.state, c.agent, arm, c.run.instance, in.target);
        if (!why.empty()) {
          c.failure =
              "gesture '" + c.om.gestures[static_cast<std::size_t>(in.target)].name + "': " + why;
          return Step::Failed;
        }
      }
      const ArmState& s = c.a.arms[static_cast<std::size_t>(c.run.hand)];
      if (!s.failure.empty()) {
        c.failure = "gesture '" + c.om.gestures[static_cast<std::size_t>(in.target)].name +
                    "': " + s.failure;
        return Step::Failed;
      }
      return s.mode == ArmState::Mode::Holding ? Step::Done : Step::Blocked;
    }
    case Op::Attach: {
      const int arm = armFor(c, in.hand);
      if (arm < 0) {
        c.failure = "attach: no such hand";
        return Step::Failed;
      }
      ArmState& s = c.a.arms[static_cast<std::size_t>(arm)];
      const ArmModel& am = c.model.agents[static_cast<std::size_t>(c.agent)]
                               .body.arms[static_cast<std::size_t>(arm)];
      const Iso3 palm = palmPose(am, bodyPose(c.a), s.joints);
      const Iso3& part = c.is.partWorld[static_cast<std::size_t>(in.target)];
      s.attachedInstance = c.run.instance;
      s.attachedPart = in.target;
      s.attachOffset = palm.inverse() * part;
      // The part now follows the hand: the hand stops tracking the grasp site on it (which
      // moves with the hand) and keeps its pose until something moves it.
      s.mode = ArmState::Mode::Idle;
      c.is.placed[static_cast<std::size_t>(in.target)] = part;
      c.is.changed = true;
      return Step::Done;
    }
    case Op::Release:
    case Op::Rest: {
      // Which arms: the named hand; else the one holding the named part; else the hand of
      // the run's last gesture; else (rest) both.
      std::vector<int> arms;
      if (in.hand != Hand::Any) {
        const int arm = c.model.agents[static_cast<std::size_t>(c.agent)].body.arm(in.hand);
        if (arm >= 0) arms.push_back(arm);
      } else if (in.op == Op::Release && in.target >= 0) {
        for (std::size_t i = 0; i < c.a.arms.size(); ++i)
          if (c.a.arms[i].attachedInstance == c.run.instance &&
              c.a.arms[i].attachedPart == in.target)
            arms.push_back(static_cast<int>(i));
      } else if (c.run.hand >= 0) {
        arms.push_back(c.run.hand);
      } else {
        for (std::size_t i = 0; i < c.a.arms.size(); ++i) arms.push_back(static_cast<int>(i));
      }
      bool done = true;
      for (int arm : arms) {
        ArmState& s = c.a.arms[static_cast<std::size_t>(arm)];
        if (first) {
          if (in.op == Op::Release && s.attachedPart >= 0) {
            const int part = s.attachedPart;
            s.attachedInstance = -1;
            s.attachedPart = -1;
            putDown(c, part);
          }
          s.gripInstance = -1;
          if (s.attachedPart < 0) s.fingerTarget.fill(0.0);  // a hand carrying something keeps it
          s.mode = in.op == Op::Rest ? ArmState::Mode::Resting : ArmState::Mode::Idle;
          s.done = in.op != Op::Rest;
        }
        done &= s.done;
      }
      return done ? Step::Done : Step::Blocked;
    }
    case Op::Comment:
      return Step::Done;
  }
  return Step::Done;
}

void finish(const Model& model, State& state, int agent, const std::string& outcome,
            const std::string& reason) {
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  RunState& run = a.run;
  InstanceState& is = state.instances[static_cast<std::size_t>(run.instance)];
  const int behaviour = run.behaviour;
  if (behaviour >= 0) {
    std::vector<int>& users = is.behaviourUsers[static_cast<std::size_t>(behaviour)];
    users.erase(std::remove(users.begin(), users.end(), agent), users.end());
    is.changed = true;  // the trace records who uses the object
  }
  if (run.positionInstance >= 0)
    state.instances[static_cast<std::size_t>(run.positionInstance)]
        .positionSlots[static_cast<std::size_t>(run.position)][static_cast<std::size_t>(run.slot)] =
        -1;
  if (run.history >= 0) {
    HistoryEntry& h = is.history[static_cast<std::size_t>(run.history)];
    h.endTick = state.tick;
    h.outcome = outcome;
    h.reason = reason;
  }
  const std::string name = behaviour >= 0 ? behaviourName(model, run.instance, behaviour) : "";
  if (outcome == "completed") {
    emit(state, agent, "behaviour-finished", name + " finished");
  } else {
    emit(state, agent, "behaviour-" + outcome,
         name + " " + outcome + (reason.empty() ? "" : ": " + reason));
  }
  RunState done;
  done.outcome = outcome;
  done.reason = reason;
  done.hand = -1;
  run = done;
}

}  // namespace

std::string startBehaviour(const Model& model, State& state, int agent, int instance,
                           int behaviour) {
  const std::string refusal = claimRefusal(model, state, agent, instance, behaviour);
  if (!refusal.empty()) return refusal;
  InstanceState& is = state.instances[static_cast<std::size_t>(instance)];
  is.behaviourUsers[static_cast<std::size_t>(behaviour)].push_back(agent);
  is.changed = true;
  HistoryEntry h;
  h.agent = agent;
  h.behaviour = behaviour;
  h.startTick = state.tick;
  h.outcome = "running";
  is.history.push_back(h);
  RunState& run = state.agents[static_cast<std::size_t>(agent)].run;
  run = RunState();
  run.active = true;
  run.instance = instance;
  run.behaviour = behaviour;
  run.stack.push_back({behaviour, 0});
  run.history = static_cast<int>(is.history.size()) - 1;
  emit(state, agent, "behaviour-started", "using " + behaviourName(model, instance, behaviour));
  return "";
}

void advanceRun(const Model& model, State& state, int agent) {
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  for (int n = 0; n < kInstructionsPerTick && a.run.active; ++n) {
    RunState& run = a.run;
    const InstanceModel& im = model.instances[static_cast<std::size_t>(run.instance)];
    const ObjectModel& om = model.objects[static_cast<std::size_t>(im.object)];
    RunState::Frame& frame = run.stack.back();
    const BehaviourModel& b = om.behaviours[static_cast<std::size_t>(frame.behaviour)];
    if (frame.ip >= static_cast<int>(b.instructions.size())) {
      run.stack.pop_back();
      if (run.stack.empty()) {
        finish(model, state, agent, "completed", "");
        return;
      }
      ++run.stack.back().ip;
      continue;
    }
    const InstrModel& in = b.instructions[static_cast<std::size_t>(frame.ip)];
    if (in.op == Op::Call) {
      const BehaviourModel& callee = om.behaviours[static_cast<std::size_t>(in.target)];
      if (callee.precondition &&
          !evaluate(*callee.precondition,
                    state.instances[static_cast<std::size_t>(run.instance)].variables)) {
        stopRun(model, state, agent, "failed",
                "call " + callee.name + ": precondition '" + callee.preconditionText +
                    "' does not hold");
        return;
      }
      run.stack.push_back({in.target, 0});
      run.begun = false;
      continue;
    }
    Context c{model, state, agent, a,
              run,   im,    om,    state.instances[static_cast<std::size_t>(run.instance)],
              {}};
    const Step s = execute(c, in);
    if (s == Step::Blocked) return;
    if (s == Step::Failed) {
      stopRun(model, state, agent, "failed", c.failure);
      return;
    }
    ++run.stack.back().ip;
    run.begun = false;
  }
}

void stopRun(const Model& model, State& state, int agent, const std::string& outcome,
             const std::string& reason) {
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  if (!a.run.active) return;
  InstanceState& is = state.instances[static_cast<std::size_t>(a.run.instance)];
  // Commands this agent started stop where they are.
  for (Play& p : is.plays) {
    if (p.agent != agent || p.done) continue;
    for (const auto& [action, target] : p.targets) {
      (void)target;
      if (is.actionOwner[static_cast<std::size_t>(action)] == p.id)
        is.actionOwner[static_cast<std::size_t>(action)] = -1;
    }
    p.done = true;
  }
  for (ArmState& s : a.arms) {
    s.attachedInstance = -1;
    s.attachedPart = -1;
    s.gripInstance = -1;
    s.fingerTarget.fill(0.0);
    s.mode = ArmState::Mode::Resting;
    s.done = false;
    s.failure.clear();
  }
  a.walk.active = false;
  a.gazeActive = false;
  finish(model, state, agent, outcome, reason);
}

}  // namespace somod::runtime::detail
