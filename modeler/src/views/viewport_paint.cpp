// Drawing of the viewport (the input side is in viewport.cpp).
#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include <cmath>
#include <unordered_set>

#include "views/viewport.h"

namespace somod::modeler {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

const QVector3D kSelectedTint(0.18f, 0.16f, 0.02f);

}  // namespace

void Viewport::paintGL() {
  ++frames_;
  camera_.setViewport(size());
  if (renderer_ && !framed_) frameAll();
  if (!beginFrame(context(), renderer_.get(), camera_)) return;

  const runtime::Aabb box = scene_->bounds();
  const double extent = box.empty() ? 2.0 : std::max(1.0, box.size().head<2>().norm());
  const double step = std::pow(10.0, std::floor(std::log10(extent))) / 2.0;
  Lines lines = floorGrid(std::ceil(extent / step) * step, step);
  drawParts();
  if (scene_->isShown(ItemKind::Position)) drawPositions(lines);
  if (scene_->isShown(ItemKind::Gesture)) drawGestures(lines);
  if (scene_->isShown(ItemKind::Action)) drawActions(lines);
  drawOverlays(lines);
  renderer_->drawLines(lines);
  if (std::optional<GizmoSpec> spec = scene_->gizmoFor(scene_->document()->currentItem()))
    renderer_->drawLines(gizmoLines(*spec, camera_, drag_ ? dragHandle_ : hover_), true);
  renderer_->flush();
}

void Viewport::drawParts() {
  const formats::SmartObject& o = scene_->document()->object();
  const ItemRef current = scene_->document()->currentItem();
  const auto& placements = scene_->placements();
  for (int i = 0; i < int(o.parts.size()); ++i) {
    std::shared_ptr<const runtime::Mesh> mesh = scene_->partMesh(i);
    if (!mesh) continue;
    const bool selected = current.kind == ItemKind::Part && current.index == i;
    renderer_->drawMesh(gpu_.idOf(*renderer_, mesh), toQt(placements[std::size_t(i)]),
                        o.parts[std::size_t(i)].material, selected ? kSelectedTint : QVector3D());
  }
  gpu_.sweep(*renderer_);
}

void Viewport::drawOverlays(Lines& lines) {
  // Stand-in agents of the previews, and their lines (gaze, path, eyes).
  for (const auto& entry : scene_->overlays()) {
    const PreviewOverlay& overlay = entry.second;
    for (const AgentFigure& figure : overlay.agents) {
      const FigureMeshes m = figureMeshes(figure);
      renderer_->drawTransient(m.body, QMatrix4x4(), glyphMaterial(0.55, 0.62, 0.78));
      renderer_->drawTransient(m.palms, QMatrix4x4(), glyphMaterial(0.95, 0.8, 0.65));
      renderer_->drawTransient(m.heldPalms, QMatrix4x4(), glyphMaterial(1.0, 0.55, 0.15));
      const Vector3d eye = figure.head;
      lines.add(eye, eye + 1.0 * figure.gaze, Eigen::Vector3f(1.0f, 0.9f, 0.2f));
    }
    lines.points.insert(lines.points.end(), overlay.lines.points.begin(),
                        overlay.lines.points.end());
    lines.colors.insert(lines.colors.end(), overlay.lines.colors.begin(),
                        overlay.lines.colors.end());
  }
}

void Viewport::drawPositions(Lines&) {
  const formats::SmartObject& o = scene_->document()->object();
  const ItemRef current = scene_->document()->currentItem();
  if (!footprint_) footprint_ = footprintMesh();
  for (int i = 0; i < int(o.positions.size()); ++i) {
    const bool selected = current.kind == ItemKind::Position && current.index == i;
    const Isometry3d p = scene_->positionPlacement(i);
    const formats::Material m =
        selected ? glyphMaterial(0.35, 0.95, 0.45) : glyphMaterial(0.2, 0.6, 0.3);
    renderer_->drawTransient(*footprint_, toQt(p), m);
    // The approach arrow ends at the footprint, along the last stretch of walking.
    Vector3d a = o.positions[std::size_t(i)].approach;
    a = a.norm() > 1e-9 ? a.normalized() : Vector3d::UnitX();
    const Vector3d head = p.translation() + Vector3d(0, 0, 0.05) - 0.26 * a;
    renderer_->drawTransient(arrowMesh(head - 0.6 * a, head, 0.012), QMatrix4x4(), m);
  }
}

