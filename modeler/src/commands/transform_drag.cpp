#include "commands/transform_drag.h"

#include "commands/change_value.h"

namespace somod::modeler {

namespace {

int nextDragSerial() {
  static int serial = 0;
  return ++serial;
}

}  // namespace

TransformDrag::TransformDrag(ObjectDocument* document, ItemRef ref, const QString& what)
    : document_(document),
      ref_(ref),
      start_(itemAt(document->object(), ref.kind, ref.index)),
      // The serial after '#' keeps two drags of the same handle apart in the undo stack.
      field_(QStringLiteral("%1#%2").arg(what).arg(nextDragSerial())) {}

void TransformDrag::update(const AnyItem& value) {
  changeItem(document_, ref_, value, field_);
}

}  // namespace somod::modeler
