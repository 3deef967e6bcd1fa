// The world's contents: object instances and agents in a tree, with buttons to place another
// object, add an agent and remove the selected item; the selection is the document's.
#pragma once

#include <QWidget>

#include "document/world_document.h"

class QTreeWidget;
class QTreeWidgetItem;

namespace somod::modeler {

/// The tree of a world's instances and agents.
class WorldTree : public QWidget {
  Q_OBJECT
 public:
  explicit WorldTree(WorldDocument* document, QWidget* parent = nullptr);
  /// The tree widget.
  QTreeWidget* tree() const { return tree_; }
  /// Rows under "Objects" and "Agents".
  int rowCount(WorldItem::Kind kind) const;

 signals:
  /// The user asked to place another object (the window asks which file).
  void addObjectRequested();
  /// The user asked to add an agent with this body preset.
  void addAgentRequested(const QString& preset);

 private:
  void rebuild();
  void select(WorldItem item);

  WorldDocument* document_;
  QTreeWidget* tree_;
  QTreeWidgetItem* objects_ = nullptr;
  QTreeWidgetItem* agents_ = nullptr;
  bool updating_ = false;
};

}  // namespace somod::modeler
