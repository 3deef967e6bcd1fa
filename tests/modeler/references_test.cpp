// Renames follow every reference; deletions are refused or fix what would dangle, and no
// saved file ever names a missing item.
#include <QTemporaryDir>
#include <QtTest>

#include "commands/add_remove_item.h"
#include "commands/rename_item.h"
#include "document/object_document.h"
#include "document/references.h"
#include "modeler_test_util.h"
#include "somod/formats/behaviour_text.h"
#include "somod/formats/io.h"
#include "somod/formats/validator.h"

using namespace somod;
using namespace somod::modeler;

namespace {

/// Errors about names that refer to nothing, after a save and a reload.
QString danglingAfterSave(const ObjectDocument& doc) {
  QTemporaryDir dir;
  const QString path = dir.filePath("saved.smobj");
  formats::SmartObject copy = doc.object();
  const formats::Diagnostics saved = formats::saveObject(copy, path.toStdString());
  if (saved.hasErrors()) return test::joined(saved);
  formats::ObjectRead read = formats::readObjectFile(path.toStdString());
  if (!read.object) return test::joined(read.diagnostics);
  read.object->source.path = doc.object().source.path;  // mesh paths stay resolvable
  QString out;
  const formats::Diagnostics found = formats::validateObject(*read.object);
  for (const formats::Diagnostic& d : found.items())
    if (d.code == "unknown-reference") out += QString::fromStdString(formats::formatDiagnostic(d));
  return out;
}

}  // namespace

class ReferencesTest : public QObject {
  Q_OBJECT
 private slots:
  void renamePositionUsedByBehaviour() {
    auto doc = test::openSample("door.smobj");
    const int front = indexOfName(doc->object(), ItemKind::Position, "front");
    QVERIFY(front >= 0);
    QVERIFY(renameItem(doc.get(), ItemRef{ItemKind::Position, front}, "at_handle"));
    const formats::Behaviour* open = doc->object().findBehaviour("open");
    QVERIFY(open != nullptr);
    QCOMPARE(QString::fromStdString(open->instructions.front().target),
             QStringLiteral("at_handle"));
    QVERIFY(danglingAfterSave(*doc).isEmpty());
    doc->undoStack()->undo();
    QCOMPARE(
        QString::fromStdString(doc->object().findBehaviour("open")->instructions.front().target),
        QStringLiteral("front"));
  }

  void renamePartFollowsEveryKindOfReference() {
    auto doc = test::openSample("door.smobj");
    const int leaf = indexOfName(doc->object(), ItemKind::Part, "leaf");
    const int handle = indexOfName(doc->object(), ItemKind::Part, "handle");
    QVERIFY(renameItem(doc.get(), ItemRef{ItemKind::Part, leaf}, "panel"));
    QVERIFY(renameItem(doc.get(), ItemRef{ItemKind::Part, handle}, "knob"));
    const formats::SmartObject& o = doc->object();
    QCOMPARE(QString::fromStdString(o.parts[std::size_t(handle)].parent), QStringLiteral("panel"));
    QCOMPARE(QString::fromStdString(o.actions[0].part), QStringLiteral("panel"));
    QCOMPARE(QString::fromStdString(o.gestures[0].part), QStringLiteral("knob"));
    QCOMPARE(QString::fromStdString(o.findBehaviour("open")->instructions[1].target),
             QStringLiteral("knob"));
    QVERIFY(danglingAfterSave(*doc).isEmpty());
  }

  void renameActionFollowsCommands() {
    auto doc = test::openSample("door.smobj");
    QVERIFY(renameItem(doc.get(), ItemRef{ItemKind::Action, 0}, "hinge"));
    for (const formats::Command& c : doc->object().commands)
      QCOMPARE(QString::fromStdString(c.moves.front().action), QStringLiteral("hinge"));
  }

  void deleteUsedGestureIsRefused() {
    auto doc = test::openSample("door.smobj");
    const formats::SmartObject before = doc->object();
    std::vector<Reference> refs;
    QVERIFY(!removeItem(doc.get(), ItemRef{ItemKind::Gesture, 0}, RemovePolicy::Refuse, &refs));
    QCOMPARE(int(refs.size()), 1);  // "open" takes the handle ("close" pushes the leaf)
    QVERIFY(QString::fromStdString(refs[0].where).contains("gesture grasp_handle"));
    QVERIFY(doc->object() == before);
  }

  void deleteUsedGestureWithFixLeavesNothingDangling() {
    auto doc = test::openSample("door.smobj");
    const formats::SmartObject before = doc->object();
    QVERIFY(removeItem(doc.get(), ItemRef{ItemKind::Gesture, 0}, RemovePolicy::Fix));
    QVERIFY(doc->object().findGesture("grasp_handle") == nullptr);
    QCOMPARE(int(doc->object().gestures.size()), 1);
    for (const formats::Behaviour& b : doc->object().behaviours)
      for (const formats::Instruction& in : b.instructions)
        if (in.op == formats::Op::Gesture)
          QCOMPARE(QString::fromStdString(in.target), QStringLiteral("push_leaf"));
    QVERIFY2(danglingAfterSave(*doc).isEmpty(), qPrintable(danglingAfterSave(*doc)));
    doc->undoStack()->undo();
    QVERIFY(doc->object() == before);
  }

  void deletePartCascades() {
    auto doc = test::openSample("door.smobj");
    const int leaf = indexOfName(doc->object(), ItemKind::Part, "leaf");
    QVERIFY(removeItem(doc.get(), ItemRef{ItemKind::Part, leaf}, RemovePolicy::Fix));
    const formats::SmartObject& o = doc->object();
    QVERIFY(o.findPart("leaf") == nullptr);
    QCOMPARE(QString::fromStdString(o.findPart("handle")->parent), QStringLiteral("frame"));
    QVERIFY(o.actions.empty());  // the swing moved the leaf
    for (const formats::Command& c : o.commands) QVERIFY(c.moves.empty());
    QVERIFY2(danglingAfterSave(*doc).isEmpty(), qPrintable(danglingAfterSave(*doc)));
  }

  void deleteVariablePrunesConditions() {
    auto doc = test::openSample("door.smobj");
    const int locked = indexOfName(doc->object(), ItemKind::Variable, "locked");
    QVERIFY(removeItem(doc.get(), ItemRef{ItemKind::Variable, locked}, RemovePolicy::Fix));
    const formats::Behaviour* open = doc->object().findBehaviour("open");
    QVERIFY(open->precondition.has_value());
    QCOMPARE(QString::fromStdString(formats::printCondition(*open->precondition)),
             QStringLiteral("state == closed"));
    QVERIFY(danglingAfterSave(*doc).isEmpty());
  }

  void unusedItemIsDeletedWithoutAsking() {
    auto doc = test::openSample("door.smobj");
    const int count = int(doc->object().commands.size());
    const int ajar = indexOfName(doc->object(), ItemKind::Command, "push_half");
    QVERIFY(!removeItem(doc.get(), ItemRef{ItemKind::Command, ajar}, RemovePolicy::Refuse));
    const int added = addNewItem(doc.get(), ItemKind::Command);
    QVERIFY(removeItem(doc.get(), ItemRef{ItemKind::Command, added}, RemovePolicy::Refuse));
    QCOMPARE(int(doc->object().commands.size()), count);
  }
};

QTEST_GUILESS_MAIN(ReferencesTest)
#include "references_test.moc"
