#include "preview/behaviour_preview.h"

#include <cmath>

#include "somod/formats/behaviour.h"

namespace somod::modeler {

namespace {

constexpr int kFrameMs = 33;           ///< timer interval while playing
constexpr int kMaxTicksPerFrame = 50;  ///< keeps the window responsive at high speeds

}  // namespace

BehaviourPreview::BehaviourPreview(ObjectDocument* document,
                                   const formats::PostureLibrary* postures, QObject* parent)
    : QObject(parent), document_(document) {
  options_.postures = postures;
  options_.perception.perceiver = "oracle";
  timer_.setInterval(kFrameMs);
  connect(&timer_, &QTimer::timeout, this, &BehaviourPreview::advance);
}

BehaviourPreview::~BehaviourPreview() = default;

void BehaviourPreview::setBehaviour(const std::string& name) {
  options_.behaviour = name;
  options_.variables.clear();
  reset();
}

void BehaviourPreview::setBody(const std::string& preset) {
  options_.body = preset;
  reset();
}

void BehaviourPreview::setVariableOverrides(
    std::vector<std::pair<std::string, formats::Value>> values) {
  options_.variables = std::move(values);
  reset();
}

bool BehaviourPreview::reset() {
  pause();
  run_.reset();
  problems_ = {};
  log_.clear();
  failure_.clear();
  status_ = Status::Unavailable;
  if (!options_.behaviour.empty()) {
    std::shared_ptr<const runtime::Model> model =
        buildPreviewWorld(document_->object(), options_, problems_);
    if (model) {
      if (model->objects.front().findBehaviour(options_.behaviour) < 0) {
        formats::Diagnostic d;
        d.message = "the object has no behaviour '" + options_.behaviour + "'";
        problems_.add(d);
      } else {
        run_ = runtime::Run::start(model, 0, "oracle", problems_);
      }
    }
    if (run_) status_ = Status::Ready;
  }
  emit updated();
  return run_ != nullptr;
}

void BehaviourPreview::step(int ticks) {
  if (!run_ || status_ == Status::Completed || status_ == Status::Failed) return;
  for (int i = 0; i < ticks; ++i) {
    run_->step();
    status_ = Status::Running;
    collect();
    if (status_ != Status::Running) break;
  }
  emit updated();
}

bool BehaviourPreview::runToEnd(double maxSeconds) {
  if (!run_) return false;
  const int ticks = int(std::ceil(maxSeconds / run_->model().timeStep));
  for (int i = 0; i < ticks && (status_ == Status::Ready || status_ == Status::Running); ++i)
    step(1);
  return status_ == Status::Completed || status_ == Status::Failed;
}

void BehaviourPreview::collect() {
  const runtime::State& s = run_->state();
  QStringList lines;
  for (const runtime::Event& e : s.events) {
    lines << QStringLiteral("%1 s  %2: %3")
                 .arg(e.time, 6, 'f', 2)
                 .arg(QString::fromStdString(e.kind), QString::fromStdString(e.message));
    // A refused claim would wait for ever: the preview ends there and says why.
    if (e.kind == "claim-refused" && status_ == Status::Running) {
      status_ = Status::Failed;
      failure_ = QString::fromStdString(e.message);
    }
  }
  if (!lines.isEmpty()) {
    log_ << lines;
    emit logged(lines);
  }
  const runtime::AgentState& a = s.agents.at(kPreviewAgent);
  if (status_ == Status::Running && run_->missionsEnded()) {
    if (a.mission.status == runtime::MissionState::Status::Completed) {
      status_ = Status::Completed;
    } else {
      status_ = Status::Failed;
      failure_ = QString::fromStdString(a.mission.failure);
    }
  }
  if (status_ == Status::Completed || status_ == Status::Failed) pause();
}

void BehaviourPreview::play() {
  if (!run_ || isPlaying()) return;
  if (status_ == Status::Completed || status_ == Status::Failed) reset();
  if (!run_) return;
  owed_ = 0.0;
  clock_.start();
  timer_.start();
  emit playingChanged(true);
}

void BehaviourPreview::pause() {
  if (!timer_.isActive()) return;
  timer_.stop();
  emit playingChanged(false);
}

void BehaviourPreview::togglePlay() {
  if (isPlaying())
    pause();
  else
    play();
}

void BehaviourPreview::setSpeed(double speed) {
  speed_ = std::max(0.01, speed);
}

void BehaviourPreview::advance() {
  if (!run_) return pause();
  owed_ += clock_.restart() / 1000.0 * speed_;
  const double dt = run_->model().timeStep;
  const int ticks = std::min(kMaxTicksPerFrame, int(owed_ / dt));
  owed_ -= ticks * dt;
  if (ticks == kMaxTicksPerFrame) owed_ = 0.0;  // too slow to keep up: do not pile up
  if (ticks > 0) step(ticks);
}

QString BehaviourPreview::statusText() const {
  switch (status_) {
    case Status::Unavailable:
      return options_.behaviour.empty() ? tr("no behaviour chosen") : tr("cannot run (see log)");
    case Status::Ready:
      return tr("ready");
    case Status::Completed:
      return tr("completed at %1 s").arg(run_->state().time, 0, 'f', 2);
    case Status::Failed:
      return tr("failed at %1 s: %2").arg(run_->state().time, 0, 'f', 2).arg(failure_);
    case Status::Running:
      break;
  }
  const runtime::State& s = run_->state();
  const runtime::AgentState& a = s.agents.at(kPreviewAgent);
  const QString time = tr("%1 s").arg(s.time, 0, 'f', 2);
  if (!a.run.active || a.run.stack.empty()) {
    const bool finding =
        a.mission.status == runtime::MissionState::Status::Running && a.mission.step == 0;
    return time + (finding ? tr(": looking for the object") : tr(": starting"));
  }
  const runtime::RunState::Frame& f = a.run.stack.back();
  const runtime::ObjectModel& om = run_->model().objects.front();
  const runtime::BehaviourModel& b = om.behaviours.at(std::size_t(f.behaviour));
  const QString op =
      f.ip < int(b.instructions.size())
          ? QString::fromLatin1(formats::opName(b.instructions[std::size_t(f.ip)].op))
          : QString();
  return tr("%1: %2, instruction %3 of %4 (%5)")
      .arg(time, QString::fromStdString(b.name))
      .arg(f.ip + 1)
      .arg(b.instructions.size())
      .arg(op);
}

}  // namespace somod::modeler
