// The perception preview dock: place a viewpoint around the object (distance, azimuth,
// elevation) or look through the stand-in agent's eyes, and see both retinas as the
// runtime's perception renders them, the regions, the attended one, its foveal view and
// what the loaded classifier predicts. The viewport shows where the eyes are.
#pragma once

#include <QWidget>

#include "preview/perception_preview.h"
#include "views/view_scene.h"

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace somod::modeler {

class PictureView;

/// Controls and picture of a PerceptionPreview, drawing the eyes into a ViewScene.
class PerceptionPanel : public QWidget {
  Q_OBJECT
 public:
  /// Looks at scene's document (scene must outlive the panel); agents (may be null) is the
  /// behaviour preview whose stand-in's eyes can be used.
  PerceptionPanel(ViewScene* scene, const formats::PostureLibrary* postures,
                  const BehaviourPreview* agents, QWidget* parent = nullptr);
  ~PerceptionPanel() override;

  /// The preview driven.
  PerceptionPreview* preview() const { return preview_; }
  /// Moves the sliders (and the eyes) to a viewpoint; looks again now.
  void setViewpoint(const Viewpoint& viewpoint);
  /// Looks through the stand-in's eyes (true) or from the viewpoint; looks again now.
  void setUseAgentEyes(bool eyes);
  /// Loads a model file and looks again; false when it cannot be used.
  bool loadModel(const QString& path);
  /// The picture shown.
  const QImage& picture() const;
  /// The prediction line shown.
  QString predictionText() const;
  /// What the model line's tooltip says: the model file, its feature extractor (manifest:
  /// description, parameters, values) and every extractor the runtime registers.
  QString modelDetails() const;

 protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

 private:
  void lookNow();
  void showLook();
  void chooseModel();
  Viewpoint sliderViewpoint() const;

  ViewScene* scene_;
  PerceptionPreview* preview_;
  const BehaviourPreview* agents_;
  QComboBox* source_;
  QSlider* distance_;
  QSlider* azimuth_;
  QSlider* elevation_;
  QLabel* viewLabel_;
  QPushButton* load_;
  QLabel* modelLabel_;
  /// The model (and its file) the model line describes: rewritten only when it changes.
  const runtime::PerceptionModel* described_ = nullptr;
  QString describedPath_;
  QLabel* prediction_;
  PictureView* picture_;
  QTimer* later_;
  bool stale_ = true;  ///< something changed while the panel was hidden
};

}  // namespace somod::modeler
