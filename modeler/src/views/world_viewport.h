// The 3D viewport of a world: every instance's parts where the frame has them (moving parts,
// carried parts), places, and the agents as in the paper's Figure 5 — body, arms reaching,
// palms (orange while holding), eyes as balls with their view cones — with rings around what
// each perceives and the path still ahead. It draws whatever RunFrame it is given: the
// initial state while editing, the live run, or a replayed trace.
#pragma once

#include <QOpenGLWidget>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "commands/world_edits.h"
#include "document/world_document.h"
#include "preview/run_frame.h"
#include "views/gizmo.h"
#include "views/gl_renderer.h"
#include "views/orbit_camera.h"

namespace somod::modeler {

/// The instance or agent a ray meets first in a frame (agents as upright cylinders), or
/// nothing.
WorldItem pickWorldItem(const RunFrame& frame, const Ray& ray);

/// Lines of one eye's view cone: apex at the eye, along its line of sight, half the
/// horizontal field of view (radians) wide, length metres long.
void addViewCone(Lines& lines, const Eigen::Vector3d& eye, const Eigen::Vector3d& sight,
                 const Eigen::Vector3d& up, double fieldOfView, double length,
                 const Eigen::Vector3f& colour);

/// A QOpenGLWidget over a world document and the frame being shown. While editing, the
/// selected instance or agent has a gizmo: left drag on a handle moves or turns it (Ctrl
/// snaps to 1 cm or 15 degrees), one undo step per drag, previewed until the world is
/// compiled again. Left drag elsewhere orbits, middle or shift+left pans, a click picks.
class WorldViewport : public QOpenGLWidget {
  Q_OBJECT
 public:
  /// Shows frames of document's world; selections go to the document.
  explicit WorldViewport(WorldDocument* document, QWidget* parent = nullptr);
  ~WorldViewport() override;

  /// The frame drawn (null: only the floor).
  void setFrame(std::shared_ptr<const RunFrame> frame);
  const std::shared_ptr<const RunFrame>& frame() const { return frame_; }
  /// What is drawn: the frame, or during and after a gizmo drag (until the dragged world
  /// compiles) the frame with the dragged item where the document has it now.
  const RunFrame* shownFrame() const { return preview_ ? preview_.get() : frame_.get(); }
  /// The camera.
  OrbitCamera& camera() { return camera_; }
  /// Aims the camera at the whole world.
  void frameAll();
  /// Picks at a pixel and selects what is there (or nothing).
  WorldItem pickAt(QPoint pixel);
  /// Frames drawn so far, and the wall-clock milliseconds the last one took.
  long long framesDrawn() const { return frames_; }
  double lastFrameMilliseconds() const { return lastFrameMs_; }
  /// Draw calls the last frame took (meshes are drawn instanced, one call per shape).
  int lastDrawCalls() const { return lastDrawCalls_; }
  /// Triangles the last frame drew.
  long long lastTriangles() const { return lastTriangles_; }
  /// Why the viewport cannot draw, or empty.
  const QString& glProblem() const { return glProblem_; }
  /// Whether the selection shows its gizmo (while editing, not running or replaying).
  void setEditable(bool editable);
  bool editable() const { return editable_; }
  /// The gizmo of the selection as it is drawn now, or nullopt.
  std::optional<GizmoSpec> gizmo() const;

 signals:
  /// A gizmo drag starts (the frame should show the document as it is) or has ended (the
  /// world should be compiled again).
  void dragStarted();
  void dragFinished();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void drawInstances(const RunFrame& frame);
  void drawAgents(const RunFrame& frame, Lines& lines);
  void drawPlaces(const RunFrame& frame, Lines& lines);
  void finishDrag();
  void cleanupGl();
  /// The hand mesh of a finger posture (radians), tessellated once.
  const std::shared_ptr<const runtime::Mesh>& handMeshFor(const std::vector<double>& fingers);

  WorldDocument* document_;
  std::shared_ptr<const RunFrame> frame_;
  OrbitCamera camera_;
  std::unique_ptr<GlRenderer> renderer_;
  GpuMeshes gpu_;
  /// Unit shapes at three levels of detail (16, 8 and 6 segments), for figures near, far
  /// and very far: a software rasteriser pays for every triangle, however small.
  std::array<std::shared_ptr<const runtime::Mesh>, 3> unitCylinder_;  ///< radius 1, length 1
  std::array<std::shared_ptr<const runtime::Mesh>, 3> unitSphere_;    ///< radius 1
  std::map<std::vector<int>, std::shared_ptr<const runtime::Mesh>> hands_;
  QString glProblem_;
  bool framed_ = false;
  long long frames_ = 0;
  double lastFrameMs_ = 0.0;
  int lastDrawCalls_ = 0;
  long long lastTriangles_ = 0;
  QPoint pressPos_, lastPos_;
  Qt::MouseButton button_ = Qt::NoButton;
  bool moved_ = false;
  bool editable_ = true;
  GizmoHandle hover_ = GizmoHandle::None;
  GizmoHandle dragHandle_ = GizmoHandle::None;
  GizmoSpec dragSpec_;
  double dragStartValue_ = 0.0;
  std::optional<WorldDrag> drag_;
  std::shared_ptr<const RunFrame> preview_;      ///< the frame with the dragged item moved
  std::shared_ptr<const RunFrame> previewBase_;  ///< the frame it was made from
};

}  // namespace somod::modeler
