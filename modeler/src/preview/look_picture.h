// A picture of one look, drawn with QPainter after the paper's Figures 4 and 6 (and the
// runtime's `somod perceive` pictures): both overview retinas (1D strips stretched), the
// candidate regions under the left one with the attended region in orange, and the foveal
// view of the attended region with its mask.
#pragma once

#include <QImage>
#include <QWidget>

#include "somod/runtime/perception.h"

namespace somod::modeler {

/// The look as an image about width pixels wide.
QImage lookPicture(const runtime::Look& look, int width = 640);

/// Grey pixels of a retina image (row 0 at the top), one pixel per retina pixel.
QImage retinaImage(const runtime::RetinaImage& retina);

/// Shows an image scaled to fit, keeping its aspect.
class PictureView : public QWidget {
  Q_OBJECT
 public:
  explicit PictureView(QWidget* parent = nullptr);
  void setImage(QImage image);
  const QImage& image() const { return image_; }
  QSize sizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage image_;
};

}  // namespace somod::modeler
