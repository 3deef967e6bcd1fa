#include "views/object_tree_view.h"

#include <QContextMenuEvent>
#include <QHeaderView>
#include <QMenu>

#include "commands/add_remove_item.h"
#include "models/object_tree_model.h"

namespace somod::modeler {

ObjectTreeView::ObjectTreeView(ObjectDocument* document, QWidget* parent)
    : QTreeView(parent), document_(document), model_(new ObjectTreeModel(document, this)) {
  setModel(model_);
  header()->hide();
  setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::SelectedClicked);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setUniformRowHeights(true);
  expandAll();
  connect(model_, &QAbstractItemModel::rowsInserted, this,
          [this](const QModelIndex& group) { expand(group); });
  connect(selectionModel(), &QItemSelectionModel::currentChanged, this,
          [this](const QModelIndex& current) {
            if (syncing_) return;
            const ItemRef ref = model_->refAt(current);
            syncing_ = true;
            document_->setCurrentItem(ref.valid() ? ref : ItemRef{});
            syncing_ = false;
          });
  connect(document, &ObjectDocument::currentItemChanged, this, [this](ItemRef ref) {
    if (syncing_) return;
    syncing_ = true;
    const QModelIndex index = ref.valid() ? model_->indexOf(ref) : QModelIndex();
    if (index.isValid()) {
      setCurrentIndex(index);
      scrollTo(index);
    } else {
      clearSelection();
      selectionModel()->setCurrentIndex(QModelIndex(), QItemSelectionModel::NoUpdate);
    }
    syncing_ = false;
  });
}

void ObjectTreeView::renameCurrent() {
  const QModelIndex index = model_->indexOf(document_->currentItem());
  if (index.isValid() && (model_->flags(index) & Qt::ItemIsEditable)) edit(index);
}

void ObjectTreeView::contextMenuEvent(QContextMenuEvent* event) {
  const QModelIndex index = indexAt(event->pos());
  const ItemRef ref = model_->refAt(index);
  QMenu menu(this);
  const ItemKind kind = index.isValid() ? ref.kind : ItemKind::Part;
  if (kind != ItemKind::Description)
    menu.addAction(tr("Add %1").arg(kindLabel(kind).toLower()), this,
                   [this, kind] { addNewItem(document_, kind); });
  const bool item = ref.valid() && ref.kind != ItemKind::Description;
  if (item) {
    menu.addAction(tr("Rename"), this, &ObjectTreeView::renameCurrent);
    menu.addAction(tr("Duplicate"), this, [this, ref] { duplicateItem(document_, ref); });
    menu.addAction(tr("Delete"), this, [this, ref] { emit deleteRequested(ref); });
  }
  if (!menu.isEmpty()) menu.exec(event->globalPos());
}

}  // namespace somod::modeler
