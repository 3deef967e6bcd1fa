#include "commands/change_value.h"

#include "commands/command_ids.h"

namespace somod::modeler {

ChangeItemCommand::ChangeItemCommand(ObjectDocument* document, int index, AnyItem value,
                                     QString field, QUndoCommand* parent)
    : QUndoCommand(parent),
      document_(document),
      index_(index),
      before_(itemAt(document->object(), kindOf(value), index)),
      after_(std::move(value)),
      field_(std::move(field)) {
  const QString label = field_.section(QLatin1Char('#'), 0, 0);
  setText(QObject::tr("Change %1 of %2 '%3'")
              .arg(label, kindLabel(kindOf(after_)).toLower(),
                   QString::fromStdString(nameOf(before_))));
}

void ChangeItemCommand::redo() {
  document_->setItem(index_, after_);
}

void ChangeItemCommand::undo() {
  document_->setItem(index_, before_);
}

int ChangeItemCommand::id() const {
  return kChangeItemId;
}

bool ChangeItemCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const ChangeItemCommand*>(other);
  if (field_.isEmpty() || o->field_ != field_ || o->index_ != index_ ||
      kindOf(o->after_) != kindOf(after_))
    return false;
  after_ = o->after_;
  setObsolete(after_ == before_);
  return true;
}

ChangeDescriptionCommand::ChangeDescriptionCommand(ObjectDocument* document,
                                                   formats::Description value, QString field,
                                                   QUndoCommand* parent)
    : QUndoCommand(parent),
      document_(document),
      before_(document->object().description),
      after_(std::move(value)),
      field_(std::move(field)) {
  setText(QObject::tr("Change %1 of the description").arg(field_));
}

void ChangeDescriptionCommand::redo() {
  document_->setDescription(after_);
}

void ChangeDescriptionCommand::undo() {
  document_->setDescription(before_);
}

int ChangeDescriptionCommand::id() const {
  return kChangeDescriptionId;
}

bool ChangeDescriptionCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const ChangeDescriptionCommand*>(other);
  if (field_.isEmpty() || o->field_ != field_) return false;
  after_ = o->after_;
  setObsolete(after_ == before_);
  return true;
}

void changeItem(ObjectDocument* document, ItemRef ref, const AnyItem& value, const QString& field) {
  if (!ref.valid() || ref.index >= itemCount(document->object(), ref.kind)) return;
  if (value == itemAt(document->object(), ref.kind, ref.index)) return;
  document->undoStack()->push(new ChangeItemCommand(document, ref.index, value, field));
}

void changeDescription(ObjectDocument* document, const formats::Description& value,
                       const QString& field) {
  if (value == document->object().description) return;
  document->undoStack()->push(new ChangeDescriptionCommand(document, value, field));
}

}  // namespace somod::modeler
