#include "preview/run_pose.h"

#include "somod/runtime/kinematics.h"
#include "somod/runtime/perceiver.h"

namespace somod::modeler {

namespace {

const runtime::ObjectModel& objectOf(const runtime::Model& model, int instance) {
  return model.objects.at(std::size_t(model.instances.at(std::size_t(instance)).object));
}

}  // namespace

std::vector<double> documentActionValues(const formats::SmartObject& document,
                                         const runtime::Model& model, const runtime::State& state,
                                         int instance) {
  const runtime::ObjectModel& om = objectOf(model, instance);
  const runtime::InstanceState& is = state.instances.at(std::size_t(instance));
  std::vector<double> out;
  for (const formats::Action& a : document.actions) {
    double value = a.initial;
    for (std::size_t i = 0; i < om.actions.size() && i < is.actions.size(); ++i)
      if (om.actions[i].name == a.name) value = is.actions[i];
    out.push_back(value);
  }
  return out;
}

std::vector<Eigen::Isometry3d> documentPartPlacements(const formats::SmartObject& document,
                                                      const runtime::Model& model,
                                                      const runtime::State& state, int instance) {
  const runtime::ObjectModel& om = objectOf(model, instance);
  const runtime::InstanceState& is = state.instances.at(std::size_t(instance));
  if (document.parts.size() != om.parts.size() || is.partWorld.size() != om.parts.size()) return {};
  std::vector<Eigen::Isometry3d> out;
  for (const formats::Part& p : document.parts) {
    const int i = om.findPart(p.name);
    if (i < 0) return {};
    out.push_back(is.partWorld[std::size_t(i)]);
  }
  return out;
}

AgentFigure agentFigure(const runtime::Model& model, const runtime::State& state, int agent) {
  const runtime::AgentModel& am = model.agents.at(std::size_t(agent));
  const runtime::AgentState& a = state.agents.at(std::size_t(agent));
  AgentFigure f;
  f.base = runtime::bodyPose(a);
  f.radius = am.body.spec.radius;
  double shoulder = 0.0;
  for (const runtime::ArmModel& arm : am.body.arms) shoulder = std::max(shoulder, arm.shoulder.z());
  f.shoulderHeight = shoulder > 0.0 ? shoulder : 0.8 * am.body.spec.head.height;
  const runtime::EyePoses eyes = runtime::eyePoses(model, state, agent);
  f.head = eyes.center;
  f.gaze = eyes.gaze;
  for (std::size_t i = 0; i < am.body.arms.size() && i < a.arms.size(); ++i) {
    f.arms.push_back(runtime::armPoints(am.body.arms[i], f.base, a.arms[i].joints));
    f.holding.push_back(a.arms[i].mode == runtime::ArmState::Mode::Holding);
    f.palms.push_back(runtime::palmPose(am.body.arms[i], f.base, a.arms[i].joints));
    f.fingers.emplace_back(a.arms[i].fingers.begin(), a.arms[i].fingers.end());
  }
  return f;
}

void addWalkPath(const runtime::State& state, int agent, Lines& lines) {
  const runtime::AgentState& a = state.agents.at(std::size_t(agent));
  if (!a.walk.active) return;
  const Eigen::Vector3f colour(0.3f, 0.85f, 0.95f);
  Eigen::Vector3d from(a.x, a.y, 0.01);
  for (std::size_t i = a.walk.next; i < a.walk.path.size(); ++i) {
    const Eigen::Vector3d to(a.walk.path[i].x(), a.walk.path[i].y(), 0.01);
    lines.add(from, to, colour);
    from = to;
  }
}

}  // namespace somod::modeler
