// Walking: along a planned path, the last stretch along the approach direction, then a turn
// to the final heading. No progress for a while means a replan; repeated, it means stuck.
#include <cmath>
#include <sstream>

#include "../state/internal.h"
#include "agent.h"

namespace somod::runtime::detail {

namespace {

constexpr double kApproachLength = 0.5;      // metres walked straight along the approach
constexpr double kWaypointTolerance = 0.04;  // metres
constexpr double kSidestep = 0.5;            // of the walking speed: the last few centimetres
constexpr double kBesideTheLine = 0.01;      // metres off the line of approach to the goal
constexpr double kHeadingTolerance = 0.05;   // radians
constexpr double kStallSeconds = 3.0;
constexpr int kMaxReplans = 3;

std::string where(double x, double y) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << "(" << x << ", " << y << ")";
  return s.str();
}

// Whether `toGoal` (from the agent to the goal, metres) leaves the agent beside the goal's line
// of approach or past the goal along it; never when the goal has no approach.
bool offTheApproach(const WalkState& w, const Vec3& toGoal) {
  if (w.approach.squaredNorm() == 0) return false;
  const double along = toGoal.dot(w.approach);
  const double beside = (toGoal - along * w.approach).norm();
  return along < -1e-4 || beside > kBesideTheLine;
}

double remaining(const WalkState& w, const AgentState& a) {
  double total = 0;
  Vec3 from(a.x, a.y, 0);
  for (std::size_t i = w.next; i < w.path.size(); ++i) {
    total += (w.path[i] - from).norm();
    from = w.path[i];
  }
  return total;
}

std::string plan(const Model& model, State& state, int agent) {
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  WalkState& w = a.walk;
  const double radius = model.agents[static_cast<std::size_t>(agent)].body.spec.radius;
  const Vec3 here(a.x, a.y, 0);
  w.path.clear();
  w.next = 0;
  if (w.approach.squaredNorm() > 0) {
    const Vec3 pre = w.goal - kApproachLength * w.approach;
    if ((here - w.goal).norm() > kApproachLength) {
      std::vector<Vec3> first = planPath(model, state, agent, here, pre, radius, w.ignoreInstance);
      if (!first.empty()) {
        w.path = std::move(first);
        w.path.push_back(w.goal);
        return "";
      }
    }
  }
  std::string why;
  w.path = planPath(model, state, agent, here, w.goal, radius, w.ignoreInstance, &why);
  return why;
}

}  // namespace

void startWalk(const Model& model, State& state, int agent, const Vec3& goal,
               std::optional<double> yaw, const Vec3& approach, int ignoreInstance) {
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  WalkState& w = a.walk;
  w = WalkState();
  w.active = true;
  w.goal = Vec3(goal.x(), goal.y(), 0);
  w.goalYaw = yaw;
  Vec3 flat(approach.x(), approach.y(), 0);
  w.approach = flat.norm() > 1e-9 ? Vec3(flat.normalized()) : Vec3::Zero();
  w.ignoreInstance = ignoreInstance;
  a.standingInstance = -1;
  a.standingPosition = -1;
  a.standingSlot = -1;
  const std::string why = plan(model, state, agent);
  if (w.path.empty() && (Vec3(a.x, a.y, 0) - w.goal).norm() > kWaypointTolerance) {
    w.active = false;
    w.failure = "no path from " + where(a.x, a.y) + " to " + where(goal.x(), goal.y()) + ": " + why;
  }
  w.best = remaining(w, a);
}

void replanWalk(const Model& model, State& state, int agent) {
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  WalkState& w = a.walk;
  if (!w.replan || !w.active) return;
  w.replan = false;
  const std::string why = plan(model, state, agent);
  w.best = remaining(w, a);
  if (w.path.empty()) {
    w.active = false;
    w.failure =
        "no path from " + where(a.x, a.y) + " to " + where(w.goal.x(), w.goal.y()) + ": " + why;
  }
}

void walkStep(const Model& model, State& state, int agent, double dt, Rng& rng) {
  AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  WalkState& w = a.walk;
  if (!w.active) return;
  const formats::BodySpec& body = model.agents[static_cast<std::size_t>(agent)].body.spec;
  const double x0 = a.x, y0 = a.y, yaw0 = a.yaw;
  if (w.next < w.path.size()) {
    const Vec3 d = w.path[w.next] - Vec3(a.x, a.y, 0);
    const double distance = d.norm();
    if (distance < kWaypointTolerance && w.next + 1 == w.path.size() && offTheApproach(w, d)) {
      // Within the tolerance of the place to stand but beside its line of approach or past it
      // (come from the side, not along the approach): the rest is a sidestep straight to it,
      // facing as it is. Standing 3 cm past a sphere's place left its grasp site too near the
      // body for the arm (perception_measures --clutter, placement 87).
      const double stride = std::min(distance, kSidestep * body.speed * dt);
      a.x += stride * d.x() / distance;
      a.y += stride * d.y() / distance;
    } else if (distance < kWaypointTolerance) {
      ++w.next;
    } else {
      const double heading = std::atan2(d.y(), d.x());
      const double error = angleDiff(heading, a.yaw);
      a.yaw += std::clamp(error, -body.turnSpeed * dt, body.turnSpeed * dt);
      if (std::abs(error) < 0.6) {
        const double stride = std::min(distance, body.speed * dt * std::cos(error));
        a.x += stride * std::cos(a.yaw);
        a.y += stride * std::sin(a.yaw);
      }
    }
  } else {
    const double target = w.goalYaw.value_or(a.yaw);
    const double error = angleDiff(target, a.yaw);
    if (std::abs(error) <= kHeadingTolerance) {
      w.active = false;
      w.arrived = true;
      return;
    }
    a.yaw += std::clamp(error, -body.turnSpeed * dt, body.turnSpeed * dt);
    a.odometry.z() += a.yaw - yaw0;
    return;
  }
  // Odometry integrates the true stride with drift proportional to the distance walked.
  const double moved = std::hypot(a.x - x0, a.y - y0);
  const double sigma =
      model.agents[static_cast<std::size_t>(agent)].perception.odometryNoise * moved;
  a.odometry.x() += a.x - x0 + (sigma > 0 ? sigma * rng.normal() : 0.0);
  a.odometry.y() += a.y - y0 + (sigma > 0 ? sigma * rng.normal() : 0.0);
  a.odometry.z() += a.yaw - yaw0 + (sigma > 0 ? sigma * rng.normal() : 0.0);
  const double left = remaining(w, a);
  if (left < w.best - 0.01) {
    w.best = left;
    w.stalled = 0;
  } else {
    w.stalled += dt;
  }
  if (w.stalled > kStallSeconds) {
    if (++w.replans > kMaxReplans) {
      w.active = false;
      w.failure = "stuck at " + where(a.x, a.y) + ", " + where(w.goal.x(), w.goal.y()) + " is " +
                  std::to_string(static_cast<int>(std::round(left * 100))) + " cm away";
      return;
    }
    w.replan = true;  // planning reads other agents: it runs in the sequential phase
    w.stalled = 0;
  }
}

}  // namespace somod::runtime::detail
