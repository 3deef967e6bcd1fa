#include "commands/add_remove_item.h"

#include "commands/apply_object.h"

namespace somod::modeler {

namespace {

QString quotedName(const std::string& name) {
  return QStringLiteral("'%1'").arg(QString::fromStdString(name));
}

}  // namespace

AddItemCommand::AddItemCommand(ObjectDocument* document, AnyItem item, int index,
                               QUndoCommand* parent)
    : QUndoCommand(parent), document_(document), item_(std::move(item)), index_(index) {
  if (index_ < 0) index_ = itemCount(document->object(), kindOf(item_));
  setText(
      QObject::tr("Add %1 %2").arg(kindLabel(kindOf(item_)).toLower(), quotedName(nameOf(item_))));
}

void AddItemCommand::redo() {
  document_->insertItem(index_, item_);
}

void AddItemCommand::undo() {
  document_->takeItem(kindOf(item_), index_);
}

RemoveItemCommand::RemoveItemCommand(ObjectDocument* document, ItemKind kind, int index,
                                     QUndoCommand* parent)
    : QUndoCommand(parent),
      document_(document),
      kind_(kind),
      index_(index),
      item_(itemAt(document->object(), kind, index)) {
  setText(QObject::tr("Delete %1 %2").arg(kindLabel(kind).toLower(), quotedName(nameOf(item_))));
}

void RemoveItemCommand::redo() {
  document_->takeItem(kind_, index_);
}

void RemoveItemCommand::undo() {
  document_->insertItem(index_, item_);
}

int addNewItem(ObjectDocument* document, ItemKind kind) {
  if (kind == ItemKind::Description) return -1;
  const std::string name = uniqueName(document->object(), kind, kindWord(kind));
  auto* command = new AddItemCommand(document, defaultItem(kind, name));
  const int index = command->index();
  document->undoStack()->push(command);
  document->setCurrentItem(ItemRef{kind, index});
  return index;
}

int duplicateItem(ObjectDocument* document, ItemRef ref) {
  if (!ref.valid() || ref.kind == ItemKind::Description) return -1;
  AnyItem copy = itemAt(document->object(), ref.kind, ref.index);
  nameOf(copy) = uniqueName(document->object(), ref.kind, nameOf(copy) + "_copy");
  auto* command = new AddItemCommand(document, copy, ref.index + 1);
  command->setText(QObject::tr("Duplicate %1 %2")
                       .arg(kindLabel(ref.kind).toLower(),
                            quotedName(itemName(document->object(), ref.kind, ref.index))));
  document->undoStack()->push(command);
  document->setCurrentItem(ItemRef{ref.kind, ref.index + 1});
  return ref.index + 1;
}

bool removeItem(ObjectDocument* document, ItemRef ref, RemovePolicy policy,
                std::vector<Reference>* references) {
  if (!ref.valid() || ref.kind == ItemKind::Description) return false;
  const formats::SmartObject& object = document->object();
  const std::string name = itemName(object, ref.kind, ref.index);
  std::vector<Reference> found = findReferences(object, ref.kind, name);
  if (references != nullptr) *references = found;
  if (found.empty()) {
    document->undoStack()->push(new RemoveItemCommand(document, ref.kind, ref.index));
    return true;
  }
  if (policy == RemovePolicy::Refuse) return false;
  formats::SmartObject after = object;
  removeItemAndReferences(after, ref.kind, name);
  document->undoStack()->push(new ApplyObjectCommand(
      document, object, after,
      QObject::tr("Delete %1 %2 and %n reference(s)", nullptr, int(found.size()))
          .arg(kindLabel(ref.kind).toLower(), quotedName(name))));
  return true;
}

}  // namespace somod::modeler
