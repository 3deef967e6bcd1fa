// A form of bound fields over one item: each field reads its value from the document and,
// when the user edits it, pushes a ChangeItem command with an edited copy of the item.
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QWidget>

#include <functional>
#include <vector>

#include "commands/change_value.h"
#include "commands/rename_item.h"
#include "views/property_editors.h"

namespace somod::modeler {

/// The fields of one item, kept in step with the document.
class PropertyForm : public QWidget {
  Q_OBJECT
 public:
  /// An empty form for the item ref of document.
  PropertyForm(ObjectDocument* document, ItemRef ref, QWidget* parent = nullptr);

  /// The document and the item the form edits.
  ObjectDocument* document() const { return document_; }
  ItemRef ref() const { return ref_; }
  /// Re-reads every field from the document.
  void refresh();
  /// Adds a bold section title.
  void addSection(const QString& title);
  /// Adds a row with any widget; refresh is called whenever the document changes.
  void addRow(const QString& label, QWidget* widget, std::function<void()> refresh);

  /// The item as the document holds it now (T: an item type or formats::Description).
  template <class T>
  T current() const {
    if constexpr (std::is_same_v<T, formats::Description>)
      return document_->object().description;
    else
      return std::get<T>(itemAt(document_->object(), kindFor<T>(), ref_.index));
  }
  /// Pushes an edit of one field (merging with the previous edit of that field).
  template <class T, class Set>
  void commit(const QString& field, Set&& set) {
    T value = current<T>();
    set(value);
    if constexpr (std::is_same_v<T, formats::Description>)
      changeDescription(document_, value, field);
    else
      changeItem(document_, ref_, AnyItem(value), field);
  }

  /// A line of text.
  template <class T>
  QLineEdit* addText(const QString& label, const QString& field,
                     std::function<std::string(const T&)> get,
                     std::function<void(T&, const std::string&)> set) {
    auto* edit = new QLineEdit(this);
    connect(edit, &QLineEdit::editingFinished, this, [=] {
      const std::string text = edit->text().toStdString();
      if (text != get(current<T>())) commit<T>(field, [&](T& v) { set(v, text); });
    });
    addRow(label, edit, [=] {
      if (!edit->hasFocus()) edit->setText(QString::fromStdString(get(current<T>())));
    });
    return edit;
  }

  /// A number with a unit; scale converts stored to shown (kDegrees for angles).
  template <class T>
  ScaledSpinBox* addNumber(const QString& label, const QString& field, const QString& suffix,
                           double scale, double min, double max,
                           std::function<double(const T&)> get,
                           std::function<void(T&, double)> set) {
    auto* box = new ScaledSpinBox(suffix, scale, this);
    box->setRange(min * scale, max * scale);
    connect(box, &ScaledSpinBox::edited, this,
            [=](double v) { commit<T>(field, [&](T& item) { set(item, v); }); });
    addRow(label, box, [=] { box->setStoredValue(get(current<T>())); });
    return box;
  }

  /// A whole number.
  template <class T>
  QSpinBox* addInteger(const QString& label, const QString& field, int min, int max,
                       std::function<int(const T&)> get, std::function<void(T&, int)> set) {
    auto* box = new QSpinBox(this);
    box->setRange(min, max);
    box->setKeyboardTracking(false);
    connect(box, QOverload<int>::of(&QSpinBox::valueChanged), this,
            [=](int v) { commit<T>(field, [&](T& item) { set(item, v); }); });
    addRow(label, box, [=] {
      const QSignalBlocker block(box);
      box->setValue(get(current<T>()));
    });
    return box;
  }

  /// A vector; scale as for addNumber.
  template <class T>
  Vec3Edit* addVector(const QString& label, const QString& field, const QString& suffix,
                      double scale, std::function<formats::Vec3(const T&)> get,
                      std::function<void(T&, const formats::Vec3&)> set) {
    auto* edit = new Vec3Edit(suffix, scale, this);
    connect(edit, &Vec3Edit::edited, this,
            [=](const formats::Vec3& v) { commit<T>(field, [&](T& item) { set(item, v); }); });
    addRow(label, edit, [=] { edit->setValue(get(current<T>())); });
    return edit;
  }

  /// A choice among fixed texts (an editable combo when editable: references by name).
  template <class T>
  QComboBox* addChoice(const QString& label, const QString& field,
                       std::function<QStringList()> options,
                       std::function<std::string(const T&)> get,
                       std::function<void(T&, const std::string&)> set) {
    auto* combo = new QComboBox(this);
    connect(combo, QOverload<int>::of(&QComboBox::activated), this, [=](int i) {
      const std::string text = combo->itemData(i).toString().toStdString();
      if (text != get(current<T>())) commit<T>(field, [&](T& item) { set(item, text); });
    });
    addRow(label, combo, [=] {
      const QSignalBlocker block(combo);
      combo->clear();
      const QString now = QString::fromStdString(get(current<T>()));
      bool found = false;
      for (const QString& o : options()) {
        combo->addItem(o.isEmpty() ? tr("(none)") : o, o);
        found = found || o == now;
      }
      if (!found) combo->addItem(tr("%1 (missing)").arg(now), now);
      combo->setCurrentIndex(combo->findData(now));
    });
    return combo;
  }

  /// A check box.
  template <class T>
  QCheckBox* addFlag(const QString& label, const QString& field, std::function<bool(const T&)> get,
                     std::function<void(T&, bool)> set) {
    auto* box = new QCheckBox(this);
    connect(box, &QCheckBox::clicked, this,
            [=](bool on) { commit<T>(field, [&](T& item) { set(item, on); }); });
    addRow(label, box, [=] {
      const QSignalBlocker block(box);
      box->setChecked(get(current<T>()));
    });
    return box;
  }

  /// The name row; renaming goes through the rename command so references follow, and a
  /// name that cannot be used turns the field red with the reason as its tool tip.
  template <class T>
  void addName() {
    auto* edit = new QLineEdit(this);
    connect(edit, &QLineEdit::editingFinished, this, [this, edit] {
      QString problem;
      const std::string name = edit->text().trimmed().toStdString();
      if (name != current<T>().name && !renameItem(document_, ref_, name, &problem)) {
        edit->setStyleSheet(QStringLiteral("background: #f4c7c3;"));
        edit->setToolTip(problem);
      }
    });
    addRow(tr("Name"), edit, [this, edit] {
      edit->setStyleSheet(QString());
      edit->setToolTip(tr("Renaming updates every reference to this item"));
      if (!edit->hasFocus()) edit->setText(QString::fromStdString(current<T>().name));
    });
  }

  /// Names of the items of a kind, for reference choices; with none, "" comes first.
  QStringList names(ItemKind kind, bool withNone) const;

 private:
  ObjectDocument* document_;
  ItemRef ref_;
  QFormLayout* layout_;
  std::vector<std::function<void()>> refreshers_;
};

/// Comma-separated text of a list of strings, and back.
QString joinList(const std::vector<std::string>& list);
/// The non-empty, trimmed entries of a comma-separated text.
std::vector<std::string> splitList(const std::string& text);

}  // namespace somod::modeler
