#include "app_options.h"

#include <QCommandLineParser>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QImageWriter>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QRegularExpression>
#include <QTimer>

#include <cmath>
#include <cstdio>
#include <memory>

#include "app_world.h"
#include "commands/change_value.h"
#include "commands/random_edits.h"
#include "document/world_document.h"
#include "preview/behaviour_preview_panel.h"
#include "preview/perception_panel.h"
#include "somod/formats/io.h"
#include "views/behaviour_editor.h"
#include "views/main_window.h"
#include "views/motion_panel.h"
#include "views/viewport.h"

namespace somod::modeler {

namespace {

void fail(const QString& message) {
  std::fprintf(stderr, "somod-modeler: %s\n", qPrintable(message));
}

/// The number in `text` for option `option` when it lies in [lo, hi]; otherwise says what the
/// option wants and returns false.
bool number(const QString& option, const QString& text, double lo, double hi, double* out) {
  bool ok = false;
  const double v = text.trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v) || v < lo || v > hi) {
    fail(QStringLiteral("%1 wants a number from %2 to %3, not '%4'")
             .arg(option)
             .arg(lo)
             .arg(hi)
             .arg(text));
    return false;
  }
  *out = v;
  return true;
}

/// Lets the window lay out and the viewport draw at least once (at most a few seconds).
void settle(MainWindow& window) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < 5000 &&
         (!window.isVisible() || window.viewport()->framesDrawn() < 2 || clock.elapsed() < 300)) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    window.viewport()->update();
  }
}

/// Opens path, then orbits the camera once around in frames frames; prints the times.
int measureOrbit(MainWindow& window, const QString& path, int frames) {
  if (path.isEmpty() || frames <= 0) {
    fail(QStringLiteral("--measure wants a FILE and a number of frames"));
    return 2;
  }
  QElapsedTimer clock;
  clock.start();
  if (!window.openFile(path)) return 1;
  const double opened = clock.elapsed() / 1000.0;  // read + validate + import every mesh
  window.resize(1400, 900);
  window.show();
  Viewport* viewport = window.viewport();
  while (viewport->framesDrawn() < 1 && clock.elapsed() < 60000) QCoreApplication::processEvents();
  viewport->makeCurrent();
  viewport->context()->functions()->glFinish();
  const double firstFrame = clock.elapsed() / 1000.0;  // + GPU upload and the first frame
  QElapsedTimer orbit;
  orbit.start();
  for (int i = 0; i < frames; ++i) {
    viewport->camera().orbit(2.0 * M_PI / frames, 0.0);
    viewport->repaint();
    viewport->makeCurrent();
    viewport->context()->functions()->glFinish();
    QCoreApplication::processEvents();
  }
  const double seconds = orbit.elapsed() / 1000.0;
  long long triangles = 0;
  for (int i = 0; i < int(window.document()->object().parts.size()); ++i)
    if (auto mesh = viewport->scene()->partMesh(i)) triangles += (long long)mesh->triangleCount();
  std::printf(
      "triangles: %lld\nopen (read, validate, import): %.3f s\nfirst frame (with GPU upload): %.3f "
      "s\n"
      "orbit: %d frames in %.3f s = %.1f frames/s (%dx%d, %s)\n",
      triangles, opened, firstFrame, frames, seconds, frames / seconds, viewport->width(),
      viewport->height(), qPrintable(viewport->glInfo()));
  return 0;
}

/// Plays the behaviour preview of "NAME[@SECONDS]" (to its end without seconds).
bool runPreview(MainWindow& window, const QString& spec) {
  const QStringList parts = spec.split('@');
  BehaviourPreviewPanel* panel = window.behaviourPreview();
  if (!panel->choose(parts.front())) {
    fail(QStringLiteral("--preview: cannot run behaviour '%1'").arg(parts.front()));
    return false;
  }
  if (parts.size() > 1) {
    double seconds = 0;
    if (!number("--preview", parts[1], 0.0, 3600.0, &seconds)) return false;
    const runtime::Run* run = panel->preview()->run();
    panel->preview()->step(int(std::lround(seconds / run->model().timeStep)));
  } else {
    panel->preview()->runToEnd();
  }
  window.dock("preview")->raise();
  return true;
}

