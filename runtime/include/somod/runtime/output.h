// What a run leaves behind: the JSON Lines trace (docs/trace.md) and top-view pictures
// like the paper's Figure 3.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "somod/formats/diagnostics.h"
#include "somod/runtime/export.h"
#include "somod/runtime/model.h"
#include "somod/runtime/perception.h"
#include "somod/runtime/state.h"

namespace somod::runtime {

/// Writes one JSON line per agent per tick, one per instance whenever it changed (every
/// instance on the first record), and one per interaction when it ends (the objects'
/// history). Deterministic: the same run gives the same bytes.
class SOMOD_RUNTIME_EXPORT TraceWriter {
 public:
  explicit TraceWriter(std::ostream& out) : out_(out) {}
  /// Records the state as it is now.
  void write(const Model& model, const State& state);

 private:
  std::ostream& out_;
  bool first_ = true;
  std::vector<std::vector<bool>> reported_;  ///< per instance, per history entry
};

/// How a top view is drawn.
struct TopViewOptions {
  int width = 900;      ///< pixels; the height follows the world's aspect
  double margin = 1.0;  ///< metres around the world's bounds
};

/// Draws the world from above (objects, positions, agents with their eyes' view cones and
/// arms, what each perceives) and writes it as a PNG.
SOMOD_RUNTIME_EXPORT formats::Diagnostics writeTopView(const Model& model, const State& state,
                                                       const std::string& path,
                                                       const TopViewOptions& options = {});

/// Draws one look (both retinas, 1D strips stretched for viewing, the candidate regions, the
/// attended region's foveal view) with caption lines under it, as a PNG. The regions marked
/// in `passedOver` (one entry a region, as RetinaPerceiver::Glance::passedOver) are drawn grey
/// and thin: specks of noise attention passed over.
SOMOD_RUNTIME_EXPORT formats::Diagnostics writeLookPicture(
    const Look& look, const std::vector<std::string>& caption, const std::string& path,
    const std::vector<char>& passedOver = {});

}  // namespace somod::runtime
