// Tessellation of the inline primitives (all centred on the origin, axis along z).
#include <cmath>

#include "somod/runtime/geometry.h"

namespace somod::runtime {

namespace {

using V3 = Eigen::Vector3f;

class Builder {
 public:
  std::uint32_t vertex(const V3& p, const V3& n) {
    mesh.vertices.push_back(p);
    mesh.normals.push_back(n.normalized());
    return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.triangles.push_back({a, b, c});
  }
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  // A flat convex polygon, counter-clockwise seen from the side its normal points to.
  void fan(const std::vector<V3>& ring, const V3& normal) {
    const std::uint32_t first = vertex(ring[0], normal);
    std::uint32_t previous = vertex(ring[1], normal);
    for (std::size_t i = 2; i < ring.size(); ++i) {
      const std::uint32_t v = vertex(ring[i], normal);
      triangle(first, previous, v);
      previous = v;
    }
  }
  Mesh mesh;
};

float angle(int k, int n) {
  return static_cast<float>(2.0 * M_PI * k / n);
}

Mesh box(const Vec3& size) {
  Builder b;
  const V3 h = (size / 2).cast<float>();
  // Each face: normal axis and sign; corners counter-clockwise seen from outside.
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      V3 n = V3::Zero();
      n[axis] = sign;
      auto corner = [&](float su, float sv) {
        V3 p;
        p[axis] = sign * h[axis];
        p[u] = su * h[u];
        p[v] = sv * h[v];
        return b.vertex(p, n);
      };
      const std::uint32_t a = corner(-1, -1), c = corner(1, 1);
      const std::uint32_t bb = sign > 0 ? corner(1, -1) : corner(-1, 1);
      const std::uint32_t d = sign > 0 ? corner(-1, 1) : corner(1, -1);
      b.quad(a, bb, c, d);
    }
  }
  return std::move(b.mesh);
}

Mesh sphere(double radius, int segments) {
  Builder b;
  const int rings = std::max(2, segments / 2);
  const float r = static_cast<float>(radius);
  std::vector<std::vector<std::uint32_t>> grid(rings + 1);
  for (int i = 0; i <= rings; ++i) {
    const float theta = static_cast<float>(M_PI * i / rings);  // 0 at +z
    for (int k = 0; k <= segments; ++k) {
      const float phi = angle(k, segments);
      const V3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      grid[i].push_back(b.vertex(r * n, n));
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      const std::uint32_t a = grid[i][k], c = grid[i + 1][k + 1];
      const std::uint32_t bb = grid[i + 1][k], d = grid[i][k + 1];
      if (i > 0) b.triangle(a, bb, d);
      if (i < rings - 1) b.triangle(d, bb, c);
    }
  return std::move(b.mesh);
}

// Side of a cylinder (topRadius == bottomRadius) or a cone (topRadius == 0).
void side(Builder& b, float bottomRadius, float topRadius, float halfHeight, int segments) {
  const float slope = (bottomRadius - topRadius) / (2 * halfHeight);
  for (int k = 0; k < segments; ++k) {
    const float a0 = angle(k, segments), a1 = angle(k + 1, segments);
    const float am = 0.5f * (a0 + a1);
    auto n = [&](float a) { return V3(std::cos(a), std::sin(a), slope); };
    const std::uint32_t p0 =
        b.vertex(V3(bottomRadius * std::cos(a0), bottomRadius * std::sin(a0), -halfHeight), n(a0));
    const std::uint32_t p1 =
        b.vertex(V3(bottomRadius * std::cos(a1), bottomRadius * std::sin(a1), -halfHeight), n(a1));
    if (topRadius > 0) {
      const std::uint32_t q1 =
          b.vertex(V3(topRadius * std::cos(a1), topRadius * std::sin(a1), halfHeight), n(a1));
      const std::uint32_t q0 =
          b.vertex(V3(topRadius * std::cos(a0), topRadius * std::sin(a0), halfHeight), n(a0));
      b.quad(p0, p1, q1, q0);
    } else {
      b.triangle(p0, p1, b.vertex(V3(0, 0, halfHeight), n(am)));
    }
  }
}

std::vector<V3> ring(float radius, float z, int n, bool reverse) {
  std::vector<V3> out;
  for (int k = 0; k < n; ++k) {
    const int i = reverse ? n - k : k;
    out.emplace_back(radius * std::cos(angle(i, n)), radius * std::sin(angle(i, n)), z);
  }
  return out;
}

Mesh roundSolid(double radius, double height, int segments, bool cone) {
  Builder b;
  const float r = static_cast<float>(radius), h = static_cast<float>(height / 2);
  side(b, r, cone ? 0.0f : r, h, segments);
  b.fan(ring(r, -h, segments, true), V3(0, 0, -1));
  if (!cone) b.fan(ring(r, h, segments, false), V3(0, 0, 1));
  return std::move(b.mesh);
}

Mesh prism(double radius, double height, int sides) {
  Builder b;
  const float r = static_cast<float>(radius), h = static_cast<float>(height / 2);
  for (int k = 0; k < sides; ++k) {
    const float a0 = angle(k, sides), a1 = angle(k + 1, sides);
    const V3 n(std::cos(0.5f * (a0 + a1)), std::sin(0.5f * (a0 + a1)), 0);
    const std::uint32_t p0 = b.vertex(V3(r * std::cos(a0), r * std::sin(a0), -h), n);
    const std::uint32_t p1 = b.vertex(V3(r * std::cos(a1), r * std::sin(a1), -h), n);
    const std::uint32_t q1 = b.vertex(V3(r * std::cos(a1), r * std::sin(a1), h), n);
    const std::uint32_t q0 = b.vertex(V3(r * std::cos(a0), r * std::sin(a0), h), n);
    b.quad(p0, p1, q1, q0);
  }
  b.fan(ring(r, -h, sides, true), V3(0, 0, -1));
  b.fan(ring(r, h, sides, false), V3(0, 0, 1));
  return std::move(b.mesh);
}

}  // namespace

Mesh tessellate(const formats::Geometry& g, int segments) {
  segments = std::max(segments, 3);
  switch (g.primitive) {
    case formats::PrimitiveKind::Box:
      return box(g.size);
    case formats::PrimitiveKind::Sphere:
      return sphere(g.radius, segments);
    case formats::PrimitiveKind::Cylinder:
      return roundSolid(g.radius, g.height, segments, false);
    case formats::PrimitiveKind::Cone:
      return roundSolid(g.radius, g.height, segments, true);
    case formats::PrimitiveKind::Prism:
      return prism(g.radius, g.height, std::max(3, g.sides));
  }
  return {};
}

}  // namespace somod::runtime
