// Internal: the agent's resources — arms (forward and inverse kinematics), hands, gaze,
// walking — each advanced by a small step per tick.
#pragma once

#include <string>
#include <vector>

#include "somod/runtime/kinematics.h"
#include "somod/runtime/model.h"
#include "somod/runtime/random.h"
#include "somod/runtime/state.h"

namespace somod::runtime::detail {

using runtime::armPoints;
using runtime::bodyPose;
using runtime::palmPose;
using runtime::planPath;
using runtime::reachStep;

/// Advances one arm: reaching, holding a grasp site, resting; fingers blend to their target.
void armStep(const Model& model, State& state, int agent, int arm, double dt);

/// Starts a gesture with an arm; returns a reason when it cannot start.
std::string startGesture(const Model& model, State& state, int agent, int arm, int instance,
                         int gesture);

/// The arm a gesture should use (hand rule of docs/behaviour-language.md), or -1 with why.
int chooseArm(const Model& model, const State& state, int agent, Hand wanted, int instance,
              int gesture, std::string& why);

/// Starts walking to (x, y) with an optional final heading and approach direction.
void startWalk(const Model& model, State& state, int agent, const Vec3& goal,
               std::optional<double> yaw, const Vec3& approach, int ignoreInstance);

/// Advances walking (odometry drifts with the agent's odometry noise); sets walk.arrived or
/// walk.failure.
void walkStep(const Model& model, State& state, int agent, double dt, Rng& rng);

/// Plans again when walkStep asked for it (sequential phase: it reads other agents).
void replanWalk(const Model& model, State& state, int agent);

/// Advances head and eyes toward the gaze target (turning the body when the head cannot).
void gazeStep(const Model& model, State& state, int agent, double dt);

/// Points the eyes at a world point.
void lookAt(State& state, int agent, const Vec3& point);

}  // namespace somod::runtime::detail
