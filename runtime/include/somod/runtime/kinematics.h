// Agent kinematics that tools and tests use directly: arm forward and inverse kinematics,
// eye geometry, floor path planning.
#pragma once

#include <string>
#include <vector>

#include "somod/runtime/export.h"
#include "somod/runtime/model.h"
#include "somod/runtime/state.h"

namespace somod::runtime {

/// Palm pose in the world for joint angles q (radians); optionally each joint's world
/// origin and axis.
SOMOD_RUNTIME_EXPORT Iso3 palmPose(const ArmModel& arm, const Iso3& body,
                                   const std::vector<double>& q,
                                   std::vector<Vec3>* origins = nullptr,
                                   std::vector<Vec3>* axes = nullptr);

/// One damped least-squares step moving q toward the palm at target (metres, world) with
/// its pointing direction (palm +x) along direction (ignored when zero), within joint limits
/// and at most dt seconds of joint speed. Returns the palm's remaining distance, metres.
SOMOD_RUNTIME_EXPORT double reachStep(const ArmModel& arm, const Iso3& body, std::vector<double>& q,
                                      const Vec3& target, const Vec3& direction, double dt);

/// Shoulder, joints and palm in the world, for drawing.
SOMOD_RUNTIME_EXPORT std::vector<Vec3> armPoints(const ArmModel& arm, const Iso3& body,
                                                 const std::vector<double>& q);

/// The agent's base frame in the world (x forward, y left, z up).
SOMOD_RUNTIME_EXPORT Iso3 bodyPose(const AgentState& agent);

/// A path on the floor from start to goal (x, y, metres) around objects' footprints and
/// other agents, inflated by radius; empty when there is none (why says why).
SOMOD_RUNTIME_EXPORT std::vector<Vec3> planPath(const Model& model, const State& state, int agent,
                                                const Vec3& start, const Vec3& goal, double radius,
                                                int ignoreInstance = -1,
                                                std::string* why = nullptr);

}  // namespace somod::runtime
