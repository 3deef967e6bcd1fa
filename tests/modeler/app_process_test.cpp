// The real somod-modeler as a process: --screenshot writes a PNG of the asked size that is
// not blank and fails clearly on bad input; autosave leaves a recovery file that survives
// kill -9, and the next start recovers the edits.
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "commands/random_edits.h"
#include "modeler_test_util.h"
#include "somod/formats/io.h"

using namespace somod;

namespace {

/// The environment of a modeler process with settings of its own in dir.
QProcessEnvironment ownSettings(const QString& dir) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("XDG_CONFIG_HOME", dir);
  env.insert("XDG_DATA_HOME", dir);
  return env;
}

/// Runs somod-modeler to the end; returns its exit code (-1 when it crashed or hung).
int run(const QStringList& args, const QString& configDir, QByteArray* out = nullptr,
        QByteArray* err = nullptr) {
  QProcess p;
  p.setProcessEnvironment(ownSettings(configDir));
  p.start(QStringLiteral(SOMOD_MODELER_EXE), args);
  if (!p.waitForFinished(60000)) {
    p.kill();
    p.waitForFinished();
    return -1;
  }
  if (out != nullptr) *out = p.readAllStandardOutput();
  if (err != nullptr) *err = p.readAllStandardError();
  return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

QString readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

QStringList recoveryFiles(const QString& dir) {
  return QDir(dir).entryList({"*.smobj"}, QDir::Files);
}

}  // namespace

