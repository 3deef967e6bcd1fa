// Saving without loss: the modeler's save under injected failures (a write that fails part
// way, a full disk, a read-only file, a read-only folder) leaves the file on disk exactly as
// it was, tells the user why, keeps the document unsaved (and its recovery file), and saves
// normally once the fault is gone.
#include <QTemporaryDir>
#include <QtTest>

#include "commands/change_value.h"
#include "fault_util.h"
#include "modeler_test_util.h"
#include "views/main_window.h"

using namespace somod;
using namespace somod::modeler;

namespace {

QStringList warnings;

void capture(QtMsgType type, const QMessageLogContext&, const QString& message) {
  if (type == QtWarningMsg) warnings << message;
}

QByteArray bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class SaveFaultsTest : public QObject {
  Q_OBJECT

  /// A window with samples/objects/door.smobj copied to path, opened and edited.
  std::unique_ptr<MainWindow> openEdited(const QString& path, const QString& recovery) {
    if (!QFile::exists(path)) QFile::copy(test::samplesObjects() + "/door.smobj", path);
    QFile::setPermissions(path, QFile::permissions(path) | QFileDevice::WriteOwner);
    WindowOptions options;
    options.interactive = false;
    options.recoveryDirectory = recovery;
    options.autosaveSeconds = 0;
    auto window = std::make_unique<MainWindow>(options);
    if (!window->openFile(path)) return nullptr;
    formats::Description d = window->document()->object().description;
    d.name = "Edited door";
    changeDescription(window->document(), d, "name");
    return window;
  }

  /// Saving fails, says `why` about the file, leaves it as it was and nothing beside it.
  void saveFails(MainWindow& window, const QString& path, const QByteArray& before,
                 const QString& why) {
    warnings.clear();
    QtMessageHandler previous = qInstallMessageHandler(capture);
    const bool saved = window.save();
    qInstallMessageHandler(previous);
    QVERIFY(!saved);
    const QString told = warnings.join("\n");
    QVERIFY2(told.contains("Not saved") && told.contains(QFileInfo(path).fileName()) &&
                 told.contains(why),
             qPrintable(told));
    QCOMPARE(bytes(path), before);
    QVERIFY(window.document()->isModified());
    const QStringList beside = QDir(QFileInfo(path).absolutePath()).entryList({"*.tmp-*"});
    QVERIFY2(beside.isEmpty(), qPrintable(beside.join(", ")));
  }

  static void savedWithTheEdit(MainWindow& window, const QString& path) {
    QVERIFY(window.save());
    QVERIFY(!window.document()->isModified());
    QVERIFY(bytes(path).contains("Edited door"));
  }

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void aWriteThatFailsPartWayKeepsTheFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("door.smobj");
    auto window = openEdited(path, dir.filePath("recovery"));
    QVERIFY(window);
    const QByteArray before = bytes(path);
    {
      test::FileSizeLimit limit(2048);  // bytes: the door's text is longer
      saveFails(*window, path, before, "writing failed after 2048 of");
    }
    savedWithTheEdit(*window, path);
  }

  void aFullDiskKeepsTheFile() {
    QTemporaryDir dir;
    test::SmallDisk disk(dir.filePath("disk"), 256);
    // (QSKIP takes a second, ignored, argument: with one, clang -Wpedantic warns.)
    if (!disk.mounted()) QSKIP("cannot mount a tmpfs here (needs root and CAP_SYS_ADMIN)", "");
    const QString path = dir.filePath("disk/door.smobj");
    auto window = openEdited(path, dir.filePath("recovery"));
    QVERIFY(window);
    const QByteArray before = bytes(path);
    QVERIFY(disk.fill());
    saveFails(*window, path, before, "No space left on device");
    disk.makeRoom();
    savedWithTheEdit(*window, path);
  }

  void aReadOnlyFileIsNotReplaced() {
    QTemporaryDir dir;
    QFile::setPermissions(dir.path(), QFileDevice::Permissions(0x7777));  // anyone may write
    const QString path = dir.filePath("door.smobj");
    auto window = openEdited(path, dir.filePath("recovery"));
    QVERIFY(window);
    QFile::setPermissions(path,
                          QFileDevice::ReadOwner | QFileDevice::ReadGroup | QFileDevice::ReadOther);
    const QByteArray before = bytes(path);
    {
      test::AsUnprivileged user;
      saveFails(*window, path, before, "read-only");
    }
    QFile::setPermissions(path, QFile::permissions(path) | QFileDevice::WriteOwner);
    savedWithTheEdit(*window, path);
  }

  void aReadOnlyFolderKeepsTheFile() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("locked");
    QVERIFY(QDir().mkpath(folder));
    const QString path = folder + "/door.smobj";
    auto window = openEdited(path, dir.filePath("recovery"));
    QVERIFY(window);
    QFile::setPermissions(path, QFileDevice::Permissions(0x6666));  // the file itself is writable
    QFile::setPermissions(dir.path(), QFileDevice::Permissions(0x7755));
    QFile::setPermissions(folder, QFileDevice::Permissions(0x5555));
    const QByteArray before = bytes(path);
    {
      test::AsUnprivileged user;
      saveFails(*window, path, before, "cannot create a temporary file beside it");
    }
    QFile::setPermissions(folder, QFileDevice::Permissions(0x7755));
    savedWithTheEdit(*window, path);
  }
};

QTEST_MAIN(SaveFaultsTest)
#include "save_faults_test.moc"
