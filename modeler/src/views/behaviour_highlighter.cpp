#include "views/behaviour_highlighter.h"

#include <QColor>
#include <QRegularExpression>
#include <QTextCharFormat>

namespace somod::modeler {

namespace {

QTextCharFormat textFormat(const QColor& color, bool bold = false, bool italic = false) {
  QTextCharFormat f;
  f.setForeground(color);
  if (bold) f.setFontWeight(QFont::Bold);
  f.setFontItalic(italic);
  return f;
}

QColor kindColor(ItemKind kind) {
  switch (kind) {
    case ItemKind::Position:
      return QColor(0x2e, 0x8b, 0x57);
    case ItemKind::Gesture:
      return QColor(0xc0, 0x60, 0x10);
    case ItemKind::Command:
      return QColor(0x1f, 0x5f, 0xbf);
    case ItemKind::Variable:
      return QColor(0x80, 0x30, 0xa0);
    case ItemKind::Part:
      return QColor(0x8b, 0x5a, 0x2b);
    case ItemKind::Behaviour:
      return QColor(0x00, 0x80, 0x80);
    default:
      return QColor(Qt::black);
  }
}

}  // namespace

BehaviourHighlighter::BehaviourHighlighter(
    QTextDocument* document, std::function<std::optional<ItemKind>(const QString&)> lookup)
    : QSyntaxHighlighter(document), lookup_(std::move(lookup)) {}

const QStringList& BehaviourHighlighter::keywords() {
  static const QStringList list = {
      "behaviour", "end",    "capacity", "description", "when", "check", "wait",  "until",
      "timeout",   "set",    "play",     "nowait",      "join", "call",  "goto",  "look",
      "gesture",   "attach", "release",  "rest",        "hand", "left",  "right", "any",
      "and",       "or",     "not",      "true",        "false"};
  return list;
}

void BehaviourHighlighter::highlightBlock(const QString& text) {
  static const QRegularExpression word(QStringLiteral("[A-Za-z_][A-Za-z0-9_]*"));
  static const QRegularExpression numberRe(
      QStringLiteral("-?\\b\\d+(\\.\\d+)?([eE][+-]?\\d+)?\\b"));
  static const QRegularExpression stringRe(QStringLiteral("\"(\\\\.|[^\"\\\\])*\"?"));
  const QTextCharFormat keyword = textFormat(QColor(0x20, 0x20, 0x90), true);
  for (auto it = numberRe.globalMatch(text); it.hasNext();) {
    const auto m = it.next();
    setFormat(int(m.capturedStart()), int(m.capturedLength()),
              textFormat(QColor(0xa0, 0x40, 0x40)));
  }
  for (auto it = word.globalMatch(text); it.hasNext();) {
    const auto m = it.next();
    if (keywords().contains(m.captured())) {
      setFormat(int(m.capturedStart()), int(m.capturedLength()), keyword);
    } else if (std::optional<ItemKind> kind = lookup_(m.captured())) {
      setFormat(int(m.capturedStart()), int(m.capturedLength()), textFormat(kindColor(*kind)));
    }
  }
  for (auto it = stringRe.globalMatch(text); it.hasNext();) {
    const auto m = it.next();
    setFormat(int(m.capturedStart()), int(m.capturedLength()),
              textFormat(QColor(0x30, 0x80, 0x30)));
  }
  // A '#' outside a string starts a comment.
  bool inString = false;
  for (int i = 0; i < text.size(); ++i) {
    if (text[i] == QLatin1Char('"') && (i == 0 || text[i - 1] != QLatin1Char('\\')))
      inString = !inString;
    if (!inString && text[i] == QLatin1Char('#')) {
      setFormat(i, int(text.size()) - i, textFormat(QColor(0x70, 0x70, 0x70), false, true));
      break;
    }
  }
}

}  // namespace somod::modeler
