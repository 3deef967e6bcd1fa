// Conditions, claims and instance queries.
#include <algorithm>
#include <cmath>

#include "somod/runtime/queries.h"

namespace somod::runtime {

namespace {

double number(const Value& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  if (const auto* d = std::get_if<double>(&v)) return *d;
  return 0.0;
}

bool compare(const Value& left, formats::CompareOp op, const Value& right) {
  using formats::CompareOp;
  const bool numeric =
      (std::holds_alternative<std::int64_t>(left) || std::holds_alternative<double>(left)) &&
      (std::holds_alternative<std::int64_t>(right) || std::holds_alternative<double>(right));
  if (numeric) {
    const double a = number(left), b = number(right);
    switch (op) {
      case CompareOp::Eq:
        return a == b;
      case CompareOp::Ne:
        return a != b;
      case CompareOp::Lt:
        return a < b;
      case CompareOp::Le:
        return a <= b;
      case CompareOp::Gt:
        return a > b;
      case CompareOp::Ge:
        return a >= b;
    }
  }
  const bool equal = left == right;
  return op == CompareOp::Ne ? !equal : (op == CompareOp::Eq && equal);
}

std::string names(const Model& model, const std::vector<int>& agents) {
  std::string out;
  for (int a : agents)
    out += (out.empty() ? "" : ", ") + model.agents[static_cast<std::size_t>(a)].name;
  return out;
}

}  // namespace

bool evaluate(const CondModel& c, const std::vector<Value>& variables) {
  using Kind = formats::Condition::Kind;
  switch (c.kind) {
    case Kind::Compare:
      return c.variable >= 0 &&
             compare(variables[static_cast<std::size_t>(c.variable)], c.op, c.value);
    case Kind::All:
      return std::all_of(c.operands.begin(), c.operands.end(),
                         [&](const CondModel& s) { return evaluate(s, variables); });
    case Kind::Any:
      return std::any_of(c.operands.begin(), c.operands.end(),
                         [&](const CondModel& s) { return evaluate(s, variables); });
    case Kind::Not:
      return !c.operands.empty() && !evaluate(c.operands.front(), variables);
  }
  return false;
}

double floorDistance(const State& state, int instance, const Vec3& from) {
  const Aabb& b = state.instances[static_cast<std::size_t>(instance)].bounds;
  const double dx = std::max({b.min.x() - from.x(), 0.0, from.x() - b.max.x()});
  const double dy = std::max({b.min.y() - from.y(), 0.0, from.y() - b.max.y()});
  return std::hypot(dx, dy);
}

std::string claimRefusal(const Model& model, const State& state, int agent, int instance,
                         int behaviour) {
  const InstanceModel& im = model.instances[static_cast<std::size_t>(instance)];
  const ObjectModel& om = model.objects[static_cast<std::size_t>(im.object)];
  const BehaviourModel& b = om.behaviours[static_cast<std::size_t>(behaviour)];
  const InstanceState& is = state.instances[static_cast<std::size_t>(instance)];
  if (agent >= 0 && state.agents[static_cast<std::size_t>(agent)].run.active) {
    const AgentState& a = state.agents[static_cast<std::size_t>(agent)];
    const InstanceModel& busy = model.instances[static_cast<std::size_t>(a.run.instance)];
    return "the agent is busy with " + busy.name + "." +
           model.objects[static_cast<std::size_t>(busy.object)]
               .behaviours[static_cast<std::size_t>(a.run.behaviour)]
               .name;
  }
  if (b.precondition && !evaluate(*b.precondition, is.variables))
    return "precondition '" + b.preconditionText + "' of " + im.name + "." + b.name +
           " does not hold";
  const std::vector<int>& users = is.behaviourUsers[static_cast<std::size_t>(behaviour)];
  if (static_cast<int>(users.size()) >= b.capacity)
    return im.name + "." + b.name + " is full: " + std::to_string(users.size()) + " of " +
           std::to_string(b.capacity) + " agent(s) (" + names(model, users) + ")";
  return "";
}

std::vector<QueryCandidate> queryInstances(const Model& model, const State& state,
                                           const InstanceQuery& q) {
  std::vector<QueryCandidate> out;
  for (std::size_t i = 0; i < model.instances.size(); ++i) {
    const ObjectModel& om = model.objects[static_cast<std::size_t>(model.instances[i].object)];
    if (!q.className.empty() && om.className != q.className) continue;
    QueryCandidate c;
    c.instance = static_cast<int>(i);
    c.distance = floorDistance(state, c.instance, q.from);
    const std::vector<std::string>& tags = om.definition->description.tags;
    if (c.distance > q.radius) {
      c.reason = "too far away";
    } else if (!q.tag.empty() && std::find(tags.begin(), tags.end(), q.tag) == tags.end()) {
      c.reason = "has no tag '" + q.tag + "'";
    } else if (!q.behaviour.empty()) {
      const int b = om.findBehaviour(q.behaviour);
      c.reason = b < 0 ? "has no behaviour '" + q.behaviour + "'"
                       : claimRefusal(model, state, -1, c.instance, b);
    }
    c.accepted = c.reason.empty();
    out.push_back(std::move(c));
  }
  std::stable_sort(out.begin(), out.end(), [](const QueryCandidate& a, const QueryCandidate& b) {
    return a.distance < b.distance;
  });
  return out;
}

}  // namespace somod::runtime
