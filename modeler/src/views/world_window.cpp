#include "views/world_window.h"

#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QUndoView>

#include <algorithm>

#include "commands/world_edits.h"
#include "preview/world_compile.h"
#include "views/mission_editor.h"
#include "views/world_properties.h"
#include "views/world_run_panel.h"
#include "views/world_tree.h"
#include "views/world_viewport.h"

namespace somod::modeler {

namespace {

QDockWidget* addDock(QMainWindow* window, const QString& title, const QString& name,
                     Qt::DockWidgetArea area, QWidget* widget) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(name);
  dock->setWidget(widget);
  window->addDockWidget(area, dock);
  return dock;
}

}  // namespace

WorldWindow::WorldWindow(std::unique_ptr<WorldDocument> document, bool interactive, QWidget* parent)
    : QMainWindow(parent),
      document_(std::move(document)),
      interactive_(interactive),
      session_(new WorldSession(document_.get(), this)),
      viewport_(new WorldViewport(document_.get())),
      tree_(new WorldTree(document_.get())),
      properties_(new WorldProperties(document_.get())),
      mission_(new MissionEditor(document_.get())),
      run_(new WorldRunPanel(session_, document_.get())),
      diagnostics_(new QListWidget) {
  setObjectName("worldWindow");
  setAttribute(Qt::WA_DeleteOnClose, false);
  setCentralWidget(viewport_);
  QDockWidget* world = addDock(this, tr("World"), "world", Qt::LeftDockWidgetArea, tree_);
  addDock(this, tr("Properties"), "properties", Qt::LeftDockWidgetArea, properties_);
  QDockWidget* mission =
      addDock(this, tr("Mission"), "mission", Qt::BottomDockWidgetArea, mission_);
  QDockWidget* diagnostics =
      addDock(this, tr("Diagnostics"), "diagnostics", Qt::BottomDockWidgetArea, diagnostics_);
  splitDockWidget(mission, diagnostics, Qt::Horizontal);
  auto* history = new QUndoView(document_->undoStack());
  history->setEmptyLabel(tr("<opened>"));
  QDockWidget* historyDock =
      addDock(this, tr("History"), "history", Qt::LeftDockWidgetArea, history);
  tabifyDockWidget(dock("properties"), historyDock);
  dock("properties")->raise();
  addDock(this, tr("Run"), "run", Qt::RightDockWidgetArea, run_);
  resizeDocks({world}, {300}, Qt::Horizontal);
  resizeDocks({dock("run")}, {420}, Qt::Horizontal);
  resizeDocks({mission}, {200}, Qt::Vertical);
  createMenus();

  connect(session_, &WorldSession::frameChanged, this, [this] {
    viewport_->setFrame(session_->frame());
    run_->setFrameMilliseconds(viewport_->lastFrameMilliseconds());
  });
  connect(session_, &WorldSession::compiled, this, [this] {
    showDiagnostics();
    if (session_->model()) {
      QStringList behaviours;
      for (const runtime::ObjectModel& o : session_->model()->objects)
        for (const runtime::BehaviourModel& b : o.behaviours)
          behaviours << QString::fromStdString(b.name);
      mission_->setWorldNames(worldClasses(*session_->model()), behaviours);
    }
  });
  // Gizmo drags: the frame shows the document before one starts; the world is compiled as
  // soon as one ends (the viewport previews the dragged item until then).
  connect(viewport_, &WorldViewport::dragStarted, this, [this] {
    if (session_->compilePending()) session_->compileNow();
  });
  connect(viewport_, &WorldViewport::dragFinished, session_, &WorldSession::compileNow);
  connect(session_, &WorldSession::modeChanged, this, [this](WorldSession::Mode mode) {
    viewport_->setEditable(mode == WorldSession::Mode::Edit);
  });
  connect(tree_, &WorldTree::addObjectRequested, this, &WorldWindow::placeObjectDialog);
  connect(tree_, &WorldTree::addAgentRequested, this, [this](const QString& preset) {
    addAgent(document_.get(), preset.toStdString(), Eigen::Vector3d::Zero());
  });
  connect(run_, &WorldRunPanel::openTraceRequested, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Replay a trace"), document_->baseDirectory(),
                                     tr("Traces (*.jsonl);;All files (*)"));
    if (!path.isEmpty()) openTrace(path);
  });
  connect(run_, &WorldRunPanel::saveViewRequested, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save the view"), "view.png", tr("PNG (*.png)"));
    QString why;
    if (!path.isEmpty() && !saveView(path, &why)) showError(tr("Save the view"), why);
  });
  connect(run_, &WorldRunPanel::saveVideoRequested, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save a video of the run"), "run.avi", tr("Motion JPEG (*.avi);;MPEG-4 (*.mp4)"));
    QString why;
    if (!path.isEmpty() && saveVideo(path, 25.0, &why) < 0) showError(tr("Save video"), why);
  });
  connect(run_, &WorldRunPanel::saveFramesRequested, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Save frames into"));
    QString why;
    if (!dir.isEmpty() && saveFrames(dir, 0.5, &why) < 0) showError(tr("Save frames"), why);
  });
  connect(document_.get(), &WorldDocument::currentItemChanged, this, [this](WorldItem item) {
    session_->runner()->setWatchedAgent(item.kind == WorldItem::Kind::Agent ? item.index : -1);
  });
  connect(document_.get(), &WorldDocument::modifiedChanged, this, &WorldWindow::updateTitle);
  connect(document_.get(), &WorldDocument::filePathChanged, this, &WorldWindow::updateTitle);
  resize(1500, 950);
  session_->compileNow();
  updateTitle();
}

