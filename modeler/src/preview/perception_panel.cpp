#include "preview/perception_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShowEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

#include "preview/behaviour_preview.h"
#include "preview/look_picture.h"
#include "somod/runtime/features.h"

namespace somod::modeler {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kLookDelayMs = 40;     ///< sliders: look again after this pause
constexpr int kEditDelayMs = 400;    ///< edits of the object: compile again after this pause
constexpr int kDistanceSteps = 100;  ///< centimetres per slider step: 1

QSlider* slider(int min, int max, QWidget* parent) {
  auto* s = new QSlider(Qt::Horizontal, parent);
  s->setRange(min, max);
  return s;
}

}  // namespace

PerceptionPanel::PerceptionPanel(ViewScene* scene, const formats::PostureLibrary* postures,
                                 const BehaviourPreview* agents, QWidget* parent)
    : QWidget(parent),
      scene_(scene),
      preview_(new PerceptionPreview(scene->document(), postures, this)),
      agents_(agents),
      source_(new QComboBox(this)),
      distance_(slider(30, 600, this)),
      azimuth_(slider(-180, 180, this)),
      elevation_(slider(-40, 85, this)),
      viewLabel_(new QLabel(this)),
      load_(new QPushButton(tr("Load model…"), this)),
      modelLabel_(new QLabel(this)),
      prediction_(new QLabel(this)),
      picture_(new PictureView(this)),
      later_(new QTimer(this)) {
  setObjectName("perceptionPreview");
  source_->addItem(tr("Viewpoint"));
  source_->addItem(tr("Stand-in agent's eyes"));
  source_->setToolTip(
      tr("Where the eyes are: placed around the object, or the behaviour "
         "preview's stand-in agent's"));
  source_->setEnabled(agents != nullptr);
  distance_->setToolTip(tr("Distance from the object's centre"));
  azimuth_->setToolTip(tr("Direction about the vertical (0° looks from +x toward -x)"));
  elevation_->setToolTip(tr("Height above the horizontal"));
  load_->setToolTip(
      tr("A trained perception model (somod train); the default is the shipped "
         "model for 1D strips"));
  modelLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  modelLabel_->setWordWrap(true);
  QFont bold = prediction_->font();
  bold.setBold(true);
  prediction_->setFont(bold);
  prediction_->setObjectName("prediction");
  prediction_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("Eyes"), source_);
  form->addRow(tr("Distance"), distance_);
  form->addRow(tr("Azimuth"), azimuth_);
  form->addRow(tr("Elevation"), elevation_);
  form->addRow(QString(), viewLabel_);
  auto* model = new QHBoxLayout;
  model->addWidget(load_);
  model->addWidget(modelLabel_, 1);
  form->addRow(tr("Model"), model);
  form->addRow(tr("Sees"), prediction_);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addLayout(form, 0);
  layout->addWidget(picture_, 1);

  later_->setSingleShot(true);
  // Hidden, the panel only notes that its look is stale (ray tracing costs).
  connect(later_, &QTimer::timeout, this, [this] {
    if (isVisible())
      lookNow();
    else
      stale_ = true;
  });
  for (QSlider* s : {distance_, azimuth_, elevation_})
    connect(s, &QSlider::valueChanged, this, [this] {
      if (source_->currentIndex() != 0) source_->setCurrentIndex(0);
      preview_->setAgentSource(nullptr);
      preview_->setViewpoint(sliderViewpoint());
      later_->start(kLookDelayMs);
    });
  connect(source_, QOverload<int>::of(&QComboBox::activated), this,
          [this](int i) { setUseAgentEyes(i == 1); });
  connect(load_, &QPushButton::clicked, this, &PerceptionPanel::chooseModel);
  connect(preview_, &PerceptionPreview::updated, this, &PerceptionPanel::showLook);
  connect(scene->document(), &ObjectDocument::changed, this, [this] {
    preview_->invalidate();
    later_->start(kEditDelayMs);
  });
  if (agents != nullptr)
    connect(agents, &BehaviourPreview::updated, this, [this] {
      if (preview_->agentSource() != nullptr && !later_->isActive()) later_->start(kLookDelayMs);
    });
  const QSignalBlocker a(distance_), b(azimuth_), c(elevation_);
  const Viewpoint v;
  distance_->setValue(int(std::lround(v.distance * kDistanceSteps)));
  azimuth_->setValue(int(std::lround(v.azimuth / kDeg)));
  elevation_->setValue(int(std::lround(v.elevation / kDeg)));
}

void PerceptionPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) lookNow();
}

void PerceptionPanel::hideEvent(QHideEvent* event) {
  QWidget::hideEvent(event);
  scene_->setOverlay("perception", {});
  stale_ = true;
}

PerceptionPanel::~PerceptionPanel() {
  scene_->setOverlay("perception", {});
}

Viewpoint PerceptionPanel::sliderViewpoint() const {
  Viewpoint v;
  v.distance = distance_->value() / double(kDistanceSteps);
  v.azimuth = azimuth_->value() * kDeg;
  v.elevation = elevation_->value() * kDeg;
  return v;
}

void PerceptionPanel::setViewpoint(const Viewpoint& v) {
  {
    const QSignalBlocker a(distance_), b(azimuth_), c(elevation_);
    distance_->setValue(int(std::lround(v.distance * kDistanceSteps)));
    azimuth_->setValue(int(std::lround(v.azimuth / kDeg)));
    elevation_->setValue(int(std::lround(v.elevation / kDeg)));
  }
  source_->setCurrentIndex(0);
  preview_->setAgentSource(nullptr);
  preview_->setViewpoint(v);
  lookNow();
}

