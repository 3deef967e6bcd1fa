// Gaze: pan, tilt and vergence toward a point, rate-limited; the body turns when the head
// cannot turn far enough.
#include <cmath>

#include "../state/internal.h"
#include "agent.h"

namespace somod::runtime::detail {

namespace {
constexpr double kOnTarget = 0.02;  // radians
}

void lookAt(State& state, int agent, const Vec3& point) {
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  a.gazeTarget = point;
  a.gazeActive = true;
  a.gazeOnTarget = false;
}

void gazeStep(const Model& model, State& state, int agent, double dt) {
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  if (!a.gazeActive) return;
  const formats::BodySpec& body = model.agents[static_cast<std::size_t>(agent)].body.spec;
  const formats::HeadSpec& h = body.head;
  const Vec3 local = bodyPose(a).inverse() * a.gazeTarget - Vec3(h.forward, 0, h.height);
  const double wantPan = std::atan2(local.y(), local.x());
  const double wantTilt = std::atan2(local.z(), std::hypot(local.x(), local.y()));
  const double wantVergence = 2.0 * std::atan2(0.5 * h.baseline, std::max(local.norm(), 1e-3));
  const double pan = std::clamp(wantPan, h.panMin, h.panMax);
  const double tilt = std::clamp(wantTilt, h.tiltMin, h.tiltMax);
  const double vergence = std::clamp(wantVergence, h.vergenceMin, h.vergenceMax);
  if (pan != wantPan && !a.walk.active) {
    // Beyond the neck's range: turn the whole body toward the point.
    a.yaw += std::clamp(wantPan - pan, -body.turnSpeed * dt, body.turnSpeed * dt);
  }
  a.pan = approach(a.pan, pan, h.speed * dt);
  a.tilt = approach(a.tilt, tilt, h.speed * dt);
  a.vergence = approach(a.vergence, vergence, h.vergenceSpeed * dt);
  a.gazeOnTarget = std::abs(wantPan - a.pan) < kOnTarget &&
                   std::abs(wantTilt - a.tilt) < kOnTarget &&
                   std::abs(wantVergence - a.vergence) < kOnTarget;
}

}  // namespace somod::runtime::detail
