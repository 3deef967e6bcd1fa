#include "preview/behaviour_preview_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSplitter>
#include <QStyle>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "preview/run_pose.h"

namespace somod::modeler {

namespace {

constexpr int kRestartDelayMs = 400;  ///< after the last edit, the preview starts again

/// A value typed into the table for a variable, or nullopt when it does not fit.
std::optional<formats::Value> parseValue(const formats::Variable& v, QString text) {
  text = text.trimmed();
  if (text.size() >= 2 && text.startsWith('"') && text.endsWith('"')) text = text.mid(1).chopped(1);
  bool ok = false;
  switch (v.type) {
    case formats::VarType::Bool:
      if (text == "true" || text == "false") return formats::Value(text == "true");
      return std::nullopt;
    case formats::VarType::Int: {
      const qlonglong i = text.toLongLong(&ok);
      return ok ? std::optional<formats::Value>(std::int64_t(i)) : std::nullopt;
    }
    case formats::VarType::Float: {
      const double d = text.toDouble(&ok);
      return ok ? std::optional<formats::Value>(d) : std::nullopt;
    }
    case formats::VarType::String:
      return formats::Value(text.toStdString());
    case formats::VarType::Enum:
      for (const std::string& e : v.values)
        if (e == text.toStdString()) return formats::Value(e);
      return std::nullopt;
  }
  return std::nullopt;
}

QString text(const formats::Value& v) {
  return QString::fromStdString(formats::valueToText(v));
}

}  // namespace

BehaviourPreviewPanel::BehaviourPreviewPanel(ViewScene* scene,
                                             const formats::PostureLibrary* postures,
                                             QWidget* parent)
    : QWidget(parent),
      scene_(scene),
      preview_(new BehaviourPreview(scene->document(), postures, this)),
      behaviour_(new QComboBox(this)),
      body_(new QComboBox(this)),
      speed_(new QComboBox(this)),
      play_(new QPushButton(this)),
      step_(new QPushButton(tr("Step"), this)),
      reset_(new QPushButton(this)),
      status_(new QLabel(this)),
      variables_(new QTableWidget(0, 3, this)),
      log_(new QListWidget(this)),
      stale_(new QTimer(this)) {
  setObjectName("behaviourPreview");
  behaviour_->setToolTip(tr("The behaviour the stand-in agent uses"));
  for (const std::string& b : bodyPresetNames()) body_->addItem(QString::fromStdString(b));
  body_->setCurrentText("humanoid");
  body_->setToolTip(tr("The stand-in agent's body"));
  for (double s : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0}) speed_->addItem(QStringLiteral("%1x").arg(s), s);
  speed_->setCurrentIndex(2);
  speed_->setToolTip(tr("Run seconds per second"));
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Play or pause the behaviour (F6)"));
  step_->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
  step_->setToolTip(tr("One tick (F7)"));
  reset_->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
  reset_->setToolTip(tr("Start again (Shift+F6)"));
  status_->setWordWrap(true);
  variables_->setHorizontalHeaderLabels({tr("Variable"), tr("Initial"), tr("Now")});
  variables_->verticalHeader()->hide();
  variables_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  variables_->horizontalHeader()->setStretchLastSection(true);
  variables_->setToolTip(
      tr("Double-click an initial value to try the behaviour from it "
         "(the object is not changed)"));
  log_->setObjectName("previewLog");

  auto* choices = new QHBoxLayout;
  choices->addWidget(new QLabel(tr("Behaviour"), this));
  choices->addWidget(behaviour_, 1);
  choices->addWidget(new QLabel(tr("Agent"), this));
  choices->addWidget(body_, 1);
  auto* controls = new QHBoxLayout;
  controls->addWidget(play_);
  controls->addWidget(step_);
  controls->addWidget(reset_);
  controls->addWidget(speed_);
  controls->addWidget(status_, 1);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(variables_);
  split->addWidget(log_);
  split->setStretchFactor(0, 2);
  split->setStretchFactor(1, 3);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addLayout(choices);
  layout->addLayout(controls);
  layout->addWidget(split, 1);

  stale_->setSingleShot(true);
  stale_->setInterval(kRestartDelayMs);
  connect(stale_, &QTimer::timeout, preview_, &BehaviourPreview::reset);
  connect(behaviour_, QOverload<int>::of(&QComboBox::activated), this,
          [this] { preview_->setBehaviour(behaviour_->currentData().toString().toStdString()); });
  connect(body_, QOverload<int>::of(&QComboBox::activated), this,
          [this] { preview_->setBody(body_->currentText().toStdString()); });
  connect(speed_, QOverload<int>::of(&QComboBox::activated), this,
          [this] { preview_->setSpeed(speed_->currentData().toDouble()); });
  connect(play_, &QPushButton::clicked, preview_, &BehaviourPreview::togglePlay);
  connect(step_, &QPushButton::clicked, this, [this] {
    preview_->pause();
    preview_->step(1);
  });
  connect(reset_, &QPushButton::clicked, preview_, &BehaviourPreview::reset);
  connect(preview_, &BehaviourPreview::updated, this, &BehaviourPreviewPanel::showRun);
  connect(preview_, &BehaviourPreview::logged, this, [this](const QStringList& lines) {
    log_->addItems(lines);
    log_->scrollToBottom();
  });
  connect(preview_, &BehaviourPreview::playingChanged, this, [this](bool playing) {
    play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  });
  connect(variables_, &QTableWidget::cellChanged, this, &BehaviourPreviewPanel::variableEdited);
  // An edit of the object makes the run stale: it starts again once the edits pause.
  connect(scene->document(), &ObjectDocument::changed, this, [this] {
    fillBehaviours();
    if (preview_->run() != nullptr || !preview_->behaviour().empty()) stale_->start();
  });
  fillBehaviours();
  showRun();
}

