// The behaviour half of the validator: references, types and domains of conditions and
// assignments, guards that can never hold, call cycles, and plan-level warnings.
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "somod/formats/behaviour_text.h"
#include "somod/formats/suggest.h"
#include "validator_context.h"

namespace somod::formats::detail {

namespace {

double asReal(const Value& v) {
  return std::holds_alternative<double>(v) ? std::get<double>(v)
                                           : static_cast<double>(std::get<std::int64_t>(v));
}

bool isNumber(const Value& v) {
  return std::holds_alternative<double>(v) || std::holds_alternative<std::int64_t>(v);
}

// Whether a literal suits a variable; fills why when it does not.
bool valueFits(const Variable& var, const Value& value, std::string& why) {
  switch (var.type) {
    case VarType::Bool:
      if (std::holds_alternative<bool>(value)) return true;
      break;
    case VarType::Int:
      if (std::holds_alternative<std::int64_t>(value)) return true;
      break;
    case VarType::Float:
      if (isNumber(value)) return true;
      break;
    case VarType::String:
      if (std::holds_alternative<std::string>(value)) return true;
      break;
    case VarType::Enum:
      if (std::holds_alternative<std::string>(value)) {
        const std::string& s = std::get<std::string>(value);
        if (std::find(var.values.begin(), var.values.end(), s) != var.values.end()) return true;
        why = "'" + s + "' is not a value of enum '" + var.name + "'";
        return false;
      }
      break;
  }
  why = std::string("'") + var.name + "' is " + varTypeName(var.type) + " but " +
        valueToText(value) + " is " + valueKindName(value);
  return false;
}

// Whether `variable op value` can hold for some value in the variable's domain.
bool comparisonCanHold(const Variable& var, CompareOp op, const Value& value) {
  // Booleans, strings and enums (whose domain valueFits checks) can always hold.
  if (var.type != VarType::Int && var.type != VarType::Float) return true;
  const double x = asReal(value);
  const double lo = var.min.value_or(-INFINITY);
  const double hi = var.max.value_or(INFINITY);
  switch (op) {
    case CompareOp::Eq:
      if (var.type == VarType::Int && std::holds_alternative<double>(value) && x != std::floor(x))
        return false;
      return x >= lo && x <= hi;
    case CompareOp::Ne: return !(lo == hi && lo == x);
    case CompareOp::Lt: return lo < x;
    case CompareOp::Le: return lo <= x;
    case CompareOp::Gt: return hi > x;
    case CompareOp::Ge: return hi >= x;
  }
  return true;
}

class BehaviourChecker {
 public:
  explicit BehaviourChecker(Validation& v) : v_(v), o_(v.object) {}

  void run() {
    for (std::size_t i = 0; i < o_.behaviours.size(); ++i) checkBehaviour(i);
    checkCallCycles();
  }

 private:
  // Reports unknown variables, type mismatches and comparisons that can never hold.
  void checkCondition(const Condition& c, const std::string& ptr) {
    if (c.kind != Condition::Kind::Compare) {
      std::map<std::string, Value> equalities;
      for (std::size_t k = 0; k < c.operands.size(); ++k) {
        const Condition& sub = c.operands[k];
        const std::string sp = c.kind == Condition::Kind::Not
                                   ? ptr + "/not"
                                   : ptr + (c.kind == Condition::Kind::All ? "/all/" : "/any/") +
                                         std::to_string(k);
        checkCondition(sub, sp);
        if (c.kind == Condition::Kind::All && sub.kind == Condition::Kind::Compare &&
            sub.op == CompareOp::Eq) {
          const auto [it, inserted] = equalities.emplace(sub.variable, sub.value);
          if (!inserted && it->second != sub.value)
            v_.error(sp, "never-holds", "the condition can never hold: '" + sub.variable +
                                            "' cannot equal both " + valueToText(it->second) +
                                            " and " + valueToText(sub.value));
        }
      }
      return;
    }
    const Variable* var = o_.findVariable(c.variable);
    if (var == nullptr) {
      v_.unknown(ptr + "/variable", "variable", c.variable, namesOf(o_.variables));
      return;
    }
    std::string why;
    if (!valueFits(*var, c.value, why)) {
      v_.error(ptr + "/value", var->type == VarType::Enum ? "never-holds" : "type-mismatch",
               var->type == VarType::Enum && std::holds_alternative<std::string>(c.value)
                   ? "the condition can never hold: " + why
                   : why,
               var->type == VarType::Enum && std::holds_alternative<std::string>(c.value)
                   ? didYouMean(std::get<std::string>(c.value), var->values)
                   : "");
      return;
    }
    const bool ordered = c.op != CompareOp::Eq && c.op != CompareOp::Ne;
    if (ordered && var->type != VarType::Int && var->type != VarType::Float) {
      v_.error(ptr + "/op", "type-mismatch",
               std::string("'") + compareOpText(c.op) + "' needs a number, but '" + var->name +
                   "' is " + varTypeName(var->type));
      return;
    }
    if (!comparisonCanHold(*var, c.op, c.value))
      v_.error(ptr, "never-holds", "the condition can never hold: " + printCondition(c) +
                                       " is outside the range of '" + var->name + "'");
  }

