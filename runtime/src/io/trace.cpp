// The JSON Lines trace (format in docs/trace.md).
#include <cmath>

#include <nlohmann/json.hpp>

#include "../state/internal.h"
#include "somod/runtime/output.h"

namespace somod::runtime {

namespace {

using Json = nlohmann::ordered_json;

// Six decimals keep the trace readable and small; equal runs print equal bytes.
double r6(double x) {
  return std::round(x * 1e6) / 1e6;
}

Json vec(const Vec3& v) {
  return Json::array({r6(v.x()), r6(v.y()), r6(v.z())});
}

Json pose(const Iso3& t) {
  const Eigen::Quaterniond q(t.linear());
  return Json::array({r6(t.translation().x()), r6(t.translation().y()), r6(t.translation().z()),
                      r6(q.w()), r6(q.x()), r6(q.y()), r6(q.z())});
}

Json value(const Value& v) {
  return std::visit([](const auto& x) { return Json(x); }, v);
}

Json agentRecord(const Model& model, const State& state, std::size_t i) {
  const AgentState& a = state.agents[i];
  const AgentModel& am = model.agents[i];
  Json j;
  j["tick"] = state.tick;
  j["time"] = r6(state.time);
  j["agent"] = am.name;
  j["pose"] = {r6(a.x), r6(a.y), r6(a.yaw)};
  j["z"] = r6(a.z);
  j["head"] = {r6(a.pan), r6(a.tilt), r6(a.vergence)};
  Json arms = Json::object();
  for (std::size_t k = 0; k < a.arms.size(); ++k) {
    const ArmState& s = a.arms[k];
    Json arm;
    Json q = Json::array();
    for (double x : s.joints) q.push_back(r6(x));
    arm["joints"] = q;
    Json f = Json::array();
    for (double x : s.fingers) f.push_back(r6(x));
    arm["fingers"] = f;
    static const char* const kModes[] = {"idle", "resting", "reaching", "holding"};
    arm["mode"] = kModes[static_cast<int>(s.mode)];
    if (s.attachedPart >= 0) {
      const InstanceModel& im = model.instances[static_cast<std::size_t>(s.attachedInstance)];
      arm["attached"] = im.name + "." +
                        model.objects[static_cast<std::size_t>(im.object)]
                            .parts[static_cast<std::size_t>(s.attachedPart)]
                            .name;
    }
    arms[formats::handName(am.body.arms[k].side)] = arm;
  }
  j["arms"] = arms;
  j["walking"] = a.walk.active;
  const MissionState& m = a.mission;
  static const char* const kStatus[] = {"idle", "running", "completed", "failed"};
  j["mission"] = kStatus[static_cast<int>(m.status)];
  if (m.task < static_cast<int>(am.tasks.size())) {
    j["task"] = am.tasks[static_cast<std::size_t>(m.task)].name;
    j["step"] = m.step;
  }
  if (a.run.active) {
    const InstanceModel& im = model.instances[static_cast<std::size_t>(a.run.instance)];
    const ObjectModel& om = model.objects[static_cast<std::size_t>(im.object)];
    const RunState::Frame& f = a.run.stack.back();
    const BehaviourModel& b = om.behaviours[static_cast<std::size_t>(f.behaviour)];
    Json run;
    run["object"] = im.name;
    run["behaviour"] = b.name;
    run["instruction"] = f.ip;
    if (f.ip < static_cast<int>(b.instructions.size()))
      run["op"] = formats::opName(b.instructions[static_cast<std::size_t>(f.ip)].op);
    j["behaviour"] = run;
  } else {
    j["behaviour"] = nullptr;
  }
  Json seen = Json::array();
  for (const Percept& p : a.percepts) {
    Json x;
    x["class"] = p.classIndex >= 0 ? Json(model.classes[static_cast<std::size_t>(p.classIndex)])
                                   : Json("unknown");
    x["instance"] = p.instance >= 0
                        ? Json(model.instances[static_cast<std::size_t>(p.instance)].name)
                        : Json(nullptr);
    x["whole"] = p.whole;
    x["position"] = vec(p.position);
    x["error"] = r6(p.error);
    x["distance"] = r6(p.distance);
    x["confidence"] = r6(p.confidence);
    seen.push_back(x);
  }
  j["perceived"] = seen;
  j["contact"] = a.contact;
  j["held_mass"] = r6(a.heldMass);
  j["odometry"] = {r6(a.odometry.x()), r6(a.odometry.y()), r6(a.odometry.z())};
  return j;
}

Json instanceRecord(const Model& model, const State& state, std::size_t i) {
  const InstanceModel& im = model.instances[i];
  const ObjectModel& om = model.objects[static_cast<std::size_t>(im.object)];
  const InstanceState& is = state.instances[i];
  Json j;
  j["tick"] = state.tick;
  j["time"] = r6(state.time);
  j["object"] = im.name;
  Json vars = Json::object();
  for (std::size_t k = 0; k < om.variables.size(); ++k)
    vars[om.variables[k].name] = value(is.variables[k]);
  j["variables"] = vars;
  Json actions = Json::object();
  for (std::size_t k = 0; k < om.actions.size(); ++k)
    actions[om.actions[k].name] = r6(is.actions[k]);
  j["actions"] = actions;
  Json parts = Json::object();
  for (std::size_t k = 0; k < om.parts.size(); ++k) parts[om.parts[k].name] = pose(is.partWorld[k]);
  j["parts"] = parts;
  Json users = Json::object();
  for (std::size_t k = 0; k < om.behaviours.size(); ++k) {
    if (is.behaviourUsers[k].empty()) continue;
    Json list = Json::array();
    for (int a : is.behaviourUsers[k])
      list.push_back(model.agents[static_cast<std::size_t>(a)].name);
    users[om.behaviours[k].name] = list;
  }
  j["users"] = users;
  return j;
}

}  // namespace

void TraceWriter::write(const Model& model, const State& state) {
  for (std::size_t i = 0; i < state.agents.size(); ++i)
    out_ << agentRecord(model, state, i).dump() << '\n';
  for (std::size_t i = 0; i < state.instances.size(); ++i)
    if (first_ || state.instances[i].changed)
      out_ << instanceRecord(model, state, i).dump() << '\n';
  reported_.resize(state.instances.size());
  for (std::size_t i = 0; i < state.instances.size(); ++i) {
    const std::vector<HistoryEntry>& history = state.instances[i].history;
    reported_[i].resize(history.size(), false);
    for (std::size_t k = 0; k < history.size(); ++k) {
      const HistoryEntry& h = history[k];
      if (reported_[i][k] || h.endTick < 0) continue;
      reported_[i][k] = true;
      const ObjectModel& om = model.objects[static_cast<std::size_t>(model.instances[i].object)];
      Json j;
      j["tick"] = state.tick;
      j["time"] = r6(state.time);
      j["interaction"] = model.instances[i].name;
      j["agent"] = model.agents[static_cast<std::size_t>(h.agent)].name;
      j["behaviour"] = om.behaviours[static_cast<std::size_t>(h.behaviour)].name;
      j["start_tick"] = h.startTick;
      j["end_tick"] = h.endTick;
      j["outcome"] = h.outcome;
      if (!h.reason.empty()) j["reason"] = h.reason;
      out_ << j.dump() << '\n';
    }
  }
  first_ = false;
}

}  // namespace somod::runtime
