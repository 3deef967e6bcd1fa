// The document of one smart object: the definition, its file, its dirty state and its undo
// stack. The object changes only through the methods here, each of which emits a typed
// signal; undo commands call them, widgets only listen (Tiled's MapDocument pattern).
#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "document/item_kind.h"
#include "somod/formats/diagnostics.h"
#include "somod/formats/object.h"

namespace somod::modeler {

/// One open smart object.
class ObjectDocument : public QObject {
  Q_OBJECT
 public:
  /// An empty, untitled object.
  explicit ObjectDocument(QObject* parent = nullptr);

  /// Reads a file; null and diagnostics when it cannot be opened at all. Diagnostics of a
  /// file that opens with errors are returned too (the broken members are skipped).
  static std::unique_ptr<ObjectDocument> load(const QString& path,
                                              formats::Diagnostics& diagnostics);

  /// The definition as it is now.
  const formats::SmartObject& object() const { return object_; }
  /// The file it was read from or saved to; empty when untitled.
  const QString& filePath() const { return filePath_; }
  /// The directory relative mesh paths are resolved against (the file's, else the cwd).
  QString baseDirectory() const;
  /// "door.smobj", or "untitled.smobj".
  QString displayName() const;
  /// True when there are changes since the last save (or load).
  bool isModified() const { return !undoStack_.isClean(); }
  /// The undo stack every edit of this document goes through.
  QUndoStack* undoStack() { return &undoStack_; }

  /// Saves atomically to path (formats::saveObject); on success the document is clean and
  /// named after path.
  formats::Diagnostics save(const QString& path);
  /// Names the document after a file without saving (used by recovery).
  void setFilePath(const QString& path);
  /// Marks the current state as unsaved although nothing changed (a recovered document).
  void markModified();

  // --- modifications; called by undo commands only ---

  /// Inserts an item of its kind at index.
  void insertItem(int index, const AnyItem& item);
  /// Removes the item of kind at index and returns it.
  AnyItem takeItem(ItemKind kind, int index);
  /// Replaces the item at index with a value of the same kind.
  void setItem(int index, const AnyItem& item);
  /// Replaces the description.
  void setDescription(const formats::Description& description);
  /// Replaces the whole list of a kind.
  void setItems(ItemKind kind, const std::vector<AnyItem>& items);
  /// Makes the object equal to next, emitting the finest signals that describe the change.
  void applyObject(const formats::SmartObject& next);

  // --- selection (not part of the object, not undoable) ---

  /// The item shown in the property panel and highlighted in the views.
  ItemRef currentItem() const { return current_; }
  /// Selects an item (or nothing with an invalid ref).
  void setCurrentItem(ItemRef ref);

 signals:
  /// An item was inserted at index.
  void itemInserted(ItemKind kind, int index);
  /// An item is about to be removed.
  void itemAboutToBeRemoved(ItemKind kind, int index);
  /// An item was removed from index.
  void itemRemoved(ItemKind kind, int index);
  /// An item's content changed (its name may have changed too).
  void itemChanged(ItemKind kind, int index);
  /// An item's name changed from oldName.
  void itemRenamed(ItemKind kind, int index, const QString& oldName);
  /// The whole list of a kind was replaced.
  void itemsReset(ItemKind kind);
  /// The description changed.
  void descriptionChanged();
  /// Any change at all (after the specific signal), for debounced consumers.
  void changed();
  /// The selection changed.
  void currentItemChanged(ItemRef ref);
  /// The file path changed (save as, recovery).
  void filePathChanged(const QString& path);
  /// The modified state changed.
  void modifiedChanged(bool modified);

 private:
  /// Keeps the selection on the same item; true when its index changed or it went.
  bool fixCurrentAfterRemoval(ItemKind kind, int index);

  formats::SmartObject object_;
  QString filePath_;
  QUndoStack undoStack_;
  ItemRef current_;
};

}  // namespace somod::modeler
