// World documents without a window: every sample world opens and compiles; edits (moves,
// turns, overrides, agents added and removed, perception settings, mission text) round-trip
// through save and load, Save As into another folder keeps the files reachable, and undoing
// every edit restores the original; broken files and missions say where they are broken.
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "commands/world_edits.h"
#include "modeler_test_util.h"
#include "preview/trace_replay.h"
#include "preview/world_compile.h"
#include "somod/formats/io.h"

using namespace somod;
using namespace somod::modeler;

namespace {

/// Every kind of world edit, pushed as undo commands.
void editEverything(WorldDocument* doc) {
  editInstance(doc, 0, "position x",
               [](formats::ObjectInstance& o) { o.pose.translation.x() += 0.25; });
  editInstance(doc, 0, "position x",
               [](formats::ObjectInstance& o) { o.pose.translation.x() += 0.25; });
  editInstance(doc, 1, "yaw", [](formats::ObjectInstance& o) { o.pose.rpy.z() = 0.5; });
  editInstance(doc, 1, "override of held", [](formats::ObjectInstance& o) {
    o.variables.emplace_back("held", formats::Value(true));
  });
  editAgent(doc, 0, "Range", [](formats::AgentSpec& a) { a.perception.range = 4.5; });
  editAgent(doc, 0, "Perceiver", [](formats::AgentSpec& a) { a.perception.perceiver = "oracle"; });
  editAgent(doc, 0, "start y", [](formats::AgentSpec& a) { a.pose.translation.y() = 0.3; });
  const std::string mission = doc->missionPath(0);
  doc->undoStack()->push(new EditMissionCommand(
      doc, mission, doc->missionText(mission) + "\n# edited in the modeler\n", 1));
  addAgent(doc, "stereo_head_robot", Eigen::Vector3d(-1.5, 1.0, 0.0));
  addInstance(doc, "../objects/box.smobj", Eigen::Vector3d(0.0, 2.0, 0.0));
  removeWorldItem(doc, {WorldItem::Kind::Instance, 4});
}

}  // namespace

class WorldDocumentTest : public QObject {
  Q_OBJECT
 private slots:
  void sampleWorldsOpenAndCompile() {
    QVERIFY(test::sampleWorldFiles().size() >= 6);
    for (const QString& path : test::sampleWorldFiles()) {
      auto doc = test::openWorld(path);
      QVERIFY(!doc->world().agents.empty());
      QVERIFY2(!doc->missionText(doc->missionPath(0)).empty(), qPrintable(path));
      formats::Diagnostics d;
      QVERIFY2(compileDocumentWorld(*doc, d) != nullptr, qPrintable(path + "\n" + test::joined(d)));
      QVERIFY(!doc->isModified());
    }
  }

