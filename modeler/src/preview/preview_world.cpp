#include "preview/preview_world.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "somod/formats/body.h"
#include "somod/runtime/compile.h"

namespace somod::modeler {

namespace {

using runtime::Vec3;

constexpr double kBackOff = 1.5;    ///< metres behind the first position the stand-in starts
constexpr double kClearance = 0.4;  ///< metres between the stand-in's footprint and the object

std::string bodiesDir() {
  return (std::filesystem::path(runtime::resourceDir()) / "bodies").string();
}

/// The first position a behaviour walks to (following calls), or -1.
int firstPosition(const runtime::ObjectModel& o, int behaviour, int depth = 0) {
  if (behaviour < 0 || depth > 8) return -1;
  for (const runtime::InstrModel& in : o.behaviours[std::size_t(behaviour)].instructions) {
    if (in.op == formats::Op::Goto && in.target >= 0) return in.target;
    if (in.op == formats::Op::Call) {
      const int p = firstPosition(o, in.target, depth + 1);
      if (p >= 0) return p;
    }
  }
  return -1;
}

}  // namespace

FloorPose standInStart(const runtime::ObjectModel& o, const std::string& behaviour) {
  const runtime::Aabb box = o.restBounds.empty() ? runtime::Aabb{} : o.restBounds;
  const Vec3 centre = box.empty() ? Vec3::Zero() : box.center();
  const double half = box.empty() ? 0.3 : 0.5 * box.size().head<2>().norm();
  int position = firstPosition(o, o.findBehaviour(behaviour));
  if (position < 0 && !o.positions.empty()) position = 0;
  Vec3 start(centre.x() - half - kBackOff, centre.y(), 0.0);
  if (position >= 0) {
    const runtime::PositionModel& p = o.positions[std::size_t(position)];
    const Vec3 at = p.pose.translation();
    Vec3 approach(p.approach.x(), p.approach.y(), 0.0);
    if (approach.norm() < 1e-9) approach = Vec3(centre.x() - at.x(), centre.y() - at.y(), 0.0);
    if (approach.norm() < 1e-9) approach = Vec3::UnitX();
    approach.normalize();
    start = Vec3(at.x(), at.y(), 0.0) - kBackOff * approach;
  }
  // Out of the object's footprint, with room for the body.
  Vec3 away(start.x() - centre.x(), start.y() - centre.y(), 0.0);
  if (away.norm() < 1e-9) away = -Vec3::UnitX();
  const double minimum = half + 0.25 + kClearance;
  if (away.norm() < minimum)
    start = Vec3(centre.x(), centre.y(), 0.0) + minimum * away.normalized();
  const double yaw = std::atan2(centre.y() - start.y(), centre.x() - start.x());
  return FloorPose{start.x(), start.y(), yaw};
}

std::vector<std::string> bodyPresetNames() {
  return formats::bodyPresets(bodiesDir());
}

std::shared_ptr<const runtime::Model> buildPreviewWorld(const formats::SmartObject& object,
                                                        const PreviewWorldOptions& options,
                                                        formats::Diagnostics& diagnostics) {
  runtime::CompileOptions compile;
  compile.postures = options.postures;
  runtime::MeshCache meshes;
  std::optional<runtime::ObjectModel> compiled = runtime::compileObject(
      std::make_shared<const formats::SmartObject>(object), compile, meshes, diagnostics);
  if (!compiled) return nullptr;

  auto model = std::make_shared<runtime::Model>();
  model->name = "preview";
  model->ambient = 0.5;
  formats::Light light;
  light.position = Vec3(0.0, -2.0, 3.0);  // as in the sample worlds
  model->lights.push_back(light);
  model->classes = {compiled->className};
  compiled->classIndex = 0;
  model->objects.push_back(std::move(*compiled));
  const runtime::ObjectModel& om = model->objects.front();

  runtime::InstanceModel instance;
  instance.name = "object";
  instance.object = 0;
  for (const formats::Variable& v : om.variables) instance.initialVariables.push_back(v.initial);
  for (const auto& [name, value] : options.variables)
    for (std::size_t i = 0; i < om.variables.size(); ++i)
      if (om.variables[i].name == name) instance.initialVariables[i] = value;
  model->instances.push_back(std::move(instance));
  model->bounds.add(om.restBounds);

  formats::Diagnostics bodyProblems;
  const formats::BodySpec body =
      formats::resolveBody(formats::Json(options.body), bodiesDir(), "", "/body", bodyProblems);
  diagnostics.append(bodyProblems);
  if (bodyProblems.hasErrors()) return nullptr;
  runtime::AgentModel agent;
  agent.name = "stand_in";
  agent.body = runtime::compileBody(body);
  const FloorPose start =
      options.agentStart ? *options.agentStart : standInStart(om, options.behaviour);
  agent.start = Vec3(start.x, start.y, 0.0);
  agent.startYaw = start.yaw;
  agent.perception = options.perception;
  if (!options.behaviour.empty()) {
    agent.missionName = "preview";
    runtime::TaskModel task;
    task.name = "preview";
    runtime::StepModel find;
    find.kind = formats::MissionStep::Kind::Find;
    find.className = om.className;
    find.classIndex = 0;
    const Vec3 centre = om.restBounds.empty() ? Vec3::Zero() : om.restBounds.center();
    const double distance = (centre.head<2>() - agent.start.head<2>()).norm();
    find.within = std::max(options.perception.range, distance + 2.0);
    runtime::StepModel use;
    use.kind = formats::MissionStep::Kind::Use;
    use.behaviour = options.behaviour;
    task.steps = {find, use};
    agent.tasks.push_back(std::move(task));
  }
  model->bounds.add(agent.start);
  model->agents.push_back(std::move(agent));
  return model;
}

}  // namespace somod::modeler
