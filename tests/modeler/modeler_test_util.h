// Helpers shared by the modeler tests.
#pragma once

#include <QDir>
#include <QString>
#include <QStringList>

#include "somod/formats/diagnostics.h"

namespace somod::modeler::test {

/// The samples/objects folder.
inline QString samplesObjects() {
  return QStringLiteral(SOMOD_SAMPLES_DIR "/objects");
}

/// Every sample object file, sorted.
inline QStringList sampleObjectFiles() {
  QStringList out;
  const QDir dir(samplesObjects());
  for (const QString& name : dir.entryList({"*.smobj"}, QDir::Files, QDir::Name))
    out << dir.absoluteFilePath(name);
  return out;
}

/// Diagnostics as compiler-style lines, for failure messages.
inline QString joined(const formats::Diagnostics& diagnostics) {
  QString out;
  for (const formats::Diagnostic& d : diagnostics.items())
    out += QString::fromStdString(formats::formatDiagnostic(d)) + "\n";
  return out;
}

}  // namespace somod::modeler::test
