#include "views/diagnostics_panel.h"

#include <QHeaderView>

#include <algorithm>

#include "somod/formats/validator.h"

namespace somod::modeler {

DiagnosticsPanel::DiagnosticsPanel(ObjectDocument* document,
                                   const formats::PostureLibrary* postures, QWidget* parent)
    : QTreeWidget(parent), document_(document), postures_(postures) {
  setColumnCount(3);
  setHeaderLabels({tr("Severity"), tr("Item"), tr("Message")});
  setRootIsDecorated(false);
  setAlternatingRowColors(true);
  header()->setStretchLastSection(true);
  setColumnWidth(0, 64);
  setColumnWidth(1, 170);
  setWordWrap(true);
  timer_.setSingleShot(true);
  timer_.setInterval(400);
  connect(&timer_, &QTimer::timeout, this, &DiagnosticsPanel::validateNow);
  connect(document, &ObjectDocument::changed, &timer_, QOverload<>::of(&QTimer::start));
  connect(document, &ObjectDocument::modifiedChanged, this, [this](bool modified) {
    if (!modified) read_ = {};  // saved: what the reader said no longer applies
  });
  connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item, int) {
    const int row = indexOfTopLevelItem(item);
    if (row >= 0 && row < int(shown_.size())) emit diagnosticActivated(shown_[std::size_t(row)]);
  });
  validateNow();
}

void DiagnosticsPanel::setReadDiagnostics(const formats::Diagnostics& read) {
  read_ = read;
  validateNow();
}

void DiagnosticsPanel::setMeshDiagnostics(const formats::Diagnostics& mesh) {
  mesh_ = mesh;
  validateNow();
}

void DiagnosticsPanel::validateNow() {
  timer_.stop();
  formats::ValidateOptions options;
  options.postures = postures_;
  const formats::Diagnostics checked = formats::validateObject(document_->object(), options);
  formats::Diagnostics all = read_;
  for (const formats::Diagnostic& m : mesh_.items()) {
    // A missing file is the validator's to report; import only adds what it alone knows.
    const bool known = std::any_of(
        checked.items().begin(), checked.items().end(), [&](const formats::Diagnostic& c) {
          return !m.pointer.empty() && c.pointer.rfind(m.pointer, 0) == 0;
        });
    if (!known) all.add(m);
  }
  all.append(checked);
  shown_ = all.items();
  clear();
  int errors = 0, warnings = 0;
  const formats::SmartObject& o = document_->object();
  for (const formats::Diagnostic& d : shown_) {
    int instruction = -1;
    const ItemRef ref = itemOfPointer(d.pointer, &instruction);
    QString where = QString::fromStdString(d.pointer);
    if (ref.valid() && ref.index < itemCount(o, ref.kind)) {
      where = QStringLiteral("%1 %2").arg(kindLabel(ref.kind).toLower(),
                                          QString::fromStdString(itemName(o, ref.kind, ref.index)));
      if (instruction >= 0) where += tr(", step %1").arg(instruction + 1);
    } else if (d.pointer.empty() && d.line > 0) {
      where = tr("line %1").arg(d.line);
    }
    QString message = QString::fromStdString(d.message);
    if (!d.suggestion.empty())
      message += QStringLiteral(" (%1)").arg(QString::fromStdString(d.suggestion));
    auto* item = new QTreeWidgetItem(
        this, {QString::fromLatin1(formats::severityName(d.severity)), where, message});
    item->setToolTip(2, QString::fromStdString(formats::formatDiagnostic(d)));
    const QColor color = d.severity == formats::Severity::Error     ? QColor(0xb0, 0x20, 0x20)
                         : d.severity == formats::Severity::Warning ? QColor(0xa0, 0x70, 0x00)
                                                                    : QColor(0x40, 0x40, 0x40);
    item->setForeground(0, color);
    errors += d.severity == formats::Severity::Error;
    warnings += d.severity == formats::Severity::Warning;
  }
  emit countsChanged(errors, warnings);
}

}  // namespace somod::modeler
