#include "models/object_tree_model.h"

#include <QColor>
#include <QFileInfo>
#include <QFont>

#include "commands/rename_item.h"
#include "somod/formats/behaviour_text.h"

namespace somod::modeler {

namespace {

constexpr quintptr kGroupId = 0;

int slot(ItemKind kind) {
  return static_cast<int>(kind);
}

int childCount(const formats::SmartObject& object, ItemKind kind) {
  return kind == ItemKind::Description ? 0 : itemCount(object, kind);
}

QColor toColor(const formats::Vec3& c) {
  return QColor::fromRgbF(std::clamp(c.x(), 0.0, 1.0), std::clamp(c.y(), 0.0, 1.0),
                          std::clamp(c.z(), 0.0, 1.0));
}

}  // namespace

ObjectTreeModel::ObjectTreeModel(ObjectDocument* document, QObject* parent)
    : QAbstractItemModel(parent), document_(document) {
  for (ItemKind kind : kAllKinds)
    counts_[std::size_t(slot(kind))] = childCount(document->object(), kind);
  connect(document, &ObjectDocument::itemInserted, this, &ObjectTreeModel::onInserted);
  connect(document, &ObjectDocument::itemAboutToBeRemoved, this, &ObjectTreeModel::onAboutToRemove);
  connect(document, &ObjectDocument::itemRemoved, this, &ObjectTreeModel::onRemoved);
  connect(document, &ObjectDocument::itemChanged, this, &ObjectTreeModel::onChanged);
  connect(document, &ObjectDocument::itemsReset, this, &ObjectTreeModel::onReset);
  connect(document, &ObjectDocument::descriptionChanged, this,
          [this] { groupChanged(ItemKind::Description); });
}

QModelIndex ObjectTreeModel::indexOf(ItemRef ref) const {
  if (ref.kind == ItemKind::Description || ref.index < 0)
    return createIndex(slot(ref.kind), 0, kGroupId);
  if (ref.index >= counts_[std::size_t(slot(ref.kind))]) return {};
  return createIndex(ref.index, 0, quintptr(slot(ref.kind) + 1));
}

ItemRef ObjectTreeModel::refAt(const QModelIndex& index) const {
  if (!index.isValid()) return {};
  if (index.internalId() == kGroupId) {
    const auto kind = static_cast<ItemKind>(index.row());
    return ItemRef{kind, kind == ItemKind::Description ? 0 : -1};
  }
  return ItemRef{static_cast<ItemKind>(index.internalId() - 1), index.row()};
}

QModelIndex ObjectTreeModel::index(int row, int column, const QModelIndex& parent) const {
  if (column != 0 || row < 0) return {};
  if (!parent.isValid())
    return row < int(kAllKinds.size()) ? createIndex(row, 0, kGroupId) : QModelIndex();
  if (parent.internalId() != kGroupId || row >= counts_[std::size_t(parent.row())]) return {};
  return createIndex(row, 0, quintptr(parent.row() + 1));
}

QModelIndex ObjectTreeModel::parent(const QModelIndex& child) const {
  if (!child.isValid() || child.internalId() == kGroupId) return {};
  return createIndex(int(child.internalId() - 1), 0, kGroupId);
}

int ObjectTreeModel::rowCount(const QModelIndex& parent) const {
  if (!parent.isValid()) return int(kAllKinds.size());
  if (parent.internalId() != kGroupId) return 0;
  return counts_[std::size_t(parent.row())];
}

int ObjectTreeModel::columnCount(const QModelIndex&) const {
  return 1;
}

QString ObjectTreeModel::detail(ItemKind kind, int index) const {
  const formats::SmartObject& o = document_->object();
  const auto i = std::size_t(index);
  switch (kind) {
    case ItemKind::Part: {
      const formats::Geometry& g = o.parts[i].geometry;
      if (g.kind == formats::Geometry::Kind::Primitive)
        return QString::fromLatin1(formats::primitiveName(g.primitive));
      const QString file = QFileInfo(QString::fromStdString(g.mesh)).fileName();
      return g.node.empty() ? file
                            : QStringLiteral("%1:%2").arg(file, QString::fromStdString(g.node));
    }
    case ItemKind::Action:
      return QStringLiteral("%1 of %2")
          .arg(o.actions[i].type == formats::ActionType::Rotation ? "rotation" : "translation",
               QString::fromStdString(o.actions[i].part));
    case ItemKind::Gesture:
      return QString::fromStdString(o.gestures[i].posture.name);
    case ItemKind::Variable:
      return QString::fromLatin1(formats::varTypeName(o.variables[i].type));
    case ItemKind::Behaviour:
      return tr("%n step(s)", nullptr, int(o.behaviours[i].instructions.size()));
    default:
      return {};
  }
}

QVariant ObjectTreeModel::data(const QModelIndex& index, int role) const {
  const ItemRef ref = refAt(index);
  const formats::SmartObject& o = document_->object();
  if (index.internalId() == kGroupId) {
    if (role == Qt::DisplayRole) {
      if (ref.kind == ItemKind::Description)
        return tr("Description: %1").arg(QString::fromStdString(o.description.name));
      return QStringLiteral("%1 (%2)").arg(kindPluralLabel(ref.kind)).arg(itemCount(o, ref.kind));
    }
    if (role == Qt::FontRole) {
      QFont font;
      font.setBold(true);
      return font;
    }
    return {};
  }
  if (ref.index >= itemCount(o, ref.kind)) return {};
  const QString name = QString::fromStdString(itemName(o, ref.kind, ref.index));
  switch (role) {
    case Qt::DisplayRole: {
      const QString more = detail(ref.kind, ref.index);
      return more.isEmpty() ? name : QStringLiteral("%1  —  %2").arg(name, more);
    }
    case Qt::EditRole:
      return name;
    case Qt::ToolTipRole:
      if (ref.kind == ItemKind::Behaviour)
        return QString::fromStdString(
            formats::printBehaviour(o.behaviours[std::size_t(ref.index)]));
      return name;
    case Qt::DecorationRole:
      if (ref.kind == ItemKind::Part)
        return toColor(o.parts[std::size_t(ref.index)].material.color);
      return {};
    default:
      return {};
  }
}

bool ObjectTreeModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  const ItemRef ref = refAt(index);
  if (role != Qt::EditRole || !ref.valid() || index.internalId() == kGroupId) return false;
  return renameItem(document_, ref, value.toString().trimmed().toStdString());
}

