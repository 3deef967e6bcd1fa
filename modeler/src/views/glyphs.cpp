#include "views/glyphs.h"

#include <cmath>

namespace somod::modeler {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

runtime::Mesh primitive(formats::PrimitiveKind kind, const Vector3d& size, double radius,
                        double height, int segments = 16) {
  formats::Geometry g;
  g.primitive = kind;
  g.size = size;
  g.radius = radius;
  g.height = height;
  return runtime::tessellate(g, segments);
}

/// The placement whose +z is dir, starting at origin.
Isometry3d zAlong(const Vector3d& origin, const Vector3d& dir) {
  Isometry3d t = Isometry3d::Identity();
  t.translation() = origin;
  t.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), dir).toRotationMatrix();
  return t;
}

Vector3d anyPerpendicular(const Vector3d& axis) {
  const Vector3d other = std::abs(axis.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX();
  return axis.cross(other).normalized();
}

}  // namespace

void Lines::add(const Vector3d& a, const Vector3d& b, const Eigen::Vector3f& color) {
  points.push_back(a.cast<float>());
  points.push_back(b.cast<float>());
  colors.push_back(color);
  colors.push_back(color);
}

void Lines::strip(const std::vector<Vector3d>& p, const Eigen::Vector3f& color) {
  for (std::size_t i = 1; i < p.size(); ++i) add(p[i - 1], p[i], color);
}

runtime::Mesh arrowMesh(const Vector3d& tail, const Vector3d& head, double radius) {
  runtime::Mesh out;
  const Vector3d d = head - tail;
  const double length = d.norm();
  if (!(length > 1e-9)) return out;
  const Vector3d dir = d / length;
  const double headLength = std::min(length * 0.4, radius * 8.0);
  const double shaft = length - headLength;
  out.append(primitive(formats::PrimitiveKind::Cylinder, Vector3d::Zero(), radius, shaft),
             zAlong(tail + dir * (0.5 * shaft), dir));
  out.append(primitive(formats::PrimitiveKind::Cone, Vector3d::Zero(), radius * 3.0, headLength),
             zAlong(tail + dir * (shaft + 0.5 * headLength), dir));
  return out;
}

runtime::Mesh footprintMesh() {
  runtime::Mesh out;
  out.append(primitive(formats::PrimitiveKind::Cylinder, Vector3d::Zero(), 0.25, 0.01, 32),
             Isometry3d(Eigen::Translation3d(0, 0, 0.005)));
  for (double side : {-1.0, 1.0}) {
    Isometry3d foot = Isometry3d::Identity();
    foot.translation() = Vector3d(0.03, side * 0.09, 0.02);
    out.append(primitive(formats::PrimitiveKind::Box, Vector3d(0.26, 0.09, 0.02), 0, 0), foot);
  }
  // A nose shows which way the agent faces.
  out.append(primitive(formats::PrimitiveKind::Prism, Vector3d::Zero(), 0.06, 0.02, 3),
             Isometry3d(Eigen::Translation3d(0.2, 0, 0.02)));
  return out;
}

runtime::Mesh handMesh(const std::vector<double>& joints) {
  auto j = [&](std::size_t i) { return i < joints.size() ? joints[i] : 0.0; };
  runtime::Mesh out;
  const double palmLength = 0.09, palmWidth = 0.08, thick = 0.022;
  // The palm sits behind the grasp point; fingers start at its front edge.
  const Vector3d palmCentre(-0.02 - 0.5 * palmLength, 0, 0.5 * thick);
  out.append(primitive(formats::PrimitiveKind::Box, Vector3d(palmLength, palmWidth, thick), 0, 0),
             Isometry3d(Eigen::Translation3d(palmCentre)));
  const double segment[2] = {0.045, 0.032};
  for (int f = 0; f < 4; ++f) {
    const std::size_t base = 4 + std::size_t(f) * 3;  // abduction, proximal, middle
    Isometry3d t = Isometry3d::Identity();
    t.translation() = Vector3d(palmCentre.x() + 0.5 * palmLength, (1.5 - f) * 0.02, 0.5 * thick);
    t.rotate(Eigen::AngleAxisd(j(base), Vector3d::UnitZ()));
    for (int s = 0; s < 2; ++s) {
      t.rotate(Eigen::AngleAxisd(j(base + 1 + std::size_t(s)), Vector3d::UnitY()));  // flex down
      Isometry3d box = t;
      box.translate(Vector3d(0.5 * segment[s], 0, 0));
      out.append(primitive(formats::PrimitiveKind::Box, Vector3d(segment[s], 0.016, 0.016), 0, 0),
                 box);
      t.translate(Vector3d(segment[s], 0, 0));
    }
  }
  // The thumb leaves the palm's side, turned by opposition and abduction.
  Isometry3d t = Isometry3d::Identity();
  t.translation() = Vector3d(palmCentre.x() + 0.2 * palmLength, 0.5 * palmWidth, 0.5 * thick);
  t.rotate(Eigen::AngleAxisd(0.6 + j(1), Vector3d::UnitZ()));
  t.rotate(Eigen::AngleAxisd(j(0), Vector3d::UnitX()));
  for (int s = 0; s < 2; ++s) {
    t.rotate(Eigen::AngleAxisd(j(2 + std::size_t(s)), Vector3d::UnitY()));
    Isometry3d box = t;
    box.translate(Vector3d(0.02, 0, 0));
    out.append(primitive(formats::PrimitiveKind::Box, Vector3d(0.04, 0.018, 0.018), 0, 0), box);
    t.translate(Vector3d(0.04, 0, 0));
  }
  return out;
}

Isometry3d frameAlong(const Vector3d& origin, const Vector3d& direction) {
  Vector3d x = direction.norm() > 1e-9 ? direction.normalized() : Vector3d::UnitX();
  Vector3d y = Vector3d::UnitZ().cross(x);
  if (y.norm() < 1e-6) y = Vector3d::UnitY();
  y.normalize();
  Isometry3d t = Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = y;
  t.linear().col(2) = x.cross(y);
  t.translation() = origin;
  return t;
}

std::vector<Vector3d> arcPoints(const Vector3d& centre, const Vector3d& axis, const Vector3d& start,
                                double radius, double a0, double a1, int segments) {
  std::vector<Vector3d> out;
  const Vector3d u = axis.normalized();
  Vector3d s = start - start.dot(u) * u;
  if (s.norm() < 1e-9) s = anyPerpendicular(u);
  s.normalize();
  for (int i = 0; i <= segments; ++i) {
    const double a = a0 + (a1 - a0) * i / segments;
    out.push_back(centre + radius * (Eigen::AngleAxisd(a, u) * s));
  }
  return out;
}

Lines floorGrid(double half, double step) {
  Lines grid;
  const int n = int(std::ceil(half / step));
  for (int i = -n; i <= n; ++i) {
    const float shade = i == 0 ? 0.55f : 0.38f;
    const Eigen::Vector3f c(shade, shade, shade);
    grid.add(Vector3d(i * step, -n * step, 0), Vector3d(i * step, n * step, 0), c);
    grid.add(Vector3d(-n * step, i * step, 0), Vector3d(n * step, i * step, 0), c);
  }
  return grid;
}

}  // namespace somod::modeler
