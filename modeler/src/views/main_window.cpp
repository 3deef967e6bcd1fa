#include "views/main_window.h"

#include <QApplication>
#include <QDockWidget>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QUndoGroup>
#include <QUndoView>

#include "commands/add_remove_item.h"
#include "views/behaviour_editor.h"
#include "views/diagnostics_panel.h"
#include "views/gesture_library.h"
#include "views/motion_panel.h"
#include "views/object_tree_view.h"
#include "views/property_panel.h"
#include "views/viewport.h"

namespace somod::modeler {

namespace {

constexpr int kDefaultAutosaveSeconds = 30;

QDockWidget* makeDock(QMainWindow* window, const QString& title, const QString& name,
                      Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(name);
  window->addDockWidget(area, dock);
  return dock;
}

/// Replaces a dock's widget, deleting the old one now (it may refer to the old document).
void replaceWidget(QDockWidget* dock, QWidget* widget) {
  QWidget* old = dock->widget();
  dock->setWidget(widget);
  delete old;
}

}  // namespace

MainWindow::MainWindow(const WindowOptions& options, QWidget* parent)
    : QMainWindow(parent),
      options_(options),
      gestures_(new GestureLibrary(this)),
      autosave_(new Autosave(options.recoveryDirectory.isEmpty() ? Autosave::defaultDirectory()
                                                                 : options.recoveryDirectory,
                             this)),
      undoGroup_(new QUndoGroup(this)),
      selectionLabel_(new QLabel(this)),
      cursorLabel_(new QLabel(this)),
      countsLabel_(new QLabel(this)) {
  setObjectName("mainWindow");
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  statusBar()->addWidget(selectionLabel_, 1);
  statusBar()->addPermanentWidget(countsLabel_);
  statusBar()->addPermanentWidget(cursorLabel_);
  cursorLabel_->setMinimumWidth(260);
  createDocks();
  createMenus();
  const int seconds = options.autosaveSeconds >= 0
                          ? options.autosaveSeconds
                          : QSettings().value("autosave/seconds", kDefaultAutosaveSeconds).toInt();
  autosave_->setInterval(seconds);
  setDocument(std::make_unique<ObjectDocument>(), {});
  resize(1400, 900);
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
}

MainWindow::~MainWindow() {
  // Panels refer to the document: they go first.
  for (const char* name : {"tree", "properties", "behaviours", "diagnostics", "gestures", "motion",
                           "perception", "preview"})
    if (QDockWidget* d = dock(name)) replaceWidget(d, nullptr);
  delete takeCentralWidget();
  undoGroup_->removeStack(document_->undoStack());
}

QDockWidget* MainWindow::dock(const QString& name) const {
  return findChild<QDockWidget*>(name, Qt::FindDirectChildrenOnly);
}

void MainWindow::createDocks() {
  makeDock(this, tr("Object"), "tree", Qt::LeftDockWidgetArea);
  makeDock(this, tr("Properties"), "properties", Qt::RightDockWidgetArea);
  QDockWidget* history = makeDock(this, tr("History"), "history", Qt::RightDockWidgetArea);
  QDockWidget* library = makeDock(this, tr("Gesture library"), "gestures", Qt::RightDockWidgetArea);
  tabifyDockWidget(history, library);
  QDockWidget* behaviours =
      makeDock(this, tr("Behaviours"), "behaviours", Qt::BottomDockWidgetArea);
  QDockWidget* diagnostics =
      makeDock(this, tr("Diagnostics"), "diagnostics", Qt::BottomDockWidgetArea);
  splitDockWidget(behaviours, diagnostics, Qt::Horizontal);
  QDockWidget* motion = makeDock(this, tr("Motion"), "motion", Qt::BottomDockWidgetArea);
  splitDockWidget(behaviours, motion, Qt::Vertical);
  createPreviewDocks();
  history_ = new QUndoView(undoGroup_);
  history_->setEmptyLabel(tr("<opened>"));
  history->setWidget(history_);
  history->raise();
  resizeDocks({behaviours, diagnostics}, {1, 1}, Qt::Horizontal);
  resizeDocks({behaviours}, {260}, Qt::Vertical);
  resizeDocks({dock("tree")}, {260}, Qt::Horizontal);
  resizeDocks({dock("properties")}, {400}, Qt::Horizontal);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), this, &MainWindow::newDocument, QKeySequence::New);
  file->addAction(tr("&Open…"), this, &MainWindow::openDialog, QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
  fillRecentMenu();
  file->addAction(tr("&Import geometry…"), this, &MainWindow::importDialog,
                  QKeySequence(tr("Ctrl+I")));
  file->addSeparator();
  file->addAction(tr("&Save"), this, &MainWindow::save, QKeySequence::Save);
  file->addAction(tr("Save &as…"), this, &MainWindow::saveAsDialog, QKeySequence::SaveAs);
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

  editMenu_ = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoGroup_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undoGroup_->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence::Redo, QKeySequence(tr("Ctrl+Y"))});
  editMenu_->addAction(undo);
  editMenu_->addAction(redo);
  editMenu_->addSeparator();
  QMenu* add = editMenu_->addMenu(tr("&Add"));
  const std::pair<ItemKind, const char*> adds[] = {
      {ItemKind::Part, "Ctrl+Alt+P"},     {ItemKind::Action, "Ctrl+Alt+A"},
      {ItemKind::Command, "Ctrl+Alt+C"},  {ItemKind::Position, "Ctrl+Alt+O"},
      {ItemKind::Gesture, "Ctrl+Alt+G"},  {ItemKind::Variable, "Ctrl+Alt+V"},
      {ItemKind::Behaviour, "Ctrl+Alt+B"}};
  for (const auto& [kind, keys] : adds) {
    const ItemKind k = kind;
    add->addAction(
        kindLabel(k), this, [this, k] { addNewItem(document(), k); }, QKeySequence(tr(keys)));
  }
  editMenu_->addAction(
      tr("Re&name"), this, [this] { tree_->renameCurrent(); }, QKeySequence(Qt::Key_F2));
  editMenu_->addAction(
      tr("D&uplicate"), this, [this] { duplicateItem(document(), document()->currentItem()); },
      QKeySequence(tr("Ctrl+D")));
  // Text fields take their own Delete key first (ShortcutOverride).
  editMenu_->addAction(
      tr("&Delete"), this, [this] { deleteItem(document()->currentItem()); }, QKeySequence::Delete);
  editMenu_->addSeparator();
  editMenu_->addAction(tr("&Preferences…"), this, &MainWindow::preferences,
                       QKeySequence(tr("Ctrl+,")));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(
      tr("&Frame selection"), this, [this] { viewport_->frameSelection(); }, QKeySequence(tr("F")));
  view->addAction(
      tr("Frame &all"), this, [this] { viewport_->frameAll(); }, QKeySequence(tr("Ctrl+Shift+F")));
  view->addSeparator();
  const std::pair<ItemKind, const char*> shows[] = {{ItemKind::Position, "Ctrl+Shift+1"},
                                                    {ItemKind::Gesture, "Ctrl+Shift+2"},
                                                    {ItemKind::Action, "Ctrl+Shift+3"}};
  for (const auto& [kind, keys] : shows) {
    const ItemKind k = kind;
    QAction* a = view->addAction(tr("Show %1").arg(kindPluralLabel(k).toLower()));
    a->setCheckable(true);
    a->setChecked(true);
    a->setShortcut(QKeySequence(tr(keys)));
    connect(a, &QAction::toggled, this, [this, k](bool on) { scene_->setShown(k, on); });
  }
  view->addSeparator();
  int n = 1;
  for (const char* name : {"tree", "properties", "behaviours", "diagnostics", "history", "gestures",
                           "motion", "preview", "perception"}) {
    QAction* toggle = dock(name)->toggleViewAction();
    toggle->setShortcut(QKeySequence(tr("Alt+%1").arg(n++)));
    view->addAction(toggle);
  }

  QMenu* motion = menuBar()->addMenu(tr("&Motion"));
  motion->addAction(
      tr("&Play / pause"), this, [this] { motion_->togglePlay(); }, QKeySequence(Qt::Key_F5));
  motion->addAction(
      tr("&Reset pose"), this, [this] { motion_->reset(); }, QKeySequence(tr("Shift+F5")));

  createPreviewMenu();

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Keyboard shortcuts"), this, &MainWindow::showShortcuts,
                  QKeySequence::HelpContents);
  help->addAction(
      tr("&About somod-modeler"), this,
      [this] {
        QMessageBox::about(
            this, tr("About somod-modeler"),
            tr("<b>somod-modeler %1</b><p>Smart objects: parts, actions, commands, positions, "
               "gestures, variables and behaviours.</p><p>Viewport: %2</p>")
                .arg(QStringLiteral(SOMOD_VERSION), viewport_->glInfo()));
      },
      QKeySequence(tr("Ctrl+F1")));
}