/// Points the perception preview at "DISTANCE,AZIMUTH,ELEVATION" (metres, degrees) or
/// through the stand-in's eyes.
bool lookFrom(MainWindow& window, const QString& spec, bool eyes) {
  window.dock("perception")->raise();
  if (eyes) {
    window.perceptionPanel()->setUseAgentEyes(true);
    return true;
  }
  const QStringList v = spec.split(',');
  if (v.size() != 3) {
    fail(QStringLiteral("--viewpoint wants DISTANCE,AZIMUTH,ELEVATION, not '%1'").arg(spec));
    return false;
  }
  Viewpoint p;  // metres; degrees on the command line, radians inside
  double azimuth = 0, elevation = 0;
  if (!number("--viewpoint distance (metres)", v[0], 0.05, 100.0, &p.distance) ||
      !number("--viewpoint azimuth (degrees)", v[1], -360.0, 360.0, &azimuth) ||
      !number("--viewpoint elevation (degrees)", v[2], -90.0, 90.0, &elevation))
    return false;
  p.azimuth = azimuth * M_PI / 180.0;
  p.elevation = elevation * M_PI / 180.0;
  window.perceptionPanel()->setViewpoint(p);
  return true;
}

/// The edits of --test-edits: seed 1, so a test can make the same ones in its own process.
void startTestEdits(MainWindow& window, int count) {
  auto* timer = new QTimer(&window);
  auto random = std::make_shared<EditRandom>(1);
  auto done = std::make_shared<int>(0);
  QObject::connect(timer, &QTimer::timeout, &window, [&window, timer, random, done, count] {
    randomEdit(window.document(), *random);
    std::printf("edit %d\n", ++*done);
    std::fflush(stdout);
    if (*done >= count) timer->stop();
  });
  timer->start(20);
}

}  // namespace

