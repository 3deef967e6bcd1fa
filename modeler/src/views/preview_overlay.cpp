#include "views/preview_overlay.h"

#include <cmath>

namespace somod::modeler {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kLimb = 0.035;  ///< metres: arm segment radius
constexpr double kHead = 0.11;   ///< metres: head radius
constexpr double kPalm = 0.045;  ///< metres

runtime::Mesh primitive(formats::PrimitiveKind kind, double radius, double height) {
  formats::Geometry g;
  g.primitive = kind;
  g.radius = radius;
  g.height = height;
  return runtime::tessellate(g, 16);
}

/// A cylinder from a to b.
void addRod(std::vector<FigurePiece>& out, const Vector3d& a, const Vector3d& b, double radius) {
  const Vector3d d = b - a;
  if (d.norm() < 1e-6) return;
  FigurePiece p;
  p.shape = FigurePiece::Shape::Cylinder;
  p.pose.translation() = 0.5 * (a + b);
  p.pose.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), d).toRotationMatrix();
  p.radius = radius;
  p.length = d.norm();
  out.push_back(p);
}

void addBall(std::vector<FigurePiece>& out, const Vector3d& centre, double radius,
             FigurePiece::Role role = FigurePiece::Role::Body) {
  FigurePiece p;
  p.role = role;
  p.pose = Isometry3d(Eigen::Translation3d(centre));
  p.radius = radius;
  out.push_back(p);
}

}  // namespace

std::vector<FigurePiece> figurePieces(const AgentFigure& f, bool coarse) {
  std::vector<FigurePiece> out;
  // Trunk up to the shoulders, narrower than the footprint; a nose on the head shows the gaze.
  const double trunk = std::max(0.2, f.shoulderHeight);
  const double r = 0.6 * f.radius;
  FigurePiece body;
  body.shape = FigurePiece::Shape::Cylinder;
  body.pose = f.base;
  body.pose.translate(Vector3d(0, 0, 0.5 * trunk));
  body.radius = r;
  body.length = trunk;
  out.push_back(body);
  addBall(out, f.base * Vector3d(0, 0, trunk), r);
  addRod(out, f.base * Vector3d(0, 0, trunk), f.head - Vector3d(0, 0, 0.5 * kHead), 0.04);
  addBall(out, f.head, kHead);
  addRod(out, f.head, f.head + (kHead + 0.05) * f.gaze, 0.02);
  for (std::size_t i = 0; i < f.arms.size(); ++i) {
    const std::vector<Vector3d>& p = f.arms[i];
    if (!p.empty()) addRod(out, f.base * Vector3d(0, 0, trunk), p.front(), kLimb);
    for (std::size_t k = 1; k < p.size(); ++k) {
      addRod(out, p[k - 1], p[k], kLimb);
      if (k + 1 < p.size() && !coarse) addBall(out, p[k], kLimb * 1.2);
    }
    if (p.empty() || (hasHand(f, i) && !coarse)) continue;
    const bool held = i < f.holding.size() && f.holding[i];
    addBall(out, p.back(), kPalm, held ? FigurePiece::Role::HeldPalm : FigurePiece::Role::Palm);
  }
  return out;
}

bool hasHand(const AgentFigure& f, std::size_t arm) {
  return arm < f.palms.size() && arm < f.fingers.size();
}

FigureMeshes figureMeshes(const AgentFigure& f) {
  FigureMeshes out;
  for (const FigurePiece& p : figurePieces(f)) {
    runtime::Mesh& mesh = p.role == FigurePiece::Role::Body   ? out.body
                          : p.role == FigurePiece::Role::Palm ? out.palms
                                                              : out.heldPalms;
    const bool rod = p.shape == FigurePiece::Shape::Cylinder;
    mesh.append(primitive(rod ? formats::PrimitiveKind::Cylinder : formats::PrimitiveKind::Sphere,
                          p.radius, rod ? p.length : 0.0),
                p.pose);
  }
  for (std::size_t i = 0; i < f.arms.size(); ++i) {
    if (!hasHand(f, i)) continue;
    const bool held = i < f.holding.size() && f.holding[i];
    (held ? out.heldPalms : out.palms).append(handMesh(f.fingers[i]), f.palms[i]);
  }
  return out;
}

}  // namespace somod::modeler
