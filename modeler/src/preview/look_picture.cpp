#include "preview/look_picture.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace somod::modeler {

namespace {

constexpr int kMargin = 10;
constexpr int kText = 16;
constexpr int kStripHeight = 36;  ///< pixels a 1D strip is stretched to
const QColor kRegion(60, 120, 220);
const QColor kFocus(255, 140, 0);

}  // namespace

QImage retinaImage(const runtime::RetinaImage& r) {
  QImage img(std::max(r.width, 1), std::max(r.height, 1), QImage::Format_RGB32);
  img.fill(Qt::black);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const int g = std::clamp(int(std::lround(255.0f * r.at(x, y))), 0, 255);
      img.setPixel(x, y, qRgb(g, g, g));
    }
  return img;
}

QImage lookPicture(const runtime::Look& look, int width) {
  const bool strips = look.left.height <= 1;
  const int inner = width - 2 * kMargin;
  // Retinas: strips one above the other across the width; images side by side.
  const int retinaW = strips ? inner : (inner - kMargin) / 2;
  const int retinaH =
      strips ? kStripHeight
             : int(std::lround(retinaW * double(look.left.height) / std::max(look.left.width, 1)));
  const runtime::Observation* obs = look.observation ? &*look.observation : nullptr;
  // A model that reads the strips (no saccade) has no foveal view: the strips are all it saw.
  const bool fovea = obs != nullptr && obs->fovea.saccade && obs->fovea.patch.width > 0;
  const int foveaH = fovea ? std::min(180, inner / 3) : 0;
  const int foveaW = fovea ? int(std::lround(foveaH * double(obs->fovea.patch.width) /
                                             std::max(obs->fovea.patch.height, 1)))
                           : 0;
  const int retinasH = strips ? 2 * (kText + retinaH) + 12 : kText + retinaH + 8;
  const int height = kMargin + retinasH + (fovea ? kText + foveaH : kText) + kMargin;
  QImage out(width, height, QImage::Format_RGB32);
  out.fill(QColor(248, 248, 248));
  QPainter p(&out);
  p.setRenderHint(QPainter::Antialiasing, false);
  QFont font = p.font();
  font.setPixelSize(12);
  p.setFont(font);
  auto caption = [&](int x, int y, const QString& text) {
    p.setPen(QColor(40, 40, 40));
    p.drawText(QPoint(x, y - 4), text);
  };
  const QRect left(kMargin, kMargin + kText, retinaW, retinaH);
  const QRect right = strips ? QRect(kMargin, left.bottom() + 12 + kText, retinaW, retinaH)
                             : QRect(left.right() + kMargin, left.top(), retinaW, retinaH);
  caption(left.left(), left.top(),
          QObject::tr("left retina, %1 region(s)").arg(look.regions.size()));
  caption(right.left(), right.top(), QObject::tr("right retina"));
  p.drawImage(left, retinaImage(look.left));
  p.drawImage(right, retinaImage(look.right));
  p.setPen(QColor(120, 120, 120));
  p.drawRect(left.adjusted(-1, -1, 0, 0));
  p.drawRect(right.adjusted(-1, -1, 0, 0));
  // Regions of the left retina; the attended one thicker and orange.
  const double sx = double(retinaW) / std::max(look.left.width, 1);
  const double sy = double(retinaH) / std::max(look.left.height, 1);
  for (int i = 0; i < int(look.regions.size()); ++i) {
    const runtime::Region& r = look.regions[std::size_t(i)];
    const bool focus = i == look.focus;
    p.setPen(QPen(focus ? kFocus : kRegion, focus ? 3 : 1.5));
    const QRectF box(left.left() + r.x0 * sx, left.top() + (strips ? 0 : r.y0 * sy),
                     (r.x1 - r.x0) * sx, strips ? retinaH : (r.y1 - r.y0) * sy);
    p.drawRect(box.adjusted(1, 1, -1, -1));
  }
  const int y = kMargin + retinasH + kText;
  if (!fovea) {
    caption(kMargin, y,
            obs != nullptr ? QObject::tr("the attended region read from the strips, no saccade")
                           : QObject::tr("no region in focus"));
    return out;
  }
  const runtime::Foveal& f = obs->fovea;
  caption(kMargin, y,
          QObject::tr("foveal view of the attended region (%1 x %2, %3 mm per column)")
              .arg(f.patch.width)
              .arg(f.patch.height)
              .arg(1000.0 * f.metresPerColumn, 0, 'f', 1));
  const QRect fr(kMargin, y, foveaW, foveaH);
  p.drawImage(fr, retinaImage(f.patch));
  const double fx = double(foveaW) / f.patch.width, fy = double(foveaH) / f.patch.height;
  p.setPen(QPen(kFocus, 1));
  for (int row = 0; row < f.patch.height; ++row)
    for (int col = 0; col < f.patch.width; ++col)
      if (f.mask[std::size_t(row * f.patch.width + col)]) {
        // The mask's outline: edges where a masked pixel meets an unmasked one.
        auto masked = [&](int c, int r) {
          return c >= 0 && r >= 0 && c < f.patch.width && r < f.patch.height &&
                 f.mask[std::size_t(r * f.patch.width + c)] != 0;
        };
        const QPointF a(fr.left() + col * fx, fr.top() + row * fy);
        if (!masked(col, row - 1)) p.drawLine(a, a + QPointF(fx, 0));
        if (!masked(col, row + 1)) p.drawLine(a + QPointF(0, fy), a + QPointF(fx, fy));
        if (!masked(col - 1, row)) p.drawLine(a, a + QPointF(0, fy));
        if (!masked(col + 1, row)) p.drawLine(a + QPointF(fx, 0), a + QPointF(fx, fy));
      }
  p.setPen(QColor(120, 120, 120));
  p.drawRect(fr.adjusted(-1, -1, 0, 0));
  return out;
}

PictureView::PictureView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 90);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void PictureView::setImage(QImage image) {
  image_ = std::move(image);
  update();
}

QSize PictureView::sizeHint() const {
  return image_.isNull() ? QSize(480, 240) : image_.size();
}

void PictureView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  if (image_.isNull()) return;
  const QSize s = image_.size().scaled(size(), Qt::KeepAspectRatio);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(QRect(QPoint((width() - s.width()) / 2, 0), s), image_);
}

}  // namespace somod::modeler
