#include "views/property_form.h"

#include <QFont>

namespace somod::modeler {

PropertyForm::PropertyForm(ObjectDocument* document, ItemRef ref, QWidget* parent)
    : QWidget(parent), document_(document), ref_(ref), layout_(new QFormLayout(this)) {
  layout_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  layout_->setLabelAlignment(Qt::AlignRight);
}

void PropertyForm::refresh() {
  if (ref_.kind != ItemKind::Description && ref_.index >= itemCount(document_->object(), ref_.kind))
    return;
  for (const auto& r : refreshers_) r();
}

void PropertyForm::addSection(const QString& title) {
  auto* label = new QLabel(title, this);
  QFont font = label->font();
  font.setBold(true);
  label->setFont(font);
  label->setContentsMargins(0, 8, 0, 0);
  layout_->addRow(label);
}

void PropertyForm::addRow(const QString& label, QWidget* widget, std::function<void()> refresh) {
  layout_->addRow(label, widget);
  refresh();
  refreshers_.push_back(std::move(refresh));
}

QStringList PropertyForm::names(ItemKind kind, bool withNone) const {
  QStringList out;
  if (withNone) out << QString();
  const formats::SmartObject& o = document_->object();
  for (int i = 0; i < itemCount(o, kind); ++i) out << QString::fromStdString(itemName(o, kind, i));
  return out;
}

QString joinList(const std::vector<std::string>& list) {
  QStringList out;
  for (const std::string& s : list) out << QString::fromStdString(s);
  return out.join(QStringLiteral(", "));
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  for (const QString& s : QString::fromStdString(text).split(QLatin1Char(','))) {
    const QString t = s.trimmed();
    if (!t.isEmpty()) out.push_back(t.toStdString());
  }
  return out;
}

}  // namespace somod::modeler