void PerceptionPanel::setUseAgentEyes(bool eyes) {
  source_->setCurrentIndex(eyes && agents_ != nullptr ? 1 : 0);
  preview_->setAgentSource(eyes ? agents_ : nullptr);
  preview_->invalidate();  // the stand-in's body may differ
  lookNow();
}

bool PerceptionPanel::loadModel(const QString& path) {
  const bool ok = preview_->loadModel(path);
  lookNow();
  return ok;
}

void PerceptionPanel::chooseModel() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Load perception model"), QFileInfo(preview_->modelPath()).absolutePath(),
      tr("Perception models (*.yml *.yaml *.json);;All files (*)"));
  if (!path.isEmpty()) loadModel(path);
}

const QImage& PerceptionPanel::picture() const {
  return picture_->image();
}

QString PerceptionPanel::predictionText() const {
  return prediction_->text();
}

QString PerceptionPanel::modelDetails() const {
  return modelLabel_->toolTip();
}

namespace {

// One extractor's manifest as a line: name, values, its own fovea or no saccade, parameters.
QString manifestLine(const runtime::ExtractorManifest& m) {
  QString line = QString::fromStdString(m.name) + ": " + QString::number(m.outputSize) +
                 QObject::tr(" values");
  if (!m.foveal)
    line += QObject::tr(", no saccade");
  else if (m.fovealColumns > 0)
    line += QObject::tr(", its own %1 x %2 fovea").arg(m.fovealColumns).arg(m.fovealRows);
  QStringList parameters;
  for (const auto& [name, value] : m.parameters)
    parameters << QString::fromStdString(name) + " " + QString::fromStdString(value);
  if (!parameters.isEmpty()) line += " (" + parameters.join(", ") + ")";
  return line;
}

// The model file, what its extractor reads, and every extractor somod train can use.
QString modelTooltip(const QString& path, const runtime::PerceptionModel& model) {
  QStringList lines{path};
  QStringList all;
  for (const runtime::ExtractorManifest& m : runtime::extractorManifests()) {
    all << "  " + manifestLine(m);
    if (m.name == model.pipeline().extractor)
      lines << QObject::tr("Extractor: ") + manifestLine(m)
            << "  " + QString::fromStdString(m.description);
  }
  lines << QObject::tr("Extractors (somod train --extractor):") << all;
  return lines.join("\n");
}

}  // namespace

void PerceptionPanel::lookNow() {
  later_->stop();
  stale_ = false;
  preview_->refresh();
}

void PerceptionPanel::showLook() {
  const Viewpoint& v = preview_->viewpoint();
  viewLabel_->setText(preview_->agentSource() != nullptr
                          ? tr("through the stand-in's eyes")
                          : tr("%1 m, %2°, %3° up")
                                .arg(v.distance, 0, 'f', 2)
                                .arg(std::lround(v.azimuth / kDeg))
                                .arg(std::lround(v.elevation / kDeg)));
  const runtime::PerceptionModel* c = preview_->classifier();
  if (c != nullptr && (c != described_ || preview_->modelPath() != describedPath_)) {
    described_ = c;
    describedPath_ = preview_->modelPath();
    modelLabel_->setText(QFileInfo(preview_->modelPath()).fileName() + " — " +
                         QString::fromStdString(c->pipeline().describe()));
    modelLabel_->setToolTip(modelTooltip(preview_->modelPath(), *c));
  }
  const runtime::RetinaPerceiver::Glance* g = preview_->glance();
  if (g == nullptr) {
    QString why;
    for (const formats::Diagnostic& d : preview_->problems().items())
      why += QString::fromStdString(formats::formatDiagnostic(d)) + "\n";
    prediction_->setText(why.trimmed().isEmpty() ? tr("cannot look") : why.trimmed());
    picture_->setImage({});
    scene_->setOverlay("perception", {});
    return;
  }
  prediction_->setText(preview_->predictionText());
  picture_->setImage(lookPicture(g->look, 640));
  // The eyes in the viewport: each eye's line of sight, to the attended point or 1 m.
  const runtime::EyePoses& e = preview_->eyes();
  const double reach = g->look.observation ? std::max(0.2, g->look.observation->region.depth)
                                           : std::max(0.5, v.distance);
  PreviewOverlay overlay;
  const Eigen::Vector3f colour(1.0f, 0.9f, 0.2f);
  overlay.lines.add(e.left, e.left + reach * e.leftDir, colour);
  overlay.lines.add(e.right, e.right + reach * e.rightDir, colour);
  const double fov = preview_->classifier()->pipeline().retina.fieldOfView;
  for (double side : {-0.5, 0.5}) {
    const Eigen::Vector3d edge = Eigen::AngleAxisd(side * fov, Eigen::Vector3d::UnitZ()) * e.gaze;
    overlay.lines.add(e.center, e.center + 0.5 * reach * edge, Eigen::Vector3f(0.7f, 0.6f, 0.2f));
  }
  for (int axis = 0; axis < 3; ++axis)
    overlay.lines.add(e.center - 0.03 * Eigen::Vector3d::Unit(axis),
                      e.center + 0.03 * Eigen::Vector3d::Unit(axis), colour);
  if (isVisible()) scene_->setOverlay("perception", std::move(overlay));
}

}  // namespace somod::modeler