class AppProcessTest : public QObject {
  Q_OBJECT
 private slots:
  void screenshotHasTheSizeAndIsNotBlank() {
    QTemporaryDir dir;
    const QString png = dir.filePath("door.png");
    QByteArray out, err;
    const int code = run({modeler::test::samplesObjects() + "/door.smobj", "--screenshot", png,
                          "--size", "1200x800"},
                         dir.path(), &out, &err);
    QVERIFY2(code == 0, err.constData());
    const QImage image(png);
    QCOMPARE(image.size(), QSize(1200, 800));
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 4)
      for (int x = 0; x < image.width(); x += 4) colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 200, qPrintable(QString::number(colours.size())));
    // The viewport is in the picture: its dark background fills a good share of it.
    int dark = 0, samples = 0;
    for (int y = 100; y < 500; y += 8)
      for (int x = 300; x < 900; x += 8, ++samples) dark += qGray(image.pixel(x, y)) < 70;
    QVERIFY2(dark > samples / 4, qPrintable(QString("%1 of %2").arg(dark).arg(samples)));
  }

  void screenshotOfABadFileFailsClearly() {
    QTemporaryDir dir;
    const QString bad = dir.filePath("broken.smobj");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ \"format\": \"somod-object\", \"version\": 2, \"parts\": [ oops");
    f.close();
    QByteArray out, err;
    const int code = run({bad, "--screenshot", dir.filePath("x.png")}, dir.path(), &out, &err);
    QVERIFY(code > 0);
    QVERIFY2(err.contains("broken.smobj") && err.contains("cannot open"), err.constData());
    QVERIFY(!QFile::exists(dir.filePath("x.png")));
  }

  void screenshotToAnUnwritablePlaceFailsClearly() {
    QTemporaryDir dir;
    QByteArray out, err;
    const int code = run({modeler::test::samplesObjects() + "/box.smobj", "--screenshot",
                          dir.filePath("no/such/folder/x.png")},
                         dir.path(), &out, &err);
    QVERIFY(code > 0);
    QVERIFY2(err.contains("cannot write"), err.constData());
  }

  void killedProcessIsRecovered() {
    QTemporaryDir dir;
    const QString recovery = dir.filePath("recovery");
    const QString object = dir.filePath("box.smobj");
    QVERIFY(QFile::copy(modeler::test::samplesObjects() + "/box.smobj", object));

    QProcess first;
    first.setProcessEnvironment(ownSettings(dir.path()));
    first.start(QStringLiteral(SOMOD_MODELER_EXE),
                {object, "--recovery-dir", recovery, "--autosave-interval", "1", "--test-set-name",
                 "Recovered box"});
    QVERIFY(first.waitForStarted());
    // Wait for the autosave to hold the edit (no timing is asserted: this only waits).
    QTRY_VERIFY_WITH_TIMEOUT(
        recoveryFiles(recovery).size() == 1 &&
            readAll(recovery + "/" + recoveryFiles(recovery).front()).contains("Recovered box"),
        30000);
    first.kill();  // SIGKILL: no chance to clean up
    QVERIFY(first.waitForFinished());
    QCOMPARE(recoveryFiles(recovery).size(), 1);

    const QString dumped = dir.filePath("recovered.smobj");
    QByteArray out, err;
    const int code = run({"--recovery-dir", recovery, "--recover", "--dump-object", dumped},
                         dir.path(), &out, &err);
    QVERIFY2(code == 0, err.constData());
    QVERIFY2(out.trimmed().endsWith("box.smobj"), out.constData());  // named after the original
    formats::ObjectRead read = formats::readObjectFile(dumped.toStdString());
    QVERIFY(read.object);
    QCOMPARE(QString::fromStdString(read.object->description.name),
             QStringLiteral("Recovered box"));
    formats::ObjectRead original = formats::readObjectFile(object.toStdString());
    QVERIFY(original.object);
    original.object->description.name = "Recovered box";
    QVERIFY(*read.object == *original.object);  // the edit, and nothing else
  }

  void killedInTheMiddleOfEditsRecoversUpToTheLastAutosave() {
    QTemporaryDir dir;
    const QString recovery = dir.filePath("recovery");
    const QString object = dir.filePath("printer.smobj");
    QVERIFY(QFile::copy(modeler::test::samplesObjects() + "/printer.smobj", object));

    QProcess first;
    first.setProcessEnvironment(ownSettings(dir.path()));
    first.start(
        QStringLiteral(SOMOD_MODELER_EXE),
        {object, "--recovery-dir", recovery, "--autosave-interval", "1", "--test-edits", "100000"});
    QVERIFY(first.waitForStarted());
    // Edits go on while the autosave runs; wait for a few autosaves, then kill mid-edit.
    QByteArray printed;
    QString autosaved;
    QTRY_VERIFY_WITH_TIMEOUT(
        (printed += first.readAllStandardOutput(), printed.count('\n') >= 150) &&
            recoveryFiles(recovery).size() == 1 &&
            !(autosaved = readAll(recovery + "/" + recoveryFiles(recovery).front())).isEmpty(),
        60000);
    first.kill();  // SIGKILL while editing
    QVERIFY(first.waitForFinished());
    printed += first.readAllStandardOutput();
    const int made = printed.count('\n');

    const QString dumped = dir.filePath("recovered.smobj");
    QByteArray out, err;
    QCOMPARE(run({"--recovery-dir", recovery, "--recover", "--dump-object", dumped}, dir.path(),
                 &out, &err),
             0);
    formats::ObjectRead recovered = formats::readObjectFile(dumped.toStdString());
    formats::ObjectRead seen = formats::readObjectText(autosaved.toStdString(), "autosaved.smobj");
    QVERIFY(recovered.object && seen.object);

    // Make the same edits here: the recovered object is the state after some edit k, no
    // earlier than the autosave seen before the kill and no later than the edits made.
    formats::Diagnostics d;
    std::unique_ptr<modeler::ObjectDocument> doc = modeler::ObjectDocument::load(object, d);
    QVERIFY(doc);
    modeler::EditRandom random(1);
    int k = -1, seenAt = -1;
    for (int i = 0; i <= made && k < 0; ++i) {
      if (i > 0) modeler::randomEdit(doc.get(), random);
      if (seenAt < 0 && doc->object() == *seen.object) seenAt = i;
      if (seenAt >= 0 && doc->object() == *recovered.object) k = i;
    }
    QVERIFY2(seenAt >= 0, "the autosave seen is not a state of the edits");
    QVERIFY2(
        k >= seenAt,
        qPrintable(QString("recovered state not found after edit %1 of %2").arg(seenAt).arg(made)));
    QVERIFY2(k > 0 && k <= made, qPrintable(QString("k = %1 of %2").arg(k).arg(made)));
    qInfo("killed after %d edits; the recovery holds the first %d (autosave seen: %d)", made, k,
          seenAt);
  }
};

QTEST_GUILESS_MAIN(AppProcessTest)
#include "app_process_test.moc"
