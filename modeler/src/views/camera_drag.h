// How a mouse drag moves a viewport's camera, the same in every viewport: left drag orbits,
// middle or Shift + left drag pans, right drag zooms.
#pragma once

#include <QPoint>

#include "views/orbit_camera.h"

namespace somod::modeler {

/// Moves camera for a drag of delta pixels with button held (and modifiers); false when
/// the button moves nothing.
bool dragCamera(OrbitCamera& camera, Qt::MouseButton button, Qt::KeyboardModifiers modifiers,
                QPoint delta);

}  // namespace somod::modeler
