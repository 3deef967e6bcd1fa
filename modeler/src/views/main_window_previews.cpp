// The main window's preview docks (behaviour preview, perception preview) and their menu.
#include <QDockWidget>
#include <QMenuBar>

#include "preview/behaviour_preview_panel.h"
#include "preview/perception_panel.h"
#include "views/gesture_library.h"
#include "views/main_window.h"

namespace somod::modeler {

void MainWindow::createPreviewDocks() {
  // Tabbed behind the diagnostics: hidden until asked for, so they cost nothing until then.
  QDockWidget* diagnostics = dock("diagnostics");
  for (const auto& [title, name] :
       {std::pair{tr("Behaviour preview"), "preview"}, std::pair{tr("Perception"), "perception"}}) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    addDockWidget(Qt::BottomDockWidgetArea, d);
    tabifyDockWidget(diagnostics, d);
  }
  diagnostics->raise();
}

void MainWindow::createPreviewMenu() {
  QMenu* menu = menuBar()->addMenu(tr("&Preview"));
  auto raise = [this](const char* name) {
    dock(name)->show();
    dock(name)->raise();
  };
  menu->addAction(
      tr("&Play / pause behaviour"), this,
      [this, raise] {
        raise("preview");
        preview_->preview()->togglePlay();
      },
      QKeySequence(Qt::Key_F6));
  menu->addAction(
      tr("&Step one tick"), this,
      [this, raise] {
        raise("preview");
        preview_->preview()->pause();
        preview_->preview()->step(1);
      },
      QKeySequence(Qt::Key_F7));
  menu->addAction(
      tr("&Reset behaviour"), this,
      [this, raise] {
        raise("preview");
        preview_->preview()->reset();
      },
      QKeySequence(tr("Shift+F6")));
  menu->addSeparator();
  menu->addAction(
      tr("Perception from the &viewpoint"), this,
      [this, raise] {
        raise("perception");
        perception_->setUseAgentEyes(false);
      },
      QKeySequence(Qt::Key_F8));
  menu->addAction(
      tr("Perception through the stand-in's &eyes"), this,
      [this, raise] {
        raise("perception");
        perception_->setUseAgentEyes(true);
      },
      QKeySequence(tr("Shift+F8")));
}

void MainWindow::setPreviewPanels() {
  preview_ = new BehaviourPreviewPanel(scene_, &gestures_->postures());
  dock("preview")->setWidget(preview_);
  perception_ = new PerceptionPanel(scene_, &gestures_->postures(), preview_->preview());
  dock("perception")->setWidget(perception_);
}

}  // namespace somod::modeler
