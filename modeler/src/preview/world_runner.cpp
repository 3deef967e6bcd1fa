#include "preview/world_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "somod/runtime/perceivers.h"
#include "somod/runtime/random.h"

namespace somod::modeler {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kMaxTicksPerBatch = 50;  ///< then a frame, so the viewport follows
constexpr auto kFrameInterval = std::chrono::milliseconds(16);
constexpr auto kPublishInterval = std::chrono::milliseconds(30);
constexpr std::uint64_t kLookStream = 0x6c6f6f6bu;  ///< random stream of the shown looks

/// What agent's retinas see now, when it perceives through retinas; the run is unchanged
/// (the look draws from a stream of its own).
std::shared_ptr<const runtime::Look> lookOf(const runtime::Run& run, int agent) {
  const runtime::State& state = run.state();
  if (agent < 0 || agent >= int(state.agents.size())) return nullptr;
  const auto* all = dynamic_cast<const runtime::AgentPerceivers*>(&run.perceiver());
  const runtime::Perceiver* own = all ? &all->of(agent) : &run.perceiver();
  const auto* eyes = dynamic_cast<const runtime::RetinaPerceiver*>(own);
  if (eyes == nullptr) return nullptr;
  runtime::Rng rng =
      runtime::Rng::stream(state.seed, state.tick, kLookStream + std::uint64_t(agent));
  return std::make_shared<runtime::Look>(
      eyes->glance(run.model(), state, agent, rng, state.agents[std::size_t(agent)].percepts).look);
}

}  // namespace

QString eventLine(const runtime::Model& model, const runtime::Event& e) {
  char time[32];
  std::snprintf(time, sizeof time, "%8.2f s", e.time);
  const std::string who =
      e.agent >= 0 ? model.agents.at(std::size_t(e.agent)).name : std::string("world");
  return QString::fromStdString(std::string(time) + "  " + who + "  " + e.message);
}

WorldRunner::WorldRunner(QObject* parent) : QObject(parent) {
  worker_ = std::thread([this] { loop(); });
}

WorldRunner::~WorldRunner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void WorldRunner::reset(std::shared_ptr<const runtime::Model> model, std::uint64_t seed,
                        const std::string& perceiver) {
  const bool wasPlaying = isPlaying();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    resetPending_ = true;
    pendingModel_ = std::move(model);
    pendingSeed_ = seed;
    pendingPerceiver_ = perceiver;
    playing_ = false;
    stepsPending_ = 0;
    runLimit_ = -1;
    frame_.reset();
    ended_ = false;
    problem_.clear();
  }
  wake_.notify_all();
  if (wasPlaying) emit playingChanged(false);
}

void WorldRunner::play() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (playing_ || ended_) return;
    playing_ = true;
    owed_ = 0.0;
    clock_ = Clock::now();
  }
  wake_.notify_all();
  emit playingChanged(true);
}

void WorldRunner::pause() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!playing_) return;
    playing_ = false;
  }
  emit playingChanged(false);
}

void WorldRunner::togglePlay() {
  if (isPlaying())
    pause();
  else
    play();
}

bool WorldRunner::isPlaying() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return playing_;
}

void WorldRunner::step(int ticks) {
  pause();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stepsPending_ += std::max(0, ticks);
  }
  wake_.notify_all();
}

void WorldRunner::runToEnd(std::int64_t maxTicks) {
  pause();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    runLimit_ = std::max<std::int64_t>(0, maxTicks);
  }
  wake_.notify_all();
}

void WorldRunner::setWatchedAgent(int agent) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (watched_ == agent) return;
    watched_ = agent;
    republish_ = true;  // the frame again, with this agent's retinas
  }
  wake_.notify_all();
}

void WorldRunner::setSpeed(double speed) {
  std::lock_guard<std::mutex> lock(mutex_);
  speed_ = std::clamp(speed, 0.01, 1000.0);
}

double WorldRunner::speed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speed_;
}

std::shared_ptr<const RunFrame> WorldRunner::frame() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frame_;
}

bool WorldRunner::ended() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ended_;
}

QString WorldRunner::problem() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return problem_;
}

double WorldRunner::millisecondsPerTick() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stepped_ > 0 ? 1000.0 * stepSeconds_ / double(stepped_) : 0.0;
}

QStringList WorldRunner::log() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return log_;
}

