// What the viewport shows, without OpenGL: part meshes (through the runtime's geometry),
// part placements for the pose being previewed, glyph placements of positions and
// gestures, picking, and how gizmo drags change items. Tests use it directly.
#pragma once

#include <QObject>

#include <array>
#include <map>
#include <optional>

#include "document/object_document.h"
#include "somod/formats/postures.h"
#include "somod/runtime/geometry.h"
#include "views/gizmo.h"
#include "views/orbit_camera.h"
#include "views/preview_overlay.h"

namespace somod::modeler {

/// The viewport's model of the document.
class ViewScene : public QObject {
  Q_OBJECT
 public:
  /// Observes document; postures (may be null) shape the hand glyphs.
  ViewScene(ObjectDocument* document, const formats::PostureLibrary* postures,
            QObject* parent = nullptr);

  /// The document shown.
  ObjectDocument* document() const { return document_; }
  /// Previews a pose: action values by action index (metres or radians); nullopt for the
  /// actions' initial values.
  void setActionValues(std::optional<std::vector<double>> values);
  /// The action values being shown.
  std::vector<double> actionValues() const;
  /// Shows the parts where a run put them (by part index; the runtime carries held parts
  /// out of the kinematics), or nullopt for the placements of the action values. Cleared by
  /// setActionValues() and by edits that change the number of parts.
  void setPartPlacements(std::optional<std::vector<Eigen::Isometry3d>> placements);
  /// What a preview draws besides the object, by preview ("behaviour", "perception");
  /// an empty overlay removes it.
  void setOverlay(const QString& source, PreviewOverlay overlay);
  /// Every preview's overlay.
  const std::map<QString, PreviewOverlay>& overlays() const { return overlays_; }
  /// Object-frame placements of the parts in the shown pose.
  const std::vector<Eigen::Isometry3d>& placements();
  /// The geometry of a part (null when it cannot be built; meshDiagnostics says why).
  std::shared_ptr<const runtime::Mesh> partMesh(int part);
  /// Bounds of a part's mesh in the part frame (empty when it has none); cached.
  runtime::Aabb partBounds(int part);
  /// Triangles of every part's mesh together.
  std::size_t triangleCount();
  /// Why some part meshes could not be built (for the parts as they are now).
  formats::Diagnostics meshDiagnostics() const;
  /// Object-frame placement of a position's agent (floor level unless on a part).
  Eigen::Isometry3d positionPlacement(int position);
  /// Object-frame grasp site of a gesture.
  Eigen::Vector3d gestureSite(int gesture);
  /// Object-frame approach direction (unit) of a gesture.
  Eigen::Vector3d gestureApproach(int gesture);
  /// The posture joints of a gesture (its own, or from the library; empty if unknown).
  std::vector<double> gestureJoints(int gesture) const;
  /// Object-frame bounds of everything, or of one item.
  runtime::Aabb bounds(ItemRef item = {});

  /// Shows or hides the glyphs of positions, gestures or actions (hidden ones are not
  /// picked either); parts are always shown.
  void setShown(ItemKind kind, bool shown);
  /// Whether the glyphs of a kind are shown.
  bool isShown(ItemKind kind) const { return !hidden_[std::size_t(kind)]; }

  /// What a ray meets first.
  struct Hit {
    ItemRef item;
    double distance = 0.0;  ///< metres along the ray
    Eigen::Vector3d point;  ///< object frame
  };
  /// The nearest part, position footprint or gesture site along the ray.
  std::optional<Hit> pick(const Ray& ray);
  /// The gizmo of an item that can be dragged (parts, positions, gestures).
  std::optional<GizmoSpec> gizmoFor(ItemRef item);
  /// The item after a drag of handle by delta (metres or radians) from start.
  AnyItem dragged(ItemRef item, const AnyItem& start, GizmoHandle handle, double delta);

 signals:
  /// Something shown changed (document or pose).
  void changed();
  /// A part's mesh was built again and what meshDiagnostics() says may have changed.
  void meshDiagnosticsChanged();

 private:
  struct CachedMesh {
    formats::Geometry geometry;
    std::string source;
    std::shared_ptr<const runtime::Mesh> mesh;
    formats::Diagnostics diagnostics;
    runtime::Aabb bounds;  ///< of the mesh, in the part frame
  };
  void invalidate();

  ObjectDocument* document_;
  const formats::PostureLibrary* postures_;
  std::optional<std::vector<double>> actionValues_;
  std::optional<std::vector<Eigen::Isometry3d>> partPlacements_;
  std::map<QString, PreviewOverlay> overlays_;
  std::vector<Eigen::Isometry3d> placements_;
  std::vector<Eigen::Isometry3d> restPlacements_;
  bool placementsValid_ = false;
  std::vector<CachedMesh> meshes_;
  runtime::MeshCache meshCache_;
  std::array<bool, 8> hidden_{};
};

/// Roll, pitch, yaw (radians) of a rotation, the inverse of formats::Transform::isometry().
Eigen::Vector3d rpyOf(const Eigen::Matrix3d& rotation);

}  // namespace somod::modeler
