// A complete object built from nothing through undo commands: it saves, reopens equal, and
// undoes back to empty and redoes to full.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "commands/add_remove_item.h"
#include "commands/change_value.h"
#include "commands/edit_behaviours.h"
#include "commands/rename_item.h"
#include "document/object_document.h"
#include "modeler_test_util.h"
#include "somod/formats/behaviour_text.h"
#include "somod/formats/io.h"
#include "somod/formats/validator.h"

using namespace somod;
using namespace somod::modeler;

class DocumentTest : public QObject {
  Q_OBJECT

 private:
  /// Builds the lever object through commands only.
  static void build(ObjectDocument& doc) {
    formats::Description d = doc.object().description;
    d.name = "Lever";
    d.className = "lever";
    changeDescription(&doc, d, "name");

    const int part = addNewItem(&doc, ItemKind::Part);
    edit<formats::Part>(&doc, part, "geometry", [](formats::Part& p) {
      p.geometry.primitive = formats::PrimitiveKind::Cylinder;
      p.geometry.radius = 0.02;
      p.geometry.height = 0.4;
      p.material.color = formats::Vec3(0.8, 0.1, 0.1);
    });
    renameItem(&doc, ItemRef{ItemKind::Part, part}, "stick");

    const int action = addNewItem(&doc, ItemKind::Action);
    edit<formats::Action>(&doc, action, "part", [](formats::Action& a) {
      a.part = "stick";
      a.axis = formats::Vec3::UnitY();
    });
    renameItem(&doc, ItemRef{ItemKind::Action, action}, "tilt");

    const int command = addNewItem(&doc, ItemKind::Command);
    edit<formats::Command>(&doc, command, "moves", [](formats::Command& c) {
      formats::CommandMove m;
      m.action = "tilt";
      m.to = 1.0;
      c.moves.push_back(m);
    });
    renameItem(&doc, ItemRef{ItemKind::Command, command}, "pull");

    const int position = addNewItem(&doc, ItemKind::Position);
    renameItem(&doc, ItemRef{ItemKind::Position, position}, "front");
    const int gesture = addNewItem(&doc, ItemKind::Gesture);
    edit<formats::Gesture>(&doc, gesture, "part", [](formats::Gesture& g) {
      g.part = "stick";
      g.site = formats::Vec3(0, 0, 0.18);
      g.posture.name = "power_cylinder";
    });
    renameItem(&doc, ItemRef{ItemKind::Gesture, gesture}, "grip");
    const int variable = addNewItem(&doc, ItemKind::Variable);
    renameItem(&doc, ItemRef{ItemKind::Variable, variable}, "pulled");

    const formats::BehavioursParse parsed = formats::parseBehaviours(
        "behaviour pull when pulled == false\n  goto front\n  gesture grip\n  play pull\n"
        "  set pulled = true\nend\n");
    QVERIFY(parsed.ok());
    doc.undoStack()->push(new EditBehavioursCommand(&doc, parsed.behaviours, 1));
  }

 private slots:
  void buildSaveReopenUndoRedo() {
    ObjectDocument doc;
    const formats::SmartObject empty = doc.object();
    build(doc);
    const formats::SmartObject full = doc.object();
    QCOMPARE(int(full.parts.size()), 1);
    QCOMPARE(int(full.behaviours.size()), 1);
    QVERIFY(doc.isModified());

    formats::ValidateOptions options;
    options.checkFiles = false;
    const formats::Diagnostics problems = formats::validateObject(full, options);
    QVERIFY2(!problems.hasErrors(), qPrintable(test::joined(problems)));

    QTemporaryDir dir;
    const QString path = dir.filePath("lever.smobj");
    const formats::Diagnostics saved = doc.save(path);
    QVERIFY2(!saved.hasErrors(), qPrintable(test::joined(saved)));
    QVERIFY(!doc.isModified());
    formats::Diagnostics read;
    std::unique_ptr<ObjectDocument> reopened = ObjectDocument::load(path, read);
    QVERIFY2(reopened && !read.hasErrors(), qPrintable(test::joined(read)));
    QVERIFY(reopened->object() == full);

    while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
    QVERIFY(doc.object() == empty);
    while (doc.undoStack()->canRedo()) doc.undoStack()->redo();
    QVERIFY(doc.object() == full);
    QVERIFY(!doc.isModified());
  }

  void consecutiveEditsOfOneFieldMerge() {
    ObjectDocument doc;
    const int part = addNewItem(&doc, ItemKind::Part);
    const int before = doc.undoStack()->count();
    for (double m : {1.5, 2.0, 2.5})
      edit<formats::Part>(&doc, part, "mass", [m](formats::Part& p) { p.mass = m; });
    QCOMPARE(doc.undoStack()->count(), before + 1);
    edit<formats::Part>(&doc, part, "name", [](formats::Part& p) { p.name = "x"; });
    QCOMPARE(doc.undoStack()->count(), before + 2);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.object().parts[0].mass, 1.0);
  }

  void badNamesAreRefused() {
    ObjectDocument doc;
    addNewItem(&doc, ItemKind::Part);
    addNewItem(&doc, ItemKind::Part);
    QString problem;
    QVERIFY(!renameItem(&doc, ItemRef{ItemKind::Part, 1}, "part", &problem));
    QVERIFY(problem.contains("already"));
    QVERIFY(!renameItem(&doc, ItemRef{ItemKind::Part, 1}, "2 words", &problem));
    QVERIFY(problem.contains("not a name"));
    QCOMPARE(QString::fromStdString(doc.object().parts[1].name), QStringLiteral("part_2"));
  }

  void selectionStaysOnTheSameItem() {
    ObjectDocument doc;
    for (int i = 0; i < 3; ++i) addNewItem(&doc, ItemKind::Part);
    doc.setCurrentItem(ItemRef{ItemKind::Part, 2});
    QSignalSpy spy(&doc, &ObjectDocument::currentItemChanged);
    QVERIFY(removeItem(&doc, ItemRef{ItemKind::Part, 0}, RemovePolicy::Refuse));
    QCOMPARE(doc.currentItem(), (ItemRef{ItemKind::Part, 1}));
    QCOMPARE(spy.count(), 1);
    doc.undoStack()->undo();  // the part comes back in front of the selected one
    QCOMPARE(doc.currentItem(), (ItemRef{ItemKind::Part, 2}));
    QCOMPARE(QString::fromStdString(doc.object().parts[2].name), QStringLiteral("part_3"));
    QVERIFY(removeItem(&doc, ItemRef{ItemKind::Part, 2}, RemovePolicy::Refuse));
    QVERIFY(!doc.currentItem().valid());
  }

  void duplicateGetsAUniqueName() {
    ObjectDocument doc;
    const int part = addNewItem(&doc, ItemKind::Part);
    QCOMPARE(duplicateItem(&doc, ItemRef{ItemKind::Part, part}), 1);
    QCOMPARE(QString::fromStdString(doc.object().parts[1].name), QStringLiteral("part_copy"));
    QCOMPARE(doc.currentItem(), (ItemRef{ItemKind::Part, 1}));
  }
};

QTEST_GUILESS_MAIN(DocumentTest)
#include "document_test.moc"
