#include "views/property_editors.h"

#include <QColorDialog>
#include <QHBoxLayout>
#include <QSignalBlocker>

#include <algorithm>
#include <cmath>
#include <limits>

namespace somod::modeler {

ScaledSpinBox::ScaledSpinBox(const QString& suffix, double scale, QWidget* parent)
    : QDoubleSpinBox(parent), scale_(scale) {
  setSuffix(suffix);
  setRange(-1e6, 1e6);
  setDecimals(scale == 1.0 ? 4 : 2);
  setSingleStep(scale == 1.0 ? 0.01 : 1.0);
  setKeyboardTracking(false);
  setAccelerated(true);
  connect(this, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          [this](double shown) { emit edited(shown / scale_); });
}

void ScaledSpinBox::setStoredValue(double stored) {
  const QSignalBlocker block(this);
  setValue(std::isfinite(stored) ? stored * scale_ : 0.0);
}

Vec3Edit::Vec3Edit(const QString& suffix, double scale, QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    auto* box = new ScaledSpinBox(suffix, scale, this);
    box->setToolTip(QLatin1String(names[i]));
    box->setMinimumWidth(72);
    box->setButtonSymbols(QAbstractSpinBox::NoButtons);
    connect(box, &ScaledSpinBox::edited, this, [this] { emit edited(value()); });
    layout->addWidget(box);
    boxes_[std::size_t(i)] = box;
  }
}

formats::Vec3 Vec3Edit::value() const {
  return formats::Vec3(boxes_[0]->storedValue(), boxes_[1]->storedValue(),
                       boxes_[2]->storedValue());
}

void Vec3Edit::setValue(const formats::Vec3& v) {
  for (int i = 0; i < 3; ++i) boxes_[std::size_t(i)]->setStoredValue(v[i]);
}

void Vec3Edit::setRange(double min, double max, double step, int decimals) {
  for (ScaledSpinBox* box : boxes_) {
    const QSignalBlocker block(box);
    box->setRange(min, max);
    box->setSingleStep(step);
    box->setDecimals(decimals);
  }
}

ColorButton::ColorButton(QWidget* parent) : QPushButton(parent) {
  setMinimumWidth(80);
  connect(this, &QPushButton::clicked, this, &ColorButton::pick);
  setColor(color_);
}

void ColorButton::setColor(const formats::Vec3& rgb) {
  color_ = rgb;
  const QColor c = QColor::fromRgbF(std::clamp(rgb.x(), 0.0, 1.0), std::clamp(rgb.y(), 0.0, 1.0),
                                    std::clamp(rgb.z(), 0.0, 1.0));
  setText(c.name());
  setStyleSheet(QStringLiteral("background-color: %1; color: %2;")
                    .arg(c.name(), c.lightnessF() > 0.5 ? "black" : "white"));
}

void ColorButton::pick() {
  const QColor start = QColor::fromRgbF(color_.x(), color_.y(), color_.z());
  const QColor c = QColorDialog::getColor(start, this, tr("Part colour"));
  if (!c.isValid()) return;
  setColor(formats::Vec3(c.redF(), c.greenF(), c.blueF()));
  emit edited(color_);
}

}  // namespace somod::modeler
