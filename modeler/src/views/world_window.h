// The window of a world document: the world viewport in the middle; the world's contents,
// the properties of the selected instance or agent, its mission, the run panel (with the
// selected agent's inspector), diagnostics and the undo history around it.
#pragma once

#include <QMainWindow>

#include <functional>
#include <memory>

#include "document/world_document.h"
#include "preview/world_session.h"

class QDockWidget;
class QListWidget;

namespace somod::modeler {

class MissionEditor;
class WorldProperties;
class WorldRunPanel;
class WorldTree;
class WorldViewport;

/// The editor window of one world.
class WorldWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// A window over document; interactive windows may show dialogs.
  explicit WorldWindow(std::unique_ptr<WorldDocument> document, bool interactive = true,
                       QWidget* parent = nullptr);
  ~WorldWindow() override;

  /// Opens a world file in a new window; null and diagnostics when it is not a world.
  static std::unique_ptr<WorldWindow> open(const QString& path, formats::Diagnostics& diagnostics,
                                           bool interactive = true);

  WorldDocument* document() const { return document_.get(); }
  WorldSession* session() const { return session_; }
  WorldViewport* viewport() const { return viewport_; }
  MissionEditor* missionEditor() const { return mission_; }
  WorldRunPanel* runPanel() const { return run_; }
  WorldProperties* properties() const { return properties_; }
  WorldTree* tree() const { return tree_; }
  QListWidget* diagnosticsList() const { return diagnostics_; }
  /// A dock by name: "world", "properties", "mission", "run", "diagnostics", "history".
  QDockWidget* dock(const QString& name) const;

  /// Saves to the document's file (asks for one when untitled and interactive).
  bool save();
  /// Saves to path; false (and a message) on failure.
  bool saveAs(const QString& path);
  /// Writes the viewport as it is now to a PNG; false with why.
  bool saveView(const QString& path, QString* why = nullptr);
  /// Writes a frame sequence (frame_00000.png, …) to dir: every frame of the replay, or the
  /// live run from tick 0 to its end, one frame every seconds of run time. The number
  /// written, or -1 with why.
  int saveFrames(const QString& dir, double seconds, QString* why = nullptr);
  /// Writes the same as a video (VideoExport: .avi Motion JPEG, .mp4 MPEG-4) at about fps
  /// frames a second of run time, playing at run speed. The frames, or -1 with why.
  int saveVideo(const QString& path, double fps, QString* why = nullptr);
  /// Opens a trace of this world for replay; false with the diagnostics shown.
  bool openTrace(const QString& path, formats::Diagnostics* diagnostics = nullptr);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createMenus();
  void showDiagnostics();
  void placeObjectDialog();
  bool maybeSave();
  void updateTitle();
  void showError(const QString& title, const QString& text);
  bool grabTo(const QString& path, QString* why);
  /// Shows the run frame by frame (every replay frame seconds apart, or the live run from
  /// tick 0 to its end) and calls shoot after each; the frames shot, or -1 with why.
  int walkRun(double seconds, const std::function<bool(QString*)>& shoot, QString* why);

  std::unique_ptr<WorldDocument> document_;
  bool interactive_;
  WorldSession* session_;
  WorldViewport* viewport_;
  WorldTree* tree_;
  WorldProperties* properties_;
  MissionEditor* mission_;
  WorldRunPanel* run_;
  QListWidget* diagnostics_;
  formats::Diagnostics read_;
};

}  // namespace somod::modeler