WorldWindow::~WorldWindow() {
  // The panels and the session refer to the document, which goes with the members: they go
  // first.
  for (QDockWidget* d : findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly))
    delete d->widget();
  delete takeCentralWidget();
  delete session_;
}

std::unique_ptr<WorldWindow> WorldWindow::open(const QString& path,
                                               formats::Diagnostics& diagnostics,
                                               bool interactive) {
  std::unique_ptr<WorldDocument> document = WorldDocument::load(path, diagnostics);
  if (!document) return nullptr;
  auto window = std::make_unique<WorldWindow>(std::move(document), interactive);
  window->read_ = diagnostics;
  window->showDiagnostics();
  return window;
}

QDockWidget* WorldWindow::dock(const QString& name) const {
  return findChild<QDockWidget*>(name, Qt::FindDirectChildrenOnly);
}

void WorldWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Save"), this, &WorldWindow::save, QKeySequence::Save);
  file->addAction(
      tr("Save &as…"), this,
      [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Save world"), document_->filePath(), tr("Worlds (*.world.json)"));
        if (!path.isEmpty()) saveAs(path);
      },
      QKeySequence::SaveAs);
  file->addSeparator();
  file->addAction(tr("Replay &trace…"), run_, &WorldRunPanel::openTraceRequested,
                  QKeySequence(tr("Ctrl+T")));
  file->addAction(tr("Export &view…"), run_, &WorldRunPanel::saveViewRequested,
                  QKeySequence(tr("Ctrl+E")));
  file->addAction(tr("Export &frames…"), run_, &WorldRunPanel::saveFramesRequested,
                  QKeySequence(tr("Ctrl+Shift+E")));
  file->addAction(tr("Export &video…"), run_, &WorldRunPanel::saveVideoRequested,
                  QKeySequence(tr("Ctrl+Shift+V")));
  file->addSeparator();
  file->addAction(tr("&Close"), this, &QWidget::close, QKeySequence::Close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence::Redo, QKeySequence(tr("Ctrl+Y"))});
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("&Place object…"), this, &WorldWindow::placeObjectDialog,
                  QKeySequence(tr("Ctrl+Alt+O")));
  edit->addAction(
      tr("Add &agent"), this,
      [this] { addAgent(document_.get(), "humanoid", Eigen::Vector3d::Zero()); },
      QKeySequence(tr("Ctrl+Alt+A")));
  edit->addAction(
      tr("&Remove"), this, [this] { removeWorldItem(document_.get(), document_->currentItem()); },
      QKeySequence::Delete);

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addAction(tr("&Play / pause"), session_, &WorldSession::togglePlay,
                 QKeySequence(Qt::Key_F6));
  run->addAction(
      tr("&Step one tick"), session_, [this] { session_->step(1); }, QKeySequence(Qt::Key_F7));
  run->addAction(tr("&Reset"), session_, &WorldSession::startRun, QKeySequence(tr("Shift+F6")));
  run->addAction(tr("Run to the &end"), session_, &WorldSession::runToEnd,
                 QKeySequence(Qt::Key_F8));
  run->addAction(tr("&Frame the world"), viewport_, &WorldViewport::frameAll,
                 QKeySequence(tr("Ctrl+Shift+F")));
}

