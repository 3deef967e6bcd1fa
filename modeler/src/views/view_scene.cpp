#include "views/view_scene.h"

#include <cmath>

#include "document/kinematics.h"
#include "views/picking.h"

namespace somod::modeler {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kFootprintRadius = 0.25;  ///< metres, as drawn by footprintMesh()
constexpr double kSiteRadius = 0.04;       ///< metres: how near a ray must pass a grasp site

}  // namespace

Vector3d rpyOf(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  if (std::abs(r(2, 0)) > 1.0 - 1e-9)  // gimbal lock: put everything in yaw
    return Vector3d(0.0, pitch, std::atan2(-r(0, 1), r(1, 1)));
  return Vector3d(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
}

ViewScene::ViewScene(ObjectDocument* document, const formats::PostureLibrary* postures,
                     QObject* parent)
    : QObject(parent), document_(document), postures_(postures) {
  connect(document, &ObjectDocument::changed, this, &ViewScene::invalidate);
  connect(document, &ObjectDocument::filePathChanged, this, [this] {
    meshes_.clear();
    invalidate();
  });
}

void ViewScene::invalidate() {
  placementsValid_ = false;
  if (actionValues_ && actionValues_->size() != document_->object().actions.size())
    actionValues_.reset();
  if (partPlacements_ && partPlacements_->size() != document_->object().parts.size())
    partPlacements_.reset();
  emit changed();
}

void ViewScene::setActionValues(std::optional<std::vector<double>> values) {
  actionValues_ = std::move(values);
  partPlacements_.reset();
  placementsValid_ = false;
  emit changed();
}

void ViewScene::setPartPlacements(std::optional<std::vector<Isometry3d>> placements) {
  if (placements && placements->size() != document_->object().parts.size()) placements.reset();
  partPlacements_ = std::move(placements);
  placementsValid_ = false;
  emit changed();
}

void ViewScene::setOverlay(const QString& source, PreviewOverlay overlay) {
  if (overlay.empty()) {
    if (overlays_.erase(source) == 0) return;
  } else {
    overlays_[source] = std::move(overlay);
  }
  emit changed();
}

std::vector<double> ViewScene::actionValues() const {
  return actionValues_ ? *actionValues_ : initialActionValues(document_->object());
}

const std::vector<Isometry3d>& ViewScene::placements() {
  if (!placementsValid_) {
    const formats::SmartObject& o = document_->object();
    placements_ = partPlacements_ ? *partPlacements_ : partPlacements(o, actionValues());
    restPlacements_ = partPlacements(o, initialActionValues(o));
    placementsValid_ = true;
  }
  return placements_;
}

std::shared_ptr<const runtime::Mesh> ViewScene::partMesh(int part) {
  const formats::SmartObject& o = document_->object();
  if (part < 0 || part >= int(o.parts.size())) return nullptr;
  if (meshes_.size() != o.parts.size()) meshes_.resize(o.parts.size());
  CachedMesh& cached = meshes_[std::size_t(part)];
  const formats::Part& p = o.parts[std::size_t(part)];
  if (cached.mesh && cached.geometry == p.geometry && cached.source == o.source.path)
    return cached.mesh;
  cached.geometry = p.geometry;
  cached.source = o.source.path;
  cached.diagnostics = {};
  cached.mesh = runtime::partMesh(o, std::size_t(part), meshCache_, cached.diagnostics);
  cached.bounds = cached.mesh ? cached.mesh->bounds() : runtime::Aabb{};
  emit meshDiagnosticsChanged();
  return cached.mesh;
}

runtime::Aabb ViewScene::partBounds(int part) {
  if (!partMesh(part)) return {};
  return meshes_[std::size_t(part)].bounds;
}

std::size_t ViewScene::triangleCount() {
  std::size_t n = 0;
  for (int i = 0; i < int(document_->object().parts.size()); ++i)
    if (std::shared_ptr<const runtime::Mesh> m = partMesh(i)) n += m->triangleCount();
  return n;
}

formats::Diagnostics ViewScene::meshDiagnostics() const {
  formats::Diagnostics all;
  const std::size_t n = std::min(meshes_.size(), document_->object().parts.size());
  for (std::size_t i = 0; i < n; ++i) all.append(meshes_[i].diagnostics);
  return all;
}

Isometry3d ViewScene::positionPlacement(int position) {
  const formats::SmartObject& o = document_->object();
  const formats::Position& p = o.positions.at(std::size_t(position));
  Isometry3d t = p.transform.isometry();
  const int part = p.part.empty() ? -1 : indexOfName(o, ItemKind::Part, p.part);
  if (part >= 0) {
    placements();
    t = placements_[std::size_t(part)] * restPlacements_[std::size_t(part)].inverse() * t;
  } else {
    t.translation().z() = 0.0;  // walking agents stay on the floor
  }
  return t;
}

Vector3d ViewScene::gestureSite(int gesture) {
  const formats::SmartObject& o = document_->object();
  const formats::Gesture& g = o.gestures.at(std::size_t(gesture));
  const int part = indexOfName(o, ItemKind::Part, g.part);
  return part >= 0 ? Vector3d(placements()[std::size_t(part)] * g.site) : g.site;
}

Vector3d ViewScene::gestureApproach(int gesture) {
  const formats::SmartObject& o = document_->object();
  const formats::Gesture& g = o.gestures.at(std::size_t(gesture));
  const int part = indexOfName(o, ItemKind::Part, g.part);
  Vector3d a =
      part >= 0 ? Vector3d(placements()[std::size_t(part)].linear() * g.approach) : g.approach;
  return a.norm() > 1e-9 ? a.normalized() : Vector3d(-Vector3d::UnitZ());
}

std::vector<double> ViewScene::gestureJoints(int gesture) const {
  const formats::Gesture& g = document_->object().gestures.at(std::size_t(gesture));
  if (!g.posture.joints.empty()) return g.posture.joints;
  if (postures_ != nullptr)
    if (const formats::NamedPosture* p = postures_->find(g.posture.name)) return p->joints;
  return {};
}

runtime::Aabb ViewScene::bounds(ItemRef item) {
  const formats::SmartObject& o = document_->object();
  runtime::Aabb box;
  const bool all = !item.valid() || item.kind == ItemKind::Description;
  for (int i = 0; i < int(o.parts.size()); ++i) {
    const bool wanted = all || (item.kind == ItemKind::Part && item.index == i) ||
                        (item.kind == ItemKind::Action && item.index < int(o.actions.size()) &&
                         o.actions[std::size_t(item.index)].part == o.parts[std::size_t(i)].name);
    if (!wanted) continue;
    box.add(partBounds(i).transformed(placements()[std::size_t(i)]));
  }
  for (int i = 0; i < int(o.positions.size()); ++i) {
    if (!all && !(item.kind == ItemKind::Position && item.index == i)) continue;
    const Vector3d c = positionPlacement(i).translation();
    box.add(c - Vector3d(kFootprintRadius, kFootprintRadius, 0));
    box.add(c + Vector3d(kFootprintRadius, kFootprintRadius, 0.05));
  }
  for (int i = 0; i < int(o.gestures.size()); ++i) {
    if (!all && !(item.kind == ItemKind::Gesture && item.index == i)) continue;
    box.add(gestureSite(i) - Vector3d::Constant(0.12));
    box.add(gestureSite(i) + Vector3d::Constant(0.12));
  }
  for (auto it = overlays_.begin(); all && it != overlays_.end(); ++it) {
    for (const AgentFigure& a : it->second.agents) {
      box.add(a.base * Vector3d(-a.radius, -a.radius, 0.0));
      box.add(a.base * Vector3d(a.radius, a.radius, 0.0));
      box.add(a.head);
    }
  }
  if (box.empty() && !all) return bounds();
  return box;
}

void ViewScene::setShown(ItemKind kind, bool shown) {
  if (kind == ItemKind::Part || isShown(kind) == shown) return;
  hidden_[std::size_t(kind)] = !shown;
  emit changed();
}

std::optional<ViewScene::Hit> ViewScene::pick(const Ray& ray) {
  const formats::SmartObject& o = document_->object();
  std::optional<Hit> best;
  auto consider = [&](ItemRef ref, double t) {
    if (!best || t < best->distance) best = Hit{ref, t, ray.origin + t * ray.direction};
  };
  for (int i = 0; i < int(o.parts.size()); ++i) {
    std::shared_ptr<const runtime::Mesh> m = partMesh(i);
    if (!m) continue;
    const Isometry3d& placement = placements()[std::size_t(i)];
    const Ray local = toLocal(ray, placement);
    if (std::optional<double> t = intersectMesh(local, *m, partBounds(i)))
      consider(ItemRef{ItemKind::Part, i}, *t);
  }
  for (int i = 0; isShown(ItemKind::Position) && i < int(o.positions.size()); ++i) {
    const Isometry3d p = positionPlacement(i);
    const Ray local = toLocal(ray, p);
    if (std::abs(local.direction.z()) < 1e-9) continue;
    const double t = (0.01 - local.origin.z()) / local.direction.z();
    if (t > 0 && (local.origin + t * local.direction).head<2>().norm() <= kFootprintRadius)
      consider(ItemRef{ItemKind::Position, i}, t);
  }
  for (int i = 0; isShown(ItemKind::Gesture) && i < int(o.gestures.size()); ++i) {
    const Vector3d c = gestureSite(i);
    const double t = (c - ray.origin).dot(ray.direction);
    if (t > 0 && (ray.origin + t * ray.direction - c).norm() < kSiteRadius)
      consider(ItemRef{ItemKind::Gesture, i}, t - kSiteRadius);  // in front of its part
  }
  return best;
}

std::optional<GizmoSpec> ViewScene::gizmoFor(ItemRef item) {
  const formats::SmartObject& o = document_->object();
  if (!item.valid() || item.index >= itemCount(o, item.kind)) return std::nullopt;
  GizmoSpec spec;
  switch (item.kind) {
    case ItemKind::Part:
      spec.origin = placements()[std::size_t(item.index)].translation();
      break;
    case ItemKind::Position:
      spec.origin = positionPlacement(item.index).translation();
      spec.move = {true, true, !o.positions[std::size_t(item.index)].part.empty()};
      spec.rotate = {false, false, true};  // agents stand upright
      break;
    case ItemKind::Gesture:
      spec.origin = gestureSite(item.index);
      spec.rotate = {false, false, false};
      break;
    default:
      return std::nullopt;
  }
  return spec;
}

AnyItem ViewScene::dragged(ItemRef item, const AnyItem& start, GizmoHandle handle, double delta) {
  const formats::SmartObject& o = document_->object();
  const Vector3d u = handleAxis(handle);
  AnyItem out = start;
  if (auto* part = std::get_if<formats::Part>(&out)) {
    // F: the frame the part's transform is expressed in, as it is shown now.
    const Isometry3d frame = placements()[std::size_t(item.index)] *
                             o.parts[std::size_t(item.index)].transform.isometry().inverse();
    if (!isRotation(handle)) {
      part->transform.translation += frame.linear().inverse() * (u * delta);
    } else {
      const Eigen::Matrix3d r = frame.linear().inverse() *
                                Eigen::AngleAxisd(delta, u).toRotationMatrix() * frame.linear() *
                                part->transform.isometry().linear();
      part->transform.rpy = rpyOf(r);
    }
  } else if (auto* position = std::get_if<formats::Position>(&out)) {
    if (!isRotation(handle))
      position->transform.translation += u * delta;
    else
      position->transform.rpy.z() = std::remainder(position->transform.rpy.z() + delta, 2 * M_PI);
  } else if (auto* gesture = std::get_if<formats::Gesture>(&out)) {
    const int holder = indexOfName(o, ItemKind::Part, gesture->part);
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    if (holder >= 0) r = placements()[std::size_t(holder)].linear();
    if (!isRotation(handle)) gesture->site += r.inverse() * (u * delta);
  }
  return out;
}

}  // namespace somod::modeler
