// Edits of the behaviours through their textual syntax: every valid text replaces the
// structured behaviours; consecutive edits from the same editor session merge.
#pragma once

#include <QUndoCommand>

#include "document/object_document.h"

namespace somod::modeler {

/// Replaces every behaviour with the list parsed from the editor's text.
class EditBehavioursCommand : public QUndoCommand {
 public:
  /// session identifies one run of typing; edits of one session merge.
  EditBehavioursCommand(ObjectDocument* document, std::vector<formats::Behaviour> behaviours,
                        int session, QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  static void apply(ObjectDocument* document, const std::vector<formats::Behaviour>& list);

  ObjectDocument* document_;
  std::vector<formats::Behaviour> before_;
  std::vector<formats::Behaviour> after_;
  int session_;
};

}  // namespace somod::modeler
