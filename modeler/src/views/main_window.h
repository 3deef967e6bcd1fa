// The main window of somod-modeler: the viewport in the middle, the object tree, property
// panel, behaviour editor, diagnostics, history, gesture library and motion panels around
// it; file handling, autosave and recovery. A panel bound to a document is rebuilt when
// another document is opened; new panels (a behaviour preview) plug in the same way.
#pragma once

#include <QLabel>
#include <QMainWindow>
#include <QPointer>

#include <memory>

#include "document/autosave.h"
#include "document/object_document.h"

class QDockWidget;
class QUndoGroup;
class QUndoView;

namespace somod::modeler {

class BehaviourEditor;
class BehaviourPreviewPanel;
class PerceptionPanel;
class DiagnosticsPanel;
class GestureLibrary;
class MotionPanel;
class ObjectTreeView;
class PropertyPanel;
class ViewScene;
class Viewport;

/// How the window was started (command-line options).
struct WindowOptions {
  QString recoveryDirectory;    ///< empty: Autosave::defaultDirectory()
  int autosaveSeconds = -1;     ///< < 0: the preference (default 30 s)
  bool interactive = true;      ///< false: never show a dialog (screenshots, tests)
  bool acceptRecovery = false;  ///< recover what a crash left without asking
};

/// The editor window.
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// A window with an empty, untitled object.
  explicit MainWindow(const WindowOptions& options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// The open document (never null).
  ObjectDocument* document() const { return document_.get(); }
  /// Opens a file; on failure keeps the current document and returns false (diagnostics
  /// say why; interactive windows also show them).
  bool openFile(const QString& path, formats::Diagnostics* diagnostics = nullptr);
  /// Saves to the document's file (asks for one when untitled); false when not saved.
  bool save();
  /// Saves to path (mesh paths are rebased when the folder changes); false on failure.
  bool saveAs(const QString& path);
  /// Imports a mesh file: every node (or the chosen ones, when interactive) becomes a part.
  bool importGeometry(const QString& path, const QStringList* nodes = nullptr);
  /// Offers (or, with acceptRecovery, performs) recovery of what a crash left; true when a
  /// document was recovered.
  bool offerRecovery();
  /// The autosave of the open document.
  Autosave* autosave() const { return autosave_; }
  /// A dock by object name ("tree", "properties", "behaviours", "diagnostics", "history",
  /// "gestures", "motion", "preview", "perception"), or null.
  QDockWidget* dock(const QString& name) const;
  /// The panels of the open document (replaced when another is opened).
  Viewport* viewport() const { return viewport_; }
  MotionPanel* motionPanel() const { return motion_; }
  BehaviourEditor* behaviourEditor() const { return behaviours_; }
  DiagnosticsPanel* diagnosticsPanel() const { return diagnostics_; }
  ObjectTreeView* treeView() const { return tree_; }
  BehaviourPreviewPanel* behaviourPreview() const { return preview_; }
  PerceptionPanel* perceptionPanel() const { return perception_; }

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createDocks();
  void createMenus();
  void createPreviewDocks();
  void createPreviewMenu();
  void setPreviewPanels();
  void setDocument(std::unique_ptr<ObjectDocument> document, const formats::Diagnostics& read);
  bool maybeSave();
  void newDocument();
  void openDialog();
  bool saveAsDialog();
  void importDialog();
  void addRecent(const QString& path);
  void fillRecentMenu();
  void updateTitle();
  void updateStatus();
  void deleteItem(ItemRef ref);
  void showDiagnostic(const formats::Diagnostic& d);
  void preferences();
  void showShortcuts();
  void showError(const QString& title, const QString& text);

  WindowOptions options_;
  std::unique_ptr<ObjectDocument> document_;
  GestureLibrary* gestures_;
  Autosave* autosave_;
  ViewScene* scene_ = nullptr;
  Viewport* viewport_ = nullptr;
  ObjectTreeView* tree_ = nullptr;
  PropertyPanel* properties_ = nullptr;
  BehaviourEditor* behaviours_ = nullptr;
  DiagnosticsPanel* diagnostics_ = nullptr;
  MotionPanel* motion_ = nullptr;
  BehaviourPreviewPanel* preview_ = nullptr;
  PerceptionPanel* perception_ = nullptr;
  QUndoGroup* undoGroup_;
  QUndoView* history_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* editMenu_ = nullptr;
  QLabel* selectionLabel_;
  QLabel* cursorLabel_;
  QLabel* countsLabel_;
};

}  // namespace somod::modeler
