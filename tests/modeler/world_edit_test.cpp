// The world viewport as an editor and an exporter: gizmo drags move and turn instances and
// agents (one undo step each, previewed at once, compiled when the drag ends), hands are
// drawn in the finger posture the run has them in, and a run exports as a video that OpenCV
// reads back frame for frame. Runs under Xvfb (OpenGL).
#include <QApplication>
#include <QDir>
#include <QMouseEvent>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <optional>

#include <opencv2/videoio.hpp>

#include "modeler_test_util.h"
#include "preview/run_pose.h"
#include "preview/video_export.h"
#include "preview/world_session.h"
#include "somod/formats/postures.h"
#include "somod/runtime/run.h"
#include "views/world_gizmo.h"
#include "views/world_viewport.h"
#include "views/world_window.h"

using namespace somod;
using namespace somod::modeler;

namespace {

/// Sends a left-button drag from a to b in steps, with modifiers.
void drag(QWidget* widget, QPointF a, QPointF b, Qt::KeyboardModifiers modifiers = {}) {
  QTest::mousePress(widget, Qt::LeftButton, modifiers, a.toPoint());
  for (int i = 1; i <= 6; ++i) {
    const QPointF p = a + (b - a) * (i / 6.0);
    QMouseEvent move(QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton, modifiers);
    QApplication::sendEvent(widget, &move);
  }
  QTest::mouseRelease(widget, Qt::LeftButton, modifiers, b.toPoint());
}

/// The pixel of a point of the gizmo of the selection (origin + along * size in world axes).
QPointF gizmoPixel(WorldViewport* viewport, const Eigen::Vector3d& along) {
  const std::optional<GizmoSpec> spec = viewport->gizmo();
  if (!spec) return {};
  QPointF p;
  viewport->camera().project(spec->origin + gizmoSize(*spec, viewport->camera()) * along, &p);
  return p;
}

std::unique_ptr<WorldWindow> openShown(const QString& path) {
  formats::Diagnostics d;
  std::unique_ptr<WorldWindow> window = WorldWindow::open(path, d, false);
  if (!window) return nullptr;
  window->resize(1400, 900);
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
  QCoreApplication::processEvents();
  return window;
}

}  // namespace

class WorldEditTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void gizmoDragMath() {
    std::unique_ptr<WorldDocument> doc =
        test::openWorld(QStringLiteral(SOMOD_SAMPLES_DIR "/worlds/grasp.world.json"));
    QVERIFY(doc);
    const formats::WorldSpec& w = doc->world();
    const WorldItem cone{WorldItem::Kind::Instance, 1};
    const WorldItem ana{WorldItem::Kind::Agent, 0};
    // Instances move in x, y, z and turn about z; agents stay on the floor.
    const std::optional<GizmoSpec> ci = worldGizmoFor(w, cone);
    QVERIFY(ci && ci->move[2] && ci->rotate[2] && !ci->rotate[0] && !ci->rotate[1]);
    QVERIFY((ci->origin - w.objects[1].pose.translation).norm() < 1e-12);
    const std::optional<GizmoSpec> ai = worldGizmoFor(w, ana);
    QVERIFY(ai && ai->move[0] && ai->move[1] && !ai->move[2] && ai->origin.z() == 0.0);
    QVERIFY(!worldGizmoFor(w, {}));
    QVERIFY(!worldGizmoFor(w, {WorldItem::Kind::Instance, 99}));

