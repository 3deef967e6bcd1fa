// Hands and arms at work: choosing a hand, reaching a grasp site along its approach,
// holding it while the part moves, resting; fingers blend toward their posture.
#include <cmath>
#include <sstream>

#include "../state/internal.h"
#include "agent.h"

namespace somod::runtime::detail {

namespace {

constexpr double kPreGrasp = 0.12;         // metres before the site, along the approach
constexpr double kSiteTolerance = 0.02;    // metres
constexpr double kPointingCos = 0.96;      // palm direction within ~16 degrees of the approach
constexpr double kFingerTolerance = 0.05;  // radians
constexpr double kStallSeconds = 1.5;
constexpr double kSlipDistance = 0.08;  // metres off the site while holding
constexpr double kSlipSeconds = 0.5;

std::string metres(double x) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << x << " m";
  return s.str();
}

Vec3 capped(const Vec3& v, double length) {
  const double n = v.norm();
  return n > length ? Vec3(v * (length / n)) : v;
}

bool fingersReached(const ArmState& s) {
  for (int k = 0; k < kFingerJoints; ++k)
    if (std::abs(s.fingers[static_cast<std::size_t>(k)] -
                 s.fingerTarget[static_cast<std::size_t>(k)]) > kFingerTolerance)
      return false;
  return true;
}

const char* sideName(Hand h) {
  return h == Hand::Left ? "left" : "right";
}

}  // namespace

