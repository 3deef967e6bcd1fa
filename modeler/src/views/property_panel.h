// The property panel: the form of the current item, rebuilt when the selection changes or
// the item's shape changes, refreshed when its values change.
#pragma once

#include <QScrollArea>

#include "document/object_document.h"
#include "somod/formats/postures.h"

namespace somod::modeler {

class PropertyForm;

/// Shows and edits the document's current item.
class PropertyPanel : public QScrollArea {
  Q_OBJECT
 public:
  /// Follows document's current item; postures (may be null) lists named postures.
  PropertyPanel(ObjectDocument* document, const formats::PostureLibrary* postures,
                QWidget* parent = nullptr);
  /// Builds the form again (after the posture library changed).
  void rebuild();
  /// The form on show (null when nothing is selected).
  PropertyForm* form() const { return form_; }

 private:
  void onChanged(ItemKind kind, int index);

  ObjectDocument* document_;
  const formats::PostureLibrary* postures_;
  PropertyForm* form_ = nullptr;
  std::string shape_;
};

}  // namespace somod::modeler
