#include "views/gizmo.h"

#include <cmath>
#include <limits>

namespace somod::modeler {

namespace {

using Eigen::Vector3d;

constexpr double kPixels = 90.0;    ///< arm length on screen
constexpr double kTolerance = 7.0;  ///< pick distance, pixels

double segmentDistance(QPointF p, QPointF a, QPointF b) {
  const QPointF ab = b - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const QPointF d = p - (a + t * ab);
  return std::sqrt(QPointF::dotProduct(d, d));
}

GizmoHandle moveHandle(int axis) {
  return static_cast<GizmoHandle>(int(GizmoHandle::MoveX) + axis);
}
GizmoHandle rotateHandle(int axis) {
  return static_cast<GizmoHandle>(int(GizmoHandle::RotateX) + axis);
}

Eigen::Vector3f axisColor(int axis, bool active) {
  if (active) return {1.0f, 0.9f, 0.1f};
  return axis == 0   ? Eigen::Vector3f(0.9f, 0.2f, 0.2f)
         : axis == 1 ? Eigen::Vector3f(0.2f, 0.8f, 0.2f)
                     : Eigen::Vector3f(0.25f, 0.4f, 1.0f);
}

std::vector<Vector3d> ring(const GizmoSpec& spec, int axis, double size) {
  const Vector3d u = Vector3d::Unit(axis);
  return arcPoints(spec.origin, u, Vector3d::Unit((axis + 1) % 3), size * 0.8, 0.0, 2 * M_PI, 64);
}

}  // namespace

bool isRotation(GizmoHandle h) {
  return h >= GizmoHandle::RotateX;
}

Vector3d handleAxis(GizmoHandle h) {
  if (h == GizmoHandle::None) return Vector3d::Zero();
  const int i =
      isRotation(h) ? int(h) - int(GizmoHandle::RotateX) : int(h) - int(GizmoHandle::MoveX);
  return Vector3d::Unit(i);
}

double gizmoSize(const GizmoSpec& spec, const OrbitCamera& camera) {
  const double depth = (spec.origin - camera.eye()).norm();
  return kPixels * camera.pixelSize() * depth / std::max(camera.distance(), 1e-6);
}

GizmoHandle hitGizmo(const GizmoSpec& spec, const OrbitCamera& camera, QPointF mouse) {
  const double size = gizmoSize(spec, camera);
  GizmoHandle best = GizmoHandle::None;
  double bestDistance = kTolerance;
  QPointF o;
  if (!camera.project(spec.origin, &o)) return best;
  for (int a = 0; a < 3; ++a) {
    QPointF tip;
    if (spec.move[std::size_t(a)] && camera.project(spec.origin + size * Vector3d::Unit(a), &tip)) {
      const double d = segmentDistance(mouse, o, tip);
      if (d < bestDistance) bestDistance = d, best = moveHandle(a);
    }
    if (!spec.rotate[std::size_t(a)]) continue;
    const std::vector<Vector3d> points = ring(spec, a, size);
    QPointF prev;
    bool havePrev = false;
    for (const Vector3d& p : points) {
      QPointF s;
      if (!camera.project(p, &s)) {
        havePrev = false;
        continue;
      }
      if (havePrev) {
        const double d = segmentDistance(mouse, prev, s);
        if (d < bestDistance) bestDistance = d, best = rotateHandle(a);
      }
      prev = s;
      havePrev = true;
    }
  }
  return best;
}

Lines gizmoLines(const GizmoSpec& spec, const OrbitCamera& camera, GizmoHandle active) {
  Lines lines;
  const double size = gizmoSize(spec, camera);
  for (int a = 0; a < 3; ++a) {
    const Vector3d u = Vector3d::Unit(a);
    if (spec.move[std::size_t(a)]) {
      const Eigen::Vector3f c = axisColor(a, active == moveHandle(a));
      const Vector3d tip = spec.origin + size * u;
      lines.add(spec.origin, tip, c);
      // A small arrow head of four strokes.
      const Vector3d side1 = Vector3d::Unit((a + 1) % 3) * size * 0.06;
      const Vector3d side2 = Vector3d::Unit((a + 2) % 3) * size * 0.06;
      for (const Vector3d& s : {side1, Vector3d(-side1), side2, Vector3d(-side2)})
        lines.add(tip, tip - 0.15 * size * u + s, c);
    }
    if (spec.rotate[std::size_t(a)])
      lines.strip(ring(spec, a, size), axisColor(a, active == rotateHandle(a)));
  }
  return lines;
}

double handleValue(const GizmoSpec& spec, GizmoHandle handle, const OrbitCamera& camera,
                   QPointF mouse) {
  const Ray ray = camera.rayAt(mouse);
  const Vector3d u = handleAxis(handle);
  if (!isRotation(handle)) {
    // Closest points of the ray and the axis line.
    const Vector3d w = spec.origin - ray.origin;
    const double b = u.dot(ray.direction), d = u.dot(w), e = ray.direction.dot(w);
    const double denom = 1.0 - b * b;
    if (std::abs(denom) < 1e-9) return 0.0;
    return (b * e - d) / denom;
  }
  const double denom = ray.direction.dot(u);
  if (std::abs(denom) < 1e-9) return 0.0;
  const double t = (spec.origin - ray.origin).dot(u) / denom;
  const Vector3d v = ray.origin + t * ray.direction - spec.origin;
  const Vector3d x = Vector3d::Unit((int(handle) - int(GizmoHandle::RotateX) + 1) % 3);
  const Vector3d y = u.cross(x);
  return std::atan2(v.dot(y), v.dot(x));
}

double dragAmount(const GizmoSpec& spec, GizmoHandle handle, const OrbitCamera& camera,
                  QPointF mouse, double startValue, bool snap) {
  double d = handleValue(spec, handle, camera, mouse) - startValue;
  if (isRotation(handle)) d = std::remainder(d, 2 * M_PI);
  if (snap)
    d = isRotation(handle) ? std::round(d / (M_PI / 12)) * (M_PI / 12) : std::round(d * 100) / 100;
  return d;
}

}  // namespace somod::modeler
