#include "document/autosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

#include <signal.h>

#include "somod/formats/io.h"

namespace somod::modeler {

namespace {

QString notePath(const QString& recoveryFile) {
  return recoveryFile + QStringLiteral(".json");
}

bool processAlive(qint64 pid) {
  if (pid <= 0) return false;
  if (pid == QCoreApplication::applicationPid()) return true;
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

int documentCounter() {
  static int counter = 0;
  return ++counter;
}

}  // namespace

Autosave::Autosave(const QString& directory, QObject* parent)
    : QObject(parent), directory_(directory) {
  connect(&timer_, &QTimer::timeout, this, &Autosave::saveNow);
}

Autosave::~Autosave() = default;

QString Autosave::defaultDirectory() {
  return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) +
         QStringLiteral("/recovery");
}

QList<RecoveryEntry> Autosave::pending(const QString& directory) {
  QList<RecoveryEntry> out;
  const QDir dir(directory);
  for (const QFileInfo& info : dir.entryInfoList({"*.smobj"}, QDir::Files, QDir::Time)) {
    QFile note(notePath(info.absoluteFilePath()));
    if (!note.open(QIODevice::ReadOnly)) continue;
    const QJsonObject json = QJsonDocument::fromJson(note.readAll()).object();
    RecoveryEntry e;
    e.recoveryFile = info.absoluteFilePath();
    e.originalPath = json.value("original").toString();
    e.pid = qint64(json.value("pid").toDouble());
    e.written = info.lastModified();
    if (!processAlive(e.pid)) out << e;
  }
  return out;
}

std::unique_ptr<ObjectDocument> Autosave::recover(const RecoveryEntry& entry,
                                                  formats::Diagnostics& diagnostics) {
  std::unique_ptr<ObjectDocument> doc = ObjectDocument::load(entry.recoveryFile, diagnostics);
  if (!doc) return nullptr;
  // Relative mesh paths are relative to the original file, which the document is again.
  doc->setFilePath(entry.originalPath.isEmpty() ? QString()
                                                : QFileInfo(entry.originalPath).absoluteFilePath());
  doc->markModified();
  return doc;
}

void Autosave::remove(const RecoveryEntry& entry) {
  QFile::remove(entry.recoveryFile);
  QFile::remove(notePath(entry.recoveryFile));
}

void Autosave::setDocument(ObjectDocument* document) {
  discard();
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  writtenGeneration_ = -1;
  path_ = QStringLiteral("%1/recovery-%2-%3.smobj")
              .arg(directory_)
              .arg(QCoreApplication::applicationPid())
              .arg(documentCounter());
  if (document_ == nullptr) return;
  connect(document_, &ObjectDocument::changed, this, [this] { ++generation_; });
  connect(document_, &ObjectDocument::modifiedChanged, this, [this](bool modified) {
    if (!modified) discard();
  });
}

void Autosave::setInterval(int seconds) {
  interval_ = std::max(seconds, 0);
  if (interval_ > 0)
    timer_.start(interval_ * 1000);
  else
    timer_.stop();
}

bool Autosave::saveNow() {
  if (document_ == nullptr || !document_->isModified()) return false;
  if (generation_ == writtenGeneration_ && QFileInfo::exists(path_)) return false;
  QDir().mkpath(directory_);
  // The note first: a recovery file is only listed with its note, so a crash between the
  // two writes must leave the note without the file (nothing to recover yet), never the
  // file without its note (edits on disk that the next start would not offer).
  QJsonObject note;
  note.insert("original", document_->filePath());
  note.insert("pid", double(QCoreApplication::applicationPid()));
  const QByteArray noteText = QJsonDocument(note).toJson();
  if (formats::writeFileAtomic(notePath(path_).toStdString(), noteText.toStdString()).hasErrors())
    return false;
  const formats::Diagnostics d =
      formats::writeFileAtomic(path_.toStdString(), formats::writeObject(document_->object()));
  if (d.hasErrors()) return false;
  writtenGeneration_ = generation_;
  emit saved(path_);
  return true;
}

void Autosave::discard() {
  if (path_.isEmpty()) return;
  QFile::remove(path_);
  QFile::remove(notePath(path_));
  writtenGeneration_ = -1;
}

}  // namespace somod::modeler
