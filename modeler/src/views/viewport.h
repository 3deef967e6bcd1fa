// The 3D viewport: parts with their Phong materials, positions as agent footprints, gestures
// as hands at their grasp sites, action axes and ranges, and gizmos. Left drag orbits (or
// drags a gizmo handle), middle or shift+left drag pans, the wheel zooms, a click picks.
#pragma once

#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QTimer>

#include <memory>
#include <optional>
#include <unordered_map>

#include "commands/transform_drag.h"
#include "views/gl_renderer.h"
#include "views/view_scene.h"

namespace somod::modeler {

/// A QOpenGLWidget over a ViewScene.
class Viewport : public QOpenGLWidget {
  Q_OBJECT
 public:
  /// Shows scene (which must outlive the viewport); samples: multisampling per pixel, or
  /// -1 for the "viewport/samples" setting, else 4, or 0 for scenes over 250,000
  /// triangles where software rendering would not stay interactive.
  explicit Viewport(ViewScene* scene, QWidget* parent = nullptr, int samples = -1);
  ~Viewport() override;

  /// The scene shown and the camera looking at it.
  ViewScene* scene() const { return scene_; }
  OrbitCamera& camera() { return camera_; }
  /// Aims the camera at the current item, or at everything when nothing is selected.
  void frameSelection();
  /// Aims the camera at everything.
  void frameAll();
  /// Picks at a pixel (device-independent) and selects what it meets (or nothing).
  ItemRef pickAt(QPoint pixel);
  /// Frames drawn since the widget was created.
  long long framesDrawn() const { return frames_; }
  /// Why the viewport cannot draw (no usable OpenGL), or empty.
  const QString& glProblem() const { return glProblem_; }
  /// The GL_RENDERER and GL_VERSION strings once initialised.
  const QString& glInfo() const { return glInfo_; }

 signals:
  /// The point under the cursor, object frame, metres (on the floor when it meets nothing).
  void cursorMoved(const Eigen::Vector3d& point, bool onObject);
  /// The cursor left the viewport.
  void cursorLeft();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void drawParts();
  void drawPositions(Lines& lines);
  void drawGestures(Lines& lines);
  void drawActions(Lines& lines);
  void drawOverlays(Lines& lines);
  void updateCursor();
  void cleanupGl();

  ViewScene* scene_;
  OrbitCamera camera_;
  std::unique_ptr<GlRenderer> renderer_;
  GpuMeshes gpu_;
  std::optional<runtime::Mesh> footprint_;
  QString glProblem_;
  QString glInfo_;
  bool framed_ = false;
  long long frames_ = 0;

  // Mouse state.
  QPoint pressPos_;
  QPoint lastPos_;
  Qt::MouseButton button_ = Qt::NoButton;
  bool moved_ = false;
  GizmoHandle hover_ = GizmoHandle::None;
  GizmoHandle dragHandle_ = GizmoHandle::None;
  GizmoSpec dragSpec_;
  double dragStartValue_ = 0.0;
  std::optional<TransformDrag> drag_;
  QTimer cursorTimer_;
  QPoint cursorPos_;
};

}  // namespace somod::modeler
