// Diagnostics marked in a text editor: a wavy underline (red for errors, amber otherwise)
// with the message as its tool tip. The behaviour and mission editors share it.
#pragma once

#include <QPlainTextEdit>
#include <QTextEdit>
#include <QTimer>

#include <functional>

#include "somod/formats/diagnostics.h"

namespace somod::modeler {

/// An underline of the word at a 1-based line and column (or of the whole line, from its
/// first non-blank character) of text, with d's message as the tool tip.
QTextEdit::ExtraSelection diagnosticMark(QTextDocument* text, int line, int column, bool wholeLine,
                                         const formats::Diagnostic& d);

/// Calls parse once typing in edit pauses (interval ms after the last change); changes made
/// while *applying is true (the editor writing its own text) do not count.
void parseWhenTypingPauses(QPlainTextEdit* edit, QTimer* timer, const bool* applying,
                           std::function<void()> parse, int interval = 300);

}  // namespace somod::modeler
