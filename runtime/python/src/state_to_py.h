// Snapshots of a run's state for Python (somod/state.py).
#pragma once

#include "convert.h"
#include "somod/runtime/model.h"
#include "somod/runtime/state.h"

namespace somod::python {

/// Agent i now, as a somod.state.AgentState.
py::object agentStateToPy(const runtime::Model& model, const runtime::State& state, std::size_t i);
/// Instance i now, as a somod.state.InstanceState.
py::object instanceStateToPy(const runtime::Model& model, const runtime::State& state,
                             std::size_t i);
/// An event, as a somod.state.Event.
py::object eventToPy(const runtime::Model& model, const runtime::Event& event);

}  // namespace somod::python