void WorldWindow::showDiagnostics() {
  diagnostics_->clear();
  formats::Diagnostics all = read_;
  all.append(session_->diagnostics());
  for (const formats::Diagnostic& d : all.items()) {
    auto* row =
        new QListWidgetItem(QString::fromStdString(formats::formatDiagnostic(d)), diagnostics_);
    row->setForeground(d.severity == formats::Severity::Error ? QColor(0xb0, 0x20, 0x20)
                                                              : QColor(0x90, 0x60, 0x00));
  }
  if (all.empty()) new QListWidgetItem(tr("The world compiles without problems."), diagnostics_);
  mission_->setCompileDiagnostics(session_->diagnostics());
}

void WorldWindow::placeObjectDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Place an object"), document_->baseDirectory(), tr("Smart objects (*.smobj)"));
  if (path.isEmpty()) return;
  const QString relative = QDir(document_->baseDirectory()).relativeFilePath(path);
  addInstance(document_.get(), relative.toStdString(), Eigen::Vector3d::Zero());
}

bool WorldWindow::save() {
  if (document_->filePath().isEmpty()) {
    if (!interactive_) return false;
    const QString path = QFileDialog::getSaveFileName(this, tr("Save world"), "untitled.world.json",
                                                      tr("Worlds (*.world.json)"));
    return !path.isEmpty() && saveAs(path);
  }
  return saveAs(document_->filePath());
}

bool WorldWindow::saveAs(const QString& path) {
  mission_->commitNow();
  const formats::Diagnostics d = document_->save(path);
  if (!d.hasErrors()) return true;
  QStringList lines;
  for (const formats::Diagnostic& x : d.items())
    lines << QString::fromStdString(formats::formatDiagnostic(x));
  showError(tr("Save world"), lines.join('\n'));
  return false;
}

bool WorldWindow::openTrace(const QString& path, formats::Diagnostics* diagnostics) {
  formats::Diagnostics d;
  const bool ok = session_->openTrace(path, d);
  if (diagnostics) diagnostics->append(d);
  if (!ok) {
    QStringList lines;
    for (const formats::Diagnostic& x : d.items())
      lines << QString::fromStdString(formats::formatDiagnostic(x));
    showError(tr("Replay a trace"), lines.join('\n'));
  }
  return ok;
}

bool WorldWindow::maybeSave() {
  if (!document_->isModified() || !interactive_) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"), tr("Save the changes to %1?").arg(document_->displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  return answer == QMessageBox::Discard || save();
}

void WorldWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) return event->ignore();
  session_->pause();
  event->accept();
}

void WorldWindow::updateTitle() {
  setWindowTitle(QStringLiteral("%1[*] — somod-modeler").arg(document_->displayName()));
  setWindowModified(document_->isModified());
}

void WorldWindow::showError(const QString& title, const QString& text) {
  if (interactive_)
    QMessageBox::warning(this, title, text);
  else
    qWarning("%s: %s", qPrintable(title), qPrintable(text));
}

}  // namespace somod::modeler
