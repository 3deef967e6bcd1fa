#include "commands/rename_item.h"

#include <QObject>

#include "commands/apply_object.h"
#include "document/references.h"

namespace somod::modeler {

QString renameProblem(const formats::SmartObject& object, ItemRef ref, const std::string& name) {
  if (ref.kind == ItemKind::Description) return {};
  if (!formats::isIdentifier(name))
    return QObject::tr("'%1' is not a name: use letters, digits and _, not starting with a digit")
        .arg(QString::fromStdString(name));
  const int other = indexOfName(object, ref.kind, name);
  if (other >= 0 && other != ref.index)
    return QObject::tr("another %1 is already called '%2'")
        .arg(QString::fromStdString(kindWord(ref.kind)), QString::fromStdString(name));
  return {};
}

bool renameItem(ObjectDocument* document, ItemRef ref, const std::string& name, QString* problem) {
  if (!ref.valid()) return false;
  const formats::SmartObject& object = document->object();
  const QString why = renameProblem(object, ref, name);
  if (problem != nullptr) *problem = why;
  if (!why.isEmpty()) return false;
  const std::string oldName = itemName(object, ref.kind, ref.index);
  if (oldName == name) return true;
  formats::SmartObject after = object;
  renameItemEverywhere(after, ref.kind, oldName, name);
  document->undoStack()->push(new ApplyObjectCommand(
      document, object, after,
      QObject::tr("Rename %1 '%2' to '%3'")
          .arg(kindLabel(ref.kind).toLower(), QString::fromStdString(oldName),
               QString::fromStdString(name))));
  return true;
}

}  // namespace somod::modeler
