#include "views/viewport.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSettings>
#include <QWheelEvent>

#include <cmath>

#include "views/camera_drag.h"

namespace somod::modeler {

namespace {

constexpr int kClickSlop = 4;                ///< pixels a press may move and still be a click
constexpr std::size_t kHeavyScene = 250000;  ///< triangles past which multisampling is off

}  // namespace

Viewport::Viewport(ViewScene* scene, QWidget* parent, int samples)
    : QOpenGLWidget(parent), scene_(scene) {
  if (samples < 0) {
    const QVariant setting = QSettings().value("viewport/samples");
    samples = setting.isValid() ? setting.toInt() : scene->triangleCount() > kHeavyScene ? 0 : 4;
  }
  setFormat(viewportFormat(samples));
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(320, 240);
  cursorTimer_.setSingleShot(true);
  cursorTimer_.setInterval(40);
  connect(&cursorTimer_, &QTimer::timeout, this, &Viewport::updateCursor);
  connect(scene, &ViewScene::changed, this, [this] { update(); });
  connect(scene->document(), &ObjectDocument::currentItemChanged, this, [this] { update(); });
}

Viewport::~Viewport() {
  // The context outlives this part of the object (QOpenGLWidget destroys it): it must not
  // call back into a Viewport that is gone.
  if (context() != nullptr) disconnect(context(), nullptr, this, nullptr);
  cleanupGl();
}

void Viewport::cleanupGl() {
  releaseGl(this, renderer_, gpu_);
}

void Viewport::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::cleanupGl,
          Qt::UniqueConnection);
  renderer_ = createRenderer(context(), &glProblem_, &glInfo_);
}

void Viewport::resizeGL(int w, int h) {
  camera_.setViewport(QSize(w, h));
}

void Viewport::frameSelection() {
  camera_.frame(scene_->bounds(scene_->document()->currentItem()));
  update();
}

void Viewport::frameAll() {
  camera_.frame(scene_->bounds());
  framed_ = true;
  update();
}

ItemRef Viewport::pickAt(QPoint pixel) {
  camera_.setViewport(size());
  if (!framed_) frameAll();
  const std::optional<ViewScene::Hit> hit = scene_->pick(camera_.rayAt(pixel));
  const ItemRef ref = hit ? hit->item : ItemRef{};
  scene_->document()->setCurrentItem(ref);
  return ref;
}

void Viewport::mousePressEvent(QMouseEvent* event) {
  pressPos_ = lastPos_ = event->pos();
  button_ = event->button();
  moved_ = false;
  if (button_ == Qt::LeftButton && !(event->modifiers() & Qt::ShiftModifier)) {
    const ItemRef current = scene_->document()->currentItem();
    if (std::optional<GizmoSpec> spec = scene_->gizmoFor(current)) {
      dragHandle_ = hitGizmo(*spec, camera_, event->pos());
      if (dragHandle_ != GizmoHandle::None) {
        dragSpec_ = *spec;
        dragStartValue_ = handleValue(*spec, dragHandle_, camera_, event->pos());
        const char* what = isRotation(dragHandle_)             ? "rotation"
                           : current.kind == ItemKind::Gesture ? "grasp site"
                                                               : "translation";
        drag_.emplace(scene_->document(), current, tr(what));
      }
    }
  }
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
  const QPoint delta = event->pos() - lastPos_;
  lastPos_ = event->pos();
  if ((event->pos() - pressPos_).manhattanLength() > kClickSlop) moved_ = true;
  const ItemRef current = scene_->document()->currentItem();
  if (drag_) {
    const double d = dragAmount(dragSpec_, dragHandle_, camera_, event->pos(), dragStartValue_,
                                event->modifiers() & Qt::ControlModifier);
    drag_->update(scene_->dragged(current, drag_->start(), dragHandle_, d));
    return;
  }
  if (button_ == Qt::NoButton) {
    if (std::optional<GizmoSpec> spec = scene_->gizmoFor(current)) {
      const GizmoHandle h = hitGizmo(*spec, camera_, event->pos());
      if (h != hover_) {
        hover_ = h;
        update();
      }
    }
    cursorPos_ = event->pos();
    if (!cursorTimer_.isActive()) cursorTimer_.start();
    return;
  }
  if (dragCamera(camera_, button_, event->modifiers(), delta)) update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
  // The edits were applied while dragging; the drag is already one undo step.
  const bool wasDrag = drag_.has_value();
  drag_.reset();
  dragHandle_ = GizmoHandle::None;
  if (!wasDrag && !moved_ && event->button() == Qt::LeftButton) pickAt(event->pos());
  button_ = Qt::NoButton;
  update();
}

void Viewport::wheelEvent(QWheelEvent* event) {
  camera_.zoom(std::pow(0.999, event->angleDelta().y()));
  update();
}

void Viewport::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_F:
      frameSelection();
      break;
    case Qt::Key_Home:
      frameAll();
      break;
    case Qt::Key_Escape:
      if (!drag_) scene_->document()->setCurrentItem({});
      break;
    default:
      QOpenGLWidget::keyPressEvent(event);
  }
}

void Viewport::leaveEvent(QEvent* event) {
  emit cursorLeft();
  QOpenGLWidget::leaveEvent(event);
}

void Viewport::updateCursor() {
  const Ray ray = camera_.rayAt(cursorPos_);
  if (std::optional<ViewScene::Hit> hit = scene_->pick(ray)) {
    emit cursorMoved(hit->point, true);
  } else if (std::abs(ray.direction.z()) > 1e-9) {
    const double t = -ray.origin.z() / ray.direction.z();
    if (t > 0)
      emit cursorMoved(ray.origin + t * ray.direction, false);
    else
      emit cursorLeft();
  }
}

}  // namespace somod::modeler
