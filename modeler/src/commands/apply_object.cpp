#include "commands/apply_object.h"

namespace somod::modeler {

ApplyObjectCommand::ApplyObjectCommand(ObjectDocument* document, formats::SmartObject before,
                                       formats::SmartObject after, const QString& text,
                                       QUndoCommand* parent)
    : QUndoCommand(text, parent),
      document_(document),
      before_(std::move(before)),
      after_(std::move(after)) {}

void ApplyObjectCommand::redo() {
  document_->applyObject(after_);
}

void ApplyObjectCommand::undo() {
  document_->applyObject(before_);
}

}  // namespace somod::modeler
