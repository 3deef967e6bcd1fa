// Replay of a trace written by `somod run --trace` (docs/trace.md) without running: every
// tick's records are applied to a state of the compiled world, so the viewport and the run
// panels show the recorded poses, variables, percepts and missions as a live run would.
#pragma once

#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

#include "preview/run_frame.h"
#include "somod/formats/diagnostics.h"

namespace somod::modeler {

/// A loaded trace: one frame per recorded tick.
class TraceReplay {
 public:
  /// Reads the trace at path against model (the world it was recorded from). Null, with
  /// file:line:col diagnostics, when a line is not JSON, names an agent, object or part the
  /// world does not have, or the trace has no records.
  static std::unique_ptr<TraceReplay> load(const QString& path,
                                           std::shared_ptr<const runtime::Model> model,
                                           formats::Diagnostics& diagnostics);

  /// Number of recorded ticks.
  int frameCount() const { return int(frames_.size()); }
  /// The frame at index (0 is the initial state), clamped to the range.
  std::shared_ptr<const RunFrame> frame(int index) const;
  /// The index of the frame of a tick (the last one at or before it).
  int indexOfTick(std::int64_t tick) const;
  /// The trace file.
  const QString& path() const { return path_; }

 private:
  QString path_;
  std::vector<std::shared_ptr<const RunFrame>> frames_;
};

}  // namespace somod::modeler
