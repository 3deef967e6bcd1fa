// The perception preview without a window: the runtime's retina perception of the edited
// object from a viewpoint the user places (distance, azimuth, elevation around the object's
// centre) or through the behaviour preview's stand-in agent's eyes, with what a trained
// classifier predicts for the attended region.
#pragma once

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

#include "document/object_document.h"
#include "preview/preview_world.h"
#include "somod/runtime/perceivers.h"

namespace somod::modeler {

class BehaviourPreview;

/// Where the eyes are, around the object's centre (its bounds at rest).
struct Viewpoint {
  double distance = 1.2;    ///< metres from the centre to the point between the eyes
  double azimuth = -1.571;  ///< radians about z from +x (-pi/2: in front, on the -y side)
  double elevation = 0.35;  ///< radians above the horizontal
};

/// One look of the retina perception at the document's object.
class PerceptionPreview : public QObject {
  Q_OBJECT
 public:
  /// Looks at document's object; postures (may be null) for gestures.
  PerceptionPreview(ObjectDocument* document, const formats::PostureLibrary* postures,
                    QObject* parent = nullptr);
  ~PerceptionPreview() override;

  /// Loads a trained model (classifier.h); false, with problems() saying why, when it
  /// cannot be used. The retinas are the model's.
  bool loadModel(const QString& path);
  /// The model file in use ("" before one is loaded).
  const QString& modelPath() const { return modelPath_; }
  /// The trained model in use, or null.
  const runtime::PerceptionModel* classifier() const { return classifier_.get(); }
  /// The shipped model for a retina kind ("1d", "2d").
  static QString defaultModel(const QString& retina = QStringLiteral("1d"));

  /// Places the eyes; takes effect at the next refresh().
  void setViewpoint(const Viewpoint& viewpoint);
  const Viewpoint& viewpoint() const { return viewpoint_; }
  /// Looks through the eyes of the behaviour preview's stand-in agent (null: the viewpoint).
  void setAgentSource(const BehaviourPreview* source);
  const BehaviourPreview* agentSource() const { return source_; }
  /// Marks the object as changed: the next refresh() compiles it again.
  void invalidate() { model_.reset(); }

  /// Senses once as things are now; false when it cannot (problems()).
  bool refresh();
  /// The last look, or null.
  const runtime::RetinaPerceiver::Glance* glance() const { return glance_ ? &*glance_ : nullptr; }
  /// The classifier's best class for the attended region whatever its confidence ("" when
  /// nothing was attended), and that confidence in [0, 1].
  const QString& bestClass() const { return bestClass_; }
  double bestConfidence() const { return bestConfidence_; }
  /// "cone 97% (whole object)", "unknown (best: box 41%)", "nothing in view", ….
  QString predictionText() const;
  /// The eyes of the last look (world = object frame), for the viewport.
  const runtime::EyePoses& eyes() const { return eyes_; }
  /// Why the last refresh or load failed.
  const formats::Diagnostics& problems() const { return problems_; }

 signals:
  /// A new look is ready (or it failed: see problems()).
  void updated();

 private:
  bool compile();
  void placeEyes(runtime::State& state) const;

  ObjectDocument* document_;
  const formats::PostureLibrary* postures_;
  QString modelPath_;
  std::shared_ptr<const runtime::PerceptionModel> classifier_;
  std::shared_ptr<const runtime::Model> model_;
  std::unique_ptr<runtime::RetinaPerceiver> perceiver_;
  std::string modelBody_;
  Viewpoint viewpoint_;
  const BehaviourPreview* source_ = nullptr;
  std::optional<runtime::RetinaPerceiver::Glance> glance_;
  runtime::EyePoses eyes_;
  QString bestClass_;
  double bestConfidence_ = 0.0;
  formats::Diagnostics problems_;
};

}  // namespace somod::modeler
