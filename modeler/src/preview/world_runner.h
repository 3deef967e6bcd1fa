// The live run of a world in the modeler, off the GUI thread: a worker thread owns the
// runtime::Run (the same API `somod run` drives) and steps it while playing (real time times
// the speed), on single steps, or as fast as it can to the end; after a batch of ticks it
// publishes a copy of the state as a RunFrame and emits frameReady (queued to the GUI).
#pragma once

#include <QObject>
#include <QStringList>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "preview/run_frame.h"
#include "somod/runtime/run.h"

namespace somod::modeler {

/// A world run on its own thread.
class WorldRunner : public QObject {
  Q_OBJECT
 public:
  explicit WorldRunner(QObject* parent = nullptr);
  /// Stops and joins the worker.
  ~WorldRunner() override;

  /// Starts again at tick 0: the model, a seed (0: the world's) and a perceiver name (empty:
  /// each agent's own). The first frame (tick 0) follows; a run that cannot start (a
  /// retina model that does not load, say) publishes no frame and problem() says why.
  void reset(std::shared_ptr<const runtime::Model> model, std::uint64_t seed,
             const std::string& perceiver = "");
  /// Plays in real time times speed().
  void play();
  void pause();
  void togglePlay();
  bool isPlaying() const;
  /// Advances ticks ticks (pauses first).
  void step(int ticks = 1);
  /// Steps as fast as it can until every mission ended or maxTicks ticks have run.
  void runToEnd(std::int64_t maxTicks);
  /// The agent whose two retinas each frame carries (-1: none); only agents that perceive
  /// through retinas have them.
  void setWatchedAgent(int agent);
  /// Run seconds per wall-clock second while playing.
  void setSpeed(double speed);
  double speed() const;

  /// The latest frame; null before the first one of a run.
  std::shared_ptr<const RunFrame> frame() const;
  /// Whether every mission has ended (or the runToEnd limit was reached).
  bool ended() const;
  /// Why the last reset could not start a run; empty when it started.
  QString problem() const;
  /// Wall-clock milliseconds per tick over the run so far (0 before the first tick).
  double millisecondsPerTick() const;
  /// Every event of the run so far, as `somod run` prints them.
  QStringList log() const;

 signals:
  /// A new frame is ready (emitted from the worker thread; connect with a queued or auto
  /// connection).
  void frameReady();
  /// Playing started or stopped.
  void playingChanged(bool playing);
  /// The missions ended (or the limit was reached).
  void finished();

 private:
  void loop();
  int ticksDue(std::unique_lock<std::mutex>& lock);
  void startRun(std::unique_lock<std::mutex>& lock);
  void publish(std::unique_lock<std::mutex>& lock, bool force);

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  // Requests (guarded by mutex_).
  bool quit_ = false;
  bool resetPending_ = false;
  std::shared_ptr<const runtime::Model> pendingModel_;
  std::uint64_t pendingSeed_ = 0;
  std::string pendingPerceiver_;
  bool playing_ = false;
  int stepsPending_ = 0;
  std::int64_t runLimit_ = -1;  ///< >= 0 while running to the end
  double speed_ = 1.0;
  int watched_ = -1;
  bool republish_ = false;
  // Results (guarded by mutex_).
  std::shared_ptr<const RunFrame> frame_;
  bool ended_ = false;
  QString problem_;
  QStringList log_;
  std::vector<QStringList> refusals_;
  double stepSeconds_ = 0.0;  ///< wall time spent stepping
  std::int64_t stepped_ = 0;
  // Worker only.
  std::unique_ptr<runtime::Run> run_;
  std::chrono::steady_clock::time_point clock_;
  std::chrono::steady_clock::time_point published_;
  double owed_ = 0.0;  ///< run seconds owed to the wall clock
  std::thread worker_;
};

}  // namespace somod::modeler