void WorldRunner::startRun(std::unique_lock<std::mutex>& lock) {
  resetPending_ = false;
  std::shared_ptr<const runtime::Model> model = std::move(pendingModel_);
  const std::uint64_t seed = pendingSeed_;
  const std::string perceiver = pendingPerceiver_;
  lock.unlock();
  // Loading a retina model can take a while: not under the lock.
  formats::Diagnostics problems;
  std::unique_ptr<runtime::Run> run =
      model ? runtime::Run::start(model, seed, perceiver, problems) : nullptr;
  lock.lock();
  if (resetPending_) return;  // another reset came meanwhile: it wins
  run_ = std::move(run);
  log_.clear();
  refusals_.assign(run_ ? run_->model().agents.size() : 0, {});
  stepSeconds_ = 0.0;
  stepped_ = 0;
  if (!run_) {
    QStringList lines;
    for (const formats::Diagnostic& d : problems.items())
      lines << QString::fromStdString(formats::formatDiagnostic(d));
    problem_ = model ? lines.join('\n') : QStringLiteral("the world does not compile");
    return;
  }
  publish(lock, true);
}

int WorldRunner::ticksDue(std::unique_lock<std::mutex>&) {
  if (!run_ || ended_) {
    stepsPending_ = 0;
    runLimit_ = -1;
    return 0;
  }
  if (stepsPending_ > 0) {
    const int n = std::min(stepsPending_, kMaxTicksPerBatch);
    stepsPending_ -= n;
    return n;
  }
  if (runLimit_ >= 0) {
    const std::int64_t left = runLimit_ - run_->state().tick;
    return int(std::clamp<std::int64_t>(left, 0, kMaxTicksPerBatch));
  }
  if (!playing_) return 0;
  const Clock::time_point now = Clock::now();
  owed_ += std::chrono::duration<double>(now - clock_).count() * speed_;
  clock_ = now;
  const double dt = run_->model().timeStep;
  const int n = std::min(kMaxTicksPerBatch, int(owed_ / dt));
  owed_ -= n * dt;
  if (n == kMaxTicksPerBatch) owed_ = 0.0;  // too slow to keep up: do not pile up
  return n;
}

void WorldRunner::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!quit_) {
    if (resetPending_) {
      startRun(lock);
      continue;
    }
    if (republish_) {
      republish_ = false;
      if (run_) publish(lock, true);
      continue;
    }
    const int ticks = ticksDue(lock);
    if (ticks == 0) {
      if (runLimit_ >= 0 && run_ && !ended_) {  // the limit is reached
        ended_ = true;
        runLimit_ = -1;
        publish(lock, true);
        lock.unlock();
        emit finished();
        lock.lock();
        continue;
      }
      if (playing_)
        wake_.wait_for(lock, kFrameInterval);
      else
        wake_.wait(lock);
      continue;
    }
    lock.unlock();
    QStringList lines;
    std::vector<std::pair<int, QString>> refused;
    const Clock::time_point started = Clock::now();
    bool over = false;
    int done = 0;
    for (; done < ticks && !over; ++done) {
      run_->step();
      for (const runtime::Event& e : run_->state().events) {
        lines << eventLine(run_->model(), e);
        if (e.kind == "claim-refused" && e.agent >= 0)
          refused.emplace_back(e.agent, QStringLiteral("%1 s: %2")
                                            .arg(e.time, 0, 'f', 2)
                                            .arg(QString::fromStdString(e.message)));
      }
      over = run_->missionsEnded();
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    lock.lock();
    stepSeconds_ += seconds;
    stepped_ += done;
    log_ << lines;
    for (const auto& [agent, text] : refused) refusals_.at(std::size_t(agent)) << text;
    const bool endedNow = over && !ended_;
    if (over) {
      ended_ = true;
      playing_ = false;
      runLimit_ = -1;
      stepsPending_ = 0;
    }
    publish(lock, endedNow || !playing_);
    if (endedNow) {
      lock.unlock();
      emit playingChanged(false);
      emit finished();
      lock.lock();
    }
  }
}

void WorldRunner::publish(std::unique_lock<std::mutex>& lock, bool force) {
  const Clock::time_point now = Clock::now();
  if (!force && now - published_ < kPublishInterval) return;
  published_ = now;
  auto frame = std::make_shared<RunFrame>();
  frame->model = run_->sharedModel();
  frame->state = run_->state();
  frame->refusals = refusals_;
  frame->lookAgent = watched_;
  frame->look = lookOf(*run_, watched_);
  frame_ = std::move(frame);
  lock.unlock();
  emit frameReady();
  lock.lock();
}

}  // namespace somod::modeler
