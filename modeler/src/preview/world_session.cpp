#include "preview/world_session.h"

#include <algorithm>
#include <cmath>

#include "preview/world_compile.h"

namespace somod::modeler {

namespace {

constexpr double kRunLimitSeconds = 600.0;  ///< as `somod run` without --seconds

}  // namespace

WorldSession::WorldSession(WorldDocument* document, QObject* parent)
    : QObject(parent), document_(document), runner_(std::make_unique<WorldRunner>()) {
  compileTimer_.setSingleShot(true);
  compileTimer_.setInterval(500);
  connect(&compileTimer_, &QTimer::timeout, this, &WorldSession::compileNow);
  connect(document, &WorldDocument::changed, &compileTimer_, [this] { compileTimer_.start(); });
  connect(runner_.get(), &WorldRunner::frameReady, this, [this] {
    if (mode_ == Mode::Live) emit frameChanged();
  });
}

WorldSession::~WorldSession() = default;

bool WorldSession::compileNow() {
  compileTimer_.stop();
  diagnostics_ = {};
  std::shared_ptr<const runtime::Model> model = compileDocumentWorld(*document_, diagnostics_);
  const bool ok = model != nullptr;
  if (ok) {
    model_ = std::move(model);
    auto frame = std::make_shared<RunFrame>();
    frame->model = model_;
    frame->state = runtime::makeState(*model_, seed_);
    frame->refusals.assign(model_->agents.size(), {});
    editFrame_ = std::move(frame);
    if (mode_ == Mode::Replay) closeReplay();  // the trace was of the world before the edit
    if (mode_ == Mode::Live) runner_->reset(model_, seed_, perceiver_);
  }
  emit compiled(ok);
  if (mode_ == Mode::Edit) emit frameChanged();
  return ok;
}

void WorldSession::setSeed(std::uint64_t seed) {
  seed_ = seed;
  if (model_) {
    auto frame = std::make_shared<RunFrame>(*editFrame_);
    frame->state = runtime::makeState(*model_, seed_);
    editFrame_ = std::move(frame);
  }
  if (mode_ == Mode::Live) startRun();
}

void WorldSession::setPerceiver(const std::string& perceiver) {
  perceiver_ = perceiver;
  if (mode_ == Mode::Live) startRun();
}

bool WorldSession::startRun() {
  if (compileTimer_.isActive() || !model_) compileNow();
  if (!model_ || diagnostics_.hasErrors()) return false;
  replay_.reset();
  runner_->reset(model_, seed_, perceiver_);
  setMode(Mode::Live);
  return true;
}

void WorldSession::play() {
  if (mode_ != Mode::Live && !startRun()) return;
  if (runner_->ended()) startRun();
  runner_->play();
}

void WorldSession::pause() {
  runner_->pause();
}

void WorldSession::togglePlay() {
  if (mode_ == Mode::Live && runner_->isPlaying())
    pause();
  else
    play();
}

void WorldSession::step(int ticks) {
  if (mode_ != Mode::Live && !startRun()) return;
  runner_->step(ticks);
}

void WorldSession::runToEnd() {
  if (mode_ != Mode::Live && !startRun()) return;
  runner_->runToEnd(std::int64_t(std::ceil(kRunLimitSeconds / model_->timeStep)));
}

bool WorldSession::openTrace(const QString& path, formats::Diagnostics& diagnostics) {
  if (compileTimer_.isActive() || !model_) compileNow();
  std::unique_ptr<TraceReplay> replay = TraceReplay::load(path, model_, diagnostics);
  if (!replay) return false;
  runner_->pause();
  replay_ = std::move(replay);
  replayIndex_ = 0;
  setMode(Mode::Replay);
  emit frameChanged();
  return true;
}

void WorldSession::seek(int index) {
  if (!replay_) return;
  replayIndex_ = std::clamp(index, 0, replay_->frameCount() - 1);
  emit frameChanged();
}

void WorldSession::closeReplay() {
  replay_.reset();
  setMode(Mode::Edit);
  emit frameChanged();
}

std::shared_ptr<const RunFrame> WorldSession::frame() const {
  switch (mode_) {
    case Mode::Live:
      if (std::shared_ptr<const RunFrame> f = runner_->frame()) return f;
      break;
    case Mode::Replay:
      if (replay_) return replay_->frame(replayIndex_);
      break;
    case Mode::Edit:
      break;
  }
  return editFrame_;
}

void WorldSession::setMode(Mode mode) {
  if (mode == mode_) return;
  mode_ = mode;
  emit modeChanged(mode);
}

}  // namespace somod::modeler
