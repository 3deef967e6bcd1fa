// Helpers shared by the modeler tests.
#pragma once

#include <QDir>
#include <QFile>
#include <QString>
#include <QStringList>

#include <memory>

#include "document/object_document.h"
#include "document/world_document.h"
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

/// Copies samples/ (objects, meshes, missions, worlds) into dir, so that tests may save
/// worlds and missions without touching the source tree; false when a copy fails.
inline bool copySamples(const QString& dir) {
  const QDir from(QStringLiteral(SOMOD_SAMPLES_DIR));
  for (const char* sub : {"objects", "meshes", "missions", "worlds"}) {
    if (!QDir().mkpath(dir + "/" + sub)) return false;
    const QDir folder(from.filePath(sub));
    for (const QString& name : folder.entryList(QDir::Files))
      if (!QFile::copy(folder.filePath(name), dir + "/" + sub + "/" + name)) return false;
  }
  return true;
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

/// Every sample world file, sorted.
inline QStringList sampleWorldFiles() {
  QStringList out;
  const QDir dir(QStringLiteral(SOMOD_SAMPLES_DIR "/worlds"));
  for (const QString& name : dir.entryList({"*.world.json"}, QDir::Files, QDir::Name))
    out << dir.absoluteFilePath(name);
  return out;
}

/// Opens a world file; stops the test run when it does not open cleanly.
inline std::unique_ptr<WorldDocument> openWorld(const QString& path) {
  formats::Diagnostics d;
  auto doc = WorldDocument::load(path, d);
  if (!doc || d.hasErrors()) qFatal("cannot open %s: %s", qPrintable(path), qPrintable(joined(d)));
  return doc;
}

}  // namespace somod::modeler::test
