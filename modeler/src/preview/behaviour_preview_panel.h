// The behaviour preview dock: pick a behaviour and a stand-in body, play, pause, step and
// reset; the viewport shows the agent and the object as the run has them, the table the
// instance's variables (their initial values can be changed for the preview, never in the
// document) and the list the run's trace events.
#pragma once

#include <QWidget>

#include "preview/behaviour_preview.h"
#include "views/view_scene.h"

class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QTableWidget;
class QTimer;

namespace somod::modeler {

/// Controls and read-outs of a BehaviourPreview, drawing into a ViewScene.
class BehaviourPreviewPanel : public QWidget {
  Q_OBJECT
 public:
  /// Previews the behaviours of scene's document, drawing into scene (which must outlive it).
  BehaviourPreviewPanel(ViewScene* scene, const formats::PostureLibrary* postures,
                        QWidget* parent = nullptr);
  ~BehaviourPreviewPanel() override;

  /// The preview driven.
  BehaviourPreview* preview() const { return preview_; }
  /// Picks a behaviour by name (as the combo box does); false when there is none.
  bool choose(const QString& behaviour);
  /// The variables table (variable, initial, now).
  QTableWidget* variablesTable() const { return variables_; }
  /// The trace event list.
  QListWidget* logList() const { return log_; }

 private:
  void fillBehaviours();
  void showRun();
  void fillVariables();
  void variableEdited(int row, int column);

  ViewScene* scene_;
  BehaviourPreview* preview_;
  QComboBox* behaviour_;
  QComboBox* body_;
  QComboBox* speed_;
  QPushButton* play_;
  QPushButton* step_;
  QPushButton* reset_;
  QLabel* status_;
  QTableWidget* variables_;
  QListWidget* log_;
  QTimer* stale_;
  bool filling_ = false;
};

}  // namespace somod::modeler
