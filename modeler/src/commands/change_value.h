// Property edits: one generic command replaces an item with an edited copy. Consecutive
// edits of the same field of the same item merge into one undo step (typing in a spin box,
// dragging a colour), like Tiled's ChangeValue.
#pragma once

#include <QUndoCommand>

#include "document/object_document.h"

namespace somod::modeler {

/// Replaces the item at index with value (same kind); merges with a following edit of the
/// same field key (an empty key never merges).
class ChangeItemCommand : public QUndoCommand {
 public:
  ChangeItemCommand(ObjectDocument* document, int index, AnyItem value, QString field,
                    QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  ObjectDocument* document_;
  int index_;
  AnyItem before_;
  AnyItem after_;
  QString field_;
};

/// Replaces the description; merges like ChangeItemCommand.
class ChangeDescriptionCommand : public QUndoCommand {
 public:
  ChangeDescriptionCommand(ObjectDocument* document, formats::Description value, QString field,
                           QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  ObjectDocument* document_;
  formats::Description before_;
  formats::Description after_;
  QString field_;
};

/// Pushes an edit of one field of an item (or of the description when ref is the
/// description and value holds nothing); does nothing when the value is unchanged.
void changeItem(ObjectDocument* document, ItemRef ref, const AnyItem& value, const QString& field);
/// Pushes an edit of one field of the description.
void changeDescription(ObjectDocument* document, const formats::Description& value,
                       const QString& field);

/// Edits one item through a function on its concrete type: edit<formats::Part>(doc, i,
/// "mass", [](formats::Part& p) { p.mass = 2; }).
template <class T, class F>
void edit(ObjectDocument* document, int index, const QString& field, F&& change) {
  AnyItem item = itemAt(document->object(), kindFor<T>(), index);
  change(std::get<T>(item));
  changeItem(document, ItemRef{kindFor<T>(), index}, item, field);
}

}  // namespace somod::modeler
