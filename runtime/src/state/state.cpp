// Making a run state, and the world-level helpers every module uses.
#include <cmath>

#include "internal.h"
#include "somod/runtime/compile.h"

namespace somod::runtime {

Iso3 bodyPose(const AgentState& a) {
  Iso3 t = Iso3::Identity();
  t.translate(Vec3(a.x, a.y, a.z));
  t.rotate(Eigen::AngleAxisd(a.yaw, Vec3::UnitZ()));
  return t;
}

namespace detail {

void updateInstancePoses(const Model& model, State& state, int instance) {
  const InstanceModel& im = model.instances[static_cast<std::size_t>(instance)];
  const ObjectModel& om = model.objects[static_cast<std::size_t>(im.object)];
  InstanceState& s = state.instances[static_cast<std::size_t>(instance)];
  partPoses(om, im.pose, s.actions, s.placed, s.partWorld);
  s.bounds = Aabb();
  for (std::size_t i = 0; i < om.parts.size(); ++i)
    s.bounds.add(om.parts[i].bounds.transformed(s.partWorld[i]));
}

Iso3 positionPose(const Model& model, const State& state, int instance, int position, int slot) {
  const InstanceModel& im = model.instances[static_cast<std::size_t>(instance)];
  const PositionModel& p = model.objects[static_cast<std::size_t>(im.object)]
                               .positions[static_cast<std::size_t>(position)];
  const Iso3 frame = p.part >= 0 ? state.instances[static_cast<std::size_t>(instance)]
                                       .partWorld[static_cast<std::size_t>(p.part)]
                                 : im.pose;
  Iso3 pose = frame * p.pose;
  if (p.capacity > 1 && slot >= 0) {
    const double spacing = 0.6;  // metres between agents sharing a position, side by side
    pose.translate(Vec3(0.0, (slot - 0.5 * (p.capacity - 1)) * spacing, 0.0));
  }
  return pose;
}

void gestureSite(const Model& model, const State& state, int instance, int gesture, Vec3& site,
                 Vec3& approachDir) {
  const InstanceModel& im = model.instances[static_cast<std::size_t>(instance)];
  const GestureModel& g = model.objects[static_cast<std::size_t>(im.object)]
                              .gestures[static_cast<std::size_t>(gesture)];
  const Iso3& part = state.instances[static_cast<std::size_t>(instance)]
                         .partWorld[static_cast<std::size_t>(g.part)];
  site = part * g.site;
  approachDir = (part.linear() * g.approach).normalized();
}

void emit(State& state, int agent, std::string kind, std::string message) {
  Event e;
  e.tick = state.tick;
  e.time = state.time;
  e.agent = agent;
  e.kind = std::move(kind);
  e.message = std::move(message);
  state.events.push_back(std::move(e));
}

std::string behaviourName(const Model& model, int instance, int behaviour) {
  const InstanceModel& im = model.instances[static_cast<std::size_t>(instance)];
  return im.name + "." +
         model.objects[static_cast<std::size_t>(im.object)]
             .behaviours[static_cast<std::size_t>(behaviour)]
             .name;
}

double angleDiff(double a, double b) {
  double d = std::fmod(a - b, 2 * M_PI);
  if (d > M_PI) d -= 2 * M_PI;
  if (d <= -M_PI) d += 2 * M_PI;
  return d;
}

double approach(double value, double target, double step) {
  if (std::abs(target - value) <= step) return target;
  return value + (target > value ? step : -step);
}

}  // namespace detail

State makeState(const Model& model, std::uint64_t seed) {
  State s;
  s.seed = seed != 0 ? seed : model.seed;
  s.instances.resize(model.instances.size());
  for (std::size_t i = 0; i < model.instances.size(); ++i) {
    const InstanceModel& im = model.instances[i];
    const ObjectModel& om = model.objects[static_cast<std::size_t>(im.object)];
    InstanceState& is = s.instances[i];
    is.variables = im.initialVariables;
    for (const ActionModel& a : om.actions) is.actions.push_back(a.initial);
    is.actionOwner.assign(om.actions.size(), -1);
    is.placed.assign(om.parts.size(), std::nullopt);
    is.behaviourUsers.resize(om.behaviours.size());
    for (const PositionModel& p : om.positions)
      is.positionSlots.emplace_back(static_cast<std::size_t>(p.capacity), -1);
    detail::updateInstancePoses(model, s, static_cast<int>(i));
  }
  s.agents.resize(model.agents.size());
  for (std::size_t i = 0; i < model.agents.size(); ++i) {
    const AgentModel& am = model.agents[i];
    AgentState& a = s.agents[i];
    a.x = am.start.x();
    a.y = am.start.y();
    a.yaw = am.startYaw;
    a.odometry = Vec3(a.x, a.y, a.yaw);
    for (const ArmModel& arm : am.body.arms) {
      ArmState as;
      as.joints = arm.rest;
      a.arms.push_back(std::move(as));
    }
    a.mission.taskDone.assign(am.tasks.size(), 0);
    a.mission.taskRuns.assign(am.tasks.size(), 0);
    a.mission.status =
        am.tasks.empty() ? MissionState::Status::Idle : MissionState::Status::Running;
  }
  return s;
}

}  // namespace somod::runtime