int chooseArm(const Model& model, const State& state, int agent, Hand wanted, int instance,
              int gesture, std::string& why) {
  const BodyModel& body = model.agents[static_cast<std::size_t>(agent)].body;
  const AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  const GestureModel& g = model
                              .objects[static_cast<std::size_t>(
                                  model.instances[static_cast<std::size_t>(instance)].object)]
                              .gestures[static_cast<std::size_t>(gesture)];
  Hand hand = wanted != Hand::Any ? wanted : g.hand;
  auto busy = [&](int arm) { return a.arms[static_cast<std::size_t>(arm)].attachedPart >= 0; };
  if (hand != Hand::Any) {
    const int arm = body.arm(hand);
    if (arm < 0) {
      why = std::string("the body has no ") + sideName(hand) + " arm";
    } else if (busy(arm)) {
      why = std::string("the ") + sideName(hand) + " hand is holding something";
      return -1;
    }
    return arm;
  }
  // The nearer free hand, unless the approach runs toward that hand's own side: a hand
  // reaching across the body toward its side twists its wrist to the limits, the other
  // hand comes from the right side naturally.
  Vec3 site, dir;
  gestureSite(model, state, instance, gesture, site, dir);
  const Iso3 pose = bodyPose(a);
  int best = -1;
  double bestScore = 1e18;
  for (std::size_t i = 0; i < body.arms.size(); ++i) {
    if (busy(static_cast<int>(i))) continue;
    const Vec3 side = pose.linear() * Vec3(0, body.arms[i].side == Hand::Left ? 1.0 : -1.0, 0);
    const double score =
        (pose * body.arms[i].shoulder - site).norm() + 0.3 * std::max(0.0, dir.dot(side));
    if (score < bestScore) {
      bestScore = score;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) why = "both hands are holding something";
  return best;
}

std::string startGesture(const Model& model, State& state, int agent, int armIndex, int instance,
                         int gesture) {
  const ArmModel& arm =
      model.agents[static_cast<std::size_t>(agent)].body.arms[static_cast<std::size_t>(armIndex)];
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  ArmState& s = a.arms[static_cast<std::size_t>(armIndex)];
  Vec3 site, dir;
  gestureSite(model, state, instance, gesture, site, dir);
  const double distance = (bodyPose(a) * arm.shoulder - site).norm();
  if (distance > 0.99 * arm.reach) {
    return std::string("out of reach: the grasp site is ") + metres(distance) + " from the " +
           sideName(arm.side) + " shoulder and the arm reaches " + metres(arm.reach);
  }
  const GestureModel& g = model
                              .objects[static_cast<std::size_t>(
                                  model.instances[static_cast<std::size_t>(instance)].object)]
                              .gestures[static_cast<std::size_t>(gesture)];
  s.mode = ArmState::Mode::Reaching;
  s.gripInstance = instance;
  s.gripGesture = gesture;
  s.phase = 0;
  s.stalled = 0.0;
  s.bestError = 1e9;
  s.fingerTarget = g.posture;
  s.done = false;
  s.failure.clear();
  return "";
}

void armStep(const Model& model, State& state, int agent, int armIndex, double dt) {
  const ArmModel& arm =
      model.agents[static_cast<std::size_t>(agent)].body.arms[static_cast<std::size_t>(armIndex)];
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  ArmState& s = a.arms[static_cast<std::size_t>(armIndex)];
  for (int k = 0; k < kFingerJoints; ++k) {
    const auto i = static_cast<std::size_t>(k);
    s.fingers[i] = approach(s.fingers[i], s.fingerTarget[i], arm.fingerSpeed * dt);
  }
  const Iso3 body = bodyPose(a);
  switch (s.mode) {
    case ArmState::Mode::Idle:
      break;
    case ArmState::Mode::Resting: {
      bool reached = true;
      for (std::size_t i = 0; i < s.joints.size(); ++i) {
        s.joints[i] = approach(s.joints[i], arm.rest[i], arm.joints[i].speed * dt);
        reached &= std::abs(s.joints[i] - arm.rest[i]) < 1e-9;
      }
      if (reached && fingersReached(s)) {
        s.mode = ArmState::Mode::Idle;
        s.done = true;
      }
      break;
    }
    case ArmState::Mode::Reaching:
    case ArmState::Mode::Holding: {
      Vec3 site, dir;
      gestureSite(model, state, s.gripInstance, s.gripGesture, site, dir);
      const bool holding = s.mode == ArmState::Mode::Holding;
      const Vec3 target = (!holding && s.phase == 0) ? Vec3(site - kPreGrasp * dir) : site;
      const Vec3 palm = palmPose(arm, body, s.joints).translation();
      const double speed = holding ? 3.0 * arm.handSpeed : arm.handSpeed;
      const Vec3 desired = palm + capped(target - palm, speed * dt);
      reachStep(arm, body, s.joints, desired, dir, dt);
      const Iso3 now = palmPose(arm, body, s.joints);
      const double error = (now.translation() - target).norm();
      const double pointing = (now.linear() * Vec3::UnitX()).dot(dir);
      if (holding) {
        s.stalled = error > kSlipDistance ? s.stalled + dt : 0.0;
        if (s.stalled > kSlipSeconds) {
          s.mode = ArmState::Mode::Idle;
          s.failure = "the hand slipped off: the grasp site moved out of its reach";
          a.notes.push_back(std::string("the ") + sideName(arm.side) + " hand slipped off " +
                            model.instances[static_cast<std::size_t>(s.gripInstance)].name);
        }
        break;
      }
      if (s.phase == 0 && error < 0.03) {
        s.phase = 1;
        s.bestError = 1e9;
        s.stalled = 0.0;
        break;
      }
      if (s.phase == 1 && error < kSiteTolerance && pointing > kPointingCos && fingersReached(s)) {
        s.mode = ArmState::Mode::Holding;
        s.stalled = 0.0;
        s.done = true;
        break;
      }
      if (error < s.bestError - 0.002) {
        s.bestError = error;
        s.stalled = 0.0;
      } else {
        s.stalled += dt;
      }
      if (s.stalled > kStallSeconds) {
        s.mode = ArmState::Mode::Idle;
        s.done = true;
        s.failure = "cannot reach the grasp site: the palm stays " + metres(error) + " from it";
      }
      break;
    }
  }
}

}  // namespace somod::runtime::detail
