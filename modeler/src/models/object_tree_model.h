// The object tree: one group per feature class, the items of the class below it. Follows the
// document's change signals; renaming in place goes through the rename command.
#pragma once

#include <QAbstractItemModel>

#include <array>

#include "document/object_document.h"

namespace somod::modeler {

/// A two-level model over an ObjectDocument.
class ObjectTreeModel : public QAbstractItemModel {
  Q_OBJECT
 public:
  /// Observes document (which must outlive the model).
  explicit ObjectTreeModel(ObjectDocument* document, QObject* parent = nullptr);

  /// The index of an item, or of its kind's group when ref.index < 0 (or Description).
  QModelIndex indexOf(ItemRef ref) const;
  /// The item at an index; a group gives {kind, -1}, the description group {Description, 0}.
  ItemRef refAt(const QModelIndex& index) const;

  QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

 private:
  void onInserted(ItemKind kind, int index);
  void onAboutToRemove(ItemKind kind, int index);
  void onRemoved(ItemKind kind, int index);
  void onChanged(ItemKind kind, int index);
  void onReset(ItemKind kind);
  void groupChanged(ItemKind kind);
  QString detail(ItemKind kind, int index) const;

  ObjectDocument* document_;
  std::array<int, 8> counts_{};  ///< rows per group as the views know them
};

}  // namespace somod::modeler
