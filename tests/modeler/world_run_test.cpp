// Worlds run inside the modeler: every sample world run to its end on the session's worker
// thread ends in the same state, with the same events, as `somod run` with the same seed;
// a trace of `somod run --trace` replays the poses a run has, tick by tick; the window plays,
// steps, inspects the selected agent, edits the mission with live diagnostics, replays and
// exports PNGs; 100 agents keep the viewport drawing.
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QProcess>
#include <QSlider>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app_world.h"
#include "crowd_world.h"
#include "modeler_test_util.h"
#include "preview/world_compile.h"
#include "preview/world_session.h"
#include "somod/runtime/output.h"
#include "views/agent_inspector.h"
#include "views/behaviour_editor.h"
#include "views/main_window.h"
#include "views/mission_editor.h"
#include "views/world_properties.h"
#include "views/world_run_panel.h"
#include "views/world_viewport.h"
#include "views/world_window.h"

using namespace somod;
using namespace somod::modeler;
using Json = nlohmann::json;

namespace {

constexpr int kSeed = 3;

/// `somod run WORLD --seed N --trace TRACE`: its event lines (stdout without the summary).
QStringList runCli(const QString& world, int seed, const QString& trace) {
  QProcess p;
  p.start(QStringLiteral(SOMOD_CLI_EXE),
          {"run", world, "--seed", QString::number(seed), "--trace", trace});
  if (!p.waitForFinished(300000)) qFatal("somod run did not finish");
  QStringList lines = QString::fromUtf8(p.readAllStandardOutput()).split('\n', Qt::SkipEmptyParts);
  while (!lines.isEmpty() &&
         (lines.back().startsWith("summary:") || lines.back().contains("unfinished")))
    lines.removeLast();
  return lines;
}

std::vector<Json> readTrace(const QString& path) {
  std::vector<Json> out;
  std::ifstream in(path.toStdString());
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(Json::parse(line));
  return out;
}

/// An object record without when it was written.
Json withoutTime(Json j) {
  j.erase("tick");
  j.erase("time");
  return j;
}

QString outputPath(const QString& name) {
  QDir().mkpath(SOMOD_TEST_OUTPUT_DIR "/screenshots");
  return QStringLiteral(SOMOD_TEST_OUTPUT_DIR "/screenshots/") + name;
}

bool hasContent(const QImage& image) {
  if (image.isNull()) return false;
  const QRgb first = image.pixel(0, 0);
  int differ = 0;
  for (int y = 0; y < image.height(); y += 7)
    for (int x = 0; x < image.width(); x += 7) differ += image.pixel(x, y) != first;
  return differ > 50;
}

}  // namespace

class WorldRunTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void sampleWorldsEndAsSomodRunDoes() {
    QTemporaryDir dir;
    for (const QString& path : test::sampleWorldFiles()) {
      const QString trace = dir.filePath(QFileInfo(path).baseName() + ".jsonl");
      const QStringList cliEvents = runCli(path, kSeed, trace);
      const std::vector<Json> records = readTrace(trace);
      QVERIFY2(!records.empty(), qPrintable(path));

      auto doc = test::openWorld(path);
      WorldSession session(doc.get());
      QVERIFY(session.compileNow());
      session.setSeed(kSeed);
      session.runToEnd();
      QVERIFY2(waitUntil([&] { return session.runner()->ended(); }, 300000), qPrintable(path));
      const std::shared_ptr<const RunFrame> end = session.runner()->frame();
      QVERIFY(end != nullptr);
      QCOMPARE(session.runner()->log(), cliEvents);

      // The final records of the trace against the modeler's final state, written the same way.
      std::ostringstream mine;
      runtime::TraceWriter writer(mine);
      writer.write(*end->model, end->state);
      std::map<std::string, Json> agents, objects;
      std::int64_t last = 0;
      for (const Json& j : records)
        last = std::max<std::int64_t>(last, j["tick"].get<std::int64_t>());
      QCOMPARE(end->state.tick, last);
      for (const Json& j : records) {
        if (j.contains("agent") && j.contains("pose") && j["tick"] == last) agents[j["agent"]] = j;
        if (j.contains("object")) objects[j["object"]] = withoutTime(j);
      }
      std::istringstream lines(mine.str());
      int compared = 0;
      for (std::string line; std::getline(lines, line);) {
        const Json j = Json::parse(line);
        if (j.contains("agent") && j.contains("pose")) {
          QVERIFY2(agents.count(j["agent"]) == 1, line.c_str());
          QCOMPARE(QString::fromStdString(j.dump()),
                   QString::fromStdString(agents[j["agent"]].dump()));
          ++compared;
        } else if (j.contains("object")) {
          QCOMPARE(QString::fromStdString(withoutTime(j).dump()),
                   QString::fromStdString(objects[j["object"]].dump()));
          ++compared;
        }
      }
      QVERIFY(compared >= int(end->model->agents.size() + end->model->instances.size()));
      qInfo("%s: %lld ticks, %d records equal, %.3f ms a tick",
            qPrintable(QFileInfo(path).fileName()), static_cast<long long>(end->state.tick),
            compared, session.runner()->millisecondsPerTick());
    }
  }

  void replayReproducesTheRecordedPoses() {
    QTemporaryDir dir;
    for (const char* name : {"door", "grasp"}) {
      const QString path = QStringLiteral(SOMOD_SAMPLES_DIR "/worlds/%1.world.json").arg(name);
      const QString trace = dir.filePath(QStringLiteral("%1.jsonl").arg(name));
      runCli(path, kSeed, trace);
      auto doc = test::openWorld(path);
      WorldSession session(doc.get());
      QVERIFY(session.compileNow());
      formats::Diagnostics d;
      QVERIFY2(session.openTrace(trace, d), qPrintable(test::joined(d)));
      QCOMPARE(session.mode(), WorldSession::Mode::Replay);
      const TraceReplay* replay = session.replay();
      // The same world run by the runtime, tick by tick, against the replayed frames.
      formats::Diagnostics started;
      std::unique_ptr<runtime::Run> run = runtime::Run::start(session.model(), kSeed, "", started);
      QVERIFY(run != nullptr);
      int checked = 0;
      for (int i = 0; i < replay->frameCount(); ++i) {
        const runtime::State& s = replay->frame(i)->state;
        const runtime::State& r = run->state();
        QCOMPARE(s.tick, r.tick);
        for (std::size_t a = 0; a < r.agents.size(); ++a) {
          const runtime::AgentState& x = s.agents[a];
          const runtime::AgentState& y = r.agents[a];
          for (const auto& [u, v] : {std::pair(x.x, y.x), std::pair(x.y, y.y),
                                     std::pair(x.yaw, y.yaw), std::pair(x.pan, y.pan),
                                     std::pair(x.tilt, y.tilt), std::pair(x.vergence, y.vergence)})
            QVERIFY2(
                std::abs(u - v) < 1e-6,
                qPrintable(QStringLiteral("tick %1: %2 against %3").arg(s.tick).arg(u).arg(v)));
          for (std::size_t k = 0; k < y.arms.size(); ++k)
            for (std::size_t j = 0; j < y.arms[k].joints.size(); ++j)
              QVERIFY(std::abs(x.arms[k].joints[j] - y.arms[k].joints[j]) < 1e-6);
          QCOMPARE(x.mission.status, y.mission.status);
          QCOMPARE(x.percepts.size(), y.percepts.size());
        }
        for (std::size_t o = 0; o < r.instances.size(); ++o)
          for (std::size_t p = 0; p < r.instances[o].partWorld.size(); ++p) {
            QVERIFY((s.instances[o].partWorld[p].translation() -
                     r.instances[o].partWorld[p].translation())
                        .norm() < 2e-6);
            QVERIFY((s.instances[o].partWorld[p].linear() - r.instances[o].partWorld[p].linear())
                        .norm() < 1e-5);
            ++checked;
          }
        if (!run->missionsEnded()) run->step();
      }
      QVERIFY(run->missionsEnded());
      QVERIFY(checked > 0);
      // Seeking by tick.
      session.seek(replay->indexOfTick(100));
      QCOMPARE(session.frame()->state.tick, std::int64_t(100));
      qInfo("%s: %d frames replayed, %d part poses equal", name, replay->frameCount(), checked);
    }
  }

  void windowRunsStepsInspectsAndExports() {
    QTemporaryDir dir;
    QVERIFY(test::copySamples(dir.path()));
    formats::Diagnostics d;
    std::unique_ptr<WorldWindow> window =
        WorldWindow::open(dir.filePath("worlds/grasp.world.json"), d, false);
    QVERIFY2(window != nullptr, qPrintable(test::joined(d)));
    window->resize(1500, 950);
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    WorldSession* session = window->session();
    window->document()->setCurrentItem({WorldItem::Kind::Agent, 0});
    // Play, and the GUI thread keeps answering while the worker runs.
    window->session()->runner()->setSpeed(4.0);  // the mission takes about 20 s of run time
    session->play();
    QElapsedTimer clock;
    clock.start();
    qint64 worstGap = 0, lastBeat = 0;
    while (clock.elapsed() < 2500) {
      QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
      worstGap = std::max(worstGap, clock.elapsed() - lastBeat);
      lastBeat = clock.elapsed();
    }
    session->pause();
    QVERIFY(session->frame()->state.tick > 100);
    qInfo("grasp: the longest the GUI thread went without events while playing: %lld ms",
          static_cast<long long>(worstGap));
    const std::int64_t paused = session->frame()->state.tick;
    session->step(1);
    QVERIFY(waitUntil([&] { return session->frame()->state.tick >= paused + 1; }, 10000));
    QVERIFY(waitUntil(
        [&] {
          window->viewport()->update();
          return window->viewport()->framesDrawn() > 3;
        },
        10000));
    QVERIFY2(window->runPanel()->inspector()->agentText().contains("task"),
             qPrintable(window->runPanel()->inspector()->agentText()));
    QVERIFY(window->runPanel()->inspector()->objectsTree()->topLevelItemCount() == 4);
    QVERIFY(hasContent(window->viewport()->grabFramebuffer()));
    QVERIFY(window->saveView(outputPath("world-live-viewport.png")));
    QVERIFY(window->grab().toImage().save(outputPath("world-live-window.png")));
    QVERIFY(window->dock("run")->grab().toImage().save(outputPath("world-run-panel.png")));

    // The mission editor: a syntax error is marked with its line; the document keeps its text.
    MissionEditor* mission = window->missionEditor();
    const std::string path = window->document()->missionPath(0);
    const std::string before = window->document()->missionText(path);
    mission->textEdit()->setPlainText(QString::fromStdString(before) + "task broken\n  find\n");
    mission->commitNow();
    QVERIFY(mission->errorCount() > 0);
    QVERIFY2(mission->statusText().contains("line"), qPrintable(mission->statusText()));
    QVERIFY(!mission->textEdit()->extraSelections().isEmpty());
    QCOMPARE(window->document()->missionText(path), before);
    mission->textEdit()->setPlainText(QString::fromStdString(before));
    mission->commitNow();
    QCOMPARE(mission->errorCount(), 0);

    // Replay a trace in the window and export its frames.
    const QString trace = dir.filePath("grasp.jsonl");
    runCli(dir.filePath("worlds/grasp.world.json"), kSeed, trace);
    QVERIFY(window->openTrace(trace));
    QVERIFY(window->runPanel()->timeline()->isEnabled());
    window->runPanel()->timeline()->setValue(400);
    QCOMPARE(session->frame()->state.tick, std::int64_t(400));
    // One frame every 5 s of the trace, from its first tick (the run lasts about 20 s).
    const int frames = window->saveFrames(dir.filePath("frames"), 5.0);
    const int every = int(std::lround(5.0 / session->model()->timeStep));
    QCOMPARE(frames, (session->replay()->frameCount() + every - 1) / every);
    QVERIFY(frames >= 3);
    QVERIFY(QFileInfo::exists(dir.filePath("frames/frame_00000.png")));
    QVERIFY(hasContent(QImage(dir.filePath(
        QStringLiteral("frames/frame_%1.png").arg(frames - 1, 5, 10, QLatin1Char('0'))))));
    qInfo("screenshots in %s", SOMOD_TEST_OUTPUT_DIR "/screenshots");
  }

  void panelsEditThroughUndoAndObjectWindowsOpenWorlds() {
    QTemporaryDir dir;
    QVERIFY(test::copySamples(dir.path()));
    formats::Diagnostics d;
    std::unique_ptr<WorldWindow> window =
        WorldWindow::open(dir.filePath("worlds/door.world.json"), d, false);
    QVERIFY2(window != nullptr, qPrintable(test::joined(d)));
    window->show();
    WorldDocument* doc = window->document();
    const formats::WorldSpec original = doc->world();
    // The first spin box of an instance is its x (metres): a change there is one undo step.
    doc->setCurrentItem({WorldItem::Kind::Instance, 0});
    const QList<QDoubleSpinBox*> spins = window->properties()->findChildren<QDoubleSpinBox*>();
    QVERIFY(!spins.isEmpty());
    spins.front()->setValue(spins.front()->value() + 0.5);
    QCOMPARE(doc->world().objects[0].pose.translation.x(),
             original.objects[0].pose.translation.x() + 0.5);
    QCOMPARE(doc->undoStack()->count(), 1);
    doc->undoStack()->undo();
    QVERIFY(doc->world() == original);
    // The edit recompiles the world (half a second later) and shows its initial state.
    QVERIFY(waitUntil([&] { return window->session()->frame() != nullptr; }, 10000));

    // An agent's perception pacing (perception.md, "Pacing") is edited there too, in seconds.
    doc->setCurrentItem({WorldItem::Kind::Agent, 0});
    QDoubleSpinBox* interval = nullptr;
    for (QDoubleSpinBox* s : window->properties()->findChildren<QDoubleSpinBox*>())
      if (s->accessibleName() == "Saccade interval") interval = s;
    QVERIFY(interval != nullptr);
    QCOMPARE(interval->suffix(), QString(" s"));
    interval->setValue(0.25);
    QCOMPARE(doc->world().agents[0].perception.saccadeInterval, 0.25);
    QDir().mkpath(SOMOD_TEST_OUTPUT_DIR "/screenshots");
    window->resize(1400, 900);
    QTest::qWait(200);
    QVERIFY(window->grab().save(SOMOD_TEST_OUTPUT_DIR "/screenshots/world-agent-properties.png"));
    QCOMPARE(doc->undoStack()->count(), 1);
    doc->undoStack()->undo();
    QCOMPARE(doc->world().agents[0].perception.saccadeInterval, 0.0);

    // An object window opens a world in a window of its own and keeps its object.
    MainWindow main(WindowOptions{QString(), 0, false, false});
    const QString before = main.document()->displayName();
    QVERIFY(main.openFile(dir.filePath("worlds/grasp.world.json")));
    QCOMPARE(main.document()->displayName(), before);
    WorldWindow* opened = nullptr;
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* ww = qobject_cast<WorldWindow*>(w); ww && ww != window.get()) opened = ww;
    QVERIFY(opened != nullptr);
    QCOMPARE(opened->document()->world().name, std::string("grasp"));
    opened->close();
  }

  // How fast is scripts/bench's (tests/bench/viewport_bench.cpp); this checks the behaviour
  // that speed rests on: the run's frames reach the viewport without being asked for, and
  // the agents are drawn instanced, in fewer draw calls than there are agents.
  void hundredAgentsKeepTheViewportDrawing() {
    QTemporaryDir dir;
    QVERIFY(test::copySamples(dir.path()));
    formats::Diagnostics d;
    std::unique_ptr<WorldWindow> window =
        WorldWindow::open(test::crowdWorld(dir.path(), 100), d, false);
    QVERIFY2(window != nullptr, qPrintable(test::joined(d)));
    window->resize(1500, 950);
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QCOMPARE(window->session()->model()->agents.size(), std::size_t(100));
    window->session()->play();
    QVERIFY(waitUntil([&] { return window->session()->frame()->state.tick > 20; }, 60000));
    const long long drawn = window->viewport()->framesDrawn();
    const std::int64_t tick = window->session()->frame()->state.tick;
    QVERIFY(waitUntil([&] { return window->viewport()->framesDrawn() >= drawn + 10; }, 60000));
    QVERIFY(window->session()->frame()->state.tick > tick);
    window->session()->pause();
    const int calls = window->viewport()->lastDrawCalls();
    qInfo("100 agents drawn in %d draw calls", calls);
    QVERIFY2(calls > 0 && calls < 100, qPrintable(QString::number(calls)));
    QVERIFY(window->saveView(outputPath("world-crowd-viewport.png")));
  }
};

QTEST_MAIN(WorldRunTest)
#include "world_run_test.moc"
