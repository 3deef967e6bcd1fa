// The behaviour preview without a window: a stand-in agent runs one of the edited object's
// behaviours in an in-memory world (preview_world.h), tick by tick, with the runtime's
// oracle perceiver. Play, pause, step and reset; the panel and the viewport only listen.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QStringList>
#include <QTimer>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "document/object_document.h"
#include "preview/preview_world.h"
#include "somod/runtime/run.h"

namespace somod::modeler {

/// A run of one behaviour of a document's object.
class BehaviourPreview : public QObject {
  Q_OBJECT
 public:
  /// How far the run is.
  enum class Status {
    Unavailable,  ///< no behaviour chosen, or the object does not compile (problems())
    Ready,        ///< reset, not stepped yet
    Running,      ///< stepped at least once, not ended
    Completed,    ///< the behaviour completed
    Failed,       ///< it failed, was refused or the agent could not find the object
  };

  /// Previews the behaviours of document's object; postures (may be null) for gestures.
  BehaviourPreview(ObjectDocument* document, const formats::PostureLibrary* postures,
                   QObject* parent = nullptr);
  ~BehaviourPreview() override;

  /// The behaviour played (by name); starts a fresh run.
  void setBehaviour(const std::string& name);
  const std::string& behaviour() const { return options_.behaviour; }
  /// The stand-in's body preset; starts a fresh run.
  void setBody(const std::string& preset);
  const std::string& body() const { return options_.body; }
  /// Initial variable values of the previewed instance (the document is not changed);
  /// starts a fresh run.
  void setVariableOverrides(std::vector<std::pair<std::string, formats::Value>> values);

  /// Compiles the object as it is now and starts again at tick 0; false when it cannot.
  bool reset();
  /// Advances ticks ticks (stops early when the run ends).
  void step(int ticks = 1);
  /// Steps until the run ends or maxSeconds of run time have passed; whether it ended.
  bool runToEnd(double maxSeconds = 120.0);
  /// Plays in real time times speed(), or pauses.
  void play();
  void pause();
  void togglePlay();
  bool isPlaying() const { return timer_.isActive(); }
  /// Run seconds per wall-clock second.
  void setSpeed(double speed);
  double speed() const { return speed_; }

  Status status() const { return status_; }
  /// "completed", "failed: why", "walking to front", … for the panel.
  QString statusText() const;
  /// The run, or null when unavailable.
  const runtime::Run* run() const { return run_.get(); }
  /// Why the preview is unavailable (compile problems), if it is.
  const formats::Diagnostics& problems() const { return problems_; }
  /// Every trace event of this run so far, one line each ("1.24 s  kind: message").
  const QStringList& log() const { return log_; }

 signals:
  /// The run changed (a new run, or ticks were stepped).
  void updated();
  /// Lines were added to the log.
  void logged(const QStringList& lines);
  /// Playing started or stopped.
  void playingChanged(bool playing);

 private:
  void advance();
  void collect();

  ObjectDocument* document_;
  PreviewWorldOptions options_;
  std::unique_ptr<runtime::Run> run_;
  formats::Diagnostics problems_;
  Status status_ = Status::Unavailable;
  QString failure_;
  QStringList log_;
  QTimer timer_;
  QElapsedTimer clock_;
  double owed_ = 0.0;  ///< run seconds owed to the wall clock while playing
  double speed_ = 1.0;
};

}  // namespace somod::modeler
