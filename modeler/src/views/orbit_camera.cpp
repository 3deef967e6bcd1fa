#include "views/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace somod::modeler {

namespace {

QVector3D q(const Eigen::Vector3d& v) {
  return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}

}  // namespace

void OrbitCamera::orbit(double dYaw, double dPitch) {
  yaw_ += dYaw;
  pitch_ = std::clamp(pitch_ + dPitch, -1.55, 1.55);
}

void OrbitCamera::pan(double dx, double dy) {
  const Eigen::Vector3d forward = (target_ - eye()).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const double s = pixelSize();
  target_ += (-dx * right + dy * up) * s;
}

void OrbitCamera::zoom(double factor) {
  distance_ = std::clamp(distance_ * factor, 0.02, 500.0);
}

void OrbitCamera::frame(const runtime::Aabb& box) {
  if (box.empty()) return;
  target_ = box.center();
  const double radius = std::max(0.5 * box.size().norm(), 0.05);
  distance_ = radius / std::sin(0.5 * fovY_) * 1.05;
}

Eigen::Vector3d OrbitCamera::eye() const {
  return target_ + distance_ * Eigen::Vector3d(std::cos(pitch_) * std::cos(yaw_),
                                               std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_));
}

QMatrix4x4 OrbitCamera::view() const {
  QMatrix4x4 m;
  m.lookAt(q(eye()), q(target_), QVector3D(0, 0, 1));
  return m;
}

QMatrix4x4 OrbitCamera::projection() const {
  QMatrix4x4 m;
  const double aspect = double(std::max(viewport_.width(), 1)) / std::max(viewport_.height(), 1);
  m.perspective(float(fovY_ * 180.0 / M_PI), float(aspect), float(distance_ * 0.01),
                float(distance_ * 100.0));
  return m;
}

Ray OrbitCamera::rayAt(QPointF pixel) const {
  const double w = std::max(viewport_.width(), 1), h = std::max(viewport_.height(), 1);
  const double x = 2.0 * pixel.x() / w - 1.0, y = 1.0 - 2.0 * pixel.y() / h;
  const Eigen::Vector3d e = eye();
  const Eigen::Vector3d forward = (target_ - e).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const double t = std::tan(0.5 * fovY_);
  const Eigen::Vector3d d = forward + x * t * (w / h) * right + y * t * up;
  return Ray{e, d.normalized()};
}

bool OrbitCamera::project(const Eigen::Vector3d& point, QPointF* pixel) const {
  const QVector4D clip = projection() * view() * QVector4D(q(point), 1.0f);
  if (clip.w() <= 1e-6f) return false;
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  *pixel = QPointF((x + 1.0) * 0.5 * viewport_.width(), (1.0 - y) * 0.5 * viewport_.height());
  return true;
}

double OrbitCamera::pixelSize() const {
  return 2.0 * distance_ * std::tan(0.5 * fovY_) / std::max(viewport_.height(), 1);
}

}  // namespace somod::modeler
