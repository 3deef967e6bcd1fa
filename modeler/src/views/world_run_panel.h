// The run controls of a world: play / pause, single step, reset, run to the end, speed, seed
// and perceiver; the replay of a trace with a timeline scrubber; export of the view and of a
// frame sequence; and the selected agent's inspector below. It drives a WorldSession.
#pragma once

#include <QWidget>

#include "preview/world_session.h"

class QDoubleSpinBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;

namespace somod::modeler {

class AgentInspector;

/// The run panel.
class WorldRunPanel : public QWidget {
  Q_OBJECT
 public:
  WorldRunPanel(WorldSession* session, WorldDocument* document, QWidget* parent = nullptr);
  /// The inspector of the selected agent.
  AgentInspector* inspector() const { return inspector_; }
  /// The timeline of a replay (disabled without one).
  QSlider* timeline() const { return timeline_; }
  /// The status line: mode, tick, time, milliseconds per tick.
  QString statusText() const;
  /// Tells the panel how long the viewport's last frame took (milliseconds).
  void setFrameMilliseconds(double ms);

 signals:
  void openTraceRequested();
  void saveViewRequested();
  void saveFramesRequested();
  void saveVideoRequested();

 private:
  void refresh();

  WorldSession* session_;
  QPushButton* play_;
  QDoubleSpinBox* speed_;
  QSpinBox* seed_;
  QComboBox* perceiver_;
  QLabel* status_;
  QSlider* timeline_;
  QLabel* tick_;
  QPushButton* leave_;
  AgentInspector* inspector_;
  double frameMs_ = 0.0;
};

}  // namespace somod::modeler
