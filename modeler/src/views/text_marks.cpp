#include "views/text_marks.h"

#include <QTextBlock>

#include <algorithm>

namespace somod::modeler {

QTextEdit::ExtraSelection diagnosticMark(QTextDocument* text, int line, int column, bool wholeLine,
                                         const formats::Diagnostic& d) {
  QTextEdit::ExtraSelection s;
  const QTextBlock block = text->findBlockByNumber(line - 1);
  s.cursor = QTextCursor(block);
  const QString content = block.text();
  int first = 0;
  while (first < content.size() && content[first].isSpace()) ++first;
  const int at =
      wholeLine ? first : std::clamp(column - 1, 0, std::max(0, int(content.size()) - 1));
  s.cursor.setPosition(block.position() + at);
  s.cursor.movePosition(wholeLine ? QTextCursor::EndOfBlock : QTextCursor::EndOfWord,
                        QTextCursor::KeepAnchor);
  if (!s.cursor.hasSelection())
    s.cursor.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
  if (!s.cursor.hasSelection())
    s.cursor.movePosition(QTextCursor::PreviousCharacter, QTextCursor::KeepAnchor);
  s.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
  s.format.setUnderlineColor(d.severity == formats::Severity::Error ? Qt::red
                                                                    : QColor(0xd0, 0x90, 0x00));
  s.format.setToolTip(
      QString::fromStdString(d.message + (d.suggestion.empty() ? "" : " (" + d.suggestion + ")")));
  return s;
}

void parseWhenTypingPauses(QPlainTextEdit* edit, QTimer* timer, const bool* applying,
                           std::function<void()> parse, int interval) {
  timer->setSingleShot(true);
  timer->setInterval(interval);
  QObject::connect(timer, &QTimer::timeout, edit, std::move(parse));
  QObject::connect(edit, &QPlainTextEdit::textChanged, timer, [timer, applying] {
    if (!*applying) timer->start();
  });
}

}  // namespace somod::modeler
