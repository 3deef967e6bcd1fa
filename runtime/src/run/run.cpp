// Runs of compiled worlds, and the perceivers a run can be given by name.
#include "somod/runtime/run.h"

#include <algorithm>
#include <utility>

#include "somod/runtime/kinematics.h"
#include "somod/runtime/perceivers.h"
#include "somod/runtime/step.h"

namespace somod::runtime {

namespace {

formats::Diagnostic runError(const std::string& file, std::string message,
                             std::string suggestion = "") {
  formats::Diagnostic d;
  d.code = "unavailable";
  d.file = file;
  d.message = std::move(message);
  d.suggestion = std::move(suggestion);
  return d;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

}  // namespace

const std::string& instanceName(const Model& model, int instance) {
  static const std::string none;
  return instance >= 0 ? model.instances.at(static_cast<std::size_t>(instance)).name : none;
}

const std::string& partName(const Model& model, int instance, int part) {
  static const std::string none;
  if (instance < 0 || part < 0) return none;
  const InstanceModel& im = model.instances.at(static_cast<std::size_t>(instance));
  return model.objects.at(static_cast<std::size_t>(im.object))
      .parts.at(static_cast<std::size_t>(part))
      .name;
}

const TaskModel* currentTask(const Model& model, const State& state, int agent) {
  const AgentModel& am = model.agents.at(static_cast<std::size_t>(agent));
  const MissionState& m = state.agents.at(static_cast<std::size_t>(agent)).mission;
  if (m.status == MissionState::Status::Idle || m.task < 0 ||
      static_cast<std::size_t>(m.task) >= am.tasks.size())
    return nullptr;
  return &am.tasks[static_cast<std::size_t>(m.task)];
}

const std::string& runningBehaviour(const Model& model, const State& state, int agent) {
  static const std::string none;
  const RunState& run = state.agents.at(static_cast<std::size_t>(agent)).run;
  if (!run.active || run.instance < 0 || run.behaviour < 0) return none;
  const InstanceModel& im = model.instances.at(static_cast<std::size_t>(run.instance));
  return model.objects.at(static_cast<std::size_t>(im.object))
      .behaviours.at(static_cast<std::size_t>(run.behaviour))
      .name;
}

Vec3 palmPosition(const Model& model, const State& state, int agent, int arm) {
  const AgentState& a = state.agents.at(static_cast<std::size_t>(agent));
  const ArmModel& am =
      model.agents.at(static_cast<std::size_t>(agent)).body.arms.at(static_cast<std::size_t>(arm));
  return palmPose(am, bodyPose(a), a.arms.at(static_cast<std::size_t>(arm)).joints).translation();
}

std::vector<std::string> perceiverNames() {
  return {"oracle", "retina"};
}

std::unique_ptr<Run> Run::start(std::shared_ptr<const Model> model, std::uint64_t seed,
                                const std::string& perceiver, formats::Diagnostics& diagnostics) {
  if (model == nullptr) {
    diagnostics.add(runError("", "no compiled world to run"));
    return nullptr;
  }
  const std::vector<std::string> names = perceiverNames();
  if (!perceiver.empty() && std::find(names.begin(), names.end(), perceiver) == names.end()) {
    diagnostics.add(runError(model->file,
                             "perceiver '" + perceiver + "' is not in this build (this build has " +
                                 joinNames(names) + ")",
                             "run with perceiver 'retina' or 'oracle'"));
    return nullptr;
  }
  // Each agent's own perceiver (its perception settings), or `perceiver` for all of them;
  // retina agents' trained models are loaded and checked against the world.
  std::unique_ptr<Perceiver> p = makePerceivers(*model, perceiver, diagnostics);
  if (p == nullptr) return nullptr;
  State state = makeState(*model, seed);
  return std::unique_ptr<Run>(new Run(std::move(model), std::move(state), std::move(p)));
}

Run::Run(std::shared_ptr<const Model> model, State state, std::unique_ptr<Perceiver> perceiver)
    : model_(std::move(model)), state_(std::move(state)), perceiver_(std::move(perceiver)) {}

void Run::step() {
  runtime::step(*model_, state_, *perceiver_);
}

bool Run::missionsEnded() const {
  return runtime::missionsEnded(state_);
}

}  // namespace somod::runtime
