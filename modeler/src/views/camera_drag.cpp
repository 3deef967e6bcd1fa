#include "views/camera_drag.h"

#include <cmath>

namespace somod::modeler {

bool dragCamera(OrbitCamera& camera, Qt::MouseButton button, Qt::KeyboardModifiers modifiers,
                QPoint delta) {
  const bool panning =
      button == Qt::MiddleButton || (button == Qt::LeftButton && (modifiers & Qt::ShiftModifier));
  if (panning)
    camera.pan(delta.x(), delta.y());
  else if (button == Qt::LeftButton)
    camera.orbit(-delta.x() * 0.008, delta.y() * 0.008);  // radians per pixel
  else if (button == Qt::RightButton)
    camera.zoom(std::exp(delta.y() * 0.01));
  else
    return false;
  return true;
}

}  // namespace somod::modeler
