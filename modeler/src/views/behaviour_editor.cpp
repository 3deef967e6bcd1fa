#include "views/behaviour_editor.h"

#include <QAbstractItemView>
#include <QCompleter>
#include <QFontDatabase>
#include <QKeyEvent>
#include <QLabel>
#include <QScrollBar>
#include <QStringListModel>
#include <QTextBlock>
#include <QToolTip>
#include <QVBoxLayout>

#include "commands/edit_behaviours.h"
#include "somod/formats/behaviour_text.h"
#include "somod/formats/validator.h"
#include "views/behaviour_highlighter.h"
#include "views/text_marks.h"

namespace somod::modeler {

namespace {

constexpr qint64 kTypingPauseMs = 2000;  ///< a pause this long ends one undo step of typing

/// Which kinds of names may follow a keyword.
std::vector<ItemKind> kindsAfter(const QString& previous) {
  if (previous == "goto") return {ItemKind::Position};
  if (previous == "gesture") return {ItemKind::Gesture};
  if (previous == "play") return {ItemKind::Command};
  if (previous == "call") return {ItemKind::Behaviour};
  if (previous == "look") return {ItemKind::Part, ItemKind::Position};
  if (previous == "attach" || previous == "release") return {ItemKind::Part};
  if (previous == "set" || previous == "check" || previous == "when" || previous == "until" ||
      previous == "and" || previous == "or" || previous == "not")
    return {ItemKind::Variable};
  return {ItemKind::Position, ItemKind::Gesture, ItemKind::Command,
          ItemKind::Variable, ItemKind::Part,    ItemKind::Behaviour};
}

}  // namespace

BehaviourTextEdit::BehaviourTextEdit(QWidget* parent)
    : QPlainTextEdit(parent), completer_(new QCompleter(this)), model_(new QStringListModel(this)) {
  setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  setLineWrapMode(QPlainTextEdit::NoWrap);
  setTabChangesFocus(false);
  completer_->setModel(model_);
  completer_->setWidget(this);
  completer_->setCompletionMode(QCompleter::PopupCompletion);
  completer_->setCaseSensitivity(Qt::CaseSensitive);
  connect(completer_, QOverload<const QString&>::of(&QCompleter::activated), this,
          &BehaviourTextEdit::insertCompletion);
}

void BehaviourTextEdit::setCompletions(
    std::function<QStringList(const QString&, const QString&)> completions) {
  completions_ = std::move(completions);
}

QString BehaviourTextEdit::wordBeforeCursor(QString* previous) const {
  QTextCursor c = textCursor();
  const QString line = c.block().text().left(c.positionInBlock());
  int start = int(line.size());
  while (start > 0 && (line[start - 1].isLetterOrNumber() || line[start - 1] == QLatin1Char('_')))
    --start;
  const QStringList before = line.left(start).split(QLatin1Char(' '), Qt::SkipEmptyParts);
  *previous = before.isEmpty() ? QString() : before.back();
  return line.mid(start);
}

void BehaviourTextEdit::complete() {
  if (!completions_) return;
  QString previous;
  const QString prefix = wordBeforeCursor(&previous);
  QStringList offered = completions_(previous, prefix);
  offered.removeDuplicates();
  offered.sort();
  model_->setStringList(offered);
  completer_->setCompletionPrefix(prefix);
  if (completer_->completionCount() == 0) {
    completer_->popup()->hide();
    return;
  }
  completer_->popup()->setCurrentIndex(completer_->completionModel()->index(0, 0));
  QRect r = cursorRect();
  r.setWidth(completer_->popup()->sizeHintForColumn(0) +
             completer_->popup()->verticalScrollBar()->sizeHint().width());
  completer_->complete(r);
}

void BehaviourTextEdit::insertCompletion(const QString& completion) {
  QString previous;
  const QString prefix = wordBeforeCursor(&previous);
  QTextCursor c = textCursor();
  c.insertText(completion.mid(prefix.size()));
  setTextCursor(c);
}

void BehaviourTextEdit::keyPressEvent(QKeyEvent* event) {
  if (completer_->popup()->isVisible()) {
    switch (event->key()) {
      case Qt::Key_Enter:
      case Qt::Key_Return:
      case Qt::Key_Escape:
      case Qt::Key_Tab:
      case Qt::Key_Backtab:
        event->ignore();
        return;  // the completer takes them
      default:
        break;
    }
  }
  if (event->key() == Qt::Key_Space && (event->modifiers() & Qt::ControlModifier)) {
    complete();
    return;
  }
  if (event->key() == Qt::Key_Tab) {
    insertPlainText(QStringLiteral("  "));
    return;
  }
  QPlainTextEdit::keyPressEvent(event);
  QString previous;
  const QString prefix = wordBeforeCursor(&previous);
  if (prefix.size() >= 2 && !event->text().isEmpty())
    complete();
  else if (prefix.isEmpty())
    completer_->popup()->hide();
}

bool BehaviourTextEdit::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    // The tool tip of an underlined error is its message.
    auto* help = static_cast<QHelpEvent*>(event);
    const int pos = cursorForPosition(help->pos()).position();
    for (const QTextEdit::ExtraSelection& s : extraSelections()) {
      if (pos >= s.cursor.selectionStart() && pos <= s.cursor.selectionEnd()) {
        QToolTip::showText(help->globalPos(), s.format.toolTip(), this);
        return true;
      }
    }
    QToolTip::hideText();
    return true;
  }
  return QPlainTextEdit::event(event);
}

