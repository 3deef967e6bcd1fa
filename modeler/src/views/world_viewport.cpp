#include "views/world_viewport.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSettings>
#include <QWheelEvent>

#include <cmath>
#include <unordered_set>

#include "preview/run_pose.h"
#include "somod/runtime/perceiver.h"
#include "views/camera_drag.h"
#include "views/preview_overlay.h"
#include "views/world_gizmo.h"

namespace somod::modeler {

namespace {

using Eigen::Vector3d;

constexpr int kClickSlop = 4;             ///< pixels a press may move and still be a click
constexpr double kEyeRadius = 0.035;      ///< metres, the eyes as balls (Figure 5)
constexpr double kEyeForward = 0.09;      ///< metres the eye balls stand out of the head
constexpr double kConeLength = 1.2;       ///< metres of view cone drawn
constexpr std::size_t kHandMeshes = 512;  ///< hand postures kept tessellated
constexpr std::size_t kCrowdAgents = 10;  ///< agents past which multisampling is off
const QVector3D kSelectedTint(0.18f, 0.16f, 0.02f);
const Eigen::Vector3f kPerceivedWhole(1.0f, 0.85f, 0.2f);
const Eigen::Vector3f kPerceivedPart(1.0f, 0.45f, 0.15f);

constexpr std::array<int, 3> kDetailSegments = {16, 8, 6};
constexpr std::array<double, 2> kDetailPixels = {150.0, 60.0};  ///< figure heights, pixels

std::array<std::shared_ptr<const runtime::Mesh>, 3> unitMeshes(formats::PrimitiveKind kind) {
  formats::Geometry g;
  g.primitive = kind;
  g.radius = 1.0;
  g.height = 1.0;
  std::array<std::shared_ptr<const runtime::Mesh>, 3> out;
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = std::make_shared<const runtime::Mesh>(runtime::tessellate(g, kDetailSegments[i]));
  return out;
}

/// Ray against an axis-aligned box; the distance to the entry point or nullopt.
std::optional<double> hitBox(const Ray& ray, const runtime::Aabb& box) {
  if (box.empty()) return std::nullopt;
  double t0 = 0.0, t1 = 1e9;
  for (int k = 0; k < 3; ++k) {
    const double d = ray.direction[k];
    if (std::abs(d) < 1e-12) {
      if (ray.origin[k] < box.min[k] || ray.origin[k] > box.max[k]) return std::nullopt;
      continue;
    }
    double a = (box.min[k] - ray.origin[k]) / d, b = (box.max[k] - ray.origin[k]) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

}  // namespace

void addViewCone(Lines& lines, const Vector3d& eye, const Vector3d& sight, const Vector3d& up,
                 double fieldOfView, double length, const Eigen::Vector3f& colour) {
  const Vector3d x = sight.normalized();
  const Vector3d side = up.cross(x).normalized();
  const Vector3d top = x.cross(side).normalized();
  const double r = length * std::tan(0.5 * fieldOfView);
  std::vector<Vector3d> rim;
  constexpr int kSegments = 24;
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2.0 * M_PI * i / kSegments;
    rim.push_back(eye + length * x + r * (std::cos(a) * side + std::sin(a) * top));
  }
  lines.strip(rim, colour);
  for (int i = 0; i < kSegments; i += kSegments / 4) lines.add(eye, rim[std::size_t(i)], colour);
}

WorldItem pickWorldItem(const RunFrame& frame, const Ray& ray) {
  WorldItem best;
  double nearest = 1e9;
  const runtime::Model& model = *frame.model;
  for (std::size_t i = 0; i < model.instances.size() && i < frame.state.instances.size(); ++i) {
    const runtime::ObjectModel& om = model.objects[std::size_t(model.instances[i].object)];
    const runtime::InstanceState& is = frame.state.instances[i];
    for (std::size_t p = 0; p < om.parts.size() && p < is.partWorld.size(); ++p) {
      const std::optional<double> t = hitBox(ray, om.parts[p].bounds.transformed(is.partWorld[p]));
      if (t && *t < nearest) {
        nearest = *t;
        best = {WorldItem::Kind::Instance, int(i)};
      }
    }
  }
  for (std::size_t i = 0; i < model.agents.size() && i < frame.state.agents.size(); ++i) {
    const runtime::AgentState& a = frame.state.agents[i];
    const double r = model.agents[i].body.spec.radius;
    runtime::Aabb box;
    box.add(Vector3d(a.x - r, a.y - r, a.z));
    box.add(Vector3d(a.x + r, a.y + r, a.z + model.agents[i].body.spec.height));
    const std::optional<double> t = hitBox(ray, box);
    if (t && *t < nearest) {
      nearest = *t;
      best = {WorldItem::Kind::Agent, int(i)};
    }
  }
  return best;
}

WorldViewport::WorldViewport(WorldDocument* document, QWidget* parent)
    : QOpenGLWidget(parent),
      document_(document),
      unitCylinder_(unitMeshes(formats::PrimitiveKind::Cylinder)),
      unitSphere_(unitMeshes(formats::PrimitiveKind::Sphere)) {
  // Multisampling quadruples what a software rasteriser (Mesa's llvmpipe) pays per pixel:
  // off for crowds unless the "viewport/samples" setting says otherwise.
  const QVariant setting = QSettings().value("viewport/samples");
  setFormat(viewportFormat(setting.isValid()                                ? setting.toInt()
                           : document->world().agents.size() > kCrowdAgents ? 0
                                                                            : 4));
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  connect(document, &WorldDocument::currentItemChanged, this, [this] { update(); });
}

WorldViewport::~WorldViewport() {
  cleanupGl();
}

void WorldViewport::cleanupGl() {
  releaseGl(this, renderer_, gpu_);
}

void WorldViewport::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &WorldViewport::cleanupGl,
          Qt::UniqueConnection);
  renderer_ = createRenderer(context(), &glProblem_, nullptr);
}

