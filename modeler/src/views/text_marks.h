// Diagnostics marked in a text editor: a wavy underline (red for errors, amber otherwise)
// with the message as its tool tip. The behaviour and mission editors share it.
#pragma once

#include <QTextEdit>

#include "somod/formats/diagnostics.h"

namespace somod::modeler {

/// An underline of the word at a 1-based line and column (or of the whole line, from its
/// first non-blank character) of text, with d's message as the tool tip.
QTextEdit::ExtraSelection diagnosticMark(QTextDocument* text, int line, int column, bool wholeLine,
                                         const formats::Diagnostic& d);

}  // namespace somod::modeler
