// Internal: the smart object reasoning module — claims, behaviour runs, the interpreter.
#pragma once

#include <string>

#include "somod/runtime/model.h"
#include "somod/runtime/state.h"

namespace somod::runtime::detail {

/// Claims behaviour for agent and starts running it; returns the refusal ("" if started).
std::string startBehaviour(const Model& model, State& state, int agent, int instance,
                           int behaviour);

/// Advances the agent's run by as many instructions as complete this tick.
void advanceRun(const Model& model, State& state, int agent);

/// Stops the agent's run cleanly (commands stop where they are, hands let go and rest,
/// claims are released) and records the outcome ("failed" or "preempted").
void stopRun(const Model& model, State& state, int agent, const std::string& outcome,
             const std::string& reason);

}  // namespace somod::runtime::detail
