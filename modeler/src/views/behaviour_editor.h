// The behaviour editor: every behaviour of the object in the textual syntax, highlighted,
// with completion of the names the object defines and parse errors underlined as you type.
// Each text that parses cleanly replaces the structured behaviours through an undo command.
#pragma once

#include <QElapsedTimer>
#include <QPlainTextEdit>
#include <QTimer>

#include "document/object_document.h"

class QCompleter;
class QLabel;
class QStringListModel;

namespace somod::modeler {

class BehaviourHighlighter;

/// A text edit with a completion popup for behaviour names.
class BehaviourTextEdit : public QPlainTextEdit {
  Q_OBJECT
 public:
  /// An empty editor in a fixed-width font.
  explicit BehaviourTextEdit(QWidget* parent = nullptr);
  /// Supplies the completions for the word before the cursor: (previous word, prefix).
  void setCompletions(std::function<QStringList(const QString&, const QString&)> completions);
  /// Opens the completion popup at the cursor (Ctrl+Space).
  void complete();
  /// The completion popup.
  QCompleter* completer() const { return completer_; }

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  bool event(QEvent* event) override;

 private:
  void insertCompletion(const QString& completion);
  QString wordBeforeCursor(QString* previous) const;

  QCompleter* completer_;
  QStringListModel* model_;
  std::function<QStringList(const QString&, const QString&)> completions_;
};

/// The behaviours of a document as text.
class BehaviourEditor : public QWidget {
  Q_OBJECT
 public:
  /// Shows and edits the behaviours of document.
  explicit BehaviourEditor(ObjectDocument* document, QWidget* parent = nullptr);

  /// The text edit itself.
  BehaviourTextEdit* textEdit() const { return edit_; }
  /// Parses the text now (instead of after the typing pause) and applies it if it is valid.
  void commitNow();
  /// Moves the cursor to a 1-based line and shows it.
  void goToLine(int line);
  /// The 1-based line of instruction (or of the header when instruction < 0) of behaviour.
  int lineOf(int behaviour, int instruction) const;
  /// Number of parse errors in the text as it is.
  int errorCount() const { return errors_; }

 private:
  void reloadFromDocument();
  void parseText();
  QString documentText() const;

  ObjectDocument* document_;
  BehaviourTextEdit* edit_;
  BehaviourHighlighter* highlighter_;
  QLabel* status_;
  QTimer parseTimer_;
  int session_ = 1;
  QElapsedTimer lastEdit_;
  int errors_ = 0;
  bool applying_ = false;
};

}  // namespace somod::modeler
