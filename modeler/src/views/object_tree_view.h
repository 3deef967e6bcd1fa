// The object tree panel: the eight feature classes and their items, selection kept in step
// with the document, a context menu to add, rename, duplicate and delete.
#pragma once

#include <QTreeView>

#include "document/object_document.h"

namespace somod::modeler {

class ObjectTreeModel;

/// A tree view over an ObjectTreeModel.
class ObjectTreeView : public QTreeView {
  Q_OBJECT
 public:
  /// A tree over document, expanded.
  explicit ObjectTreeView(ObjectDocument* document, QWidget* parent = nullptr);
  /// The model behind the view.
  ObjectTreeModel* treeModel() const { return model_; }
  /// Starts editing the name of the current item in place.
  void renameCurrent();

 signals:
  /// The user asked to delete the current item (the main window asks about references).
  void deleteRequested(ItemRef ref);

 protected:
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  ObjectDocument* document_;
  ObjectTreeModel* model_;
  bool syncing_ = false;
};

}  // namespace somod::modeler
