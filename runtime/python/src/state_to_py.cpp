// Snapshots of a run's state as the dataclasses of somod/state.py, with numpy arrays.
#include "state_to_py.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "somod/runtime/kinematics.h"
#include "somod/runtime/run.h"

namespace somod::python {

namespace rt = somod::runtime;

namespace {

py::object cls(const char* name) {
  return pyClass("state", name);
}

py::array_t<double> array(const double* data, std::size_t n) {
  return py::array_t<double>(static_cast<py::ssize_t>(n), data);
}

template <int N>
py::array_t<double> matrix(const Eigen::Matrix<double, N, N>& m) {
  py::array_t<double> out({N, N});
  auto view = out.mutable_unchecked<2>();
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) view(r, c) = m(r, c);
  return out;
}

py::array_t<double> pose(const rt::Iso3& iso) {
  return matrix<4>(iso.matrix());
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

py::object armToPy(const rt::Model& m, const rt::State& s, std::size_t agent, std::size_t k) {
  const rt::ArmState& arm = s.agents[agent].arms[k];
  const Eigen::Vector3d palm = rt::palmPosition(m, s, static_cast<int>(agent), static_cast<int>(k));
  return cls("ArmState")(formats::handName(m.agents[agent].body.arms[k].side),
                         armModeName(arm.mode), array(arm.joints.data(), arm.joints.size()),
                         array(arm.fingers.data(), arm.fingers.size()), array(palm.data(), 3),
                         rt::instanceName(m, arm.attachedInstance),
                         rt::partName(m, arm.attachedInstance, arm.attachedPart));
}

py::object perceptToPy(const rt::Model& m, const rt::Percept& p) {
  const std::string className =
      p.classIndex >= 0 ? m.classes[static_cast<std::size_t>(p.classIndex)] : "";
  py::dict evidence;
  for (std::size_t c = 0; c < p.evidence.size() && c < m.classes.size(); ++c)
    evidence[py::str(m.classes[c])] = p.evidence[c];
  return cls("Percept")(className, rt::instanceName(m, p.instance),
                        rt::partName(m, p.instance, p.part), p.whole, array(p.position.data(), 3),
                        p.error, matrix<3>(p.covariance), p.distance, p.confidence, evidence);
}

}  // namespace

py::object agentStateToPy(const rt::Model& m, const rt::State& s, std::size_t i) {
  const int agent = static_cast<int>(i);
  const rt::AgentModel& am = m.agents[i];
  const rt::AgentState& a = s.agents[i];
  const rt::TaskModel* task = rt::currentTask(m, s, agent);
  py::list arms, percepts;
  for (std::size_t k = 0; k < a.arms.size(); ++k) arms.append(armToPy(m, s, i, k));
  for (const rt::Percept& p : a.percepts) percepts.append(perceptToPy(m, p));
  return cls("AgentState")(
      am.name, pose(rt::bodyPose(a)), a.x, a.y, a.z, a.yaw, a.pan, a.tilt, a.vergence,
      missionStatusName(a.mission.status), am.missionName,
      task != nullptr ? py::cast(a.mission.task) : py::none(),
      task != nullptr ? task->name : std::string(),
      task != nullptr ? py::cast(a.mission.step) : py::none(), a.mission.failure,
      a.run.active ? rt::instanceName(m, a.run.instance) : std::string(),
      rt::runningBehaviour(m, s, agent), a.contact, a.heldMass, arms, percepts);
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
