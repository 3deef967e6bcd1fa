// Checks only a compiled world can answer: whether the places agents must stand on are
// inside objects (unreachable), and whether agents start inside objects.
#include <cmath>

#include "compile_internal.h"
#include "somod/runtime/state.h"

namespace somod::runtime::detail {

namespace {

constexpr double kFloorClearance = 0.08;  // parts entirely below this do not block walking, metres

// The part (of any instance) whose footprint contains the floor point, as "counter.top".
std::string obstacleAt(const Model& model, const State& state, const Vec3& point, double height,
                       int skipInstance) {
  for (std::size_t i = 0; i < model.instances.size(); ++i) {
    if (static_cast<int>(i) == skipInstance) continue;
    const ObjectModel& om = model.objects[static_cast<std::size_t>(model.instances[i].object)];
    for (std::size_t p = 0; p < om.parts.size(); ++p) {
      const Aabb& local = om.parts[p].bounds;
      if (local.empty()) continue;
      const Iso3& world = state.instances[i].partWorld[p];
      const Aabb b = local.transformed(world);
      if (b.max.z() < kFloorClearance || b.min.z() > height) continue;
      // Inside the part's own (oriented) box, looked at from above.
      const Vec3 q =
          world.inverse() * Vec3(point.x(), point.y(),
                                 0.5 * (std::max(b.min.z(), 0.0) + std::min(b.max.z(), height)));
      const Vec3 lo = local.min, hi = local.max;
      const Vec3 up = world.linear().transpose() * Vec3::UnitZ();
      // Only upright parts are tested exactly; a tilted part by its world box.
      const bool upright = std::abs(up.z()) > 0.999;
      const bool inside =
          upright ? (q.x() > lo.x() && q.x() < hi.x() && q.y() > lo.y() && q.y() < hi.y())
                  : (point.x() > b.min.x() && point.x() < b.max.x() && point.y() > b.min.y() &&
                     point.y() < b.max.y());
      if (inside) return model.instances[i].name + "." + om.parts[p].name;
    }
  }
  return "";
}

}  // namespace

void checkReachability(const Model& model, WorldReporter& report) {
  const State state = makeState(model);
  double height = 1.8;
  for (const AgentModel& a : model.agents) height = std::max(height, a.body.spec.height);
  for (std::size_t i = 0; i < model.instances.size(); ++i) {
    const ObjectModel& om = model.objects[static_cast<std::size_t>(model.instances[i].object)];
    for (std::size_t p = 0; p < om.positions.size(); ++p) {
      if (om.positions[p].part >= 0) continue;  // moves with its part: checked when used
      const Vec3 at = (model.instances[i].pose * om.positions[p].pose).translation();
      const std::string inside = obstacleAt(model, state, at, height, -1);
      if (!inside.empty())
        report.error("/objects/" + std::to_string(i) + "/pose", "unreachable",
                     "position '" + om.positions[p].name + "' of " + model.instances[i].name +
                         " is inside " + inside + ": no agent can stand there");
    }
  }
  for (std::size_t k = 0; k < model.places.size(); ++k) {
    const std::string inside = obstacleAt(model, state, model.places[k].position, height, -1);
    if (!inside.empty())
      report.error("/places/" + std::to_string(k) + "/position", "unreachable",
                   "place '" + model.places[k].name + "' is inside " + inside);
  }
  for (std::size_t k = 0; k < model.agents.size(); ++k) {
    for (const TaskModel& t : model.agents[k].tasks)
      for (const StepModel& s : t.steps) {
        if (s.kind != formats::MissionStep::Kind::Goto || !s.place.empty()) continue;
        const std::string inside =
            obstacleAt(model, state, s.point, model.agents[k].body.spec.height, -1);
        if (!inside.empty())
          report.error("/agents/" + std::to_string(k) + "/mission", "unreachable",
                       "task '" + t.name + "' goes to a point inside " + inside);
      }
    const std::string inside =
        obstacleAt(model, state, model.agents[k].start, model.agents[k].body.spec.height, -1);
    if (!inside.empty())
      report.error("/agents/" + std::to_string(k) + "/pose", "unreachable",
                   "agent '" + model.agents[k].name + "' starts inside " + inside);
  }
}

}  // namespace somod::runtime::detail
