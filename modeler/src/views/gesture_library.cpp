#include "views/gesture_library.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "commands/change_value.h"
#include "resources.h"

namespace somod::modeler {

namespace {

const char* kSettingsKey = "gestures/libraries";

QString joinedMessages(const formats::Diagnostics& d) {
  QStringList lines;
  for (const formats::Diagnostic& x : d.items())
    lines << QString::fromStdString(formats::formatDiagnostic(x));
  return lines.join('\n');
}

}  // namespace

GestureLibrary::GestureLibrary(QObject* parent) : QObject(parent) {
  files_ << defaultPostureFile() << QSettings().value(kSettingsKey).toStringList();
  files_.removeDuplicates();
  reload();
}

formats::Diagnostics GestureLibrary::reload() {
  library_ = formats::PostureLibrary();
  formats::Diagnostics all;
  for (const QString& f : files_) all.append(library_.load(f.toStdString()));
  emit changed();
  return all;
}

formats::Diagnostics GestureLibrary::addFile(const QString& path) {
  formats::PostureLibrary probe;
  formats::Diagnostics d = probe.load(path.toStdString());
  if (d.hasErrors()) return d;
  files_ << path;
  files_.removeDuplicates();
  QSettings().setValue(kSettingsKey, QStringList(files_.mid(1)));
  reload();
  return d;
}

void GestureLibrary::removeFile(const QString& path) {
  if (files_.indexOf(path) <= 0) return;  // the default library stays
  files_.removeAll(path);
  QSettings().setValue(kSettingsKey, QStringList(files_.mid(1)));
  reload();
}

GestureLibraryPanel::GestureLibraryPanel(GestureLibrary* library, ObjectDocument* document,
                                         QWidget* parent)
    : QWidget(parent), library_(library), document_(document), list_(new QTreeWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  list_->setHeaderLabels({tr("Posture"), tr("Description")});
  list_->setRootIsDecorated(false);
  layout->addWidget(list_);
  auto* buttons = new QHBoxLayout;
  auto* apply = new QPushButton(tr("Use for gesture"), this);
  apply->setToolTip(tr("Give the selected gesture this posture"));
  auto* add = new QPushButton(tr("Add library…"), this);
  add->setToolTip(tr("Add a posture library file (JSON, \"format\": \"somod-postures\")"));
  buttons->addWidget(apply);
  buttons->addWidget(add);
  buttons->addStretch();
  layout->addLayout(buttons);
  connect(apply, &QPushButton::clicked, this, &GestureLibraryPanel::applyToGesture);
  connect(list_, &QTreeWidget::itemDoubleClicked, this, &GestureLibraryPanel::applyToGesture);
  connect(add, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Add posture library"), QString(),
                                     tr("Posture libraries (*.json);;All files (*)"));
    if (path.isEmpty()) return;
    const formats::Diagnostics d = library_->addFile(path);
    if (d.hasErrors())
      QMessageBox::warning(this, tr("Posture library not added"), joinedMessages(d));
  });
  connect(library_, &GestureLibrary::changed, this, &GestureLibraryPanel::fill);
  fill();
}

void GestureLibraryPanel::fill() {
  list_->clear();
  for (const formats::NamedPosture& p : library_->postures().postures())
    new QTreeWidgetItem(list_,
                        {QString::fromStdString(p.name), QString::fromStdString(p.description)});
  list_->resizeColumnToContents(0);
}

void GestureLibraryPanel::applyToGesture() {
  const ItemRef ref = document_->currentItem();
  QTreeWidgetItem* item = list_->currentItem();
  if (item == nullptr || ref.kind != ItemKind::Gesture || !ref.valid()) return;
  const std::string name = item->text(0).toStdString();
  edit<formats::Gesture>(document_, ref.index, "posture", [&](formats::Gesture& g) {
    g.posture.name = name;
    g.posture.joints.clear();
  });
}

}  // namespace somod::modeler
