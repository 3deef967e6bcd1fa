// The behaviour and perception previews driven without a human: the door's behaviours run to
// their end through the runtime (the variable is set, the leaf turns, the agent walks),
// step and reset, a refused claim says why; the cone seen through the shipped 1D and 2D
// models gives retinas, regions and a prediction; the window's preview docks are captured
// into PNGs under the build folder.
#include <QDockWidget>
#include <QListWidget>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include "modeler_test_util.h"
#include "preview/behaviour_preview.h"
#include "preview/behaviour_preview_panel.h"
#include "preview/look_picture.h"
#include "preview/perception_panel.h"
#include "preview/perception_preview.h"
#include "preview/run_pose.h"
#include "somod/runtime/features.h"
#include "views/main_window.h"
#include "views/viewport.h"

using namespace somod;
using namespace somod::modeler;

namespace {

formats::Value variable(const runtime::Run& run, const std::string& name) {
  const runtime::ObjectModel& om = run.model().objects.front();
  for (std::size_t i = 0; i < om.variables.size(); ++i)
    if (om.variables[i].name == name) return run.state().instances.front().variables[i];
  return formats::Value(false);
}

QString describe(const BehaviourPreview& p) {
  return p.statusText() + "\n" + p.log().join('\n') + "\n" + test::joined(p.problems());
}

/// Pixels of a retina where an object was hit.
int objectPixels(const runtime::RetinaImage& r) {
  int n = 0;
  for (int i : r.instance) n += i >= 0 ? 1 : 0;
  return n;
}

/// Whether an image has more than a handful of distinct colours (not blank).
bool hasContent(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 3)
    for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
  return colours.size() > 20;
}

QString outputPath(const QString& name) {
  QDir().mkpath(QStringLiteral(SOMOD_TEST_OUTPUT_DIR "/screenshots"));
  return QStringLiteral(SOMOD_TEST_OUTPUT_DIR "/screenshots/") + name;
}

void settle(MainWindow& window, int ms = 400) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < ms || window.viewport()->framesDrawn() < 2) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    window.viewport()->update();
    if (clock.elapsed() > 5000) break;
  }
}

}  // namespace

class PreviewTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void doorOpensToTheEnd() {
    auto doc = test::openSample("door.smobj");
    BehaviourPreview p(doc.get(), nullptr);
    p.setBehaviour("open");
    QVERIFY2(p.run() != nullptr, qPrintable(describe(p)));
    QCOMPARE(p.status(), BehaviourPreview::Status::Ready);
    const runtime::Run& run = *p.run();
    const runtime::AgentState start = run.state().agents.front();
    const std::vector<Eigen::Isometry3d> closed =
        documentPartPlacements(doc->object(), run.model(), run.state(), kPreviewInstance);
    QCOMPARE(closed.size(), doc->object().parts.size());
    QCOMPARE(std::get<std::string>(variable(run, "state")), std::string("closed"));
    QVERIFY2(p.runToEnd(120.0), qPrintable(describe(p)));
    QVERIFY2(p.status() == BehaviourPreview::Status::Completed, qPrintable(describe(p)));
    QCOMPARE(std::get<std::string>(variable(*p.run(), "state")), std::string("open"));
    // The leaf swung, the agent walked, the behaviour's events were logged.
    const std::vector<Eigen::Isometry3d> open =
        documentPartPlacements(doc->object(), run.model(), run.state(), kPreviewInstance);
    const int leaf = indexOfName(doc->object(), ItemKind::Part, "leaf");
    QVERIFY(leaf >= 0);
    QVERIFY((open[std::size_t(leaf)].linear() - closed[std::size_t(leaf)].linear()).norm() > 0.5);
    const std::vector<double> values =
        documentActionValues(doc->object(), run.model(), run.state(), kPreviewInstance);
    const int swing = indexOfName(doc->object(), ItemKind::Action, "swing");
    QVERIFY(std::abs(values[std::size_t(swing)] -
                     doc->object().actions[std::size_t(swing)].initial) > 0.5);
    const runtime::AgentState& end = run.state().agents.front();
    QVERIFY(std::hypot(end.x - start.x, end.y - start.y) > 0.3);
    QVERIFY(p.log().filter("behaviour-finished").size() == 1);
    qInfo("door open: %s, %d log lines", qPrintable(p.statusText()), int(p.log().size()));
    // The figure has two arms ending in palms.
    const AgentFigure f = agentFigure(run.model(), run.state(), kPreviewAgent);
    QCOMPARE(f.arms.size(), std::size_t(2));
    QVERIFY(f.arms[0].size() >= 3);
    QVERIFY(f.head.z() > 1.0);
  }

  void stepAndReset() {
    auto doc = test::openSample("door.smobj");
    BehaviourPreview p(doc.get(), nullptr);
    p.setBehaviour("open");
    QVERIFY(p.run() != nullptr);
    const double dt = p.run()->model().timeStep;
    p.step();
    QCOMPARE(p.run()->state().tick, std::int64_t(1));
    QCOMPARE(p.status(), BehaviourPreview::Status::Running);
    p.step(99);
    QCOMPARE(p.run()->state().tick, std::int64_t(100));
    QVERIFY(std::abs(p.run()->state().time - 100 * dt) < 1e-9);
    QVERIFY(!p.log().isEmpty());
    QVERIFY(p.reset());
    QCOMPARE(p.run()->state().tick, std::int64_t(0));
    QCOMPARE(p.status(), BehaviourPreview::Status::Ready);
    QVERIFY(p.log().isEmpty());
    QCOMPARE(std::get<std::string>(variable(*p.run(), "state")), std::string("closed"));
    // Playing runs in real time; pausing stops it.
    p.setSpeed(8.0);
    p.play();
    QVERIFY(p.isPlaying());
    QTRY_VERIFY_WITH_TIMEOUT(p.run()->state().tick > 10, 5000);
    p.pause();
    const std::int64_t paused = p.run()->state().tick;
    QTest::qWait(100);
    QCOMPARE(p.run()->state().tick, paused);
  }

  void refusedClaimSaysWhyAndOverridesHelp() {
    auto doc = test::openSample("door.smobj");
    BehaviourPreview p(doc.get(), nullptr);
    p.setBehaviour("close");  // the door starts closed: its precondition does not hold
    QVERIFY(p.runToEnd(60.0));
    QCOMPARE(p.status(), BehaviourPreview::Status::Failed);
    QVERIFY2(p.statusText().contains("precondition"), qPrintable(p.statusText()));
    // With the variable said open the claim is granted (the leaf is still shut, so the
    // behaviour itself may then fail: the preview only overrides variables).
    p.setVariableOverrides({{"state", formats::Value(std::string("open"))}});
    QCOMPARE(std::get<std::string>(variable(*p.run(), "state")), std::string("open"));
    p.runToEnd(120.0);
    QVERIFY2(p.log().filter("behaviour-started").size() == 1, qPrintable(describe(p)));
    QVERIFY(p.log().filter("claim-refused").isEmpty());
    // The document was never changed.
    QVERIFY(!doc->isModified());
  }

  void unknownBehaviourIsUnavailable() {
    auto doc = test::openSample("door.smobj");
    BehaviourPreview p(doc.get(), nullptr);
    p.setBehaviour("fly");
    QVERIFY(p.run() == nullptr);
    QCOMPARE(p.status(), BehaviourPreview::Status::Unavailable);
    QVERIFY(p.problems().hasErrors());
  }

  void coneIsSeenWithTheShippedModels() {
    auto doc = test::openSample("cone.smobj");
    for (const char* retina : {"1d", "2d"}) {
      PerceptionPreview p(doc.get(), nullptr);
      QVERIFY2(p.loadModel(PerceptionPreview::defaultModel(retina)),
               qPrintable(test::joined(p.problems())));
      QVERIFY2(p.refresh(), qPrintable(test::joined(p.problems())));
      const runtime::RetinaPerceiver::Glance* g = p.glance();
      QVERIFY(g != nullptr);
      QVERIFY(objectPixels(g->look.left) > 0);
      QVERIFY(objectPixels(g->look.right) > 0);
      QVERIFY(!g->look.regions.empty());
      QVERIFY(g->look.focus >= 0);
      QVERIFY(g->look.observation.has_value());
      QVERIFY(!p.bestClass().isEmpty());
      QVERIFY(p.bestConfidence() > 0.0);
      qInfo("cone, %s model: %s", retina, qPrintable(p.predictionText()));
      const QImage picture = lookPicture(g->look);
      QVERIFY(hasContent(picture));
      QVERIFY(picture.save(outputPath(QStringLiteral("look-cone-%1.png").arg(retina))));
    }
  }

  // A model of strip_profile looks with no saccade: the picture shows the strips and says
  // so, with no foveal panel (a 128 x 1 "view" stretched to the panel's height before).
  void aStripModelIsPicturedWithoutAFovealView() {
    auto doc = test::openSample("cone.smobj");
    PerceptionPreview p(doc.get(), nullptr);
    QVERIFY(p.loadModel(PerceptionPreview::defaultModel("1d")));
    QVERIFY(p.refresh());
    const QImage foveal = lookPicture(p.glance()->look);
    const QString strips =
        QStringLiteral(SOMOD_TESTS_DIR) + "/fuzz/seeds/models/mlp-strip-profile.yml";
    QVERIFY2(p.loadModel(strips), qPrintable(test::joined(p.problems())));
    QVERIFY2(p.refresh(), qPrintable(test::joined(p.problems())));
    const runtime::RetinaPerceiver::Glance* g = p.glance();
    QVERIFY(g != nullptr && g->look.observation.has_value());
    QVERIFY(!g->look.observation->fovea.saccade);
    QVERIFY(!g->look.observation->features.empty());
    const QImage picture = lookPicture(g->look);
    QVERIFY(hasContent(picture));
    QCOMPARE(picture.width(), foveal.width());
    QVERIFY2(picture.height() < foveal.height(),
             qPrintable(QStringLiteral("%1 %2").arg(picture.height()).arg(foveal.height())));
    QVERIFY(picture.save(outputPath(QStringLiteral("look-cone-strips.png"))));
  }

  void viewpointsChangeWhatIsSeen() {
    auto doc = test::openSample("cone.smobj");
    PerceptionPreview p(doc.get(), nullptr);
    Viewpoint near;
    near.distance = 0.8;
    p.setViewpoint(near);
    QVERIFY(p.refresh());
    const int nearPixels = objectPixels(p.glance()->look.left);
    Viewpoint far = near;
    far.distance = 3.0;
    p.setViewpoint(far);
    QVERIFY(p.refresh());
    const int farPixels = objectPixels(p.glance()->look.left);
    QVERIFY2(nearPixels > farPixels,
             qPrintable(QStringLiteral("%1 %2").arg(nearPixels).arg(farPixels)));
    // The eyes are where the viewpoint puts them, around the cone's centre.
    QVERIFY(std::abs((p.eyes().center - Eigen::Vector3d(0, 0, 0.08)).norm() - 3.0) < 0.01);
    QVERIFY(!p.loadModel("/nonexistent/model.yml"));
    QVERIFY(p.problems().hasErrors());
    QVERIFY(p.classifier() != nullptr);  // the model loaded before stays
  }

  void windowPreviewsAreCaptured() {
    QTemporaryDir dir;
    WindowOptions options;
    options.interactive = false;
    options.recoveryDirectory = dir.path();
    options.autosaveSeconds = 0;
    MainWindow window(options);
    QVERIFY(window.openFile(test::samplesObjects() + "/door.smobj"));
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    BehaviourPreviewPanel* panel = window.behaviourPreview();
    QVERIFY(panel->choose("open"));
    window.dock("preview")->raise();
    panel->preview()->step(int(6.0 / panel->preview()->run()->model().timeStep));
    QCOMPARE(window.viewport()->scene()->overlays().count("behaviour"), std::size_t(1));
    QVERIFY(panel->logList()->count() > 0);
    QCOMPARE(panel->variablesTable()->rowCount(), 2);
    window.viewport()->frameAll();
    settle(window);
    const QImage viewport = window.viewport()->grabFramebuffer();
    QVERIFY(hasContent(viewport));
    QVERIFY(viewport.save(outputPath("preview-viewport.png")));
    QVERIFY(window.dock("preview")->grab().toImage().save(outputPath("preview-dock.png")));
    QVERIFY(window.grab().toImage().save(outputPath("preview-window.png")));
    // Run to the end: the variables table says open.
    panel->preview()->runToEnd();
    QCOMPARE(panel->variablesTable()->item(0, 2)->text(), QString("\"open\""));

    // Perception through the stand-in's eyes, then from a viewpoint.
    QVERIFY(window.openFile(test::samplesObjects() + "/cone.smobj"));
    window.dock("perception")->raise();
    settle(window);
    PerceptionPanel* perception = window.perceptionPanel();
    Viewpoint v;
    v.distance = 1.0;
    perception->setViewpoint(v);
    QVERIFY(!perception->picture().isNull());
    QVERIFY2(!perception->predictionText().isEmpty(), "no prediction shown");
    // The model line names the model's extractor and lists every registered one, so that a
    // user choosing what to train sees them all.
    const QString details = perception->modelDetails();
    QVERIFY2(details.contains("default-1d.yml"), qPrintable(details));
    QVERIFY2(details.contains("Extractor: shape_profile: 260 values"), qPrintable(details));
    for (const runtime::ExtractorManifest& m : runtime::extractorManifests())
      QVERIFY2(details.contains("  " + QString::fromStdString(m.name) + ": " +
                                QString::number(m.outputSize) + " values"),
               qPrintable(details));
    QVERIFY2(details.contains("glimpse_profile: 113 values, its own 16 x 16 fovea"),
             qPrintable(details));
    QVERIFY2(details.contains("strip_profile: 74 values, no saccade"), qPrintable(details));
    QCOMPARE(window.viewport()->scene()->overlays().count("perception"), std::size_t(1));
    window.viewport()->frameAll();
    settle(window);
    QVERIFY(window.dock("perception")->grab().toImage().save(outputPath("perception-dock.png")));
    QVERIFY(window.viewport()->grabFramebuffer().save(outputPath("perception-viewport.png")));
    qInfo("screenshots in %s", SOMOD_TEST_OUTPUT_DIR "/screenshots");
  }
};

QTEST_MAIN(PreviewTest)
#include "preview_test.moc"
