#include "document/object_document.h"

#include <QDir>
#include <QFileInfo>

#include "document/item_lists.h"
#include "somod/formats/io.h"

namespace somod::modeler {

ObjectDocument::ObjectDocument(QObject* parent) : QObject(parent) {
  object_.description.name = "Untitled";
  object_.description.className = "object";
  connect(&undoStack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

std::unique_ptr<ObjectDocument> ObjectDocument::load(const QString& path,
                                                     formats::Diagnostics& diagnostics) {
  formats::ObjectRead read = formats::readObjectFile(path.toStdString());
  diagnostics.append(read.diagnostics);
  if (!read.object) return nullptr;
  auto document = std::make_unique<ObjectDocument>();
  document->object_ = std::move(*read.object);
  document->filePath_ = QFileInfo(path).absoluteFilePath();
  document->object_.source.path = document->filePath_.toStdString();
  return document;
}

QString ObjectDocument::baseDirectory() const {
  return filePath_.isEmpty() ? QDir::currentPath() : QFileInfo(filePath_).absolutePath();
}

QString ObjectDocument::displayName() const {
  return filePath_.isEmpty() ? QStringLiteral("untitled.smobj") : QFileInfo(filePath_).fileName();
}

formats::Diagnostics ObjectDocument::save(const QString& path) {
  formats::Diagnostics diagnostics = formats::saveObject(object_, path.toStdString());
  if (!diagnostics.hasErrors()) {
    setFilePath(QFileInfo(path).absoluteFilePath());
    // The text the file now holds anchors diagnostics' lines.
    formats::ObjectRead reread = formats::readObjectFile(filePath_.toStdString());
    if (reread.object) object_.source = reread.object->source;
    undoStack_.setClean();
  }
  return diagnostics;
}

void ObjectDocument::setFilePath(const QString& path) {
  if (path == filePath_) return;
  filePath_ = path;
  object_.source.path = path.toStdString();
  object_.source.text.reset();
  emit filePathChanged(path);
}

void ObjectDocument::markModified() {
  undoStack_.resetClean();
  emit modifiedChanged(true);
}

void ObjectDocument::insertItem(int index, const AnyItem& item) {
  const ItemKind kind = kindOf(item);
  visitList(object_, kind, [&](auto& list) {
    using T = typename std::decay_t<decltype(list)>::value_type;
    list.insert(list.begin() + index, std::get<T>(item));
  });
  const bool shifted = current_.kind == kind && current_.valid() && current_.index >= index;
  if (shifted) ++current_.index;
  emit itemInserted(kind, index);
  if (shifted) emit currentItemChanged(current_);  // same item, new index
  emit changed();
}

AnyItem ObjectDocument::takeItem(ItemKind kind, int index) {
  emit itemAboutToBeRemoved(kind, index);
  AnyItem taken = itemAt(object_, kind, index);
  visitList(object_, kind, [&](auto& list) { list.erase(list.begin() + index); });
  const bool moved = fixCurrentAfterRemoval(kind, index);
  emit itemRemoved(kind, index);
  // Only now, with the models consistent again, may views react to the selection.
  if (moved) emit currentItemChanged(current_);
  emit changed();
  return taken;
}

void ObjectDocument::setItem(int index, const AnyItem& item) {
  const ItemKind kind = kindOf(item);
  const std::string oldName = itemName(object_, kind, index);
  visitList(object_, kind, [&](auto& list) {
    using T = typename std::decay_t<decltype(list)>::value_type;
    list.at(static_cast<std::size_t>(index)) = std::get<T>(item);
  });
  emit itemChanged(kind, index);
  if (oldName != nameOf(item)) emit itemRenamed(kind, index, QString::fromStdString(oldName));
  emit changed();
}

void ObjectDocument::setDescription(const formats::Description& description) {
  object_.description = description;
  emit descriptionChanged();
  emit changed();
}

void ObjectDocument::setItems(ItemKind kind, const std::vector<AnyItem>& items) {
  visitList(object_, kind, [&](auto& list) {
    using T = typename std::decay_t<decltype(list)>::value_type;
    list.clear();
    for (const AnyItem& item : items) list.push_back(std::get<T>(item));
  });
  const bool deselected = current_.kind == kind && current_.index >= static_cast<int>(items.size());
  if (deselected) current_ = ItemRef{};
  emit itemsReset(kind);
  if (deselected) emit currentItemChanged(current_);
  emit changed();
}

void ObjectDocument::applyObject(const formats::SmartObject& next) {
  if (!(next.description == object_.description)) setDescription(next.description);
  for (ItemKind kind : kAllKinds) {
    if (kind == ItemKind::Description) continue;
    const int count = itemCount(next, kind);
    if (count != itemCount(object_, kind)) {
      std::vector<AnyItem> items;
      for (int i = 0; i < count; ++i) items.push_back(itemAt(next, kind, i));
      setItems(kind, items);
      continue;
    }
    for (int i = 0; i < count; ++i) {
      AnyItem item = itemAt(next, kind, i);
      if (!(item == itemAt(object_, kind, i))) setItem(i, item);
    }
  }
  if (next.extra != object_.extra) {
    object_.extra = next.extra;
    emit changed();
  }
}

void ObjectDocument::setCurrentItem(ItemRef ref) {
  if (ref.valid() && (ref.index >= itemCount(object_, ref.kind))) ref = ItemRef{};
  if (ref == current_) return;
  current_ = ref;
  emit currentItemChanged(ref);
}

bool ObjectDocument::fixCurrentAfterRemoval(ItemKind kind, int index) {
  if (current_.kind != kind || !current_.valid()) return false;
  if (current_.index == index) {
    current_ = ItemRef{};
    return true;
  }
  if (current_.index < index) return false;
  --current_.index;
  return true;
}

}  // namespace somod::modeler
