// The world window's exports: the view as a PNG, and a run (live, or a replayed trace) as a
// frame sequence of PNGs or as a video.
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QImageWriter>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "preview/video_export.h"
#include "views/world_viewport.h"
#include "views/world_window.h"

namespace somod::modeler {

namespace {

constexpr qint64 kStallMilliseconds = 60000;  ///< a run that long without a frame is stuck

}  // namespace

bool WorldWindow::grabTo(const QString& path, QString* why) {
  const QImage image = viewport_->grabFramebuffer();
  QImageWriter writer(path, "png");
  if (image.isNull() || !writer.write(image)) {
    if (why)
      *why = tr("cannot write %1: %2")
                 .arg(path, image.isNull() ? tr("nothing drawn") : writer.errorString());
    return false;
  }
  return true;
}

bool WorldWindow::saveView(const QString& path, QString* why) {
  viewport_->setFrame(session_->frame());
  return grabTo(path, why);
}

int WorldWindow::walkRun(double seconds, const std::function<bool(QString*)>& shoot, QString* why) {
  int shot = 0;
  auto take = [&] {
    viewport_->setFrame(session_->frame());
    if (!shoot(why)) return false;
    ++shot;
    return true;
  };
  if (session_->mode() == WorldSession::Mode::Replay) {
    const TraceReplay* replay = session_->replay();
    const int every = std::max(1, int(std::lround(seconds / session_->model()->timeStep)));
    for (int i = 0; i < replay->frameCount(); i += every) {
      session_->seek(i);
      if (!take()) return -1;
    }
    return shot;
  }
  if (!session_->startRun()) {
    if (why) *why = tr("the world does not compile (see Diagnostics)");
    return -1;
  }
  const int every = std::max(1, int(std::lround(seconds / session_->model()->timeStep)));
  std::int64_t next = 0;
  const auto limit = std::int64_t(std::ceil(600.0 / session_->model()->timeStep));
  // Step the worker `every` ticks at a time and wait for each frame; the GUI stays live. The
  // run may end inside a step: its last frame is then taken too.
  QElapsedTimer quiet;
  quiet.start();
  for (;;) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    const std::shared_ptr<const RunFrame> f = session_->runner()->frame();
    const bool ended = session_->runner()->ended();
    if (!f || (f->state.tick < next && !ended)) {
      if (quiet.elapsed() > kStallMilliseconds) {
        if (why) *why = tr("the run gave no frame for a minute; %1 frame(s) taken").arg(shot);
        return -1;
      }
      continue;
    }
    quiet.restart();
    if (!take()) return -1;
    if (ended || f->state.tick >= limit) break;
    next = f->state.tick + every;
    session_->step(every);
  }
  return shot;
}

int WorldWindow::saveFrames(const QString& dir, double seconds, QString* why) {
  if (!QDir().mkpath(dir)) {
    if (why) *why = tr("cannot make the folder %1").arg(dir);
    return -1;
  }
  int n = 0;
  return walkRun(
      seconds,
      [&](QString* w) {
        return grabTo(
            QDir(dir).filePath(QStringLiteral("frame_%1.png").arg(n++, 5, 10, QLatin1Char('0'))),
            w);
      },
      why);
}

int WorldWindow::saveVideo(const QString& path, double fps, QString* why) {
  if (VideoExport::codecFor(path).isEmpty() || !(fps >= 0.1 && fps <= 240.0)) {
    VideoExport probe;  // says what is wrong with the name or the rate
    probe.open(path, fps, 16, 16, why);
    return -1;
  }
  if ((!session_->model() || session_->compilePending()) && !session_->compileNow()) {
    if (why) *why = tr("the world does not compile (see Diagnostics)");
    return -1;
  }
  // Whole ticks per frame; the video's rate is what they make, so it plays in run time.
  const double dt = session_->model()->timeStep;
  const int every = std::max(1, int(std::lround(1.0 / (fps * dt))));
  const double rate = 1.0 / (every * dt);
  VideoExport video;
  const int frames = walkRun(
      every * dt,
      [&](QString* w) {
        const QImage image = viewport_->grabFramebuffer();
        if (!video.isOpen() && !video.open(path, rate, image.width(), image.height(), w))
          return false;
        return video.write(image, w);
      },
      why);
  if (frames < 0 || !video.finish(why)) return -1;
  return frames;
}

}  // namespace somod::modeler
