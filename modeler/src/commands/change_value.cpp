#include "commands/change_value.h"

namespace somod::modeler {

void changeItem(ObjectDocument* document, ItemRef ref, const AnyItem& value, const QString& field) {
  if (!ref.valid() || ref.index >= itemCount(document->object(), ref.kind)) return;
  const AnyItem before = itemAt(document->object(), ref.kind, ref.index);
  if (value == before) return;
  const QString text =
      QObject::tr("Change %1 of %2 '%3'")
          .arg(field.section(QLatin1Char('#'), 0, 0), kindLabel(ref.kind).toLower(),
               QString::fromStdString(nameOf(before)));
  document->undoStack()->push(
      new ChangeValueCommand<AnyItem>(document, ref.index, value, field, text));
}

void changeDescription(ObjectDocument* document, const formats::Description& value,
                       const QString& field) {
  if (value == document->object().description) return;
  const QString text = QObject::tr("Change %1 of the description").arg(field);
  document->undoStack()->push(
      new ChangeValueCommand<formats::Description>(document, 0, value, field, text));
}

}  // namespace somod::modeler
