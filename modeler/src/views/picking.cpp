#include "views/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace somod::modeler {

std::optional<double> intersectBox(const Ray& ray, const runtime::Aabb& box) {
  if (box.empty()) return std::nullopt;
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double inv = 1.0 / ray.direction[a];
    double tn = (box.min[a] - ray.origin[a]) * inv, tf = (box.max[a] - ray.origin[a]) * inv;
    if (tn > tf) std::swap(tn, tf);
    t0 = std::max(t0, std::isnan(tn) ? t0 : tn);
    t1 = std::min(t1, std::isnan(tf) ? t1 : tf);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

std::optional<double> intersectMesh(const Ray& ray, const runtime::Mesh& mesh,
                                    const runtime::Aabb& bounds) {
  if (!intersectBox(ray, bounds)) return std::nullopt;
  const Eigen::Vector3f o = ray.origin.cast<float>(), d = ray.direction.cast<float>();
  float best = std::numeric_limits<float>::infinity();
  for (const auto& tri : mesh.triangles) {
    // Möller–Trumbore, two-sided.
    const Eigen::Vector3f& a = mesh.vertices[tri[0]];
    const Eigen::Vector3f e1 = mesh.vertices[tri[1]] - a, e2 = mesh.vertices[tri[2]] - a;
    const Eigen::Vector3f p = d.cross(e2);
    const float det = e1.dot(p);
    if (std::abs(det) < 1e-12f) continue;
    const float inv = 1.0f / det;
    const Eigen::Vector3f s = o - a;
    const float u = s.dot(p) * inv;
    if (u < 0.0f || u > 1.0f) continue;
    const Eigen::Vector3f qv = s.cross(e1);
    const float v = d.dot(qv) * inv;
    if (v < 0.0f || u + v > 1.0f) continue;
    const float t = e2.dot(qv) * inv;
    if (t > 0.0f && t < best) best = t;
  }
  if (!std::isfinite(best)) return std::nullopt;
  return double(best);
}

Ray toLocal(const Ray& ray, const Eigen::Isometry3d& placement) {
  const Eigen::Isometry3d inv = placement.inverse();
  return Ray{inv * ray.origin, (inv.linear() * ray.direction).normalized()};
}

}  // namespace somod::modeler
