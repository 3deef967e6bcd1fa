// What somod-modeler does when FILE is a world (*.world.json): the world window, and the
// batch options for it (screenshots of a live run or a replayed trace, frame sequences,
// frame-time measures).
#pragma once

#include <QApplication>
#include <QString>

#include <functional>

namespace somod::modeler {

/// The command-line options that apply to a world.
struct WorldCommandLine {
  QString file;
  QString screenshot;  ///< PNG to write, then exit
  int width = 1400, height = 900;
  QString panel;    ///< a dock name or "viewport"
  QString select;   ///< "/agents/N", "/objects/N" or the name of an agent or instance
  QString run;      ///< run SECONDS of the live run first, or "end"
  QString seed;     ///< seed of the run
  QString trace;    ///< replay this trace
  QString tick;     ///< show this tick of the replay
  QString frames;   ///< write a frame sequence here, then exit
  QString video;    ///< write a video of the run (or replay) here, then exit
  double fps = 25;  ///< frames per second of the video
  QString measure;  ///< frames to measure the viewport over while the run plays
};

/// Processes events until done() holds or milliseconds pass; whether it held.
bool waitUntil(const std::function<bool()>& done, int milliseconds);

/// Opens the world window and does what the options say; the process exit code.
int runWorldWindow(QApplication& app, const WorldCommandLine& options);

}  // namespace somod::modeler
