// The C API's view of a run's state: agents (pose, head, arms, percepts, mission) and
// object instances (variables, actions, part poses), rebuilt on each access.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "guard.h"
#include "handles.h"

namespace somod::c {

namespace {

namespace rt = somod::runtime;

const rt::ObjectModel& objectOf(const rt::Model& m, int instance) {
  return m
      .objects[static_cast<std::size_t>(m.instances[static_cast<std::size_t>(instance)].object)];
}

somod_agent_state agentInfo(const rt::Model& m, const rt::State& s, std::size_t i) {
  const int agent = static_cast<int>(i);
  const rt::AgentModel& am = m.agents[i];
  const rt::AgentState& a = s.agents[i];
  const rt::TaskModel* task = rt::currentTask(m, s, agent);
  somod_agent_state out{};
  out.name = am.name.c_str();
  out.x = a.x, out.y = a.y, out.z = a.z, out.yaw = a.yaw;
  out.pan = a.pan, out.tilt = a.tilt, out.vergence = a.vergence;
  out.mission_status = static_cast<somod_mission_status>(a.mission.status);
  out.mission = am.missionName.c_str();
  out.task = task != nullptr ? a.mission.task : -1;
  out.task_name = task != nullptr ? task->name.c_str() : "";
  out.step = task != nullptr ? a.mission.step : -1;
  out.failure = a.mission.failure.c_str();
  out.instance = a.run.active ? rt::instanceName(m, a.run.instance).c_str() : "";
  out.behaviour = rt::runningBehaviour(m, s, agent).c_str();
  out.contact = a.contact ? 1 : 0;
  out.held_mass = a.heldMass;
  out.arm_count = a.arms.size();
  out.percept_count = a.percepts.size();
  return out;
}

somod_arm_state armInfo(const rt::Model& m, const rt::State& s, std::size_t agent, std::size_t k) {
  const rt::ArmState& as = s.agents[agent].arms[k];
  somod_arm_state out{};
  out.side = toC(m.agents[agent].body.arms[k].side);
  out.mode = static_cast<somod_arm_mode>(as.mode);
  out.joint_count = as.joints.size();
  out.joints = as.joints.data();
  out.finger_count = as.fingers.size();
  out.fingers = as.fingers.data();
  copy3(rt::palmPosition(m, s, static_cast<int>(agent), static_cast<int>(k)), out.palm);
  out.attached_instance = rt::instanceName(m, as.attachedInstance).c_str();
  out.attached_part = rt::partName(m, as.attachedInstance, as.attachedPart).c_str();
  return out;
}

somod_percept perceptInfo(const rt::Model& m, const rt::Percept& p) {
  somod_percept out{};
  out.class_name =
      p.classIndex >= 0 ? m.classes[static_cast<std::size_t>(p.classIndex)].c_str() : "";
  out.instance = rt::instanceName(m, p.instance).c_str();
  out.part = rt::partName(m, p.instance, p.part).c_str();
  out.whole = p.whole ? 1 : 0;
  copy3(p.position, out.position);
  out.distance = p.distance;
  out.confidence = p.confidence;
  return out;
}

// Roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll), the file format's convention.
void rpyOf(const Eigen::Matrix3d& r, double out[3]) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  if (std::abs(r(2, 0)) < 1.0 - 1e-12) {
    out[0] = std::atan2(r(2, 1), r(2, 2));
    out[2] = std::atan2(r(1, 0), r(0, 0));
  } else {  // gimbal lock: put the whole turn into yaw
    out[0] = 0.0;
    out[2] = std::atan2(-r(0, 1), r(1, 1));
  }
  out[1] = pitch;
}

somod_part_pose partPose(const std::string& name, const rt::Iso3& pose) {
  somod_part_pose out{};
  out.name = name.c_str();
  copy3(pose.translation(), out.translation);
  const Eigen::Matrix3d r = pose.linear();
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) out.rotation[3 * row + col] = r(row, col);
  rpyOf(r, out.rpy);
  return out;
}

// Rebuilds slot index of an info cache for n items and returns it; NULL, with the
// out-of-range error, when index >= n.
template <typename Info, typename Build>
const Info* refresh(const char* fn, const char* what, std::vector<Info>& cache, std::size_t n,
                    std::size_t index, Build&& build) {
  if (index >= n) return failIndex(fn, what, index, n), nullptr;
  cache.resize(n);
  cache[index] = build();
  return &cache[index];
}

// The agent and instance indices are checked; returns false with the last error set.
bool checkAgent(const char* fn, const somod_run* run, std::size_t agent) {
  if (run == nullptr) return failNull(fn, "run"), false;
  const std::size_t n = run->run->model().agents.size();
  return agent < n || (failIndex(fn, "agent", agent, n), false);
}

bool checkInstance(const char* fn, const somod_run* run, std::size_t instance) {
  if (run == nullptr) return failNull(fn, "run"), false;
  const std::size_t n = run->instances.size();
  return instance < n || (failIndex(fn, "instance", instance, n), false);
}

template <typename Name>
int64_t findByName(const char* fn, const somod_run* run, const char* name, Name&& lookup) {
  if (run == nullptr) return failNull(fn, "run"), -1;
  if (name == nullptr) return failNull(fn, "name"), -1;
  return lookup(run->run->model(), std::string(name));
}

}  // namespace

}  // namespace somod::c

