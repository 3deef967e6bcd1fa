// Adding, duplicating and removing items of every kind.
#pragma once

#include <QUndoCommand>

#include "document/object_document.h"
#include "document/references.h"

namespace somod::modeler {

/// Inserts one item; undo removes it.
class AddItemCommand : public QUndoCommand {
 public:
  /// Inserts item at index (-1: at the end).
  AddItemCommand(ObjectDocument* document, AnyItem item, int index = -1,
                 QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;
  /// Where the item was inserted.
  int index() const { return index_; }

 private:
  ObjectDocument* document_;
  AnyItem item_;
  int index_;
};

/// Removes one item; undo puts it back at its index.
class RemoveItemCommand : public QUndoCommand {
 public:
  /// Removes the item of kind at index.
  RemoveItemCommand(ObjectDocument* document, ItemKind kind, int index,
                    QUndoCommand* parent = nullptr);
  void redo() override;
  void undo() override;

 private:
  ObjectDocument* document_;
  ItemKind kind_;
  int index_;
  AnyItem item_;
};

/// Adds a new default item of the kind with a unique name, selects it; returns its index.
int addNewItem(ObjectDocument* document, ItemKind kind);
/// Adds a copy of the item with a unique name after it, selects it; returns its index.
int duplicateItem(ObjectDocument* document, ItemRef ref);

/// What removing an item would do to the references to it.
enum class RemovePolicy {
  Refuse,  ///< remove only when nothing refers to the item
  Fix,     ///< remove it and what refers to it (references.h explains what goes)
};

/// Removes an item. With Refuse, returns false and fills references when something refers
/// to it; with Fix, removes the references as one undo step. Never leaves a dangling name.
bool removeItem(ObjectDocument* document, ItemRef ref, RemovePolicy policy,
                std::vector<Reference>* references = nullptr);

}  // namespace somod::modeler
