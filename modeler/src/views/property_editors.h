// Small editors the property panel is built from: a three-component vector, a colour
// button, and spin boxes that show degrees while their value is radians.
#pragma once

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QWidget>

#include <array>

#include "somod/formats/common.h"

namespace somod::modeler {

/// A double spin box with a unit suffix and a scale between shown and stored values
/// (degrees shown, radians stored: scale 180/pi).
class ScaledSpinBox : public QDoubleSpinBox {
  Q_OBJECT
 public:
  /// suffix like " m" or "°"; scale multiplies the stored value to give the shown one.
  ScaledSpinBox(const QString& suffix, double scale, QWidget* parent = nullptr);
  /// The stored value (e.g. radians).
  double storedValue() const { return value() / scale_; }
  /// Shows a stored value without emitting edited().
  void setStoredValue(double stored);

 signals:
  /// The user changed the value (stored units).
  void edited(double stored);

 private:
  double scale_;
};

/// Three spin boxes for x, y, z.
class Vec3Edit : public QWidget {
  Q_OBJECT
 public:
  Vec3Edit(const QString& suffix, double scale, QWidget* parent = nullptr);
  /// The stored vector.
  formats::Vec3 value() const;
  /// Shows a vector without emitting edited().
  void setValue(const formats::Vec3& v);
  /// Sets the shown range and step of every component.
  void setRange(double min, double max, double step, int decimals);

 signals:
  /// The user changed a component.
  void edited(const formats::Vec3& value);

 private:
  std::array<ScaledSpinBox*, 3> boxes_{};
};

/// A button showing a linear RGB colour; clicking it opens a colour dialog.
class ColorButton : public QPushButton {
  Q_OBJECT
 public:
  /// A button showing the default grey.
  explicit ColorButton(QWidget* parent = nullptr);
  /// Shows a colour (linear RGB in [0, 1]) without emitting edited().
  void setColor(const formats::Vec3& rgb);
  formats::Vec3 color() const { return color_; }

 signals:
  /// The user picked a colour.
  void edited(const formats::Vec3& rgb);

 private:
  void pick();
  formats::Vec3 color_ = formats::Vec3(0.7, 0.7, 0.7);
};

/// Degrees per radian.
inline constexpr double kDegrees = 57.29577951308232;

}  // namespace somod::modeler