using namespace somod::c;  // NOLINT: the entry points below are thin
namespace rt = somod::runtime;

extern "C" {

size_t somod_run_agent_count(const somod_run* run) {
  return guardValue<size_t>(__func__, 0, [&](const char* fn) {
    return run == nullptr ? missing<size_t>(fn, "run") : run->agents.size();
  });
}

int64_t somod_run_find_agent(const somod_run* run, const char* name) {
  return guardValue<int64_t>(__func__, -1, [&](const char* fn) {
    return findByName(fn, run, name, [](const rt::Model& m, const std::string& n) -> int64_t {
      return m.findAgent(n);
    });
  });
}

const somod_agent_state* somod_run_agent(const somod_run* run, size_t index) {
  return guardValue<const somod_agent_state*>(
      __func__, nullptr, [&](const char* fn) -> const somod_agent_state* {
        if (!checkAgent(fn, run, index)) return nullptr;
        run->agents[index] = agentInfo(run->run->model(), run->run->state(), index);
        return &run->agents[index];
      });
}

const somod_arm_state* somod_run_agent_arm(const somod_run* run, size_t agent, size_t arm) {
  return guardValue<const somod_arm_state*>(
      __func__, nullptr, [&](const char* fn) -> const somod_arm_state* {
        if (!checkAgent(fn, run, agent)) return nullptr;
        const rt::State& s = run->run->state();
        return refresh(fn, "arm", run->arms[agent], s.agents[agent].arms.size(), arm,
                       [&] { return armInfo(run->run->model(), s, agent, arm); });
      });
}

const somod_percept* somod_run_agent_percept(const somod_run* run, size_t agent, size_t index) {
  return guardValue<const somod_percept*>(
      __func__, nullptr, [&](const char* fn) -> const somod_percept* {
        if (!checkAgent(fn, run, agent)) return nullptr;
        const std::vector<rt::Percept>& percepts = run->run->state().agents[agent].percepts;
        return refresh(fn, "percept", run->percepts[agent], percepts.size(), index,
                       [&] { return perceptInfo(run->run->model(), percepts[index]); });
      });
}

size_t somod_run_instance_count(const somod_run* run) {
  return guardValue<size_t>(__func__, 0, [&](const char* fn) {
    return run == nullptr ? missing<size_t>(fn, "run") : run->instances.size();
  });
}

int64_t somod_run_find_instance(const somod_run* run, const char* name) {
  return guardValue<int64_t>(__func__, -1, [&](const char* fn) {
    return findByName(fn, run, name, [](const rt::Model& m, const std::string& n) -> int64_t {
      return m.findInstance(n);
    });
  });
}

const somod_instance_state* somod_run_instance(const somod_run* run, size_t index) {
  return guardValue<const somod_instance_state*>(
      __func__, nullptr, [&](const char* fn) -> const somod_instance_state* {
        return checkInstance(fn, run, index) ? &run->instances[index] : nullptr;
      });
}

const somod_variable_state* somod_run_instance_variable(const somod_run* run, size_t instance,
                                                        size_t index) {
  return guardValue<const somod_variable_state*>(
      __func__, nullptr, [&](const char* fn) -> const somod_variable_state* {
        if (!checkInstance(fn, run, instance)) return nullptr;
        const rt::ObjectModel& om = objectOf(run->run->model(), static_cast<int>(instance));
        return refresh(fn, "variable", run->variables[instance], om.variables.size(), index,
                       [&]() -> somod_variable_state {
                         const somod::formats::Variable& v = om.variables[index];
                         return {v.name.c_str(), static_cast<somod_variable_type>(v.type),
                                 toC(run->run->state().instances[instance].variables[index])};
                       });
      });
}

const somod_action_state* somod_run_instance_action(const somod_run* run, size_t instance,
                                                    size_t index) {
  return guardValue<const somod_action_state*>(
      __func__, nullptr, [&](const char* fn) -> const somod_action_state* {
        if (!checkInstance(fn, run, instance)) return nullptr;
        const rt::ObjectModel& om = objectOf(run->run->model(), static_cast<int>(instance));
        const rt::InstanceState& s = run->run->state().instances[instance];
        return refresh(fn, "action", run->actions[instance], om.actions.size(), index,
                       [&]() -> somod_action_state {
                         return {om.actions[index].name.c_str(), s.actions[index],
                                 s.actionOwner[index] >= 0 ? 1 : 0};
                       });
      });
}

const somod_part_pose* somod_run_instance_part(const somod_run* run, size_t instance,
                                               size_t index) {
  return guardValue<const somod_part_pose*>(
      __func__, nullptr, [&](const char* fn) -> const somod_part_pose* {
        if (!checkInstance(fn, run, instance)) return nullptr;
        const rt::ObjectModel& om = objectOf(run->run->model(), static_cast<int>(instance));
        return refresh(fn, "part", run->parts[instance], om.parts.size(), index, [&] {
          return partPose(om.parts[index].name,
                          run->run->state().instances[instance].partWorld[index]);
        });
      });
}

}  // extern "C"
