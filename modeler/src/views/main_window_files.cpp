// File handling of the main window: new, open, save, recent files, import, drag and drop,
// recovery.
#include <QAction>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>

#include "commands/import_geometry.h"
#include "views/import_dialog.h"
#include "views/main_window.h"
#include "views/world_window.h"

namespace somod::modeler {

namespace {

constexpr int kRecentFiles = 9;

QString describe(const formats::Diagnostics& d, int limit = 12) {
  QStringList lines;
  for (const formats::Diagnostic& x : d.items()) {
    if (int(lines.size()) == limit) {
      lines << QObject::tr("… and %1 more").arg(int(d.size()) - limit);
      break;
    }
    lines << QString::fromStdString(formats::formatDiagnostic(x));
  }
  return lines.join('\n');
}

bool isObjectFile(const QString& path) {
  return path.endsWith(QLatin1String(".smobj"), Qt::CaseInsensitive);
}

}  // namespace

bool MainWindow::maybeSave() {
  if (!document_->isModified() || !options_.interactive) return true;
  const auto answer = QMessageBox::warning(
      this, tr("Unsaved changes"),
      tr("%1 has changes that are not saved. Save them?").arg(document_->displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void MainWindow::newDocument() {
  if (!maybeSave()) return;
  autosave_->discard();
  setDocument(std::make_unique<ObjectDocument>(), {});
}

void MainWindow::openDialog() {
  if (!maybeSave()) return;
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open smart object or world"), QSettings().value("files/lastDir").toString(),
      tr("Smart objects (*.smobj);;Worlds (*.world.json);;All files (*)"));
  if (!path.isEmpty()) openFile(path);
}

bool MainWindow::openFile(const QString& path, formats::Diagnostics* out) {
  formats::Diagnostics diagnostics;
  if (isWorldFile(path)) {
    // A world is a document of its own, in its own window; the object stays open here.
    std::unique_ptr<WorldWindow> world = WorldWindow::open(path, diagnostics, options_.interactive);
    if (out != nullptr) *out = diagnostics;
    if (!world) {
      showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), describe(diagnostics));
      return false;
    }
    world->setAttribute(Qt::WA_DeleteOnClose);
    world.release()->show();
    addRecent(QFileInfo(path).absoluteFilePath());
    return true;
  }
  std::unique_ptr<ObjectDocument> doc = ObjectDocument::load(path, diagnostics);
  if (out != nullptr) *out = diagnostics;
  if (!doc) {
    showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), describe(diagnostics));
    return false;
  }
  autosave_->discard();
  setDocument(std::move(doc), diagnostics);
  addRecent(document_->filePath());
  QSettings().setValue("files/lastDir", QFileInfo(path).absolutePath());
  if (diagnostics.hasErrors())
    statusBar()->showMessage(
        tr("Opened with %n error(s): the broken members were skipped; see Diagnostics", nullptr,
           int(diagnostics.count(formats::Severity::Error))),
        10000);
  return true;
}

bool MainWindow::save() {
  if (document_->filePath().isEmpty()) return saveAsDialog();
  return saveAs(document_->filePath());
}

bool MainWindow::saveAsDialog() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save smart object"),
                                              document_->filePath().isEmpty()
                                                  ? QSettings().value("files/lastDir").toString()
                                                  : document_->filePath(),
                                              tr("Smart objects (*.smobj)"));
  if (path.isEmpty()) return false;
  if (!isObjectFile(path)) path += QStringLiteral(".smobj");
  return saveAs(path);
}

bool MainWindow::saveAs(const QString& path) {
  const QString dir = QFileInfo(path).absolutePath();
  if (document_->filePath().isEmpty() || QFileInfo(document_->filePath()).absolutePath() != dir)
    rebaseMeshPaths(document(), dir);
  const formats::Diagnostics d = document_->save(path);
  if (d.hasErrors()) {
    showError(tr("Not saved"), describe(d));
    return false;
  }
  autosave_->discard();
  addRecent(document_->filePath());
  statusBar()->showMessage(tr("Saved %1").arg(document_->filePath()), 4000);
  return true;
}

