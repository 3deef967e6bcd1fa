// What the world window shows, without widgets: the document compiled (again, half a second
// after the last edit), and the frame on view — the initial state while editing, the live
// run's latest frame, or a replayed trace's frame. Tests drive it directly; the viewport and
// the panels only listen.
#pragma once

#include <QObject>
#include <QTimer>

#include <cstdint>
#include <memory>

#include "document/world_document.h"
#include "preview/trace_replay.h"
#include "preview/world_runner.h"

namespace somod::modeler {

/// Compile, run and replay of one world document.
class WorldSession : public QObject {
  Q_OBJECT
 public:
  /// What the frame on view comes from.
  enum class Mode { Edit, Live, Replay };

  explicit WorldSession(WorldDocument* document, QObject* parent = nullptr);
  ~WorldSession() override;

  /// Compiles the document now; true when it compiles. Shows its initial state while
  /// editing and starts a live run again from the new world.
  bool compileNow();
  /// True when the document changed since the last compile (one is due shortly).
  bool compilePending() const { return compileTimer_.isActive(); }
  /// The last successful compile (null before one), and what the last compile said.
  const std::shared_ptr<const runtime::Model>& model() const { return model_; }
  const formats::Diagnostics& diagnostics() const { return diagnostics_; }

  /// The seed of runs (0: the world's).
  void setSeed(std::uint64_t seed);
  std::uint64_t seed() const { return seed_; }
  /// The perceiver every agent uses ("": each its own; "oracle", "retina").
  void setPerceiver(const std::string& perceiver);

  /// Starts the live run at tick 0 (leaves a replay); false when the world does not compile.
  bool startRun();
  /// Live run controls; each starts the live run first when there is none.
  void play();
  void pause();
  void togglePlay();
  void step(int ticks = 1);
  /// Runs as fast as it can to the end (600 s of run time at most, as `somod run`).
  void runToEnd();
  /// The live run.
  WorldRunner* runner() const { return runner_.get(); }

  /// Loads a trace of this world and shows its first frame; false with diagnostics.
  bool openTrace(const QString& path, formats::Diagnostics& diagnostics);
  /// The trace replayed (null when none).
  const TraceReplay* replay() const { return replay_.get(); }
  /// Shows frame index of the replay.
  void seek(int index);
  int replayIndex() const { return replayIndex_; }
  /// Leaves the replay for the editing view.
  void closeReplay();

  Mode mode() const { return mode_; }
  /// The frame on view (null when the world never compiled).
  std::shared_ptr<const RunFrame> frame() const;

 signals:
  /// The frame on view changed.
  void frameChanged();
  /// A compile finished (diagnostics() says what it found).
  void compiled(bool ok);
  /// The mode changed.
  void modeChanged(Mode mode);

 private:
  void setMode(Mode mode);

  WorldDocument* document_;
  std::unique_ptr<WorldRunner> runner_;
  std::unique_ptr<TraceReplay> replay_;
  std::shared_ptr<const runtime::Model> model_;
  std::shared_ptr<const RunFrame> editFrame_;
  formats::Diagnostics diagnostics_;
  QTimer compileTimer_;
  std::uint64_t seed_ = 0;
  std::string perceiver_;
  Mode mode_ = Mode::Edit;
  int replayIndex_ = 0;
};

}  // namespace somod::modeler
