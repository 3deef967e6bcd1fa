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

/// Wall-clock seconds one step spent in each of its phases (benchmarks read them).
struct StepTimes {
  double near = 0.0;   ///< seconds: near objects found and sorted
  double sense = 0.0;  ///< seconds: perception (retinas, features, classification)
  /// Of sense: seconds extracting features and classifying, summed over the threads that
  /// perceived (Perceiver::takeStageSeconds(); with one thread, parts of `sense`).
  double features = 0.0, classify = 0.0;
  double reason = 0.0;   ///< seconds: missions and behaviours
  double act = 0.0;      ///< seconds: walking, gaze, arms and hands
  double objects = 0.0;  ///< seconds: objects' commands, attached parts, haptics
};

/// step(), adding the seconds of each phase to `times` when it is not null.
SOMOD_RUNTIME_EXPORT void step(const Model& model, State& state, Perceiver& perceiver,
                               StepTimes* times);

/// Whether every agent's mission has ended (completed, failed, or there was none).
SOMOD_RUNTIME_EXPORT bool missionsEnded(const State& state);

}  // namespace somod::runtime
