// Internal: the mission runner.
#pragma once

#include "somod/runtime/model.h"
#include "somod/runtime/state.h"

namespace somod::runtime::detail {

/// Advances the agent's mission: preemption, then the current task's step.
void advanceMission(const Model& model, State& state, int agent);

}  // namespace somod::runtime::detail
