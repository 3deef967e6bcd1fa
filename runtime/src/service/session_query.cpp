// One look: the query's agent pose, near list, moved objects and memory go into the
// session's run state, and the agent's perceiver looks with the run's noise stream for that
// agent and tick, exactly as step() makes it, so the answer is the in-process one.
#include <cmath>

#include "session.h"
#include "somod/runtime/perceivers.h"
#include "state/internal.h"
#include "state/near.h"

namespace somod::runtime::service::detail {

namespace {

void keep(double& field, double value) {
  if (!std::isnan(value)) field = value;
}

}  // namespace

Json Session::query(const Json& request) {
  if (!world_) throw ServiceError("not-declared", "query before declare: declare a world first");
  const Model& m = *world_->model;
  const Query q = queryFromJson(request);
  const int instances = static_cast<int>(m.instances.size());
  if (q.agent >= static_cast<int>(m.agents.size()))
    throw ServiceError("bad-agent", "no agent " + std::to_string(q.agent) +
                                        " in the declared world (it has " +
                                        std::to_string(m.agents.size()) + ")");
  const formats::PerceptionSettings& settings =
      m.agents[static_cast<std::size_t>(q.agent)].perception;
  if (q.fieldOfView && std::abs(*q.fieldOfView - settings.fieldOfView) > 1e-9)
    throw ServiceError("view-mismatch", "field_of_view " + std::to_string(*q.fieldOfView) +
                                            " is not the agent's " +
                                            std::to_string(settings.fieldOfView) + " rad");
  // Check everything before changing anything: a refused query leaves the session as it was.
  for (const InstanceUpdate& u : q.instances) {
    if (u.id >= instances) throw ServiceError("bad-object", "no object " + std::to_string(u.id));
    const ObjectModel& om =
        m.objects[static_cast<std::size_t>(m.instances[static_cast<std::size_t>(u.id)].object)];
    if (u.actions.size() != om.actions.size() || u.placed.size() != om.parts.size())
      throw ServiceError("bad-object", "object " + std::to_string(u.id) + " has " +
                                           std::to_string(om.actions.size()) + " action(s) and " +
                                           std::to_string(om.parts.size()) + " part(s)");
    for (double v : u.actions)
      if (!std::isfinite(v)) throw ServiceError("bad-object", "action values must be finite");
  }
  if (q.near)
    for (int id : *q.near)
      if (id >= instances) throw ServiceError("bad-object", "no object " + std::to_string(id));
  if (q.memory)
    for (const Percept& p : *q.memory)
      if (p.instance >= instances || p.classIndex >= static_cast<int>(m.classes.size()) ||
          (p.instance < 0 && p.part >= 0))
        throw ServiceError("bad-object", "a remembered percept names an unknown object or class");
  if (q.retina && !retinaImages_)
    throw ServiceError("bad-message", "'retina' needs the retina-images capability (hello)");

  for (const InstanceUpdate& u : q.instances) {
    InstanceState& is = state_.instances[static_cast<std::size_t>(u.id)];
    is.actions = u.actions;
    is.placed = u.placed;
    runtime::detail::updateInstancePoses(m, state_, u.id);
  }
  AgentState& a = state_.agents[static_cast<std::size_t>(q.agent)];
  keep(a.x, q.pose.x);
  keep(a.y, q.pose.y);
  keep(a.z, q.pose.z);
  keep(a.yaw, q.pose.yaw);
  keep(a.pan, q.pose.pan);
  keep(a.tilt, q.pose.tilt);
  keep(a.vergence, q.pose.vergence);
  state_.tick = q.tick;
  state_.time = q.time;
  if (q.near) {
    a.near.clear();
    for (int id : *q.near) a.near.emplace_back(id, 0.0);
  } else {
    runtime::detail::SpatialGrid grid;
    grid.build(state_);
    runtime::detail::updateNear(m, state_, grid, q.agent);
  }
  if (q.memory) a.percepts = *q.memory;

  Rng rng = Rng::stream(q.seed.value_or(seed_), q.tick, static_cast<std::uint64_t>(q.agent));
  Perceiver& perceiver = *perceivers_[static_cast<std::size_t>(q.agent)];
  Answer answer;
  answer.agent = q.agent;
  answer.tick = q.tick;
  if (q.retina) {
    const auto* retina = dynamic_cast<const RetinaPerceiver*>(&perceiver);
    if (retina == nullptr)
      throw ServiceError("bad-message", "agent " + std::to_string(q.agent) +
                                            " perceives by oracle: it has no retinas");
    // The same draws as the look below: the overview retinas come before attention, so the
    // images are those of that look whatever the memory.
    Rng copy = rng;
    RetinaPerceiver::Glance g = retina->glance(m, state_, q.agent, copy, a.percepts);
    answer.left = std::move(g.look.left);
    answer.right = std::move(g.look.right);
  }
  std::vector<Percept> out;
  perceiver.perceive(m, state_, q.agent, rng, out);
  a.percepts = out;
  const EyePoses eyes = eyePoses(m, state_, q.agent);
  answer.eyePosition = eyes.center;
  answer.eyeDirection = eyes.gaze;
  answer.percepts = std::move(out);
  return answerJson(answer, m.classes);
}

}  // namespace somod::runtime::service::detail
