// Mouse drags of gizmos: every change during one drag merges into a single undo step.
#pragma once

#include <QString>

#include "document/object_document.h"

namespace somod::modeler {

/// One drag of a gizmo on one item; update() as the mouse moves, each drag is one undo step.
class TransformDrag {
 public:
  /// Starts a drag of the item (a part, position or gesture); what names the handle
  /// ("translation", "rotation", "site") for the undo text.
  TransformDrag(ObjectDocument* document, ItemRef ref, const QString& what);
  /// The item as it was when the drag started.
  const AnyItem& start() const { return start_; }
  /// Sets the item to value (same kind) as part of this drag.
  void update(const AnyItem& value);

 private:
  ObjectDocument* document_;
  ItemRef ref_;
  AnyItem start_;
  QString field_;
};

}  // namespace somod::modeler
