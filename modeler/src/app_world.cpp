#include "app_world.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QImageWriter>

#include <cmath>
#include <cstdio>
#include <functional>

#include "views/world_viewport.h"
#include "views/world_window.h"

namespace somod::modeler {

namespace {

void fail(const QString& message) {
  std::fprintf(stderr, "somod-modeler: %s\n", qPrintable(message));
}

/// Lets the window lay out and the viewport draw at least twice.
void settle(WorldWindow& window) {
  const long long before = window.viewport()->framesDrawn();
  QElapsedTimer clock;
  clock.start();
  waitUntil(
      [&] {
        window.viewport()->update();
        return window.isVisible() && window.viewport()->framesDrawn() >= before + 2 &&
               clock.elapsed() > 300;
      },
      5000);
}

bool selectItem(WorldWindow& window, const QString& spec) {
  const formats::WorldSpec& w = window.document()->world();
  WorldItem item;
  const QStringList parts = spec.split('/', Qt::SkipEmptyParts);
  if (parts.size() == 2 && (parts[0] == "agents" || parts[0] == "objects")) {
    item = {parts[0] == "agents" ? WorldItem::Kind::Agent : WorldItem::Kind::Instance,
            parts[1].toInt()};
  } else {
    for (std::size_t i = 0; i < w.agents.size(); ++i)
      if (w.agents[i].name == spec.toStdString()) item = {WorldItem::Kind::Agent, int(i)};
    for (std::size_t i = 0; i < w.objects.size(); ++i)
      if (w.objects[i].name == spec.toStdString()) item = {WorldItem::Kind::Instance, int(i)};
  }
  window.document()->setCurrentItem(item);
  if (window.document()->currentItem().valid()) return true;
  fail(QStringLiteral("--select: the world has no '%1'").arg(spec));
  return false;
}

/// Runs the live run for "SECONDS" or to "end": 0, or 1 when it cannot run (diagnostics on
/// stderr), 2 for a spec that is neither.
int runFor(WorldWindow& window, const QString& spec) {
  bool ok = spec == "end";
  const double seconds = ok ? 0.0 : spec.toDouble(&ok);
  if (!ok || !std::isfinite(seconds) || seconds < 0 || seconds > 3600) {
    fail(QStringLiteral("--run wants SECONDS from 0 to 3600 or 'end', not '%1'").arg(spec));
    return 2;
  }
  WorldSession* session = window.session();
  if (!session->startRun()) {
    for (const formats::Diagnostic& d : session->diagnostics().items())
      std::fprintf(stderr, "%s\n", formats::formatDiagnostic(d).c_str());
    fail(QStringLiteral("--run: the world does not compile"));
    return 1;
  }
  WorldRunner* runner = session->runner();
  waitUntil([&] { return runner->frame() != nullptr || !runner->problem().isEmpty(); }, 60000);
  if (!runner->problem().isEmpty()) {
    fail(runner->problem());
    return 1;
  }
  if (spec == "end")
    session->runToEnd();
  else
    runner->runToEnd(std::int64_t(std::lround(seconds / session->model()->timeStep)));
  if (waitUntil([&] { return runner->ended(); }, 600000)) return 0;
  fail(QStringLiteral("--run: timed out"));
  return 1;
}

/// Plays the run and prints the viewport's frame time over frames frames.
int measure(WorldWindow& window, int frames) {
  WorldSession* session = window.session();
  session->play();
  WorldViewport* viewport = window.viewport();
  double total = 0.0;
  waitUntil([&] { return session->frame() && session->frame()->state.tick > 10; }, 60000);
  for (int i = 0; i < frames; ++i) {
    QElapsedTimer clock;
    clock.start();
    viewport->repaint();  // draws and composes now: the wall time of a whole frame
    total += clock.nsecsElapsed() / 1e6;
    QCoreApplication::processEvents();
  }
  session->pause();
  const std::shared_ptr<const RunFrame> f = session->frame();
  std::printf(
      "agents: %zu, objects: %zu\nframe: %.2f ms on average over %d frames (%dx%d)\ntick: %.3f "
      "ms\n",
      f ? f->model->agents.size() : 0, f ? f->model->instances.size() : 0, total / frames, frames,
      viewport->width(), viewport->height(), session->runner()->millisecondsPerTick());
  return 0;
}

}  // namespace

bool waitUntil(const std::function<bool()>& done, int milliseconds) {
  QElapsedTimer clock;
  clock.start();
  while (!done()) {
    if (clock.elapsed() > milliseconds) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return true;
}

int runWorldWindow(QApplication& app, const WorldCommandLine& o) {
  const bool batch =
      !o.screenshot.isEmpty() || !o.frames.isEmpty() || !o.measure.isEmpty() || !o.video.isEmpty();
  formats::Diagnostics diagnostics;
  std::unique_ptr<WorldWindow> window = WorldWindow::open(o.file, diagnostics, !batch);
  for (const formats::Diagnostic& d : diagnostics.items())
    std::fprintf(stderr, "%s\n", formats::formatDiagnostic(d).c_str());
  if (!window) {
    fail(QStringLiteral("cannot open %1").arg(o.file));
    return 1;
  }
  if (!o.seed.isEmpty()) {
    bool ok = false;
    const qulonglong seed = o.seed.toULongLong(&ok);
    if (!ok) {
      fail(QStringLiteral("--seed wants a non-negative integer, not '%1'").arg(o.seed));
      return 2;
    }
    window->session()->setSeed(seed);
  }
  if (!o.select.isEmpty() && !selectItem(*window, o.select)) return 2;
  window->resize(o.width, o.height);
  if (!batch) {
    window->show();
    return app.exec();
  }
  window->show();
  settle(*window);
  if (!o.run.isEmpty()) {
    if (const int failed = runFor(*window, o.run)) return failed;
  }
  if (!o.trace.isEmpty()) {
    formats::Diagnostics d;
    if (!window->openTrace(o.trace, &d)) return 1;  // the window says why
    if (!o.tick.isEmpty())
      window->session()->seek(window->session()->replay()->indexOfTick(o.tick.toLongLong()));
  }
  if (!o.measure.isEmpty()) return measure(*window, std::max(1, o.measure.toInt()));
  if (!o.video.isEmpty()) {
    QString why;
    const int n = window->saveVideo(o.video, o.fps, &why);
    if (n < 0) {
      fail(why);
      return 2;
    }
    std::printf("%d frame(s) in %s\n", n, qPrintable(o.video));
    return 0;
  }
  if (!o.frames.isEmpty()) {
    QString why;
    const int n = window->saveFrames(o.frames, 0.5, &why);
    if (n < 0) {
      fail(why);
      return 2;
    }
    std::printf("%d frame(s) in %s\n", n, qPrintable(o.frames));
    return 0;
  }
  settle(*window);
  QImage image;
  if (o.panel.isEmpty()) {
    image = window->grab().toImage();
  } else if (o.panel == "viewport") {
    image = window->viewport()->grabFramebuffer();
  } else if (QDockWidget* dock = window->dock(o.panel)) {
    dock->raise();
    settle(*window);
    image = dock->grab().toImage();
  } else {
    fail(QStringLiteral("--panel: a world has no panel '%1'").arg(o.panel));
    return 2;
  }
  if (!window->viewport()->glProblem().isEmpty()) fail(window->viewport()->glProblem());
  QImageWriter writer(o.screenshot, "png");
  if (!writer.write(image)) {
    fail(QStringLiteral("cannot write %1: %2").arg(o.screenshot, writer.errorString()));
    return 2;
  }
  std::printf("%s: %dx%d\n", qPrintable(o.screenshot), image.width(), image.height());
  return 0;
}

}  // namespace somod::modeler
