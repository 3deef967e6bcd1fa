// Advancing a run by one tick: the closed loop of the paper's Figure 2.
#pragma once

#include "somod/runtime/export.h"
#include "somod/runtime/model.h"
#include "somod/runtime/perceiver.h"
#include "somod/runtime/state.h"

namespace somod::runtime {

/// Advances the state by one time step (model.timeStep seconds): near objects, sensing,
/// reasoning (missions and behaviours), acting (walking, gaze, arms, hands), objects.
SOMOD_RUNTIME_EXPORT void step(const Model& model, State& state, Perceiver& perceiver);

/// Whether every agent's mission has ended (completed, failed, or there was none).
SOMOD_RUNTIME_EXPORT bool missionsEnded(const State& state);

}  // namespace somod::runtime
