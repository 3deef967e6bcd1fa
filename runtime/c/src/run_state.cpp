// The C API's view of a run's state: agents (pose, head, arms, percepts, mission) and
// object instances (variables, actions, part poses), rebuilt on each access.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "guard.h"
#include "handles.h"
#include "somod/runtime/kinematics.h"

namespace somod::c {

namespace {

namespace rt = somod::runtime;

const char* instanceName(const rt::Model& m, int instance) {
  return instance >= 0 ? m.instances[static_cast<std::size_t>(instance)].name.c_str() : "";
}

const rt::ObjectModel& objectOf(const rt::Model& m, int instance) {
  return m
      .objects[static_cast<std::size_t>(m.instances[static_cast<std::size_t>(instance)].object)];
}

somod_agent_state agentInfo(const rt::Model& m, const rt::State& s, std::size_t i) {
  const rt::AgentModel& am = m.agents[i];
  const rt::AgentState& a = s.agents[i];
  somod_agent_state out{};
  out.name = am.name.c_str();
  out.x = a.x, out.y = a.y, out.z = a.z, out.yaw = a.yaw;
  out.pan = a.pan, out.tilt = a.tilt, out.vergence = a.vergence;
  out.mission_status = static_cast<somod_mission_status>(a.mission.status);
  out.mission = am.missionName.c_str();
  const bool hasTask = a.mission.status != rt::MissionState::Status::Idle && a.mission.task >= 0 &&
                       static_cast<std::size_t>(a.mission.task) < am.tasks.size();
  out.task = hasTask ? a.mission.task : -1;
  out.task_name = hasTask ? am.tasks[static_cast<std::size_t>(a.mission.task)].name.c_str() : "";
  out.step = hasTask ? a.mission.step : -1;
  out.failure = a.mission.failure.c_str();
  out.instance = a.run.active ? instanceName(m, a.run.instance) : "";
  out.behaviour = a.run.active && a.run.behaviour >= 0
                      ? objectOf(m, a.run.instance)
                            .behaviours[static_cast<std::size_t>(a.run.behaviour)]
                            .name.c_str()
                      : "";
  out.contact = a.contact ? 1 : 0;
  out.held_mass = a.heldMass;
  out.arm_count = a.arms.size();
  out.percept_count = a.percepts.size();
  return out;
}

somod_arm_state armInfo(const rt::Model& m, const rt::State& s, std::size_t agent, std::size_t k) {
  const rt::ArmModel& arm = m.agents[agent].body.arms[k];
  const rt::AgentState& a = s.agents[agent];
  const rt::ArmState& as = a.arms[k];
  somod_arm_state out{};
  out.side = toC(arm.side);
  out.mode = static_cast<somod_arm_mode>(as.mode);
  out.joint_count = as.joints.size();
  out.joints = as.joints.data();
  out.finger_count = as.fingers.size();
  out.fingers = as.fingers.data();
  copy3(rt::palmPose(arm, rt::bodyPose(a), as.joints).translation(), out.palm);
  out.attached_instance = instanceName(m, as.attachedInstance);
  out.attached_part = as.attachedInstance >= 0 && as.attachedPart >= 0
                          ? objectOf(m, as.attachedInstance)
                                .parts[static_cast<std::size_t>(as.attachedPart)]
                                .name.c_str()
                          : "";
  return out;
}

somod_percept perceptInfo(const rt::Model& m, const rt::Percept& p) {
  somod_percept out{};
  out.class_name =
      p.classIndex >= 0 ? m.classes[static_cast<std::size_t>(p.classIndex)].c_str() : "";
  out.instance = instanceName(m, p.instance);
  out.part = p.instance >= 0 && p.part >= 0
                 ? objectOf(m, p.instance).parts[static_cast<std::size_t>(p.part)].name.c_str()
                 : "";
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
        const std::size_t n = s.agents[agent].arms.size();
        if (arm >= n) return failIndex(fn, "arm", arm, n), nullptr;
        std::vector<somod_arm_state>& infos = run->arms[agent];
        infos.resize(n);
        infos[arm] = armInfo(run->run->model(), s, agent, arm);
        return &infos[arm];
      });
}

const somod_percept* somod_run_agent_percept(const somod_run* run, size_t agent, size_t index) {
  return guardValue<const somod_percept*>(
      __func__, nullptr, [&](const char* fn) -> const somod_percept* {
        if (!checkAgent(fn, run, agent)) return nullptr;
        const std::vector<rt::Percept>& percepts = run->run->state().agents[agent].percepts;
        if (index >= percepts.size())
          return failIndex(fn, "percept", index, percepts.size()), nullptr;
        std::vector<somod_percept>& infos = run->percepts[agent];
        infos.resize(percepts.size());
        infos[index] = perceptInfo(run->run->model(), percepts[index]);
        return &infos[index];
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
        if (index >= om.variables.size())
          return failIndex(fn, "variable", index, om.variables.size()), nullptr;
        std::vector<somod_variable_state>& infos = run->variables[instance];
        infos.resize(om.variables.size());
        const somod::formats::Variable& v = om.variables[index];
        infos[index] = {v.name.c_str(), static_cast<somod_variable_type>(v.type),
                        toC(run->run->state().instances[instance].variables[index])};
        return &infos[index];
      });
}

const somod_action_state* somod_run_instance_action(const somod_run* run, size_t instance,
                                                    size_t index) {
  return guardValue<const somod_action_state*>(
      __func__, nullptr, [&](const char* fn) -> const somod_action_state* {
        if (!checkInstance(fn, run, instance)) return nullptr;
        const rt::ObjectModel& om = objectOf(run->run->model(), static_cast<int>(instance));
        if (index >= om.actions.size())
          return failIndex(fn, "action", index, om.actions.size()), nullptr;
        const rt::InstanceState& s = run->run->state().instances[instance];
        std::vector<somod_action_state>& infos = run->actions[instance];
        infos.resize(om.actions.size());
        infos[index] = {om.actions[index].name.c_str(), s.actions[index],
                        s.actionOwner[index] >= 0 ? 1 : 0};
        return &infos[index];
      });
}

const somod_part_pose* somod_run_instance_part(const somod_run* run, size_t instance,
                                               size_t index) {
  return guardValue<const somod_part_pose*>(
      __func__, nullptr, [&](const char* fn) -> const somod_part_pose* {
        if (!checkInstance(fn, run, instance)) return nullptr;
        const rt::ObjectModel& om = objectOf(run->run->model(), static_cast<int>(instance));
        if (index >= om.parts.size()) return failIndex(fn, "part", index, om.parts.size()), nullptr;
        const rt::Iso3& pose = run->run->state().instances[instance].partWorld[index];
        std::vector<somod_part_pose>& infos = run->parts[instance];
        infos.resize(om.parts.size());
        somod_part_pose& out = infos[index];
        out.name = om.parts[index].name.c_str();
        copy3(pose.translation(), out.translation);
        const Eigen::Matrix3d r = pose.linear();
        for (int row = 0; row < 3; ++row)
          for (int col = 0; col < 3; ++col) out.rotation[3 * row + col] = r(row, col);
        rpyOf(r, out.rpy);
        return &out;
      });
}

}  // extern "C"
