#include "views/world_run_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include "somod/runtime/step.h"
#include "views/agent_inspector.h"

namespace somod::modeler {

WorldRunPanel::WorldRunPanel(WorldSession* session, WorldDocument* document, QWidget* parent)
    : QWidget(parent),
      session_(session),
      play_(new QPushButton(tr("Play"), this)),
      speed_(new QDoubleSpinBox(this)),
      seed_(new QSpinBox(this)),
      perceiver_(new QComboBox(this)),
      status_(new QLabel(this)),
      timeline_(new QSlider(Qt::Horizontal, this)),
      tick_(new QLabel(this)),
      leave_(new QPushButton(tr("Leave replay"), this)),
      inspector_(new AgentInspector(document, this)) {
  auto* stepButton = new QPushButton(tr("Step"), this);
  auto* reset = new QPushButton(tr("Reset"), this);
  auto* toEnd = new QPushButton(tr("Run to end"), this);
  auto* trace = new QPushButton(tr("Open trace…"), this);
  auto* view = new QPushButton(tr("Save view…"), this);
  auto* frames = new QPushButton(tr("Save frames…"), this);
  auto* video = new QPushButton(tr("Save video…"), this);
  speed_->setRange(0.1, 100.0);
  speed_->setValue(1.0);
  speed_->setSuffix(tr(" ×"));
  speed_->setToolTip(tr("Run seconds per wall-clock second"));
  seed_->setRange(0, 1 << 30);
  seed_->setSpecialValueText(tr("world's"));
  seed_->setToolTip(tr("Seed of the run's random numbers (0: the world's)"));
  perceiver_->addItem(tr("each agent's perceiver"), QString());
  perceiver_->addItem(tr("oracle for all"), QStringLiteral("oracle"));
  perceiver_->addItem(tr("retina for all"), QStringLiteral("retina"));
  timeline_->setEnabled(false);
  leave_->setEnabled(false);
  status_->setWordWrap(true);
  auto* grid = new QGridLayout;
  grid->addWidget(play_, 0, 0);
  grid->addWidget(stepButton, 0, 1);
  grid->addWidget(reset, 0, 2);
  grid->addWidget(toEnd, 0, 3);
  grid->addWidget(new QLabel(tr("Speed"), this), 1, 0);
  grid->addWidget(speed_, 1, 1);
  grid->addWidget(new QLabel(tr("Seed"), this), 1, 2);
  grid->addWidget(seed_, 1, 3);
  grid->addWidget(perceiver_, 2, 0, 1, 4);
  grid->addWidget(trace, 3, 0);
  grid->addWidget(timeline_, 3, 1, 1, 2);
  grid->addWidget(tick_, 3, 3);
  grid->addWidget(leave_, 4, 0);
  grid->addWidget(view, 4, 1);
  grid->addWidget(frames, 4, 2);
  grid->addWidget(video, 4, 3);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(grid);
  layout->addWidget(status_);
  layout->addWidget(inspector_, 1);
  connect(play_, &QPushButton::clicked, session, &WorldSession::togglePlay);
  connect(stepButton, &QPushButton::clicked, session, [session] { session->step(1); });
  connect(reset, &QPushButton::clicked, session, &WorldSession::startRun);
  connect(toEnd, &QPushButton::clicked, session, &WorldSession::runToEnd);
  connect(speed_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), session,
          [session](double v) { session->runner()->setSpeed(v); });
  connect(seed_, QOverload<int>::of(&QSpinBox::valueChanged), session,
          [session](int v) { session->setSeed(std::uint64_t(v)); });
  connect(perceiver_, QOverload<int>::of(&QComboBox::activated), session, [this](int i) {
    session_->setPerceiver(perceiver_->itemData(i).toString().toStdString());
  });
  connect(trace, &QPushButton::clicked, this, &WorldRunPanel::openTraceRequested);
  connect(view, &QPushButton::clicked, this, &WorldRunPanel::saveViewRequested);
  connect(frames, &QPushButton::clicked, this, &WorldRunPanel::saveFramesRequested);
  connect(video, &QPushButton::clicked, this, &WorldRunPanel::saveVideoRequested);
  connect(leave_, &QPushButton::clicked, session, &WorldSession::closeReplay);
  connect(timeline_, &QSlider::valueChanged, session, [this](int v) {
    if (session_->mode() == WorldSession::Mode::Replay) session_->seek(v);
  });
  connect(session, &WorldSession::frameChanged, this, &WorldRunPanel::refresh);
  connect(session, &WorldSession::modeChanged, this, &WorldRunPanel::refresh);
  connect(session->runner(), &WorldRunner::playingChanged, this, &WorldRunPanel::refresh);
  refresh();
}

void WorldRunPanel::setFrameMilliseconds(double ms) {
  frameMs_ = ms;
}

QString WorldRunPanel::statusText() const {
  return status_->text();
}

void WorldRunPanel::refresh() {
  const std::shared_ptr<const RunFrame> frame = session_->frame();
  inspector_->setFrame(frame);
  play_->setText(session_->runner()->isPlaying() ? tr("Pause") : tr("Play"));
  const bool replaying = session_->mode() == WorldSession::Mode::Replay;
  leave_->setEnabled(replaying);
  timeline_->setEnabled(replaying);
  if (replaying) {
    const QSignalBlocker block(timeline_);
    timeline_->setRange(0, session_->replay()->frameCount() - 1);
    timeline_->setValue(session_->replayIndex());
  }
  if (!frame) {
    status_->setText(tr("The world does not compile (see Diagnostics)."));
    tick_->clear();
    return;
  }
  tick_->setText(tr("tick %1").arg(frame->state.tick));
  QString mode;
  switch (session_->mode()) {
    case WorldSession::Mode::Edit:
      mode = tr("Editing: the initial state");
      break;
    case WorldSession::Mode::Live: {
      const QString problem = session_->runner()->problem();
      mode = !problem.isEmpty() ? tr("Cannot run: %1").arg(problem)
             : session_->runner()->ended()
                 ? (runtime::missionsEnded(frame->state) ? tr("Run ended")
                                                         : tr("Stopped at the time limit"))
             : session_->runner()->isPlaying() ? tr("Running")
                                               : tr("Paused");
      break;
    }
    case WorldSession::Mode::Replay:
      mode = tr("Replaying %1").arg(session_->replay()->path());
      break;
  }
  status_->setText(tr("%1 — tick %2, %3 s; %4 ms a tick, %5 ms a frame")
                       .arg(mode)
                       .arg(frame->state.tick)
                       .arg(frame->state.time, 0, 'f', 2)
                       .arg(session_->runner()->millisecondsPerTick(), 0, 'f', 3)
                       .arg(frameMs_, 0, 'f', 1));
}

}  // namespace somod::modeler
