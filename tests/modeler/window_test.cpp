// The main window driven in-process: bad files keep the editor usable, the behaviour
// editor flows into the document through undo commands, diagnostics select what they are
// about, geometry imports, gizmo drags are one undo step each, and autosave cleans up.
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "commands/add_remove_item.h"
#include "document/autosave.h"
#include "modeler_test_util.h"
#include "views/behaviour_editor.h"
#include "views/diagnostics_panel.h"
#include "views/main_window.h"
#include "views/property_form.h"
#include "views/property_panel.h"
#include "views/viewport.h"

using namespace somod;
using namespace somod::modeler;

namespace {

WindowOptions quiet(const QString& recovery) {
  WindowOptions o;
  o.interactive = false;
  o.recoveryDirectory = recovery;
  o.autosaveSeconds = 0;
  return o;
}

void writeFile(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(text);
}

}  // namespace

class WindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void corruptFileKeepsTheEditorUsable() {
    QTemporaryDir dir;
    MainWindow window(quiet(dir.path()));
    QVERIFY(window.openFile(test::samplesObjects() + "/box.smobj"));
    const formats::SmartObject before = window.document()->object();
    for (const QByteArray& text :
         {QByteArray("not json at all"), QByteArray("{\"format\": \"somod-world\"}"),
          QByteArray("\xff\xfe\x00garbage", 10), QByteArray()}) {
      writeFile(dir.filePath("bad.smobj"), text);
      formats::Diagnostics d;
      QVERIFY(!window.openFile(dir.filePath("bad.smobj"), &d));
      QVERIFY(d.hasErrors());
      QVERIFY(window.document()->object() == before);
    }
    QVERIFY(!window.openFile(dir.filePath("missing.smobj")));
    QVERIFY(addNewItem(window.document(), ItemKind::Part) >= 0);
  }

  void fileWithErrorsOpensAndShowsThem() {
    QTemporaryDir dir;
    writeFile(
        dir.filePath("dangling.smobj"),
        R"({"format": "somod-object", "version": 2, "description": {"name": "D", "class": "d"},
                  "parts": [{"name": "p", "geometry": {"primitive": "box", "size": [1, 1, 1]}}],
                  "gestures": [{"name": "g", "part": "nowhere", "posture": "power_sphere"}]})");
    MainWindow window(quiet(dir.path()));
    QVERIFY(window.openFile(dir.filePath("dangling.smobj")));
    window.diagnosticsPanel()->validateNow();
    const auto& shown = window.diagnosticsPanel()->shown();
    auto it = std::find_if(shown.begin(), shown.end(), [](const formats::Diagnostic& d) {
      return d.code == "unknown-reference";
    });
    QVERIFY(it != shown.end());
    // Activating it selects the gesture.
    emit window.diagnosticsPanel()->diagnosticActivated(*it);
    QCOMPARE(window.document()->currentItem(), (ItemRef{ItemKind::Gesture, 0}));
  }

  void behaviourTextFlowsIntoTheDocument() {
    QTemporaryDir dir;
    MainWindow window(quiet(dir.path()));
    QVERIFY(window.openFile(test::samplesObjects() + "/door.smobj"));
    BehaviourEditor* editor = window.behaviourEditor();
    const auto behaviours = window.document()->object().behaviours;
    QString text = editor->textEdit()->toPlainText();
    text.replace("goto swing_side", "goto sw1ng_side");  // parses, but names nothing
    text += "\nbehaviour knock\n  wait 0.5\nend\n";
    editor->textEdit()->setPlainText(text);
    editor->commitNow();
    QCOMPARE(editor->errorCount(), 0);
    QCOMPARE(int(window.document()->object().behaviours.size()), int(behaviours.size()) + 1);
    // The unknown position is underlined on its line, from the validator.
    const auto marks = editor->textEdit()->extraSelections();
    QVERIFY(std::any_of(marks.begin(), marks.end(), [](const QTextEdit::ExtraSelection& m) {
      return m.cursor.selectedText().contains("sw1ng_side") &&
             m.format.toolTip().contains("swing_side");
    }));
    QVERIFY(window.document()->undoStack()->canUndo());

    editor->textEdit()->setPlainText(text + "behaviour broken\n  goto\nend\n");
    editor->commitNow();
    QVERIFY(editor->errorCount() > 0);
    QVERIFY(!editor->textEdit()->extraSelections().isEmpty());  // underlined
    QCOMPARE(int(window.document()->object().behaviours.size()), int(behaviours.size()) + 1);

    window.document()->undoStack()->undo();
    QVERIFY(window.document()->object().behaviours == behaviours);
    QVERIFY(!editor->textEdit()->toPlainText().contains("knock"));  // the text follows undo
  }

  void importChoosesNodes() {
    QTemporaryDir dir;
    MainWindow window(quiet(dir.path()));
    const QString mesh = QStringLiteral(SOMOD_SAMPLES_DIR "/meshes/door.obj");
    const QStringList nodes = {"leaf", "handle"};
    QVERIFY(window.importGeometry(mesh, &nodes));
    const formats::SmartObject& o = window.document()->object();
    QCOMPARE(int(o.parts.size()), 2);
    QCOMPARE(QString::fromStdString(o.parts[1].geometry.node), QStringLiteral("handle"));
    QVERIFY(QFileInfo(QString::fromStdString(o.parts[0].geometry.mesh)).isAbsolute());  // untitled
    QVERIFY(window.saveAs(dir.filePath("imported.smobj")));
    QVERIFY(!QFileInfo(QString::fromStdString(window.document()->object().parts[0].geometry.mesh))
                 .isAbsolute());
    QVERIFY(
        !window.importGeometry(dir.filePath("imported.smobj")));  // not a mesh: refused, no crash
    window.document()->undoStack()->undo();                       // the path rebase
    window.document()->undoStack()->undo();                       // the import, as one step
    QCOMPARE(int(window.document()->object().parts.size()), 0);
  }

  void gizmoDragIsOneUndoStep() {
    QTemporaryDir dir;
    MainWindow window(quiet(dir.path()));
    QVERIFY(window.openFile(test::samplesObjects() + "/box.smobj"));
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    Viewport* viewport = window.viewport();
    window.document()->setCurrentItem(ItemRef{ItemKind::Part, 0});
    const std::optional<GizmoSpec> spec = viewport->scene()->gizmoFor(ItemRef{ItemKind::Part, 0});
    QVERIFY(spec);
    QPointF start, end;
    const double size = gizmoSize(*spec, viewport->camera());
    QVERIFY(
        viewport->camera().project(spec->origin + 0.7 * size * Eigen::Vector3d::UnitX(), &start));
    QVERIFY(viewport->camera().project(spec->origin + 1.5 * size * Eigen::Vector3d::UnitX(), &end));
    const double x0 = window.document()->object().parts[0].transform.translation.x();
    const int steps = window.document()->undoStack()->count();
    QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, start.toPoint());
    for (int i = 1; i <= 5; ++i) {
      const QPointF p = start + (end - start) * (i / 5.0);
      QMouseEvent move(QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(viewport, &move);
    }
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, end.toPoint());
    const formats::Part& moved = window.document()->object().parts[0];
    QVERIFY2(moved.transform.translation.x() > x0 + 0.2 * size,
             qPrintable(QString::number(moved.transform.translation.x())));
    QCOMPARE(moved.transform.translation.y(), 0.0);
    QCOMPARE(window.document()->undoStack()->count(), steps + 1);
    window.document()->undoStack()->undo();
    QCOMPARE(window.document()->object().parts[0].transform.translation.x(), x0);
  }

  void propertyEditsGoThroughCommands() {
    QTemporaryDir dir;
    MainWindow window(quiet(dir.path()));
    QVERIFY(window.openFile(test::samplesObjects() + "/door.smobj"));
    window.show();
    ObjectDocument* doc = window.document();
    doc->setCurrentItem(ItemRef{ItemKind::Action, 0});
    auto* panel = window.findChild<PropertyPanel*>();
    QVERIFY(panel && panel->form());
    // Angles show in degrees and are stored in radians.
    ScaledSpinBox* maximum = nullptr;
    for (ScaledSpinBox* box : panel->form()->findChildren<ScaledSpinBox*>())
      if (box->suffix() == QStringLiteral("°") && std::abs(box->value() - 90.0) < 0.01)
        maximum = box;
    QVERIFY(maximum);
    maximum->setValue(45.0);
    QVERIFY(std::abs(doc->object().actions[0].max - M_PI / 4) < 1e-9);
    doc->undoStack()->undo();
    QVERIFY(std::abs(doc->object().actions[0].max - 1.570796) < 1e-9);
    QVERIFY(std::abs(maximum->value() - 90.0) < 0.01);  // the field follows undo

    // Switching a part from mesh to primitive rebuilds the form from inside its own handler.
    doc->setCurrentItem(ItemRef{ItemKind::Part, 0});
    QComboBox* kind = nullptr;
    for (QComboBox* c : panel->form()->findChildren<QComboBox*>())
      if (c->findData("primitive") >= 0 && c->findData("mesh") >= 0) kind = c;
    QVERIFY(kind);
    kind->setCurrentIndex(kind->findData("primitive"));
    emit kind->activated(kind->currentIndex());
    QCoreApplication::processEvents();
    QCOMPARE(int(doc->object().parts[0].geometry.kind), int(formats::Geometry::Kind::Primitive));
    QVERIFY(panel->form() != nullptr);
  }

  void autosaveWritesAndCleansUp() {
    QTemporaryDir dir;
    std::unique_ptr<ObjectDocument> doc = std::make_unique<ObjectDocument>();
    Autosave autosave(dir.filePath("rec"));
    autosave.setDocument(doc.get());
    QVERIFY(!autosave.saveNow());  // nothing changed
    addNewItem(doc.get(), ItemKind::Part);
    QVERIFY(autosave.saveNow());
    QVERIFY(QFile::exists(autosave.recoveryPath()));
    QVERIFY(Autosave::pending(dir.filePath("rec")).isEmpty());  // this process is alive
    QVERIFY(!doc->save(dir.filePath("saved.smobj")).hasErrors());
    QVERIFY(!QFile::exists(autosave.recoveryPath()));  // saved: nothing to recover
  }
};

QTEST_MAIN(WindowTest)
#include "window_test.moc"
