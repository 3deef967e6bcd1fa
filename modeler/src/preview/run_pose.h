// From a run's state to what the viewport shows: the object's action values and part
// placements in the document's order (the runtime orders parts parents first), and the
// stand-in agent as a figure.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "somod/formats/object.h"
#include "somod/runtime/model.h"
#include "somod/runtime/state.h"
#include "views/preview_overlay.h"

namespace somod::modeler {

/// The instance's action values by the document's action index (its initial value where
/// the compiled object has no action of that name).
std::vector<double> documentActionValues(const formats::SmartObject& document,
                                         const runtime::Model& model, const runtime::State& state,
                                         int instance);

/// The instance's part poses (world = object frame here) by the document's part index;
/// empty when the document's parts are not the compiled object's.
std::vector<Eigen::Isometry3d> documentPartPlacements(const formats::SmartObject& document,
                                                      const runtime::Model& model,
                                                      const runtime::State& state, int instance);

/// An agent as the viewport draws it.
AgentFigure agentFigure(const runtime::Model& model, const runtime::State& state, int agent);

/// The walk still ahead of an agent, as floor lines (empty when it is not walking).
void addWalkPath(const runtime::State& state, int agent, Lines& lines);

}  // namespace somod::modeler
