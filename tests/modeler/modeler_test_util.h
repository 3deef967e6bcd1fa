// Helpers shared by the modeler tests.
#pragma once

#include <QDir>
#include <QString>
#include <QStringList>

#include <memory>

#include "document/object_document.h"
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

/// Opens samples/objects/NAME; stops the test run when it does not open cleanly.
inline std::unique_ptr<ObjectDocument> openSample(const char* name) {
  formats::Diagnostics d;
  auto doc = ObjectDocument::load(samplesObjects() + "/" + name, d);
  if (!doc || d.hasErrors()) qFatal("cannot open %s: %s", name, qPrintable(joined(d)));
  return doc;
}

}  // namespace somod::modeler::test