    formats::WorldSpec moved = worldDragged(w, cone, GizmoHandle::MoveZ, 0.25);
    QCOMPARE(moved.objects[1].pose.translation.z(), w.objects[1].pose.translation.z() + 0.25);
    QCOMPARE(moved.objects[1].pose.translation.x(), w.objects[1].pose.translation.x());
    QVERIFY(moved.agents == w.agents);
    formats::WorldSpec turned = worldDragged(w, ana, GizmoHandle::RotateZ, 3.0 * M_PI);
    QVERIFY(std::abs(std::remainder(turned.agents[0].pose.rpy.z() - w.agents[0].pose.rpy.z() - M_PI,
                                    2 * M_PI)) < 1e-12);
    QVERIFY(turned.agents[0].pose.rpy.z() > -M_PI && turned.agents[0].pose.rpy.z() <= M_PI);
    // The motion between the two carries the old pose onto the new one.
    const Eigen::Isometry3d m = itemMotion(w, moved, cone);
    QVERIFY(
        ((m * w.objects[1].pose.isometry()).matrix() - moved.objects[1].pose.isometry().matrix())
            .norm() < 1e-12);
  }

  void draggingMovesAndTurnsInstancesAndAgents() {
    QTemporaryDir dir;
    QVERIFY(test::copySamples(dir.path()));
    std::unique_ptr<WorldWindow> window = openShown(dir.filePath("worlds/grasp.world.json"));
    QVERIFY(window);
    WorldDocument* doc = window->document();
    WorldViewport* viewport = window->viewport();
    const formats::WorldSpec original = doc->world();
    QVERIFY(viewport->editable());

    // Move the cone along x, into the counter: one undo step; the world no longer compiles
    // (its front position is inside the counter), Diagnostics says so, and the viewport keeps
    // drawing the cone where the document has it.
    doc->setCurrentItem({WorldItem::Kind::Instance, 1});
    auto conePart = [&](const RunFrame* f) {
      return f->state.instances[1].partWorld[0].translation();
    };
    const Eigen::Vector3d before = conePart(window->session()->frame().get());
    const double size = gizmoSize(*viewport->gizmo(), viewport->camera());
    drag(viewport, gizmoPixel(viewport, 0.7 * Eigen::Vector3d::UnitX()),
         gizmoPixel(viewport, 1.6 * Eigen::Vector3d::UnitX()));
    const formats::Transform& cone = doc->world().objects[1].pose;
    const double dx = cone.translation.x() - original.objects[1].pose.translation.x();
    QVERIFY2(dx > 0.4 * size && dx < 1.4 * size, qPrintable(QString::number(dx)));
    QCOMPARE(cone.translation.y(), original.objects[1].pose.translation.y());
    QCOMPARE(cone.translation.z(), original.objects[1].pose.translation.z());
    QCOMPARE(doc->undoStack()->count(), 1);
    QVERIFY(doc->undoStack()->text(0).contains("cone"));
    QVERIFY2(test::joined(window->session()->diagnostics()).contains("inside counter"),
             qPrintable(test::joined(window->session()->diagnostics())));
    QVERIFY((conePart(window->session()->frame().get()) - before).norm() < 1e-12);
    const Eigen::Vector3d previewed = conePart(viewport->shownFrame());
    QVERIFY2(
        (previewed - before - Eigen::Vector3d(dx, 0, 0)).norm() < 1e-9,
        qPrintable(QStringLiteral("%1 -> %2 (dx %3)").arg(before.x()).arg(previewed.x()).arg(dx)));
    doc->undoStack()->undo();
    QVERIFY(window->session()->compileNow());

    // A short move along y compiles as soon as the drag ends: the frame has the cone there.
    drag(viewport, gizmoPixel(viewport, 0.7 * Eigen::Vector3d::UnitY()),
         gizmoPixel(viewport, 0.9 * Eigen::Vector3d::UnitY()));
    const double dy = cone.translation.y() - original.objects[1].pose.translation.y();
    QVERIFY2(dy > 0.05 * size, qPrintable(QString::number(dy)));
    QVERIFY2(!window->session()->diagnostics().hasErrors(),
             qPrintable(test::joined(window->session()->diagnostics())));
    QVERIFY(
        (conePart(window->session()->frame().get()) - before - Eigen::Vector3d(0, dy, 0)).norm() <
        1e-9);
    QVERIFY(viewport->shownFrame() == window->session()->frame().get());
    QCOMPARE(doc->undoStack()->count(), 1);  // the undone move was replaced by this one

    // Turn the agent a quarter turn with Ctrl: snapped to a multiple of 15 degrees.
    doc->setCurrentItem({WorldItem::Kind::Agent, 0});
    // On the ring, between the x and y arrows (which cross it).
    auto onRing = [](double a) -> Eigen::Vector3d {
      return 0.8 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    };
    const Eigen::Vector3d start = onRing(M_PI / 4), end = onRing(M_PI / 4 + 1.3);
    QVERIFY(hitGizmo(*viewport->gizmo(), viewport->camera(), gizmoPixel(viewport, start)) ==
            GizmoHandle::RotateZ);
    drag(viewport, gizmoPixel(viewport, start), gizmoPixel(viewport, end), Qt::ControlModifier);
    const double turn = doc->world().agents[0].pose.rpy.z() - original.agents[0].pose.rpy.z();
    QVERIFY2(std::abs(turn) > 0.5, qPrintable(QString::number(turn)));
    QVERIFY2(std::abs(std::remainder(turn, M_PI / 12)) < 1e-9, qPrintable(QString::number(turn)));
    QCOMPARE(doc->undoStack()->count(), 2);
    QCOMPARE(doc->undoStack()->text(1), QStringLiteral("Turn ana"));
    // An agent has no height arrow: where it would be there is nothing to take.
    const QPointF up = gizmoPixel(viewport, 1.2 * Eigen::Vector3d::UnitZ());
    QCOMPARE(hitGizmo(*viewport->gizmo(), viewport->camera(), up), GizmoHandle::None);

    // Undo both: the world is the file again.
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    QVERIFY(doc->world() == original);

    // A click away from the gizmo still picks; no gizmo while the run plays.
    window->session()->startRun();
    QVERIFY(!viewport->editable());
    QVERIFY(!viewport->gizmo());
    window->session()->closeReplay();
  }

  void handsTakeTheRunsFingerPosture() {
    std::unique_ptr<WorldDocument> doc =
        test::openWorld(QStringLiteral(SOMOD_SAMPLES_DIR "/worlds/grasp.world.json"));
    QVERIFY(doc);
    WorldSession session(doc.get());
    QVERIFY(session.compileNow());
    runtime::State state = session.frame()->state;
    const runtime::Model& model = *session.model();
    QVERIFY(!state.agents[0].arms.empty());
    const AgentFigure open = agentFigure(model, state, 0);
    QCOMPARE(open.palms.size(), open.arms.size());
    QVERIFY(hasHand(open, 0));
    // The palm frame is where the runtime puts the palm.
    QVERIFY((open.palms[0].translation() - runtime::palmPosition(model, state, 0, 0)).norm() <
            1e-9);
    // Close the first hand into a fist: its fingers no longer reach as far along the palm.
    formats::PostureLibrary library;
    QVERIFY(!library.load(SOMOD_RESOURCE_DIR "/gestures/postures.json").hasErrors());
    const formats::NamedPosture* fist = library.find("power_sphere");
    QVERIFY(fist);
    for (std::size_t k = 0; k < state.agents[0].arms[0].fingers.size(); ++k)
      state.agents[0].arms[0].fingers[k] = fist->joints.at(k);
    const AgentFigure closed = agentFigure(model, state, 0);
    auto reach = [](const AgentFigure& f) {
      const runtime::Mesh hand = handMesh(f.fingers[0]);
      double far = 0.0;
      for (const Eigen::Vector3f& v : hand.vertices) far = std::max(far, double(v.x()));
      return far;
    };
    QVERIFY2(reach(closed) < reach(open) - 0.02,
             qPrintable(QStringLiteral("%1 %2").arg(reach(closed)).arg(reach(open))));
    // The figure's meshes carry the hands: the palms mesh is the hand, not a ball.
    const FigureMeshes meshes = figureMeshes(closed);
    QVERIFY(meshes.palms.vertices.size() >= handMesh(closed.fingers[0]).vertices.size());
    // The world viewport culls the hands' back faces: each triangle must be wound
    // counter-clockwise seen from outside, as its normals point.
    for (const AgentFigure* f : {&open, &closed}) {
      const runtime::Mesh hand = handMesh(f->fingers[0]);
      for (const auto& t : hand.triangles) {
        const Eigen::Vector3f face = (hand.vertices[t[1]] - hand.vertices[t[0]])
                                         .cross(hand.vertices[t[2]] - hand.vertices[t[0]]);
        QVERIFY(face.dot(hand.normals[t[0]]) > 0.0f);
      }
    }
  }

  void runsExportAsVideo() {
    QTemporaryDir dir;
    QVERIFY(test::copySamples(dir.path()));
    std::unique_ptr<WorldWindow> window = openShown(dir.filePath("worlds/grasp.world.json"));
    QVERIFY(window);
    const QString out = dir.filePath("grasp.avi");
    QString why;
    const int frames = window->saveVideo(out, 5.0, &why);
    QVERIFY2(frames > 100, qPrintable(why));
    cv::VideoCapture video(out.toStdString());
    QVERIFY(video.isOpened());
    QCOMPARE(int(video.get(cv::CAP_PROP_FRAME_COUNT)), frames);
    QCOMPARE(video.get(cv::CAP_PROP_FPS), 5.0);
    QCOMPARE(int(video.get(cv::CAP_PROP_FRAME_WIDTH)), window->viewport()->width() & ~1);
    cv::Mat first, frame;
    QVERIFY(video.read(first));
    int read = 1;
    double change = 0.0;
    while (video.read(frame)) {
      ++read;
      change = std::max(change, cv::norm(frame, first, cv::NORM_L1) / double(frame.total()));
    }
    QCOMPARE(read, frames);
    QVERIFY2(change > 1.0, qPrintable(QString::number(change)));  // the run moves
    // Only the video is left in the folder: the temporary file was renamed over it.
    QCOMPARE(QDir(dir.path()).entryList(QStringList{"*.avi", ".*.avi"}, QDir::Files | QDir::Hidden),
             QStringList{"grasp.avi"});

    // Bad requests say what is wrong and write nothing.
    QCOMPARE(window->saveVideo(dir.filePath("grasp.gif"), 5.0, &why), -1);
    QVERIFY2(why.contains("not '.gif'"), qPrintable(why));
    QCOMPARE(window->saveVideo(dir.filePath("no/such/folder/grasp.avi"), 5.0, &why), -1);
    QVERIFY2(why.contains("does not exist"), qPrintable(why));
    QCOMPARE(window->saveVideo(dir.filePath("slow.avi"), 0.0, &why), -1);
    QVERIFY2(why.contains("0.1 to 240"), qPrintable(why));
    QVERIFY(!QFileInfo::exists(dir.filePath("slow.avi")));
  }

  void commandLineVideo() {
    QTemporaryDir dir;
    QVERIFY(test::copySamples(dir.path()));
    QProcess p;
    p.start(QStringLiteral(SOMOD_MODELER_EXE),
            {dir.filePath("worlds/door.world.json"), "--video", dir.filePath("door.avi"), "--fps",
             "4", "--size", "800x600"});
    QVERIFY(p.waitForFinished(300000));
    QCOMPARE(p.exitCode(), 0);
    QVERIFY2(p.readAllStandardOutput().contains("door.avi"), "no report of the frames");
    QVERIFY(cv::VideoCapture(dir.filePath("door.avi").toStdString()).isOpened());
    p.start(QStringLiteral(SOMOD_MODELER_EXE), {dir.filePath("worlds/door.world.json"), "--video",
                                                dir.filePath("door.avi"), "--fps", "fast"});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 2);
    QVERIFY(p.readAllStandardError().contains("--fps wants a number from 0.1 to 240, not 'fast'"));
  }
};

QTEST_MAIN(WorldEditTest)
#include "world_edit_test.moc"
