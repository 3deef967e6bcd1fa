// Autosave and crash recovery: a modified document is written every few seconds to a
// recovery file (with a note of its original path and the writing process); files whose
// process is gone are offered for recovery at the next start.
#pragma once

#include <QDateTime>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <memory>

#include "document/object_document.h"

namespace somod::modeler {

/// A recovery file left by a process that is no longer running.
struct RecoveryEntry {
  QString recoveryFile;  ///< the object as autosaved
  QString originalPath;  ///< where the document lived; empty for untitled
  QDateTime written;     ///< when it was autosaved
  qint64 pid = 0;        ///< the process that wrote it
};

/// Writes the recovery file of one document.
class Autosave : public QObject {
  Q_OBJECT
 public:
  /// Recovery files go to directory (created when needed).
  explicit Autosave(const QString& directory, QObject* parent = nullptr);
  ~Autosave() override;

  /// The default recovery directory (under the user's application data).
  static QString defaultDirectory();
  /// Recovery files of processes that are no longer running, newest first.
  static QList<RecoveryEntry> pending(const QString& directory);
  /// Opens a recovery file as a modified document named after its original path.
  static std::unique_ptr<ObjectDocument> recover(const RecoveryEntry& entry,
                                                 formats::Diagnostics& diagnostics);
  /// Deletes a recovery file and its note.
  static void remove(const RecoveryEntry& entry);

  /// Follows document (null to stop); its recovery file is removed when it becomes clean.
  void setDocument(ObjectDocument* document);
  /// Seconds between autosaves; 0 turns autosave off.
  void setInterval(int seconds);
  /// Seconds between autosaves (0: off).
  int interval() const { return interval_; }
  /// Writes the recovery file now if the document changed since the last write.
  bool saveNow();
  /// Removes this process's recovery file (after a save, or a close without saving).
  void discard();
  /// The recovery file of the current document.
  QString recoveryPath() const { return path_; }

 signals:
  /// A recovery file was written.
  void saved(const QString& path);

 private:
  QString directory_;
  QString path_;
  QPointer<ObjectDocument> document_;
  QTimer timer_;
  int interval_ = 0;
  int generation_ = 0;          ///< bumped by every change of the document
  int writtenGeneration_ = -1;  ///< generation at the last write; -1: nothing written
};

}  // namespace somod::modeler
