// Snapshots of a run's state as the dataclasses of somod/state.py, with numpy arrays.
#include "state_to_py.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "somod/runtime/kinematics.h"

namespace somod::python {

namespace rt = somod::runtime;

namespace {

py::object cls(const char* name) {
  return pyClass("state", name);
}

py::array_t<double> array(const double* data, std::size_t n) {
  return py::array_t<double>(static_cast<py::ssize_t>(n), data);
}

py::array_t<double> pose(const rt::Iso3& iso) {
  const Eigen::Matrix4d m = iso.matrix();
  py::array_t<double> out({4, 4});
  auto view = out.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) view(r, c) = m(r, c);
  return out;
}

const rt::ObjectModel& objectOf(const rt::Model& m, int instance) {
  return m
      .objects[static_cast<std::size_t>(m.instances[static_cast<std::size_t>(instance)].object)];
}

std::string instanceName(const rt::Model& m, int instance) {
  return instance >= 0 ? m.instances[static_cast<std::size_t>(instance)].name : "";
}

std::string partName(const rt::Model& m, int instance, int part) {
  return instance >= 0 && part >= 0
             ? objectOf(m, instance).parts[static_cast<std::size_t>(part)].name
             : "";
}

const char* armModeName(rt::ArmState::Mode mode) {
  switch (mode) {
    case rt::ArmState::Mode::Resting:
      return "resting";
    case rt::ArmState::Mode::Reaching:
      return "reaching";
    case rt::ArmState::Mode::Holding:
      return "holding";
    case rt::ArmState::Mode::Idle:
      return "idle";
  }
  return "idle";
}

const char* missionStatusName(rt::MissionState::Status status) {
  switch (status) {
    case rt::MissionState::Status::Running:
      return "running";
    case rt::MissionState::Status::Completed:
      return "completed";
    case rt::MissionState::Status::Failed:
      return "failed";
    case rt::MissionState::Status::Idle:
      return "idle";
  }
  return "idle";
}

py::object armToPy(const rt::Model& m, const rt::AgentState& a, const rt::ArmModel& arm,
                   const rt::ArmState& s) {
  const Eigen::Vector3d palm = rt::palmPose(arm, rt::bodyPose(a), s.joints).translation();
  return cls("ArmState")(
      formats::handName(arm.side), armModeName(s.mode), array(s.joints.data(), s.joints.size()),
      array(s.fingers.data(), s.fingers.size()), array(palm.data(), 3),
      instanceName(m, s.attachedInstance), partName(m, s.attachedInstance, s.attachedPart));
}

py::object perceptToPy(const rt::Model& m, const rt::Percept& p) {
  const std::string className =
      p.classIndex >= 0 ? m.classes[static_cast<std::size_t>(p.classIndex)] : "";
  return cls("Percept")(className, instanceName(m, p.instance), partName(m, p.instance, p.part),
                        p.whole, array(p.position.data(), 3), p.distance, p.confidence);
}

}  // namespace

py::object agentStateToPy(const rt::Model& m, const rt::State& s, std::size_t i) {
  const rt::AgentModel& am = m.agents[i];
  const rt::AgentState& a = s.agents[i];
  const bool hasTask = a.mission.status != rt::MissionState::Status::Idle && a.mission.task >= 0 &&
                       static_cast<std::size_t>(a.mission.task) < am.tasks.size();
  py::list arms, percepts;
  for (std::size_t k = 0; k < a.arms.size() && k < am.body.arms.size(); ++k)
    arms.append(armToPy(m, a, am.body.arms[k], a.arms[k]));
  for (const rt::Percept& p : a.percepts) percepts.append(perceptToPy(m, p));
  const std::string behaviour =
      a.run.active && a.run.behaviour >= 0
          ? objectOf(m, a.run.instance).behaviours[static_cast<std::size_t>(a.run.behaviour)].name
          : "";
  return cls("AgentState")(am.name, pose(rt::bodyPose(a)), a.x, a.y, a.z, a.yaw, a.pan, a.tilt,
                           a.vergence, missionStatusName(a.mission.status), am.missionName,
                           hasTask ? py::cast(a.mission.task) : py::none(),
                           hasTask ? am.tasks[static_cast<std::size_t>(a.mission.task)].name : "",
                           hasTask ? py::cast(a.mission.step) : py::none(), a.mission.failure,
                           a.run.active ? instanceName(m, a.run.instance) : "", behaviour,
                           a.contact, a.heldMass, arms, percepts);
}

py::object instanceStateToPy(const rt::Model& m, const rt::State& s, std::size_t i) {
  const rt::InstanceModel& im = m.instances[i];
  const rt::ObjectModel& om = m.objects[static_cast<std::size_t>(im.object)];
  const rt::InstanceState& is = s.instances[i];
  py::dict variables, actions, parts;
  py::list playing;
  for (std::size_t k = 0; k < om.variables.size(); ++k)
    variables[py::str(om.variables[k].name)] = valueToPy(is.variables[k]);
  for (std::size_t k = 0; k < om.actions.size(); ++k) {
    actions[py::str(om.actions[k].name)] = is.actions[k];
    if (is.actionOwner[k] >= 0) playing.append(om.actions[k].name);
  }
  for (std::size_t k = 0; k < om.parts.size(); ++k)
    parts[py::str(om.parts[k].name)] = pose(is.partWorld[k]);
  return cls("InstanceState")(im.name, om.className, om.file, variables, actions, playing, parts);
}

py::object eventToPy(const rt::Model& m, const rt::Event& e) {
  const std::string agent =
      e.agent >= 0 ? m.agents[static_cast<std::size_t>(e.agent)].name : std::string();
  return cls("Event")(e.tick, e.time, agent, e.kind, e.message);
}

}  // namespace somod::python
