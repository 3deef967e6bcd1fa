// Property test of the undo machinery: seeded random edits of every sample object through the
// editor's commands, then undo of everything, restore the original exactly (equal object,
// byte-identical file text); redo of everything gives the edited object back, and the edited
// object survives save and load.
#include <QTemporaryDir>
#include <QtTest>

#include "commands/random_edits.h"
#include "modeler_test_util.h"
#include "somod/formats/io.h"

using namespace somod;
using namespace somod::modeler;

class UndoPropertyTest : public QObject {
  Q_OBJECT

 private slots:
  void randomEditsUndoToTheOriginal_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("seed");
    for (const QString& file : test::sampleObjectFiles())
      for (int seed = 1; seed <= 12; ++seed)
        QTest::newRow(qPrintable(QFileInfo(file).baseName() + "/" + QString::number(seed)))
            << file << seed;
  }

  void randomEditsUndoToTheOriginal() {
    QFETCH(QString, file);
    QFETCH(int, seed);
    formats::Diagnostics d;
    std::unique_ptr<ObjectDocument> doc = ObjectDocument::load(file, d);
    QVERIFY2(doc, qPrintable(test::joined(d)));
    const formats::SmartObject original = doc->object();
    const std::string originalText = formats::writeObject(original);

    EditRandom random(static_cast<std::uint64_t>(seed));
    QStringList log;
    int changed = 0;
    for (int i = 0; i < 60; ++i) {
      const formats::SmartObject before = doc->object();
      log << randomEdit(doc.get(), random);
      changed += !(doc->object() == before);
    }
    QVERIFY2(changed >= 30, qPrintable(log.join("\n")));  // the edits really edit
    const formats::SmartObject edited = doc->object();
    const std::string editedText = formats::writeObject(edited);
    QVERIFY(editedText != originalText);

    while (doc->undoStack()->canUndo()) doc->undoStack()->undo();
    QVERIFY2(doc->object() == original, qPrintable(log.join("\n")));
    QCOMPARE(formats::writeObject(doc->object()), originalText);
    QVERIFY(!doc->isModified());

    while (doc->undoStack()->canRedo()) doc->undoStack()->redo();
    QVERIFY2(doc->object() == edited, qPrintable(log.join("\n")));
    QCOMPARE(formats::writeObject(doc->object()), editedText);

    // What the edits made saves and reads back the same (even if it does not validate).
    QTemporaryDir dir;
    QVERIFY(!doc->save(dir.filePath("edited.smobj")).hasErrors());
    formats::ObjectRead again = formats::readObjectFile(dir.filePath("edited.smobj").toStdString());
    QVERIFY2(again.object, qPrintable(test::joined(again.diagnostics)));
    QVERIFY(*again.object == edited);
  }

  void theSameSeedMakesTheSameEdits() {
    auto a = test::openSample("door.smobj");
    auto b = test::openSample("door.smobj");
    EditRandom ra(7), rb(7);
    for (int i = 0; i < 40; ++i) QCOMPARE(randomEdit(a.get(), ra), randomEdit(b.get(), rb));
    QVERIFY(a->object() == b->object());
  }
};

QTEST_GUILESS_MAIN(UndoPropertyTest)
#include "undo_property_test.moc"
