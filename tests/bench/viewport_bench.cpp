// The world viewport with a crowd (issue 10: "the viewport stays responsive with 100
// agents"), in the modeler as a user has it: a 1500x950 world window on Xvfb, Mesa's
// llvmpipe doing the OpenGL. scripts/bench runs it under xvfb-run.
//
//   BM_ViewportFrame/N   one frame of N agents, paused: paintGL, the rasterisation and the
//                        window composed onto the screen (real time; llvmpipe uses threads)
//   BM_PlayingCrowd/N    one second of the event loop while N agents run: frames shown per
//                        second, and how late a 10 ms timer fires (what a click waits)
#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTimer>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "crowd_world.h"
#include "modeler_test_util.h"
#include "preview/world_runner.h"
#include "preview/world_session.h"
#include "views/world_viewport.h"
#include "views/world_window.h"

namespace somod::modeler {
namespace {

struct Crowd {
  QTemporaryDir dir;
  std::unique_ptr<WorldWindow> window;
};

/// Runs the event loop for ms milliseconds.
void spin(int ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
}

/// A shown world window of n agents that has run 20 ticks, playing or paused; null (and
/// the benchmark told) when it cannot be opened.
std::unique_ptr<Crowd> openCrowd(benchmark::State& state, int n, bool playing) {
  auto crowd = std::make_unique<Crowd>();
  formats::Diagnostics d;
  if (!test::copySamples(crowd->dir.path())) {
    state.SkipWithError("cannot copy samples/");
    return nullptr;
  }
  crowd->window = WorldWindow::open(test::crowdWorld(crowd->dir.path(), n), d, false);
  if (!crowd->window) {
    state.SkipWithError(qPrintable(test::joined(d)));
    return nullptr;
  }
  crowd->window->resize(1500, 950);
  crowd->window->show();
  WorldSession* session = crowd->window->session();
  session->play();
  QElapsedTimer clock;
  clock.start();
  while (session->frame()->state.tick < 20 && clock.elapsed() < 60000) spin(10);
  if (!playing) session->pause();
  spin(200);
  return crowd;
}

void BM_ViewportFrame(benchmark::State& state) {
  std::unique_ptr<Crowd> crowd = openCrowd(state, int(state.range(0)), false);
  if (!crowd) return;
  WorldViewport* viewport = crowd->window->viewport();
  double paint = 0.0;
  for (auto _ : state) {
    const long long before = viewport->framesDrawn();
    viewport->update();
    while (viewport->framesDrawn() == before)
      QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
    paint += viewport->lastFrameMilliseconds();
  }
  state.counters["paintGL_ms"] = paint / double(state.iterations());
  state.counters["draw_calls"] = viewport->lastDrawCalls();
  state.counters["triangles"] = double(viewport->lastTriangles());
  state.counters["frames_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(
      QStringLiteral("%1x%2 px").arg(viewport->width()).arg(viewport->height()).toStdString());
}

void BM_PlayingCrowd(benchmark::State& state) {
  std::unique_ptr<Crowd> crowd = openCrowd(state, int(state.range(0)), true);
  if (!crowd) return;
  WorldViewport* viewport = crowd->window->viewport();
  WorldSession* session = crowd->window->session();
  std::vector<double> lateness;  // ms past its due time each 10 ms timeout came
  QElapsedTimer clock;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  probe.setInterval(10);
  qint64 due = 0;
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    lateness.push_back(std::max<qint64>(0, now - due) / 1e6);
    due = now + 10'000'000;
  });
  long long frames = 0;
  std::int64_t ticks = 0;
  for (auto _ : state) {
    const long long frames0 = viewport->framesDrawn();
    const std::int64_t tick0 = session->frame()->state.tick;
    clock.start();
    due = 10'000'000;
    probe.start();
    spin(1000);
    probe.stop();
    frames += viewport->framesDrawn() - frames0;
    ticks += session->frame()->state.tick - tick0;
  }
  session->pause();
  std::sort(lateness.begin(), lateness.end());
  const double seconds = double(state.iterations());
  state.counters["frames_per_s"] = double(frames) / seconds;
  state.counters["ticks_per_s"] = double(ticks) / seconds;
  if (!lateness.empty()) {
    state.counters["late_p50_ms"] = lateness[lateness.size() / 2];
    state.counters["late_p99_ms"] = lateness[lateness.size() * 99 / 100];
    state.counters["late_max_ms"] = lateness.back();
  }
}

BENCHMARK(BM_ViewportFrame)
    ->Arg(1)
    ->Arg(10)
    ->Arg(100)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlayingCrowd)
    ->Arg(1)
    ->Arg(10)
    ->Arg(100)
    ->Iterations(3)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace somod::modeler

int main(int argc, char** argv) {
  // It needs a display with OpenGL: scripts/bench and scripts/test give it Xvfb.
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    std::fprintf(stderr,
                 "viewport_bench: no display; run it under xvfb-run -a (scripts/bench does)\n");
    return 2;
  }
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