  void checkBehaviour(std::size_t index) {
    const Behaviour& b = o_.behaviours[index];
    const std::string ptr = "/behaviours/" + std::to_string(index);
    if (b.capacity < 1) v_.error(ptr + "/capacity", "out-of-range", "capacity must be at least 1");
    if (b.precondition) checkCondition(*b.precondition, ptr + "/precondition");
    bool pendingNowait = false;
    bool gestured = false;
    for (std::size_t k = 0; k < b.instructions.size(); ++k) {
      const Instruction& in = b.instructions[k];
      const std::string ip = ptr + "/instructions/" + std::to_string(k);
      switch (in.op) {
        case Op::Check:
        case Op::WaitUntil:
          if (in.condition) checkCondition(*in.condition, ip + "/condition");
          if (in.timeout && !(*in.timeout > 0.0))
            v_.error(ip + "/timeout", "out-of-range", "timeout must be > 0 s");
          break;
        case Op::Set: checkSet(in, ip); break;
        case Op::Play: {
          const Command* c = o_.findCommand(in.target);
          if (c == nullptr) {
            v_.unknown(ip + "/command", "command", in.target, namesOf(o_.commands));
            break;
          }
          std::set<std::string> given;
          for (std::size_t a = 0; a < in.arguments.size(); ++a) {
            const Argument& arg = in.arguments[a];
            const std::string ap = ip + "/arguments/" + std::to_string(a);
            const auto it = std::find_if(c->parameters.begin(), c->parameters.end(),
                                         [&](const CommandParameter& p) { return p.name == arg.name; });
            if (it == c->parameters.end()) {
              v_.unknown(ap + "/name", "parameter", arg.name, namesOf(c->parameters));
            } else if (arg.value < it->min || arg.value > it->max) {
              v_.error(ap + "/value", "out-of-range", "argument '" + arg.name + "' is outside [" +
                                                          formatReal(it->min) + ", " + formatReal(it->max) + "]");
            }
            if (!given.insert(arg.name).second)
              v_.error(ap + "/name", "duplicate-name", "argument '" + arg.name + "' is given twice");
          }
          if (!in.wait) pendingNowait = true;
          break;
        }
        case Op::Join:
          if (!pendingNowait)
            v_.warning(ip, "useless-join", "'join' waits for nothing: no 'play ... nowait' before it");
          pendingNowait = false;
          break;
        case Op::Wait:
          if (!(in.seconds >= 0.0)) v_.error(ip + "/seconds", "out-of-range", "wait must be >= 0 s");
          break;
        case Op::Call:
          if (o_.findBehaviour(in.target) == nullptr)
            v_.unknown(ip + "/behaviour", "behaviour", in.target, namesOf(o_.behaviours));
          break;
        case Op::Goto: {
          const Position* p = o_.findPosition(in.target);
          if (p == nullptr) {
            v_.unknown(ip + "/position", "position", in.target, namesOf(o_.positions));
          } else if (p->capacity >= 1 && p->capacity < b.capacity) {
            v_.warning(ip + "/position", "capacity",
                       "behaviour '" + b.name + "' admits " + std::to_string(b.capacity) +
                           " agents but position '" + p->name + "' holds " +
                           std::to_string(p->capacity) + "; the others will wait their turn");
          }
          break;
        }
        case Op::Look: {
          const bool part = o_.findPart(in.target) != nullptr;
          const bool position = o_.findPosition(in.target) != nullptr;
          if (part && position) {
            v_.error(ip + "/target", "ambiguous",
                     "'" + in.target + "' names both a part and a position; rename one");
          } else if (!part && !position) {
            std::vector<std::string> names = namesOf(o_.parts);
            const std::vector<std::string> more = namesOf(o_.positions);
            names.insert(names.end(), more.begin(), more.end());
            v_.unknown(ip + "/target", "part or position", in.target, names);
          }
          break;
        }
        case Op::Gesture: {
          const Gesture* g = o_.findGesture(in.target);
          if (g == nullptr) {
            v_.unknown(ip + "/gesture", "gesture", in.target, namesOf(o_.gestures));
          } else if (g->hand != Hand::Any && in.hand != Hand::Any && g->hand != in.hand) {
            v_.error(ip + "/hand", "hand-mismatch",
                     "gesture '" + g->name + "' is for the " + handName(g->hand) +
                         " hand, not the " + handName(in.hand));
          }
          gestured = true;
          break;
        }
        case Op::Attach:
          if (o_.findPart(in.target) == nullptr) {
            v_.unknown(ip + "/part", "part", in.target, namesOf(o_.parts));
          } else if (!gestured) {
            v_.warning(ip, "attach-without-gesture",
                       "'attach " + in.target + "' comes before any gesture: the hand is not at the part");
          }
          break;
        case Op::Release:
          if (!in.target.empty() && o_.findPart(in.target) == nullptr)
            v_.unknown(ip + "/part", "part", in.target, namesOf(o_.parts));
          break;
        default: break;
      }
    }
  }