void MainWindow::importDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Import geometry"), QSettings().value("files/lastMeshDir").toString(),
      tr("Meshes (*.obj *.stl *.ply *.fbx *.dae *.gltf *.glb *.3ds *.off *.x3d *.blend);;All files "
         "(*)"));
  if (path.isEmpty()) return;
  QSettings().setValue("files/lastMeshDir", QFileInfo(path).absolutePath());
  importGeometry(path);
}

bool MainWindow::importGeometry(const QString& path, const QStringList* nodes) {
  formats::Diagnostics d;
  std::shared_ptr<const runtime::MeshFile> file = runtime::MeshFile::load(path.toStdString(), d);
  if (!file) {
    showError(tr("Cannot import %1").arg(QFileInfo(path).fileName()), describe(d));
    return false;
  }
  QStringList chosen;
  if (nodes != nullptr) {
    chosen = *nodes;
  } else if (options_.interactive) {
    ImportDialog dialog(file, this);
    if (dialog.exec() != QDialog::Accepted) return false;
    chosen = dialog.chosenNodes();
  } else {
    for (const runtime::MeshNode& n : file->nodes()) chosen << QString::fromStdString(n.name);
    if (chosen.isEmpty()) chosen << QString();
  }
  return importMeshParts(document(), path, chosen) > 0;
}

void MainWindow::addRecent(const QString& path) {
  if (path.isEmpty()) return;
  QSettings settings;
  QStringList recent = settings.value("files/recent").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kRecentFiles) recent.removeLast();
  settings.setValue("files/recent", recent);
  fillRecentMenu();
}

void MainWindow::fillRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("files/recent").toStringList();
  int n = 1;
  for (const QString& path : recent) {
    QAction* a = recentMenu_->addAction(
        QStringLiteral("&%1 %2").arg(n).arg(QFileInfo(path).fileName()), this, [this, path] {
          if (maybeSave()) openFile(path);
        });
    a->setToolTip(path);
    a->setShortcut(QKeySequence(tr("Alt+Shift+%1").arg(n++)));
  }
  if (recent.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
  recentMenu_->addSeparator();
  recentMenu_->addAction(
      tr("&Clear list"), this,
      [this] {
        QSettings().remove("files/recent");
        fillRecentMenu();
      },
      QKeySequence(tr("Alt+Shift+0")));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    if (!url.isLocalFile()) continue;
    const QString path = url.toLocalFile();
    if (isObjectFile(path)) {
      if (maybeSave()) openFile(path);
      break;  // one object at a time
    }
    importGeometry(path);
  }
  event->acceptProposedAction();
}

bool MainWindow::offerRecovery() {
  const QString dir = options_.recoveryDirectory.isEmpty() ? Autosave::defaultDirectory()
                                                           : options_.recoveryDirectory;
  const QList<RecoveryEntry> entries = Autosave::pending(dir);
  if (entries.isEmpty()) return false;
  const RecoveryEntry& entry = entries.front();  // the newest
  if (!options_.acceptRecovery) {
    if (!options_.interactive) return false;
    const QString name =
        entry.originalPath.isEmpty() ? tr("an untitled object") : entry.originalPath;
    const auto answer = QMessageBox::question(
        this, tr("Recover unsaved changes?"),
        tr("somod-modeler did not shut down cleanly. Recover the unsaved changes to %1 autosaved "
           "at %2?")
            .arg(name, QLocale().toString(entry.written, QLocale::ShortFormat)),
        QMessageBox::Yes | QMessageBox::Discard | QMessageBox::Ignore, QMessageBox::Yes);
    if (answer == QMessageBox::Discard) {
      for (const RecoveryEntry& e : entries) Autosave::remove(e);
      return false;
    }
    if (answer != QMessageBox::Yes) return false;
  }
  formats::Diagnostics d;
  std::unique_ptr<ObjectDocument> doc = Autosave::recover(entry, d);
  if (!doc) {
    showError(tr("Cannot recover"), describe(d));
    return false;
  }
  setDocument(std::move(doc), d);
  autosave_->saveNow();  // the edits live in this process's recovery file now
  Autosave::remove(entry);
  statusBar()->showMessage(tr("Recovered unsaved changes; save to keep them"), 10000);
  return true;
}

}  // namespace somod::modeler