  void editsRoundTripThroughSaveAndLoad() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(test::copySamples(dir.path()));
    auto doc = test::openWorld(dir.filePath("worlds/grasp.world.json"));
    editEverything(doc.get());
    QVERIFY(doc->isModified());
    const formats::WorldSpec edited = doc->world();
    const QString target = dir.filePath("nested/grasp-edited.world.json");
    QVERIFY(QDir().mkpath(dir.filePath("nested")));
    // Save As into another folder: the paths are rebased, the missions written where they are.
    const formats::Diagnostics saved = doc->save(target);
    QVERIFY2(!saved.hasErrors(), qPrintable(test::joined(saved)));
    QVERIFY(!doc->isModified());
    auto reread = test::openWorld(target);
    QCOMPARE(reread->world().objects.size(), edited.objects.size());
    QVERIFY(reread->world() == doc->world());
    // Rebased: the objects are the same files.
    for (std::size_t i = 0; i < edited.objects.size(); ++i) {
      const QString a = QDir(dir.filePath("worlds"))
                            .absoluteFilePath(QString::fromStdString(edited.objects[i].file));
      const QString b =
          QDir(dir.filePath("nested"))
              .absoluteFilePath(QString::fromStdString(reread->world().objects[i].file));
      QCOMPARE(QFileInfo(b).canonicalFilePath(), QFileInfo(a).canonicalFilePath());
    }
    QCOMPARE(reread->world().objects[0].pose.translation.x(),
             edited.objects[0].pose.translation.x());
    QCOMPARE(reread->world().agents[0].perception.perceiver, std::string("oracle"));
    QCOMPARE(reread->world().agents.size(), std::size_t(2));
    // Both missions were written (the edited one and the new agent's).
    for (int i = 0; i < 2; ++i)
      QCOMPARE(reread->missionText(reread->missionPath(i)), doc->missionText(doc->missionPath(i)));
    formats::Diagnostics d;
    QVERIFY2(compileDocumentWorld(*reread, d) != nullptr, qPrintable(test::joined(d)));
    // Saving again writes the same bytes.
    const QByteArray first = [&] {
      QFile f(target);
      f.open(QIODevice::ReadOnly);
      return f.readAll();
    }();
    QVERIFY(!reread->save(target).hasErrors());
    QFile f(target);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), first);
  }

  void undoOfEveryEditRestoresTheOriginal() {
    auto doc = test::openWorld(SOMOD_SAMPLES_DIR "/worlds/grasp.world.json");
    const formats::WorldSpec original = doc->world();
    const WorldDocument::MissionTexts missions = doc->missions();
    editEverything(doc.get());
    const formats::WorldSpec edited = doc->world();
    QVERIFY(edited != original);
    // Two moves of one field merged into one step.
    QCOMPARE(doc->undoStack()->count(), 10);
    while (doc->undoStack()->canUndo()) doc->undoStack()->undo();
    QVERIFY(doc->world() == original);
    for (const auto& [path, text] : missions) QCOMPARE(doc->missionText(path), text);
    QVERIFY(!doc->isModified());
    while (doc->undoStack()->canRedo()) doc->undoStack()->redo();
    QVERIFY(doc->world() == edited);
    // One step at a time, each undo goes back exactly one edit.
    for (int i = doc->undoStack()->count(); i > 0; --i) {
      const formats::WorldSpec before = doc->world();
      doc->undoStack()->undo();
      doc->undoStack()->redo();
      QVERIFY(doc->world() == before);
      doc->undoStack()->undo();
    }
    QVERIFY(doc->world() == original);
  }

  void brokenWorldFilesSayWhere() {
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.world.json");
    QVERIFY(formats::writeFileAtomic(
                path.toStdString(),
                "{\n  \"format\": \"somod-world\",\n  \"version\": 1,\n  \"objects\": [\n")
                .empty());
    formats::Diagnostics d;
    QVERIFY(WorldDocument::load(path, d) == nullptr);
    QVERIFY(d.hasErrors());
    QVERIFY2(d.items().front().line > 0, qPrintable(test::joined(d)));
    QVERIFY(QString::fromStdString(formats::formatDiagnostic(d.items().front()))
                .startsWith(path + ":"));

    // A world naming a missing object opens (to be mended) but does not compile, and says
    // where the name is.
    const QString missing = dir.filePath("missing.world.json");
    QVERIFY(
        formats::writeFileAtomic(missing.toStdString(),
                                 "{\"format\": \"somod-world\", \"version\": 1, \"name\": \"m\",\n"
                                 " \"objects\": [{\"name\": \"a\", \"file\": \"nowhere.smobj\"}],\n"
                                 " \"agents\": []}\n")
            .empty());
    formats::Diagnostics opened;
    auto doc = WorldDocument::load(missing, opened);
    QVERIFY(doc != nullptr);
    formats::Diagnostics compiled;
    QVERIFY(compileDocumentWorld(*doc, compiled) == nullptr);
    QVERIFY(compiled.hasErrors());
    bool located = false;
    for (const formats::Diagnostic& x : compiled.items())
      located = located || (x.file == missing.toStdString() && x.line == 2);
    QVERIFY2(located, qPrintable(test::joined(compiled)));
  }

  void badMissionTextSaysWhereAndDoesNotCompile() {
    auto doc = test::openWorld(SOMOD_SAMPLES_DIR "/worlds/grasp.world.json");
    const std::string path = doc->missionPath(0);
    // A class no object of the world has: the compile names the mission file and line.
    doc->undoStack()->push(
        new EditMissionCommand(doc.get(), path, "mission m\n\ntask t\n  find unicorn\nend\n", 1));
    formats::Diagnostics d;
    QVERIFY(compileDocumentWorld(*doc, d) == nullptr);
    bool located = false;
    for (const formats::Diagnostic& x : d.items())
      located = located || (x.file == path && x.line == 4);
    QVERIFY2(located, qPrintable(test::joined(d)));
    QVERIFY2(!test::joined(d).contains("/tmp"), qPrintable(test::joined(d)));  // no temporary names
  }

  void brokenTracesSayWhichLine() {
    auto doc = test::openWorld(SOMOD_SAMPLES_DIR "/worlds/grasp.world.json");
    formats::Diagnostics compiled;
    std::shared_ptr<const runtime::Model> model = compileDocumentWorld(*doc, compiled);
    QVERIFY(model != nullptr);
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.jsonl");
    const std::string good =
        "{\"tick\":0,\"time\":0,\"agent\":\"ana\",\"pose\":[-1,0,0],\"z\":0,\"head\":[0,0,0]}\n";
    const struct {
      std::string text;
      int line;
      const char* says;
    } cases[] = {{good + "{not json\n", 2, "not JSON"},
                 {good + "{\"tick\":1,\"agent\":\"bob\",\"pose\":[0,0,0],\"head\":[0,0,0]}\n", 2,
                  "no agent 'bob'"},
                 {good + "{\"tick\":1,\"object\":\"cone\",\"parts\":{\"nose\":[0,0,0,1,0,0,0]}}\n",
                  2, "no part 'nose'"},
                 {"{\"tick\":0,\"agent\":\"ana\",\"pose\":\"here\",\"head\":[0,0,0]}\n", 1, "pose"},
                 {"\n", 0, "no records"}};
    for (const auto& c : cases) {
      QVERIFY(formats::writeFileAtomic(path.toStdString(), c.text).empty());
      formats::Diagnostics d;
      QVERIFY(TraceReplay::load(path, model, d) == nullptr);
      QVERIFY(d.hasErrors());
      const formats::Diagnostic& first = d.items().front();
      QCOMPARE(first.line, c.line);
      QVERIFY2(QString::fromStdString(first.message).contains(c.says), first.message.c_str());
      QCOMPARE(QString::fromStdString(first.file), path);
    }
  }
};

QTEST_MAIN(WorldDocumentTest)
#include "world_document_test.moc"