void WorldViewport::resizeGL(int w, int h) {
  camera_.setViewport(QSize(w, h));
}

void WorldViewport::setFrame(std::shared_ptr<const RunFrame> frame) {
  const bool first = !frame_ && frame;
  frame_ = std::move(frame);
  // A frame compiled from the dragged world replaces the drag's preview (not while dragging).
  // When that compile fails the window shows the last good frame again: the preview stays,
  // so the item is drawn where the document has it while Diagnostics says what is wrong.
  if (!drag_ && frame_ != previewBase_) {
    preview_.reset();
    previewBase_.reset();
  }
  if (first && !framed_) frameAll();
  update();
}

void WorldViewport::frameAll() {
  if (!frame_) return;
  camera_.setViewport(size());
  camera_.frame(frame_->model->bounds);
  framed_ = true;
  update();
}

void WorldViewport::setEditable(bool editable) {
  if (editable == editable_) return;
  editable_ = editable;
  if (!editable_ && drag_) finishDrag();
  hover_ = GizmoHandle::None;
  update();
}

std::optional<GizmoSpec> WorldViewport::gizmo() const {
  if (!editable_ || !frame_) return std::nullopt;
  return worldGizmoFor(document_->world(), document_->currentItem());
}

void WorldViewport::finishDrag() {
  drag_.reset();
  dragHandle_ = GizmoHandle::None;
  emit dragFinished();
}

WorldItem WorldViewport::pickAt(QPoint pixel) {
  if (!frame_) return {};
  camera_.setViewport(size());
  const WorldItem item = pickWorldItem(*shownFrame(), camera_.rayAt(pixel));
  document_->setCurrentItem(item);
  return item;
}

void WorldViewport::paintGL() {
  QElapsedTimer clock;
  clock.start();
  ++frames_;
  camera_.setViewport(size());
  if (!beginFrame(context(), renderer_.get(), camera_)) return;
  const runtime::Aabb box = frame_ ? frame_->model->bounds : runtime::Aabb{};
  const double extent = box.empty() ? 4.0 : std::max(2.0, box.size().head<2>().norm());
  Lines lines = floorGrid(std::ceil(extent), 0.5);
  if (const RunFrame* shown = shownFrame()) {
    drawInstances(*shown);
    drawPlaces(*shown, lines);
    drawAgents(*shown, lines);
    gpu_.sweep(*renderer_);
  }
  renderer_->drawLines(lines);
  if (std::optional<GizmoSpec> spec = gizmo())
    renderer_->drawLines(gizmoLines(*spec, camera_, drag_ ? dragHandle_ : hover_), true);
  renderer_->flush();
  lastDrawCalls_ = renderer_->drawCalls();
  lastTriangles_ = renderer_->triangles();
  lastFrameMs_ = clock.nsecsElapsed() / 1e6;
}

void WorldViewport::drawInstances(const RunFrame& frame) {
  const runtime::Model& model = *frame.model;
  const WorldItem current = document_->currentItem();
  for (std::size_t i = 0; i < model.instances.size() && i < frame.state.instances.size(); ++i) {
    const runtime::ObjectModel& om = model.objects[std::size_t(model.instances[i].object)];
    const runtime::InstanceState& is = frame.state.instances[i];
    const bool selected = current.kind == WorldItem::Kind::Instance && current.index == int(i);
    for (std::size_t p = 0; p < om.parts.size() && p < is.partWorld.size(); ++p) {
      const std::shared_ptr<const runtime::Mesh>& mesh = om.parts[p].mesh;
      if (!mesh) continue;
      renderer_->drawMesh(gpu_.idOf(*renderer_, mesh), toQt(is.partWorld[p]), om.parts[p].material,
                          selected ? kSelectedTint : QVector3D());
    }
  }
}

