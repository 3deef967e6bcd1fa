// Every sample opens in the modeler; the object tree shows as many items per feature class
// as the file holds; an edit through commands saves (elsewhere, mesh paths rebased) and
// reopens equal and valid.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "commands/change_value.h"
#include "commands/import_geometry.h"
#include "commands/rename_item.h"
#include "document/object_document.h"
#include "modeler_test_util.h"
#include "models/object_tree_model.h"
#include "somod/formats/io.h"
#include "somod/formats/validator.h"

using namespace somod;
using namespace somod::modeler;

class SamplesTest : public QObject {
  Q_OBJECT
 private slots:
  void treeCountsMatchTheFile_data() {
    QTest::addColumn<QString>("path");
    for (const QString& path : test::sampleObjectFiles())
      QTest::newRow(qPrintable(QFileInfo(path).baseName())) << path;
  }

  void treeCountsMatchTheFile() {
    QFETCH(QString, path);
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    formats::Diagnostics d;
    std::unique_ptr<ObjectDocument> doc = ObjectDocument::load(path, d);
    QVERIFY2(doc && !d.hasErrors(), qPrintable(test::joined(d)));
    ObjectTreeModel model(doc.get());
    QCOMPARE(model.rowCount(), 8);
    for (ItemKind kind : kAllKinds) {
      if (kind == ItemKind::Description) continue;
      const QModelIndex group = model.indexOf(ItemRef{kind, -1});
      const int inFile = json.value(QString::fromStdString(kindMember(kind))).toArray().size();
      QCOMPARE(model.rowCount(group), inFile);
      for (int i = 0; i < inFile; ++i) {
        const QString name = json.value(QString::fromStdString(kindMember(kind)))
                                 .toArray()[i]
                                 .toObject()["name"]
                                 .toString();
        QCOMPARE(model.data(model.index(i, 0, group), Qt::EditRole).toString(), name);
      }
    }
  }

  void editSaveReopen_data() { treeCountsMatchTheFile_data(); }

  void editSaveReopen() {
    QFETCH(QString, path);
    formats::Diagnostics d;
    std::unique_ptr<ObjectDocument> doc = ObjectDocument::load(path, d);
    QVERIFY(doc);
    const formats::SmartObject original = doc->object();
    ObjectTreeModel model(doc.get());  // the tree follows every edit below

    formats::Description description = doc->object().description;
    description.purpose += " (edited)";
    changeDescription(doc.get(), description, "purpose");
    if (!doc->object().parts.empty()) {
      edit<formats::Part>(doc.get(), 0, "mass", [](formats::Part& p) { p.mass += 1.0; });
      QVERIFY(renameItem(doc.get(), ItemRef{ItemKind::Part, 0}, "renamed_part"));
    }
    QVERIFY(doc->isModified());

    QTemporaryDir dir;
    const QString target = dir.filePath("copy.smobj");
    rebaseMeshPaths(doc.get(), dir.path());
    const formats::Diagnostics saved = doc->save(target);
    QVERIFY2(!saved.hasErrors(), qPrintable(test::joined(saved)));
    std::unique_ptr<ObjectDocument> reopened = ObjectDocument::load(target, d);
    QVERIFY(reopened);
    QVERIFY(reopened->object() == doc->object());
    QVERIFY(!(reopened->object() == original));
    const formats::Diagnostics problems = formats::validateObject(reopened->object());
    QVERIFY2(!problems.hasErrors(), qPrintable(test::joined(problems)));
    QCOMPARE(model.rowCount(model.indexOf(ItemRef{ItemKind::Part, -1})),
             int(original.parts.size()));
    if (!original.parts.empty())
      QCOMPARE(
          model.data(model.index(0, 0, model.indexOf(ItemRef{ItemKind::Part, -1})), Qt::EditRole)
              .toString(),
          QStringLiteral("renamed_part"));
  }
};

QTEST_GUILESS_MAIN(SamplesTest)
#include "samples_test.moc"