BehaviourPreviewPanel::~BehaviourPreviewPanel() {
  scene_->setOverlay("behaviour", {});
  if (preview_->run() != nullptr) scene_->setActionValues(std::nullopt);
}

bool BehaviourPreviewPanel::choose(const QString& behaviour) {
  const int i = behaviour_->findData(behaviour);
  if (i <= 0) return false;
  behaviour_->setCurrentIndex(i);
  preview_->setBehaviour(behaviour.toStdString());
  return preview_->run() != nullptr;
}

void BehaviourPreviewPanel::fillBehaviours() {
  const QSignalBlocker block(behaviour_);
  const QString keep = QString::fromStdString(preview_->behaviour());
  behaviour_->clear();
  behaviour_->addItem(tr("(none)"), QString());
  for (const formats::Behaviour& b : scene_->document()->object().behaviours)
    behaviour_->addItem(QString::fromStdString(b.name), QString::fromStdString(b.name));
  behaviour_->setCurrentIndex(std::max(0, behaviour_->findData(keep)));
}

void BehaviourPreviewPanel::showRun() {
  const runtime::Run* run = preview_->run();
  status_->setText(preview_->statusText());
  const bool ended = preview_->status() == BehaviourPreview::Status::Completed ||
                     preview_->status() == BehaviourPreview::Status::Failed;
  play_->setEnabled(run != nullptr);
  step_->setEnabled(run != nullptr && !ended);
  reset_->setEnabled(run != nullptr);
  if (preview_->log().isEmpty()) {
    log_->clear();
    for (const formats::Diagnostic& d : preview_->problems().items())
      log_->addItem(QString::fromStdString(formats::formatDiagnostic(d)));
  }
  fillVariables();
  if (run == nullptr) {
    scene_->setOverlay("behaviour", {});
    return;
  }
  const formats::SmartObject& o = scene_->document()->object();
  const runtime::State& s = run->state();
  scene_->setActionValues(documentActionValues(o, run->model(), s, kPreviewInstance));
  std::vector<Eigen::Isometry3d> placed =
      documentPartPlacements(o, run->model(), s, kPreviewInstance);
  if (!placed.empty()) scene_->setPartPlacements(std::move(placed));
  PreviewOverlay overlay;
  overlay.agents.push_back(agentFigure(run->model(), s, kPreviewAgent));
  addWalkPath(s, kPreviewAgent, overlay.lines);
  scene_->setOverlay("behaviour", std::move(overlay));
}

void BehaviourPreviewPanel::fillVariables() {
  filling_ = true;
  const formats::SmartObject& o = scene_->document()->object();
  const runtime::Run* run = preview_->run();
  variables_->setRowCount(int(o.variables.size()));
  for (int row = 0; row < int(o.variables.size()); ++row) {
    const formats::Variable& v = o.variables[std::size_t(row)];
    formats::Value initial = v.initial;
    formats::Value now = v.initial;
    if (run != nullptr) {
      const runtime::ObjectModel& om = run->model().objects.front();
      const runtime::InstanceModel& im = run->model().instances.front();
      const runtime::InstanceState& is = run->state().instances.front();
      for (std::size_t i = 0; i < om.variables.size(); ++i) {
        if (om.variables[i].name != v.name) continue;
        initial = im.initialVariables.at(i);
        now = is.variables.at(i);
      }
    }
    auto set = [&](int column, const QString& value, bool editable) {
      QTableWidgetItem* item = variables_->item(row, column);
      if (item == nullptr) {
        item = new QTableWidgetItem;
        variables_->setItem(row, column, item);
      }
      item->setText(value);
      item->setFlags(editable ? Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable
                              : Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    };
    set(0, QString::fromStdString(v.name), false);
    set(1, text(initial), run != nullptr);
    set(2, text(now), false);
    QFont font = variables_->item(row, 2)->font();
    font.setBold(!(initial == now));
    variables_->item(row, 2)->setFont(font);
  }
  filling_ = false;
}

void BehaviourPreviewPanel::variableEdited(int row, int column) {
  if (filling_ || column != 1) return;
  const formats::SmartObject& o = scene_->document()->object();
  if (row < 0 || row >= int(o.variables.size())) return;
  std::vector<std::pair<std::string, formats::Value>> overrides;
  for (int r = 0; r < variables_->rowCount() && r < int(o.variables.size()); ++r) {
    const formats::Variable& v = o.variables[std::size_t(r)];
    const std::optional<formats::Value> value = parseValue(v, variables_->item(r, 1)->text());
    if (!value) {
      if (r == row)
        status_->setText(tr("'%1' does not fit %2")
                             .arg(variables_->item(r, 1)->text(), QString::fromStdString(v.name)));
      if (r == row) return;
      continue;
    }
    if (!(*value == v.initial)) overrides.emplace_back(v.name, *value);
  }
  preview_->setVariableOverrides(std::move(overrides));
}

}  // namespace somod::modeler