void WorldViewport::drawPlaces(const RunFrame& frame, Lines& lines) {
  const Eigen::Vector3f colour(0.3f, 0.75f, 0.4f);
  for (const formats::Place& p : frame.model->places) {
    const Vector3d c(p.position.x(), p.position.y(), 0.01);
    lines.strip(arcPoints(c, Vector3d::UnitZ(), Vector3d::UnitX(), 0.2, 0.0, 2 * M_PI, 32), colour);
    lines.add(c, c + 0.3 * Vector3d(std::cos(p.heading), std::sin(p.heading), 0.0), colour);
  }
}

void WorldViewport::drawAgents(const RunFrame& frame, Lines& lines) {
  const runtime::Model& model = *frame.model;
  const runtime::State& state = frame.state;
  const WorldItem current = document_->currentItem();
  // Unit shapes scaled into place: one upload each, however many agents there are, and
  // coarser ones for figures that are small on the screen.
  std::array<int, 3> cylinders{}, spheres{};
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    cylinders[i] = gpu_.idOf(*renderer_, unitCylinder_[i], true);
    spheres[i] = gpu_.idOf(*renderer_, unitSphere_[i], true);
  }
  std::size_t detail = 0;
  auto draw = [&](bool rod, const Eigen::Isometry3d& pose, double radius, double length,
                  const formats::Material& material) {
    QMatrix4x4 m = toQt(pose);
    m.scale(float(radius), float(radius), float(rod ? length : radius));
    renderer_->drawMesh(rod ? cylinders[detail] : spheres[detail], m, material);
  };
  const Vector3d eye = camera_.eye();
  // Metres a pixel spans one metre from the eye (radians per pixel, nearly).
  const double pixelAngle = camera_.pixelSize() / std::max(camera_.distance(), 1e-6);
  const formats::Material body = glyphMaterial(0.55, 0.62, 0.78);
  const formats::Material bodySelected = glyphMaterial(0.75, 0.8, 0.95);
  const formats::Material palm = glyphMaterial(0.95, 0.8, 0.65);
  const formats::Material held = glyphMaterial(1.0, 0.55, 0.15);
  const formats::Material eyeWhite = glyphMaterial(0.95, 0.95, 0.95);
  for (std::size_t i = 0; i < model.agents.size() && i < state.agents.size(); ++i) {
    const bool selected = current.kind == WorldItem::Kind::Agent && current.index == int(i);
    const AgentFigure figure = agentFigure(model, state, int(i));
    const double height = model.agents[i].body.spec.height;
    const Vector3d middle(state.agents[i].x, state.agents[i].y, state.agents[i].z + 0.5 * height);
    const double pixels = height / (pixelAngle * std::max((middle - eye).norm(), 1e-6));
    detail = pixels >= kDetailPixels[0] ? 0 : pixels >= kDetailPixels[1] ? 1 : 2;
    const bool coarse = detail == 2;  // no fingers nor joint balls a few pixels wide
    for (const FigurePiece& p : figurePieces(figure, coarse)) {
      const formats::Material& m = p.role == FigurePiece::Role::Body
                                       ? (selected ? bodySelected : body)
                                   : p.role == FigurePiece::Role::Palm ? palm
                                                                       : held;
      draw(p.shape == FigurePiece::Shape::Cylinder, p.pose, p.radius, p.length, m);
    }
    // The hands with their fingers as the run has them now (the posture being taken).
    for (std::size_t k = 0; k < figure.arms.size(); ++k) {
      if (coarse || !hasHand(figure, k)) continue;
      const bool holding = k < figure.holding.size() && figure.holding[k];
      renderer_->drawMesh(gpu_.idOf(*renderer_, handMeshFor(figure.fingers[k]), true),
                          toQt(figure.palms[k]), holding ? held : palm);
    }
    // The eyes as balls and their view cones (the paper's Figure 5).
    const runtime::EyePoses eyes = runtime::eyePoses(model, state, int(i));
    const double fov = model.agents[i].perception.fieldOfView;
    const Vector3d up = eyes.head.linear().col(2);
    const Eigen::Vector3f cone =
        selected ? Eigen::Vector3f(1.0f, 0.95f, 0.4f) : Eigen::Vector3f(0.85f, 0.8f, 0.45f);
    for (const auto& [at, sight] :
         {std::pair(eyes.left, eyes.leftDir), std::pair(eyes.right, eyes.rightDir)}) {
      // Just in front of the head, so that they show.
      draw(false, Eigen::Isometry3d(Eigen::Translation3d(at + kEyeForward * sight)), kEyeRadius,
           0.0, eyeWhite);
      addViewCone(lines, at, sight, up, fov, kConeLength, cone);
    }
    addWalkPath(state, int(i), lines);
    if (selected) {
      const Vector3d c(state.agents[i].x, state.agents[i].y, state.agents[i].z + 0.02);
      lines.strip(arcPoints(c, Vector3d::UnitZ(), Vector3d::UnitX(), figure.radius + 0.08, 0.0,
                            2 * M_PI, 40),
                  Eigen::Vector3f(1.0f, 0.95f, 0.4f));
    }
    for (const runtime::Percept& p : state.agents[i].percepts) {
      const Vector3d c = p.position;
      lines.strip(arcPoints(c, Vector3d::UnitZ(), Vector3d::UnitX(), 0.12, 0.0, 2 * M_PI, 24),
                  p.whole ? kPerceivedWhole : kPerceivedPart);
      if (selected) lines.add(eyes.center, c, p.whole ? kPerceivedWhole : kPerceivedPart);
    }
  }
}