BehaviourEditor::BehaviourEditor(ObjectDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      edit_(new BehaviourTextEdit(this)),
      status_(new QLabel(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(edit_);
  layout->addWidget(status_);
  highlighter_ = new BehaviourHighlighter(
      edit_->document(), [this](const QString& name) -> std::optional<ItemKind> {
        const std::string n = name.toStdString();
        for (ItemKind kind : {ItemKind::Position, ItemKind::Gesture, ItemKind::Command,
                              ItemKind::Variable, ItemKind::Part, ItemKind::Behaviour})
          if (indexOfName(document_->object(), kind, n) >= 0) return kind;
        return std::nullopt;
      });
  edit_->setCompletions([this](const QString& previous, const QString&) {
    QStringList out;
    const formats::SmartObject& o = document_->object();
    for (ItemKind kind : kindsAfter(previous))
      for (int i = 0; i < itemCount(o, kind); ++i)
        out << QString::fromStdString(itemName(o, kind, i));
    if (previous.isEmpty() || kindsAfter(previous).size() > 2)
      out << BehaviourHighlighter::keywords();
    return out;
  });
  parseWhenTypingPauses(edit_, &parseTimer_, &applying_, [this] { parseText(); });
  connect(document, &ObjectDocument::changed, this, &BehaviourEditor::reloadFromDocument);
  connect(document, &ObjectDocument::currentItemChanged, this, [this](ItemRef ref) {
    if (ref.kind == ItemKind::Behaviour && ref.valid()) goToLine(lineOf(ref.index, -1));
  });
  reloadFromDocument();
}

QString BehaviourEditor::documentText() const {
  std::string text;
  for (const formats::Behaviour& b : document_->object().behaviours) {
    if (!text.empty()) text += "\n";
    text += formats::printBehaviour(b);
  }
  return QString::fromStdString(text);
}

void BehaviourEditor::reloadFromDocument() {
  if (applying_) return;
  // Keep the user's own layout of the text when it already says what the document says.
  const formats::BehavioursParse mine =
      formats::parseBehaviours(edit_->toPlainText().toStdString());
  if (mine.ok() && mine.behaviours == document_->object().behaviours) return;
  if (!mine.ok() && edit_->hasFocus()) return;  // do not throw away text being typed
  applying_ = true;
  const int line = edit_->textCursor().blockNumber();
  edit_->setPlainText(documentText());
  goToLine(line + 1);
  applying_ = false;
  ++session_;  // a change from elsewhere starts a new undo step for typing
  parseText();
}

void BehaviourEditor::commitNow() {
  parseTimer_.stop();
  parseText();
}

void BehaviourEditor::parseText() {
  const formats::BehavioursParse parsed =
      formats::parseBehaviours(edit_->toPlainText().toStdString());
  QList<QTextEdit::ExtraSelection> marks;
  errors_ = 0;
  for (const formats::Diagnostic& d : parsed.diagnostics.items()) {
    if (d.line <= 0 || !edit_->document()->findBlockByNumber(d.line - 1).isValid()) continue;
    marks << diagnosticMark(edit_->document(), d.line, d.column, false, d);
    if (d.severity == formats::Severity::Error) ++errors_;
  }
  if (!parsed.ok()) {
    edit_->setExtraSelections(marks);
    const formats::Diagnostic& first = parsed.diagnostics.items().front();
    status_->setText(tr("<span style='color:#b00'>line %1: %2</span> — the object keeps its last "
                        "valid behaviours")
                         .arg(first.line)
                         .arg(QString::fromStdString(first.message).toHtmlEscaped()));
    return;
  }
  if (!(parsed.behaviours == document_->object().behaviours)) {
    applying_ = true;
    // A pause in typing starts a new undo step; a run of typing is one.
    if (lastEdit_.isValid() && lastEdit_.elapsed() > kTypingPauseMs) ++session_;
    lastEdit_.start();
    document_->undoStack()->push(new EditBehavioursCommand(document_, parsed.behaviours, session_));
    applying_ = false;
  }
  // What the validator says about the behaviours (unknown names, wrong values) is
  // underlined on the lines it is about.
  formats::ValidateOptions options;
  options.checkFiles = false;
  int problems = 0;
  const formats::Diagnostics checked = formats::validateObject(document_->object(), options);
  for (const formats::Diagnostic& d : checked.items()) {
    int instruction = -1;
    const ItemRef ref = itemOfPointer(d.pointer, &instruction);
    if (ref.kind != ItemKind::Behaviour || ref.index < 0 ||
        ref.index >= int(parsed.behaviours.size()))
      continue;
    const formats::Behaviour& b = parsed.behaviours[std::size_t(ref.index)];
    const int line = instruction >= 0 && instruction < int(b.instructions.size())
                         ? b.instructions[std::size_t(instruction)].span.line
                         : b.span.line;
    if (line <= 0) continue;
    marks << diagnosticMark(edit_->document(), line, 0, true, d);
    ++problems;
  }
  edit_->setExtraSelections(marks);
  status_->setText(
      problems == 0
          ? tr("%n behaviour(s), no problems", nullptr, int(parsed.behaviours.size()))
          : tr("%n behaviour(s), no syntax errors; ", nullptr, int(parsed.behaviours.size())) +
                tr("%n problem(s) underlined (see Diagnostics)", nullptr, problems));
}

void BehaviourEditor::goToLine(int line) {
  const QTextBlock block = edit_->document()->findBlockByNumber(std::max(line, 1) - 1);
  if (!block.isValid()) return;
  QTextCursor c(block);
  edit_->setTextCursor(c);
  edit_->centerCursor();
}

int BehaviourEditor::lineOf(int behaviour, int instruction) const {
  const formats::BehavioursParse parsed =
      formats::parseBehaviours(edit_->toPlainText().toStdString());
  if (behaviour < 0 || behaviour >= int(parsed.behaviours.size())) return 1;
  const formats::Behaviour& b = parsed.behaviours[std::size_t(behaviour)];
  if (instruction >= 0 && instruction < int(b.instructions.size()))
    return b.instructions[std::size_t(instruction)].span.line;
  return b.span.line;
}

}  // namespace somod::modeler
