// The mission of the selected agent in the textual syntax of docs/mission-language.md, with
// live diagnostics: parse errors are underlined as you type (the mission keeps its last
// text that parses, as the behaviour editor does), and what compiling the world says about
// the mission (a class no object has, an unknown place, a behaviour the found object lacks)
// is underlined on its line when the world has been compiled again.
#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "document/world_document.h"
#include "somod/formats/diagnostics.h"

class QLabel;

namespace somod::modeler {

class BehaviourTextEdit;

/// The mission editor.
class MissionEditor : public QWidget {
  Q_OBJECT
 public:
  explicit MissionEditor(WorldDocument* document, QWidget* parent = nullptr);

  /// The text edit.
  BehaviourTextEdit* textEdit() const { return edit_; }
  /// The mission file shown (absolute), or empty when no agent with a mission is selected.
  const std::string& path() const { return path_; }
  /// Parses the text now and applies it when it parses.
  void commitNow();
  /// What the last compile of the world said (only those about this mission are shown).
  void setCompileDiagnostics(const formats::Diagnostics& diagnostics);
  /// Syntax errors and compile problems marked in the text now.
  int errorCount() const { return errors_; }
  /// The status line ("2 tasks, no problems", "line 3: …").
  QString statusText() const;
  /// Names completion offers: classes, behaviours and places of the world.
  void setWorldNames(const QStringList& classes, const QStringList& behaviours);

 private:
  void showAgent();
  void parseText();
  void mark();

  WorldDocument* document_;
  BehaviourTextEdit* edit_;
  QLabel* status_;
  QTimer parseTimer_;
  std::string path_;
  formats::Diagnostics syntax_;
  formats::Diagnostics compiled_;
  QStringList classes_, behaviours_;
  QElapsedTimer lastEdit_;
  int session_ = 1;
  int errors_ = 0;
  int tasks_ = 0;
  bool applying_ = false;
};

}  // namespace somod::modeler
