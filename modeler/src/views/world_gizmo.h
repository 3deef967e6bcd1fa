// Gizmos on a world's items: an instance moves along the world's x, y and z and turns about
// its vertical; an agent moves on the floor and turns about its vertical (its pose ignores
// height, roll and pitch). The drag math is plain functions over the world definition, so
// tests check it without a window; the viewport previews a drag with itemMotion() until the
// edited world is compiled again.
#pragma once

#include <optional>

#include "document/world_document.h"
#include "preview/run_frame.h"
#include "views/gizmo.h"

namespace somod::modeler {

/// The gizmo of item in world (world frame), or nullopt when it has none.
std::optional<GizmoSpec> worldGizmoFor(const formats::WorldSpec& world, WorldItem item);

/// The world with item dragged from its pose in start: delta metres along a move handle's
/// axis, or delta radians about a rotation handle's (the yaw kept in (-pi, pi]).
formats::WorldSpec worldDragged(const formats::WorldSpec& start, WorldItem item, GizmoHandle handle,
                                double delta);

/// The rigid motion (world frame) from item's pose in from to its pose in to.
Eigen::Isometry3d itemMotion(const formats::WorldSpec& from, const formats::WorldSpec& to,
                             WorldItem item);

/// The frame with item moved by motion (world frame): an instance's parts, or an agent's
/// base (on the floor: only the motion's x, y and yaw count).
RunFrame movedInFrame(const RunFrame& frame, WorldItem item, const Eigen::Isometry3d& motion);

}  // namespace somod::modeler