const std::shared_ptr<const runtime::Mesh>& WorldViewport::handMeshFor(
    const std::vector<double>& fingers) {
  // Postures a hundredth of a radian apart look the same: one mesh (and upload) for them.
  std::vector<int> key;
  key.reserve(fingers.size());
  for (double a : fingers) key.push_back(int(std::lround(a * 100.0)));
  auto found = hands_.find(key);
  if (found != hands_.end()) return found->second;
  if (hands_.size() >= kHandMeshes) hands_.clear();  // fingers in motion: start afresh
  std::vector<double> rounded;
  for (int k : key) rounded.push_back(k / 100.0);
  return hands_.emplace(key, std::make_shared<const runtime::Mesh>(handMesh(rounded)))
      .first->second;
}

void WorldViewport::mousePressEvent(QMouseEvent* event) {
  pressPos_ = lastPos_ = event->pos();
  button_ = event->button();
  moved_ = false;
  if (button_ != Qt::LeftButton || (event->modifiers() & Qt::ShiftModifier)) return;
  const std::optional<GizmoSpec> spec = gizmo();
  if (!spec) return;
  const GizmoHandle handle = hitGizmo(*spec, camera_, event->pos());
  if (handle == GizmoHandle::None) return;
  emit dragStarted();  // the window brings the frame up to date with the document first
  dragHandle_ = handle;
  dragSpec_ = *spec;
  dragStartValue_ = handleValue(*spec, handle, camera_, event->pos());
  drag_.emplace(document_, document_->currentItem(), isRotation(handle));
}

void WorldViewport::mouseMoveEvent(QMouseEvent* event) {
  const QPoint delta = event->pos() - lastPos_;
  lastPos_ = event->pos();
  if ((event->pos() - pressPos_).manhattanLength() > kClickSlop) moved_ = true;
  if (drag_) {
    const double d = dragAmount(dragSpec_, dragHandle_, camera_, event->pos(), dragStartValue_,
                                event->modifiers() & Qt::ControlModifier);
    formats::WorldSpec dragged = worldDragged(drag_->start(), drag_->item(), dragHandle_, d);
    if (frame_) {
      preview_ = std::make_shared<const RunFrame>(
          movedInFrame(*frame_, drag_->item(), itemMotion(drag_->start(), dragged, drag_->item())));
      previewBase_ = frame_;
    }
    drag_->update(std::move(dragged));
    update();
    return;
  }
  if (button_ == Qt::NoButton) {
    const std::optional<GizmoSpec> spec = gizmo();
    const GizmoHandle h = spec ? hitGizmo(*spec, camera_, event->pos()) : GizmoHandle::None;
    if (h != hover_) {
      hover_ = h;
      update();
    }
    return;
  }
  if (dragCamera(camera_, button_, event->modifiers(), delta)) update();
}

void WorldViewport::mouseReleaseEvent(QMouseEvent* event) {
  // The edits were made while dragging, as one undo step; the window compiles the result.
  if (drag_) {
    finishDrag();
  } else if (!moved_ && event->button() == Qt::LeftButton) {
    pickAt(event->pos());
  }
  button_ = Qt::NoButton;
  update();
}

void WorldViewport::wheelEvent(QWheelEvent* event) {
  camera_.zoom(std::pow(0.999, event->angleDelta().y()));
  update();
}

}  // namespace somod::modeler