void MainWindow::setDocument(std::unique_ptr<ObjectDocument> document,
                             const formats::Diagnostics& read) {
  for (const char* name : {"tree", "properties", "behaviours", "diagnostics", "gestures", "motion",
                           "perception", "preview"})
    replaceWidget(dock(name), nullptr);
  delete takeCentralWidget();
  delete scene_;
  if (document_) undoGroup_->removeStack(document_->undoStack());
  autosave_->setDocument(nullptr);
  document_ = std::move(document);
  ObjectDocument* doc = document_.get();
  undoGroup_->addStack(doc->undoStack());
  undoGroup_->setActiveStack(doc->undoStack());

  scene_ = new ViewScene(doc, &gestures_->postures(), this);
  scene_->bounds();  // imports every part's mesh now: import problems show at once
  viewport_ = new Viewport(scene_);
  setCentralWidget(viewport_);
  for (QAction* a : menuBar()->findChildren<QAction*>())
    if (a->isCheckable() && a->text().startsWith(tr("Show ")) && !a->isChecked())
      a->setChecked(true);
  tree_ = new ObjectTreeView(doc);
  dock("tree")->setWidget(tree_);
  properties_ = new PropertyPanel(doc, &gestures_->postures());
  dock("properties")->setWidget(properties_);
  behaviours_ = new BehaviourEditor(doc);
  dock("behaviours")->setWidget(behaviours_);
  diagnostics_ = new DiagnosticsPanel(doc, &gestures_->postures());
  dock("diagnostics")->setWidget(diagnostics_);
  motion_ = new MotionPanel(scene_);
  dock("motion")->setWidget(motion_);
  dock("gestures")->setWidget(new GestureLibraryPanel(gestures_, doc));
  setPreviewPanels();
  connect(gestures_, &GestureLibrary::changed, properties_, &PropertyPanel::rebuild);
  connect(gestures_, &GestureLibrary::changed, diagnostics_, &DiagnosticsPanel::validateNow);

  diagnostics_->setReadDiagnostics(read);
  diagnostics_->setMeshDiagnostics(scene_->meshDiagnostics());
  connect(
      scene_, &ViewScene::meshDiagnosticsChanged, diagnostics_,
      [this] { diagnostics_->setMeshDiagnostics(scene_->meshDiagnostics()); },
      Qt::QueuedConnection);
  connect(diagnostics_, &DiagnosticsPanel::diagnosticActivated, this, &MainWindow::showDiagnostic);
  connect(diagnostics_, &DiagnosticsPanel::countsChanged, this, [this](int errors, int warnings) {
    countsLabel_->setText(tr("%n error(s)", nullptr, errors) + ", " +
                          tr("%n warning(s)", nullptr, warnings));
    countsLabel_->setStyleSheet(errors > 0 ? "color: #b02020;" : QString());
  });
  diagnostics_->validateNow();
  connect(tree_, &ObjectTreeView::deleteRequested, this, &MainWindow::deleteItem);
  connect(doc, &ObjectDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(doc, &ObjectDocument::filePathChanged, this, &MainWindow::updateTitle);
  connect(doc, &ObjectDocument::currentItemChanged, this, &MainWindow::updateStatus);
  connect(doc, &ObjectDocument::changed, this, &MainWindow::updateStatus);
  connect(viewport_, &Viewport::cursorMoved, this, [this](const Eigen::Vector3d& p, bool onObject) {
    cursorLabel_->setText(tr("%1 x %2  y %3  z %4 m")
                              .arg(onObject ? tr("object") : tr("floor"))
                              .arg(p.x(), 0, 'f', 3)
                              .arg(p.y(), 0, 'f', 3)
                              .arg(p.z(), 0, 'f', 3));
  });
  connect(viewport_, &Viewport::cursorLeft, cursorLabel_, &QLabel::clear);
  autosave_->setDocument(doc);
  updateTitle();
  updateStatus();
}

void MainWindow::updateTitle() {
  setWindowTitle(QStringLiteral("%1[*] — somod-modeler").arg(document_->displayName()));
  setWindowModified(document_->isModified());
}

void MainWindow::updateStatus() {
  const ItemRef ref = document_->currentItem();
  const formats::SmartObject& o = document_->object();
  if (!ref.valid()) {
    selectionLabel_->setText(tr("%1: %2 parts, %3 behaviours")
                                 .arg(QString::fromStdString(o.description.name))
                                 .arg(o.parts.size())
                                 .arg(o.behaviours.size()));
    return;
  }
  if (ref.kind == ItemKind::Description) {
    selectionLabel_->setText(
        tr("Description of %1").arg(QString::fromStdString(o.description.name)));
    return;
  }
  const std::string name = itemName(o, ref.kind, ref.index);
  const int uses = int(findReferences(o, ref.kind, name).size());
  selectionLabel_->setText(tr("%1 '%2' — used %n time(s)", nullptr, uses)
                               .arg(kindLabel(ref.kind), QString::fromStdString(name)));
}

void MainWindow::deleteItem(ItemRef ref) {
  if (!ref.valid() || ref.kind == ItemKind::Description) return;
  std::vector<Reference> refs;
  if (removeItem(document(), ref, RemovePolicy::Refuse, &refs)) return;
  QStringList lines;
  for (const Reference& r : refs) lines << QString::fromStdString(r.where);
  const QString name = QString::fromStdString(itemName(document_->object(), ref.kind, ref.index));
  if (!options_.interactive) return;  // refused: nothing would dangle
  QMessageBox box(
      QMessageBox::Warning, tr("Delete %1 '%2'").arg(kindLabel(ref.kind).toLower(), name),
      tr("'%1' is used %n time(s). Deleting it also removes what uses it "
         "(instructions, moves, dependent actions and gestures); undo brings everything back.",
         nullptr, int(refs.size()))
          .arg(name),
      QMessageBox::Cancel, this);
  box.setDetailedText(lines.join('\n'));
  QAbstractButton* fix = box.addButton(tr("Delete with references"), QMessageBox::DestructiveRole);
  box.exec();
  if (box.clickedButton() == fix) removeItem(document(), ref, RemovePolicy::Fix);
}

void MainWindow::showDiagnostic(const formats::Diagnostic& d) {
  int instruction = -1;
  const ItemRef ref = itemOfPointer(d.pointer, &instruction);
  if (ref.valid()) document_->setCurrentItem(ref);
  if (ref.kind == ItemKind::Behaviour && ref.valid()) {
    dock("behaviours")->raise();
    behaviours_->goToLine(behaviours_->lineOf(ref.index, instruction));
    behaviours_->textEdit()->setFocus();
  }
}

void MainWindow::preferences() {
  bool ok = false;
  const int seconds =
      QInputDialog::getInt(this, tr("Preferences"), tr("Autosave every (seconds, 0 = never):"),
                           autosave_->interval(), 0, 3600, 5, &ok);
  if (!ok) return;
  QSettings().setValue("autosave/seconds", seconds);
  autosave_->setInterval(seconds);
}

void MainWindow::showShortcuts() {
  QString text = QStringLiteral("<table>");
  for (QMenu* menu : menuBar()->findChildren<QMenu*>()) {
    for (QAction* a : menu->actions()) {
      if (a->shortcut().isEmpty()) continue;
      text += QStringLiteral("<tr><td>%1</td><td>&nbsp;&nbsp;<b>%2</b></td></tr>")
                  .arg(a->text().remove('&'), a->shortcut().toString(QKeySequence::NativeText));
    }
  }
  text += QStringLiteral(
      "</table><p>Viewport: left drag orbits (or drags a gizmo handle; Ctrl snaps), "
      "middle or Shift+left drag pans, wheel zooms, click picks, F frames the "
      "selection, Esc clears it.</p>");
  QMessageBox::information(this, tr("Keyboard shortcuts"), text);
}

void MainWindow::showError(const QString& title, const QString& text) {
  if (options_.interactive)
    QMessageBox::warning(this, title, text);
  else
    qWarning("%s: %s", qPrintable(title), qPrintable(text));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  autosave_->discard();  // saved or discarded on purpose: nothing to recover
  event->accept();
}

}  // namespace somod::modeler
