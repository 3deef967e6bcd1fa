// One picture of a running (or replayed) world: the compiled model and the state at a tick,
// with what the runtime said on the way there. The world viewport and the run panels draw
// frames; the runner (live) and the trace replay make them.
#pragma once

#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

#include "somod/runtime/model.h"
#include "somod/runtime/perception.h"
#include "somod/runtime/state.h"

namespace somod::modeler {

/// A world at one tick.
struct RunFrame {
  std::shared_ptr<const runtime::Model> model;
  runtime::State state;
  std::vector<QStringList> refusals;  ///< per agent: claims refused so far, with the reasons
  int lookAgent = -1;                 ///< the agent whose retinas `look` holds, -1 none
  std::shared_ptr<const runtime::Look> look;  ///< its two retinas now (retina perceivers only)
};

/// An event as `somod run` prints it: "    2.34 s  ana  found cone …".
QString eventLine(const runtime::Model& model, const runtime::Event& event);

}  // namespace somod::modeler
