// The 3D viewport of a world: every instance's parts where the frame has them (moving parts,
// carried parts), places, and the agents as in the paper's Figure 5 — body, arms reaching,
// palms (orange while holding), eyes as balls with their view cones — with rings around what
// each perceives and the path still ahead. It draws whatever RunFrame it is given: the
// initial state while editing, the live run, or a replayed trace.
#pragma once

#include <QOpenGLWidget>

#include <memory>
#include <optional>
#include <unordered_map>

#include "document/world_document.h"
#include "preview/run_frame.h"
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

/// A QOpenGLWidget over a world document and the frame being shown.
class WorldViewport : public QOpenGLWidget {
  Q_OBJECT
 public:
  /// Shows frames of document's world; selections go to the document.
  explicit WorldViewport(WorldDocument* document, QWidget* parent = nullptr);
  ~WorldViewport() override;

  /// The frame drawn (null: only the floor).
  void setFrame(std::shared_ptr<const RunFrame> frame);
  const std::shared_ptr<const RunFrame>& frame() const { return frame_; }
  /// The camera.
  OrbitCamera& camera() { return camera_; }
  /// Aims the camera at the whole world.
  void frameAll();
  /// Picks at a pixel and selects what is there (or nothing).
  WorldItem pickAt(QPoint pixel);
  /// Frames drawn so far, and the wall-clock milliseconds the last one took.
  long long framesDrawn() const { return frames_; }
  double lastFrameMilliseconds() const { return lastFrameMs_; }
  /// Why the viewport cannot draw, or empty.
  const QString& glProblem() const { return glProblem_; }

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void drawInstances();
  void drawAgents(Lines& lines);
  void drawPlaces(Lines& lines);
  void cleanupGl();

  WorldDocument* document_;
  std::shared_ptr<const RunFrame> frame_;
  OrbitCamera camera_;
  std::unique_ptr<GlRenderer> renderer_;
  GpuMeshes gpu_;
  std::shared_ptr<const runtime::Mesh> unitCylinder_;  ///< radius 1, length 1, along z
  std::shared_ptr<const runtime::Mesh> unitSphere_;    ///< radius 1
  QString glProblem_;
  bool framed_ = false;
  long long frames_ = 0;
  double lastFrameMs_ = 0.0;
  QPoint pressPos_, lastPos_;
  Qt::MouseButton button_ = Qt::NoButton;
  bool moved_ = false;
};

}  // namespace somod::modeler
