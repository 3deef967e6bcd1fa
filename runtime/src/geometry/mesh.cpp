#include "somod/runtime/geometry.h"

namespace somod::runtime {

Aabb Aabb::transformed(const Eigen::Isometry3d& t) const {
  Aabb out;
  if (empty()) return out;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(),
                      (i & 4) ? max.z() : min.z());
    out.add(t * corner);
  }
  return out;
}

Aabb Mesh::bounds() const {
  Aabb box;
  for (const Eigen::Vector3f& v : vertices) box.add(v.cast<double>());
  return box;
}

void Mesh::append(const Mesh& other, const Eigen::Isometry3d& t) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  const Eigen::Isometry3f tf = t.cast<float>();
  const Eigen::Matrix3f rotation = tf.linear();
  vertices.reserve(vertices.size() + other.vertices.size());
  normals.reserve(normals.size() + other.normals.size());
  for (std::size_t i = 0; i < other.vertices.size(); ++i) {
    vertices.push_back(tf * other.vertices[i]);
    normals.push_back(i < other.normals.size() ? Eigen::Vector3f(rotation * other.normals[i])
                                               : Eigen::Vector3f::UnitZ());
  }
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& tri : other.triangles)
    triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
}

double Mesh::area() const {
  double total = 0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = vertices[t[0]].cast<double>(), b = vertices[t[1]].cast<double>(),
                          c = vertices[t[2]].cast<double>();
    total += 0.5 * (b - a).cross(c - a).norm();
  }
  return total;
}

}  // namespace somod::runtime
