#include "views/preview_overlay.h"

#include <cmath>

namespace somod::modeler {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kLimb = 0.035;  ///< metres: arm segment radius
constexpr double kHead = 0.11;   ///< metres: head radius
constexpr double kPalm = 0.045;  ///< metres

runtime::Mesh primitive(formats::PrimitiveKind kind, double radius, double height,
                        const Vector3d& size = Vector3d::Zero()) {
  formats::Geometry g;
  g.primitive = kind;
  g.radius = radius;
  g.height = height;
  g.size = size;
  return runtime::tessellate(g, 16);
}

/// A cylinder from a to b.
void addRod(runtime::Mesh& out, const Vector3d& a, const Vector3d& b, double radius) {
  const Vector3d d = b - a;
  if (d.norm() < 1e-6) return;
  Isometry3d t = Isometry3d::Identity();
  t.translation() = 0.5 * (a + b);
  t.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), d).toRotationMatrix();
  out.append(primitive(formats::PrimitiveKind::Cylinder, radius, d.norm()), t);
}

void addBall(runtime::Mesh& out, const Vector3d& centre, double radius) {
  out.append(primitive(formats::PrimitiveKind::Sphere, radius, 0.0),
             Isometry3d(Eigen::Translation3d(centre)));
}

}  // namespace

FigureMeshes figureMeshes(const AgentFigure& f) {
  FigureMeshes out;
  // Trunk up to the shoulders, narrower than the footprint; a nose on the head shows the gaze.
  const double trunk = std::max(0.2, f.shoulderHeight);
  const double r = 0.6 * f.radius;
  Isometry3d t = f.base;
  t.translate(Vector3d(0, 0, 0.5 * trunk));
  out.body.append(primitive(formats::PrimitiveKind::Cylinder, r, trunk), t);
  addBall(out.body, f.base * Vector3d(0, 0, trunk), r);
  addRod(out.body, f.base * Vector3d(0, 0, trunk), f.head - Vector3d(0, 0, 0.5 * kHead), 0.04);
  addBall(out.body, f.head, kHead);
  addRod(out.body, f.head, f.head + (kHead + 0.05) * f.gaze, 0.02);
  for (std::size_t i = 0; i < f.arms.size(); ++i) {
    const std::vector<Vector3d>& p = f.arms[i];
    if (!p.empty()) addRod(out.body, f.base * Vector3d(0, 0, trunk), p.front(), kLimb);
    for (std::size_t k = 1; k < p.size(); ++k) {
      addRod(out.body, p[k - 1], p[k], kLimb);
      if (k + 1 < p.size()) addBall(out.body, p[k], kLimb * 1.2);
    }
    if (p.empty()) continue;
    const bool held = i < f.holding.size() && f.holding[i];
    addBall(held ? out.heldPalms : out.palms, p.back(), kPalm);
  }
  return out;
}

}  // namespace somod::modeler
