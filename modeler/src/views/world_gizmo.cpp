#include "views/world_gizmo.h"

#include <cmath>

namespace somod::modeler {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

/// The pose of item in world (const or not); null when item is not one of its instances or
/// agents.
template <class World>
auto poseOf(World& world, WorldItem item) -> decltype(&world.objects.front().pose) {
  if (!item.valid() || item.index >= worldItemCount(world, item.kind)) return nullptr;
  const std::size_t i = std::size_t(item.index);
  return item.kind == WorldItem::Kind::Instance ? &world.objects[i].pose : &world.agents[i].pose;
}

/// An agent's pose as the runtime places it: on the floor, turned by its yaw only.
Isometry3d floorPose(const formats::Transform& t) {
  Isometry3d out = Isometry3d::Identity();
  out.translate(Vector3d(t.translation.x(), t.translation.y(), 0.0));
  out.rotate(Eigen::AngleAxisd(t.rpy.z(), Vector3d::UnitZ()));
  return out;
}

Isometry3d placement(const formats::WorldSpec& world, WorldItem item) {
  const formats::Transform* t = poseOf(world, item);
  if (t == nullptr) return Isometry3d::Identity();
  return item.kind == WorldItem::Kind::Agent ? floorPose(*t) : t->isometry();
}

}  // namespace

std::optional<GizmoSpec> worldGizmoFor(const formats::WorldSpec& world, WorldItem item) {
  const formats::Transform* t = poseOf(world, item);
  if (t == nullptr) return std::nullopt;
  GizmoSpec spec;
  spec.origin = t->translation;
  spec.rotate = {false, false, true};
  if (item.kind == WorldItem::Kind::Agent) {
    spec.origin.z() = 0.0;
    spec.move = {true, true, false};
  }
  return spec;
}

formats::WorldSpec worldDragged(const formats::WorldSpec& start, WorldItem item, GizmoHandle handle,
                                double delta) {
  formats::WorldSpec out = start;
  const formats::Transform* from = poseOf(start, item);
  if (from == nullptr || handle == GizmoHandle::None) return out;
  formats::Transform& pose = *poseOf(out, item);
  if (isRotation(handle)) {
    // Only turns about the vertical are offered; a turn keeps roll and pitch as they were.
    pose.rpy.z() = std::remainder(from->rpy.z() + delta, 2.0 * M_PI);
    if (pose.rpy.z() == -M_PI) pose.rpy.z() = M_PI;
  } else {
    pose.translation = from->translation + delta * handleAxis(handle);
  }
  return out;
}

Isometry3d itemMotion(const formats::WorldSpec& from, const formats::WorldSpec& to,
                      WorldItem item) {
  return placement(to, item) * placement(from, item).inverse();
}

RunFrame movedInFrame(const RunFrame& frame, WorldItem item, const Isometry3d& motion) {
  RunFrame out = frame;
  if (!item.valid()) return out;
  const std::size_t i = std::size_t(item.index);
  if (item.kind == WorldItem::Kind::Instance && i < out.state.instances.size()) {
    runtime::InstanceState& is = out.state.instances[i];
    for (Isometry3d& p : is.partWorld) p = motion * p;
    for (std::optional<Isometry3d>& p : is.placed)
      if (p) *p = motion * *p;
    is.bounds = is.bounds.transformed(motion);
  } else if (item.kind == WorldItem::Kind::Agent && i < out.state.agents.size()) {
    runtime::AgentState& a = out.state.agents[i];
    const Vector3d at = motion * Vector3d(a.x, a.y, 0.0);
    const Vector3d heading = motion.linear() * Vector3d::UnitX();
    a.x = at.x();
    a.y = at.y();
    a.yaw += std::atan2(heading.y(), heading.x());
  }
  return out;
}

}  // namespace somod::modeler
