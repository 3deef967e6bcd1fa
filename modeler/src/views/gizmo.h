// The transform gizmo: arrows to move along the object's x, y, z and rings to turn about
// them, drawn at a fixed size on screen; hit tests and drag math in the object frame.
#pragma once

#include <array>

#include "views/glyphs.h"
#include "views/orbit_camera.h"

namespace somod::modeler {

/// A handle of the gizmo.
enum class GizmoHandle { None, MoveX, MoveY, MoveZ, RotateX, RotateY, RotateZ };

/// Which handles an item offers and where.
struct GizmoSpec {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< metres, object frame
  std::array<bool, 3> move{true, true, true};        ///< x, y, z arrows
  std::array<bool, 3> rotate{true, true, true};      ///< rings about x, y, z
};

/// True for the three rotation handles.
bool isRotation(GizmoHandle handle);
/// The object-frame axis of a handle (unit).
Eigen::Vector3d handleAxis(GizmoHandle handle);

/// The gizmo's arm length in metres for this camera (a fixed size on screen).
double gizmoSize(const GizmoSpec& spec, const OrbitCamera& camera);

/// The handle under the mouse, if any (within a few pixels).
GizmoHandle hitGizmo(const GizmoSpec& spec, const OrbitCamera& camera, QPointF mouse);

/// The gizmo as lines; the hovered or dragged handle is highlighted.
Lines gizmoLines(const GizmoSpec& spec, const OrbitCamera& camera, GizmoHandle active);

/// For a move handle: the parameter along its axis (metres from origin) nearest the mouse
/// ray. For a rotation handle: the angle (radians) of the mouse in the ring's plane.
double handleValue(const GizmoSpec& spec, GizmoHandle handle, const OrbitCamera& camera,
                   QPointF mouse);

/// How far a drag of handle has gone: handleValue() at mouse less startValue (its value at
/// the press, so that the drag is absolute), an angle kept in (-pi, pi]; snapped to 1 cm or
/// 15 degrees when snap is set (Ctrl held).
double dragAmount(const GizmoSpec& spec, GizmoHandle handle, const OrbitCamera& camera,
                  QPointF mouse, double startValue, bool snap);

}  // namespace somod::modeler