int runModeler(QApplication& app) {
  QCoreApplication::setOrganizationName("somod");
  QCoreApplication::setApplicationName("somod-modeler");
  QCoreApplication::setApplicationVersion(SOMOD_VERSION);
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("somod-modeler: author smart objects."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("file", "A .smobj or .world.json file to open.", "[FILE]");
  const QCommandLineOption screenshot("screenshot", "Render the window once into PNG and exit.",
                                      "PNG");
  const QCommandLineOption size("size", "Window size for --screenshot (default 1400x900).", "WxH",
                                "1400x900");
  const QCommandLineOption panel("panel",
                                 "With --screenshot: capture only this panel (tree, properties, "
                                 "behaviours, diagnostics, history, gestures, motion, preview, "
                                 "perception, viewport).",
                                 "NAME");
  const QCommandLineOption select("select", "Select the item at a JSON pointer, e.g. /parts/1.",
                                  "POINTER");
  const QCommandLineOption frame("frame", "With --screenshot: aim the viewport at the selection.");
  const QCommandLineOption motion("motion", "Show an action or command part way: NAME[@FRACTION].",
                                  "NAME");
  const QCommandLineOption preview(
      "preview", "Run the behaviour preview of BEHAVIOUR for SECONDS (default: to its end).",
      "BEHAVIOUR[@SECONDS]");
  const QCommandLineOption viewpoint(
      "viewpoint", "Perception preview from DISTANCE m, AZIMUTH and ELEVATION degrees.",
      "DISTANCE,AZIMUTH,ELEVATION");
  const QCommandLineOption eyes("eyes", "Perception preview through the stand-in's eyes.");
  const QCommandLineOption recoveryDir("recovery-dir", "Directory of autosaved recovery files.",
                                       "DIR");
  const QCommandLineOption autosave("autosave-interval", "Seconds between autosaves (0: never).",
                                    "SECONDS");
  const QCommandLineOption recover("recover", "Recover what a crash left without asking.");
  const QCommandLineOption testName("test-set-name",
                                    "Test hook: rename the object (an undoable edit).", "NAME");
  const QCommandLineOption testEdits(
      "test-edits",
      "Test hook: make N seeded random edits, one every 20 ms, printing \"edit K\" after each.",
      "N");
  const QCommandLineOption dump(
      "dump-object", "Test hook: write the open object's text to PATH and exit.", "PATH");
  const QCommandLineOption measure("measure",
                                   "Print the time to open FILE and the orbit frame rate over "
                                   "FRAMES frames, then exit.",
                                   "FRAMES");
  const QCommandLineOption run("run", "World: run the live run for SECONDS (or to the end) first.",
                               "SECONDS|end");
  const QCommandLineOption seed("seed", "World: the seed of the run (default: the world's).", "N");
  const QCommandLineOption trace("trace", "World: replay this trace of `somod run --trace`.",
                                 "FILE.jsonl");
  const QCommandLineOption tick("tick", "World: with --trace, show this tick.", "N");
  const QCommandLineOption frameDir("frames",
                                    "World: write a frame sequence of the run (or the replay) "
                                    "into DIR, one every 0.5 s, then exit.",
                                    "DIR");
  const QCommandLineOption video("video",
                                 "World: write a video of the run (or the replay) to FILE "
                                 "(.avi Motion JPEG, .mp4 MPEG-4), then exit.",
                                 "FILE");
  const QCommandLineOption fps("fps", "World: frames per second of --video (default 25).", "FPS",
                               "25");
  parser.addOptions({screenshot, size,      panel,    select,      frame,    motion,
                     preview,    viewpoint, eyes,     recoveryDir, autosave, recover,
                     testName,   testEdits, dump,     measure,     run,      seed,
                     trace,      tick,      frameDir, video,       fps});
  parser.process(app);

  const QString first = parser.positionalArguments().value(0);
  if (isWorldFile(first)) {
    WorldCommandLine w;
    w.file = first;
    w.screenshot = parser.value(screenshot);
    const QRegularExpressionMatch wh =
        QRegularExpression("^(\\d+)x(\\d+)$").match(parser.value(size));
    if (!wh.hasMatch()) {
      fail(QStringLiteral("--size wants WIDTHxHEIGHT, not '%1'").arg(parser.value(size)));
      return 2;
    }
    w.width = wh.captured(1).toInt();
    w.height = wh.captured(2).toInt();
    w.panel = parser.value(panel);
    w.select = parser.value(select);
    w.run = parser.value(run);
    w.seed = parser.value(seed);
    w.trace = parser.value(trace);
    w.tick = parser.value(tick);
    w.frames = parser.value(frameDir);
    w.video = parser.value(video);
    if (!number("--fps", parser.value(fps), 0.1, 240, &w.fps)) return 2;
    w.measure = parser.value(measure);
    return runWorldWindow(app, w);
  }

  const bool batch = parser.isSet(screenshot) || parser.isSet(dump) || parser.isSet(measure);
  WindowOptions options;
  options.recoveryDirectory = parser.value(recoveryDir);
  double autosaveSeconds = -1;
  if (parser.isSet(autosave) &&
      !number("--autosave-interval", parser.value(autosave), 0, 86400, &autosaveSeconds))
    return 2;
  options.autosaveSeconds = static_cast<int>(autosaveSeconds);
  options.interactive = !batch;
  options.acceptRecovery = parser.isSet(recover);
  MainWindow window(options);

  if (parser.isSet(measure)) {
    double frames = 0;
    if (!number("--measure", parser.value(measure), 1, 100000, &frames)) return 2;
    return measureOrbit(window, parser.positionalArguments().value(0), static_cast<int>(frames));
  }
  bool recovered = false;
  if (parser.positionalArguments().isEmpty() || parser.isSet(recover))
    recovered = window.offerRecovery();
  if (!recovered && !parser.positionalArguments().isEmpty()) {
    const QString path = parser.positionalArguments().front();
    formats::Diagnostics diagnostics;
    if (!window.openFile(path, &diagnostics)) {
      for (const formats::Diagnostic& d : diagnostics.items())
        std::fprintf(stderr, "%s\n", formats::formatDiagnostic(d).c_str());
      fail(QStringLiteral("cannot open %1").arg(path));
      if (batch) return 1;
    }
  }
  if (parser.isSet(testName)) {
    formats::Description d = window.document()->object().description;
    d.name = parser.value(testName).toStdString();
    changeDescription(window.document(), d, "name");
  }
  if (parser.isSet(testEdits)) {
    double count = 0;
    if (!number("--test-edits", parser.value(testEdits), 1, 1e6, &count)) return 2;
    startTestEdits(window, static_cast<int>(count));
  }
  if (parser.isSet(select)) {
    const ItemRef ref = itemOfPointer(parser.value(select).toStdString());
    if (!ref.valid()) {
      fail(
          QStringLiteral("--select: '%1' is not the pointer of an item").arg(parser.value(select)));
      return 2;
    }
    window.document()->setCurrentItem(ref);
  }
  if (parser.isSet(dump)) {
    const std::string text = formats::writeObject(window.document()->object());
    const formats::Diagnostics d = formats::writeFileAtomic(parser.value(dump).toStdString(), text);
    if (d.hasErrors()) {
      fail(QString::fromStdString(formats::formatDiagnostic(d.items().front())));
      return 2;
    }
    std::printf("%s\n", qPrintable(window.document()->filePath()));
    return 0;
  }
  if (!parser.isSet(screenshot)) {
    window.show();
    return app.exec();
  }

  const QRegularExpressionMatch m = QRegularExpression("^(\\d+)x(\\d+)$").match(parser.value(size));
  if (!m.hasMatch()) {
    fail(QStringLiteral("--size wants WIDTHxHEIGHT, not '%1'").arg(parser.value(size)));
    return 2;
  }
  window.resize(m.captured(1).toInt(), m.captured(2).toInt());
  window.show();
  if (parser.isSet(motion)) {
    const QStringList spec = parser.value(motion).split('@');
    const std::string name = spec.front().toStdString();
    const formats::SmartObject& o = window.document()->object();
    ItemRef ref{ItemKind::Action, indexOfName(o, ItemKind::Action, name)};
    if (!ref.valid()) ref = ItemRef{ItemKind::Command, indexOfName(o, ItemKind::Command, name)};
    if (!window.motionPanel()->choose(ref)) {
      fail(QStringLiteral("--motion: no action or command '%1'").arg(spec.front()));
      return 2;
    }
    double fraction = 1.0;
    if (spec.size() > 1 && !number("--motion fraction", spec[1], 0.0, 1.0, &fraction)) return 2;
    window.motionPanel()->setFraction(fraction);
  }
  if (parser.isSet(preview) && !runPreview(window, parser.value(preview))) return 2;
  if (parser.isSet(viewpoint) || parser.isSet(eyes)) {
    if (!lookFrom(window, parser.value(viewpoint), parser.isSet(eyes))) return 2;
  }
  settle(window);
  if (parser.isSet(frame)) {
    window.viewport()->frameSelection();
    settle(window);
  }
  QImage image;
  const QString which = parser.value(panel);
  if (which.isEmpty()) {
    image = window.grab().toImage();
  } else if (which == "viewport") {
    image = window.viewport()->grabFramebuffer();
  } else if (QDockWidget* dock = window.dock(which)) {
    dock->raise();
    settle(window);
    image = dock->grab().toImage();
  } else {
    fail(QStringLiteral("--panel: no panel '%1'").arg(which));
    return 2;
  }
  if (!window.viewport()->glProblem().isEmpty()) fail(window.viewport()->glProblem());
  QImageWriter writer(parser.value(screenshot), "png");
  if (!writer.write(image)) {
    fail(QStringLiteral("cannot write %1: %2").arg(parser.value(screenshot), writer.errorString()));
    return 2;
  }
  std::printf("%s: %dx%d\n", qPrintable(parser.value(screenshot)), image.width(), image.height());
  return 0;
}

}  // namespace somod::modeler
