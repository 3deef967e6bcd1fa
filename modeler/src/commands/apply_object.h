// An edit that changes several items at once (a rename with its references, a deletion that
// fixes what would dangle): it holds the object before and after and lets the document emit
// the finest signals for the difference.
#pragma once

#include <QUndoCommand>

#include "document/object_document.h"

namespace somod::modeler {

/// Turns the document's object from before into after, and back on undo.
class ApplyObjectCommand : public QUndoCommand {
 public:
  /// The document must currently hold before.
  ApplyObjectCommand(ObjectDocument* document, formats::SmartObject before,
                     formats::SmartObject after, const QString& text,
                     QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  ObjectDocument* document_;
  formats::SmartObject before_;
  formats::SmartObject after_;
};

}  // namespace somod::modeler