  void checkSet(const Instruction& in, const std::string& ip) {
    const Variable* var = o_.findVariable(in.target);
    if (var == nullptr) {
      v_.unknown(ip + "/variable", "variable", in.target, namesOf(o_.variables));
      return;
    }
    std::string why;
    if (in.mode != SetMode::Assign) {
      if (var->type != VarType::Int && var->type != VarType::Float) {
        v_.error(ip + "/mode", "type-mismatch",
                 std::string("'+=' and '-=' need a number variable; '") + var->name + "' is " +
                     varTypeName(var->type));
        return;
      }
    }
    if (!valueFits(*var, in.value, why)) {
      v_.error(ip + "/value", "type-mismatch", why,
               var->type == VarType::Enum && std::holds_alternative<std::string>(in.value)
                   ? didYouMean(std::get<std::string>(in.value), var->values)
                   : "");
      return;
    }
    if (in.mode == SetMode::Assign && isNumber(in.value)) {
      const double x = asReal(in.value);
      if ((var->min && x < *var->min) || (var->max && x > *var->max))
        v_.error(ip + "/value", "out-of-range",
                 valueToText(in.value) + " is outside the range of '" + var->name + "'");
    }
  }

  void checkCallCycles() {
    // Depth-first search over "behaviour calls behaviour"; a back edge is a cycle.
    std::map<std::string, int> state;  // 0 unseen, 1 on stack, 2 done
    std::vector<std::string> stack;
    std::set<std::string> reported;
    std::function<void(const Behaviour&, std::size_t)> visit = [&](const Behaviour& b,
                                                                  std::size_t index) {
      state[b.name] = 1;
      stack.push_back(b.name);
      for (std::size_t k = 0; k < b.instructions.size(); ++k) {
        const Instruction& in = b.instructions[k];
        if (in.op != Op::Call) continue;
        const Behaviour* callee = o_.findBehaviour(in.target);
        if (callee == nullptr) continue;
        const int s = state[callee->name];
        if (s == 1) {
          std::string path;
          bool on = false;
          for (const std::string& n : stack) {
            if (n == callee->name) on = true;
            if (on) path += n + " -> ";
          }
          path += callee->name;
          if (reported.insert(path).second)
            v_.error("/behaviours/" + std::to_string(index) + "/instructions/" + std::to_string(k),
                     "call-cycle", "behaviours call each other in a cycle: " + path);
        } else if (s == 0) {
          const std::size_t calleeIndex = static_cast<std::size_t>(callee - o_.behaviours.data());
          visit(*callee, calleeIndex);
        }
      }
      stack.pop_back();
      state[b.name] = 2;
    };
    for (std::size_t i = 0; i < o_.behaviours.size(); ++i)
      if (state[o_.behaviours[i].name] == 0) visit(o_.behaviours[i], i);
  }

  Validation& v_;
  const SmartObject& o_;
};

}  // namespace

void validateBehaviours(Validation& v) { BehaviourChecker(v).run(); }

}  // namespace somod::formats::detail
