// Plays actions and commands in the viewport: pick one, drag the slider or press play and
// the part moves through its range. The pose is the viewport's alone; the document is not
// changed (a later behaviour preview drives the same ViewScene pose).
#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "views/view_scene.h"

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;

namespace somod::modeler {

/// Slider and play button over the actions and commands of the scene's document.
class MotionPanel : public QWidget {
  Q_OBJECT
 public:
  /// Plays the actions and commands of scene's document in scene.
  explicit MotionPanel(ViewScene* scene, QWidget* parent = nullptr);

  /// Chooses what to play: an action or command ref; false when it is neither.
  bool choose(ItemRef ref);
  /// Shows the motion at a fraction of its way, 0 to 1.
  void setFraction(double fraction);
  /// Starts or pauses playing.
  void togglePlay();
  /// Back to the actions' initial values.
  void reset();
  /// Seconds the chosen motion lasts at its speeds.
  double duration() const;

 private:
  void fillChoices();
  void apply();
  ItemRef chosen() const;

  ViewScene* scene_;
  QComboBox* choice_;
  QSlider* slider_;
  QPushButton* play_;
  QLabel* label_;
  QTimer timer_;
  QElapsedTimer clock_;
  double fractionAtStart_ = 0.0;
};

}  // namespace somod::modeler
