// Property edits: one generic command replaces an item (or the description) with an
// edited copy. Consecutive edits of the same field of the same item merge into one undo
// step (typing in a spin box, dragging a gizmo), like Tiled's ChangeValue.
#pragma once

#include <QUndoCommand>

#include <type_traits>

#include "commands/command_ids.h"
#include "document/object_document.h"

namespace somod::modeler {

namespace detail {

inline AnyItem currentValue(const ObjectDocument* d, int index, const AnyItem& like) {
  return itemAt(d->object(), kindOf(like), index);
}
inline formats::Description currentValue(const ObjectDocument* d, int,
                                         const formats::Description&) {
  return d->object().description;
}
inline void applyValue(ObjectDocument* d, int index, const AnyItem& v) {
  d->setItem(index, v);
}
inline void applyValue(ObjectDocument* d, int, const formats::Description& v) {
  d->setDescription(v);
}
inline bool sameItem(const AnyItem& a, const AnyItem& b) {
  return kindOf(a) == kindOf(b);
}
inline bool sameItem(const formats::Description&, const formats::Description&) {
  return true;
}

}  // namespace detail

/// Replaces the value at index (an AnyItem of a list, or the description) and merges with
/// a following edit of the same field key of the same item (an empty key never merges).
template <class Value>
class ChangeValueCommand : public QUndoCommand {
 public:
  ChangeValueCommand(ObjectDocument* document, int index, Value value, QString field,
                     const QString& text, QUndoCommand* parent = nullptr)
      : QUndoCommand(text, parent),
        document_(document),
        index_(index),
        before_(detail::currentValue(document, index, value)),
        after_(std::move(value)),
        field_(std::move(field)) {}
  void redo() override { detail::applyValue(document_, index_, after_); }
  void undo() override { detail::applyValue(document_, index_, before_); }
  int id() const override {
    return std::is_same_v<Value, AnyItem> ? kChangeItemId : kChangeDescriptionId;
  }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const ChangeValueCommand*>(other);
    if (field_.isEmpty() || o->field_ != field_ || o->index_ != index_ ||
        !detail::sameItem(o->after_, after_))
      return false;
    after_ = o->after_;
    setObsolete(after_ == before_);
    return true;
  }

 private:
  ObjectDocument* document_;
  int index_;
  Value before_;
  Value after_;
  QString field_;
};

/// Pushes an edit of one field of an item; does nothing when the value is unchanged. A
/// field key like "translation#3" merges only with edits of the same key; the part before
/// '#' names the field in the undo history.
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
