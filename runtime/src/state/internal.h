// Internal: helpers over model and state shared by the runtime's modules.
#pragma once

#include <string>

#include "somod/runtime/kinematics.h"
#include "somod/runtime/model.h"
#include "somod/runtime/state.h"

namespace somod::runtime::detail {

using runtime::bodyPose;

/// Recomputes the world poses and bounds of an instance's parts.
void updateInstancePoses(const Model& model, State& state, int instance);

/// World pose of a position (slot k of its capacity laid out side by side).
Iso3 positionPose(const Model& model, const State& state, int instance, int position, int slot);

/// World point and approach direction of a gesture's grasp site.
void gestureSite(const Model& model, const State& state, int instance, int gesture, Vec3& site,
                 Vec3& approach);

/// Records an event for the tick.
void emit(State& state, int agent, std::string kind, std::string message);

/// "door1.open", the way messages name an instance's behaviour.
std::string behaviourName(const Model& model, int instance, int behaviour);

/// Signed smallest difference a - b of two angles, in (-pi, pi].
double angleDiff(double a, double b);

/// Moves value toward target by at most step; returns the new value.
double approach(double value, double target, double step);

}  // namespace somod::runtime::detail