Qt::ItemFlags ObjectTreeModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  if (index.internalId() != kGroupId) f |= Qt::ItemIsEditable;
  return f;
}

void ObjectTreeModel::onInserted(ItemKind kind, int index) {
  const QModelIndex group = indexOf(ItemRef{kind, -1});
  beginInsertRows(group, index, index);
  ++counts_[std::size_t(slot(kind))];
  endInsertRows();
  groupChanged(kind);
}

void ObjectTreeModel::onAboutToRemove(ItemKind kind, int index) {
  beginRemoveRows(indexOf(ItemRef{kind, -1}), index, index);
}

void ObjectTreeModel::onRemoved(ItemKind kind, int) {
  --counts_[std::size_t(slot(kind))];
  endRemoveRows();
  groupChanged(kind);
}

void ObjectTreeModel::onChanged(ItemKind kind, int index) {
  const QModelIndex i = indexOf(ItemRef{kind, index});
  emit dataChanged(i, i);
}

void ObjectTreeModel::onReset(ItemKind kind) {
  const QModelIndex group = indexOf(ItemRef{kind, -1});
  int& count = counts_[std::size_t(slot(kind))];
  if (count > 0) {
    beginRemoveRows(group, 0, count - 1);
    count = 0;
    endRemoveRows();
  }
  const int now = childCount(document_->object(), kind);
  if (now > 0) {
    beginInsertRows(group, 0, now - 1);
    count = now;
    endInsertRows();
  }
  groupChanged(kind);
}

void ObjectTreeModel::groupChanged(ItemKind kind) {
  const QModelIndex group = indexOf(ItemRef{kind, -1});
  emit dataChanged(group, group);
}

}  // namespace somod::modeler
