#include "views/property_panel.h"

#include <QLabel>

#include "views/property_forms.h"

namespace somod::modeler {

PropertyPanel::PropertyPanel(ObjectDocument* document, const formats::PostureLibrary* postures,
                             QWidget* parent)
    : QScrollArea(parent), document_(document), postures_(postures) {
  setWidgetResizable(true);
  setMinimumWidth(320);
  connect(document, &ObjectDocument::currentItemChanged, this, &PropertyPanel::rebuild);
  connect(document, &ObjectDocument::itemChanged, this, &PropertyPanel::onChanged);
  connect(document, &ObjectDocument::itemsReset, this, &PropertyPanel::rebuild);
  connect(document, &ObjectDocument::itemInserted, this, [this] {
    if (form_) form_->refresh();  // reference choices list the new item
  });
  connect(document, &ObjectDocument::itemRemoved, this, [this] {
    if (form_) form_->refresh();
  });
  connect(document, &ObjectDocument::descriptionChanged, this,
          [this] { onChanged(ItemKind::Description, 0); });
  rebuild();
}

void PropertyPanel::rebuild() {
  const ItemRef ref = document_->currentItem();
  form_ = nullptr;
  // The old form may be running the handler that caused this rebuild: delete it later.
  if (QWidget* old = takeWidget()) old->deleteLater();
  if (!ref.valid()) {
    auto* hint = new QLabel(tr("Select an item in the object tree or the viewport to edit it."));
    hint->setWordWrap(true);
    hint->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    hint->setMargin(12);
    setWidget(hint);
    return;
  }
  form_ = new PropertyForm(document_, ref);
  buildForm(*form_, postures_);
  shape_ = formShape(document_->object(), ref);
  setWidget(form_);
}

void PropertyPanel::onChanged(ItemKind kind, int index) {
  const ItemRef ref = document_->currentItem();
  if (!form_ || ref.kind != kind || (kind != ItemKind::Description && ref.index != index)) {
    if (form_) form_->refresh();
    return;
  }
  if (formShape(document_->object(), ref) != shape_)
    rebuild();
  else
    form_->refresh();
}

}  // namespace somod::modeler