void Viewport::drawGestures(Lines& lines) {
  const formats::SmartObject& o = scene_->document()->object();
  const ItemRef current = scene_->document()->currentItem();
  for (int i = 0; i < int(o.gestures.size()); ++i) {
    const bool selected = current.kind == ItemKind::Gesture && current.index == i;
    const Vector3d site = scene_->gestureSite(i);
    const Vector3d a = scene_->gestureApproach(i);
    const formats::Material m =
        selected ? glyphMaterial(1.0, 0.7, 0.3) : glyphMaterial(0.85, 0.5, 0.25);
    // The hand's fingers point along the approach, palm facing down the world's -z.
    Isometry3d hand = frameAlong(site, a);
    if (o.gestures[std::size_t(i)].hand == formats::Hand::Left)
      hand.linear().col(1) = -hand.linear().col(1);  // mirror for the left hand
    renderer_->drawTransient(handMesh(scene_->gestureJoints(i)), toQt(hand), m);
    renderer_->drawTransient(arrowMesh(site - 0.35 * a, site - 0.13 * a, 0.008), QMatrix4x4(), m);
    const Eigen::Vector3f c = m.color.cast<float>();
    const double r = 0.02;
    for (int axis = 0; axis < 3; ++axis)
      lines.add(site - r * Vector3d::Unit(axis), site + r * Vector3d::Unit(axis), c);
  }
}

void Viewport::drawActions(Lines& lines) {
  const formats::SmartObject& o = scene_->document()->object();
  const ItemRef current = scene_->document()->currentItem();
  const auto& placements = scene_->placements();
  for (int i = 0; i < int(o.actions.size()); ++i) {
    const formats::Action& a = o.actions[std::size_t(i)];
    const int part = indexOfName(o, ItemKind::Part, a.part);
    if (part < 0 || a.axis.norm() < 1e-9) continue;
    const bool selected = (current.kind == ItemKind::Action && current.index == i) ||
                          (current.kind == ItemKind::Part && current.index == part);
    const Eigen::Vector3f c =
        selected ? Eigen::Vector3f(1.0f, 0.85f, 0.2f) : Eigen::Vector3f(0.8f, 0.6f, 0.2f);
    // Axis and pivot live in the parent frame.
    const Isometry3d parent = [&] {
      const std::string& name = o.parts[std::size_t(part)].parent;
      const int p = name.empty() ? -1 : indexOfName(o, ItemKind::Part, name);
      return p >= 0 ? placements[std::size_t(p)] : Isometry3d::Identity();
    }();
    const Vector3d u = (parent.linear() * a.axis).normalized();
    const runtime::Aabb box = scene_->partBounds(part).transformed(placements[std::size_t(part)]);
    const double size = box.empty() ? 0.5 : std::max(0.2, 0.6 * box.size().norm());
    if (a.type == formats::ActionType::Rotation) {
      const Vector3d pivot = parent * a.pivot;
      lines.add(pivot - 0.6 * size * u, pivot + 0.6 * size * u, c);
      const Vector3d centre = box.empty() ? pivot : box.center();
      const Vector3d offset = centre - pivot - (centre - pivot).dot(u) * u;
      const double radius = std::max(offset.norm(), 0.25 * size);
      // The rest direction: undo the current value so the arc starts at q = min.
      const double q = i < int(scene_->actionValues().size())
                           ? scene_->actionValues()[std::size_t(i)]
                           : a.initial;
      const Vector3d rest = Eigen::AngleAxisd(-q, u) * offset;
      const Vector3d base = pivot + (centre - pivot).dot(u) * u;
      lines.strip(arcPoints(base, u, rest, radius, a.min, a.max), c);
      lines.add(base, base + radius * (Eigen::AngleAxisd(a.min, u) * rest.normalized()), c);
      lines.add(base, base + radius * (Eigen::AngleAxisd(a.max, u) * rest.normalized()), c);
    } else {
      const Vector3d origin = placements[std::size_t(part)].translation();
      const double q = i < int(scene_->actionValues().size())
                           ? scene_->actionValues()[std::size_t(i)]
                           : a.initial;
      const Vector3d rest = origin - q * u;
      lines.add(rest + a.min * u, rest + a.max * u, c);
      for (double end : {a.min, a.max}) {
        const Vector3d e = rest + end * u;
        const Vector3d side =
            u.cross(std::abs(u.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX()).normalized();
        lines.add(e - 0.03 * side, e + 0.03 * side, c);
      }
    }
  }
}

}  // namespace somod::modeler
