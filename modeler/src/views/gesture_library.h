// The gesture library: the hand postures from resources/ plus the library files the user
// added (remembered in QSettings), and a panel that lists them.
#pragma once

#include <QObject>
#include <QStringList>
#include <QWidget>

#include "document/object_document.h"
#include "somod/formats/postures.h"

class QTreeWidget;

namespace somod::modeler {

/// The postures in use, and the files they came from.
class GestureLibrary : public QObject {
  Q_OBJECT
 public:
  /// Loads the default file and the user's files from settings.
  explicit GestureLibrary(QObject* parent = nullptr);
  /// Every posture loaded.
  const formats::PostureLibrary& postures() const { return library_; }
  /// The files loaded, default first.
  const QStringList& files() const { return files_; }
  /// Adds a user library file and remembers it; diagnostics say what was wrong with it.
  formats::Diagnostics addFile(const QString& path);
  /// Forgets a user file and reloads.
  void removeFile(const QString& path);

 signals:
  /// The set of postures changed.
  void changed();

 private:
  formats::Diagnostics reload();

  formats::PostureLibrary library_;
  QStringList files_;
};

/// Lists the postures; applies one to the current gesture; adds library files.
class GestureLibraryPanel : public QWidget {
  Q_OBJECT
 public:
  /// Lists library; applies postures to the current gesture of document.
  GestureLibraryPanel(GestureLibrary* library, ObjectDocument* document, QWidget* parent = nullptr);

 private:
  void fill();
  void applyToGesture();

  GestureLibrary* library_;
  ObjectDocument* document_;
  QTreeWidget* list_;
};

}  // namespace somod::modeler
