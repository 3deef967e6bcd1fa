#include "commands/edit_behaviours.h"

#include "commands/command_ids.h"

namespace somod::modeler {

EditBehavioursCommand::EditBehavioursCommand(ObjectDocument* document,
                                             std::vector<formats::Behaviour> behaviours,
                                             int session, QUndoCommand* parent)
    : QUndoCommand(QObject::tr("Edit behaviours"), parent),
      document_(document),
      before_(document->object().behaviours),
      after_(std::move(behaviours)),
      session_(session) {}

void EditBehavioursCommand::apply(ObjectDocument* document,
                                  const std::vector<formats::Behaviour>& list) {
  formats::SmartObject next = document->object();
  next.behaviours = list;
  document->applyObject(next);
}

void EditBehavioursCommand::redo() {
  apply(document_, after_);
}

void EditBehavioursCommand::undo() {
  apply(document_, before_);
}

int EditBehavioursCommand::id() const {
  return kEditBehavioursId;
}

bool EditBehavioursCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const EditBehavioursCommand*>(other);
  if (o->session_ != session_) return false;
  after_ = o->after_;
  setObsolete(after_ == before_);
  return true;
}

}  // namespace somod::modeler
