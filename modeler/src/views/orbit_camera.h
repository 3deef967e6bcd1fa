// The viewport camera: orbits a target point in the object frame (z up), pans and zooms;
// maps between pixels and rays.
#pragma once

#include <QMatrix4x4>
#include <QPointF>
#include <QSize>

#include <Eigen/Geometry>

#include "somod/runtime/geometry.h"

namespace somod::modeler {

/// A ray in the object frame.
struct Ray {
  Eigen::Vector3d origin;     ///< metres
  Eigen::Vector3d direction;  ///< unit
};

/// An orbiting perspective camera.
class OrbitCamera {
 public:
  /// Viewport size in device-independent pixels.
  void setViewport(QSize size) { viewport_ = size; }
  /// Viewport size in device-independent pixels.
  QSize viewport() const { return viewport_; }
  /// Turns about the target: yaw and pitch in radians.
  void orbit(double dYaw, double dPitch);
  /// Moves target and eye sideways by a drag of (dx, dy) pixels.
  void pan(double dx, double dy);
  /// Moves toward the target by factor (< 1 closer, > 1 farther).
  void zoom(double factor);
  /// Aims at the centre of box from a distance that shows it whole.
  void frame(const runtime::Aabb& box);
  /// The eye position, metres.
  Eigen::Vector3d eye() const;
  /// The orbit target, metres.
  const Eigen::Vector3d& target() const { return target_; }
  /// Distance from the eye to the target, metres.
  double distance() const { return distance_; }

  /// World-to-camera matrix.
  QMatrix4x4 view() const;
  /// Camera-to-clip matrix.
  QMatrix4x4 projection() const;
  /// The ray through a pixel (origin at the top left).
  Ray rayAt(QPointF pixel) const;
  /// The pixel a point projects to; false when it is behind the eye.
  bool project(const Eigen::Vector3d& point, QPointF* pixel) const;
  /// Metres per pixel at the target's depth.
  double pixelSize() const;

 private:
  QSize viewport_{800, 600};
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  double distance_ = 3.0;  ///< metres
  double yaw_ = -0.9;      ///< radians, about z
  double pitch_ = 0.45;    ///< radians, above the xy plane
  double fovY_ = 0.7854;   ///< radians
};

}  // namespace somod::modeler
