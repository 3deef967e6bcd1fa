#include "somod/formats/behaviour.h"

#include "behaviour_ops.h"

namespace somod::formats {

namespace {
constexpr detail::OpInfo kOps[] = {
    {Op::Check, "check", nullptr, false},   {Op::WaitUntil, "wait_until", nullptr, false},
    {Op::Set, "set", "variable", false},    {Op::Play, "play", "command", false},
    {Op::Join, "join", nullptr, false},     {Op::Wait, "wait", nullptr, false},
    {Op::Call, "call", "behaviour", false}, {Op::Goto, "goto", "position", true},
    {Op::Look, "look", "target", true},     {Op::Gesture, "gesture", "gesture", true},
    {Op::Attach, "attach", "part", true},   {Op::Release, "release", "part", true},
    {Op::Rest, "rest", nullptr, true},      {Op::Comment, "comment", nullptr, false},
};
}  // namespace

const detail::OpInfo& detail::opInfo(Op op) {
  for (const OpInfo& info : kOps)
    if (info.op == op) return info;
  return kOps[0];
}

std::vector<std::string> detail::opKeys(Op op) {
  std::vector<std::string> keys{"op"};
  const OpInfo& info = opInfo(op);
  if (info.targetKey != nullptr) keys.emplace_back(info.targetKey);
  switch (op) {
    case Op::Check:
      keys.emplace_back("condition");
      break;
    case Op::WaitUntil:
      keys.insert(keys.end(), {"condition", "timeout"});
      break;
    case Op::Set:
      keys.insert(keys.end(), {"mode", "value"});
      break;
    case Op::Play:
      keys.insert(keys.end(), {"arguments", "wait"});
      break;
    case Op::Wait:
      keys.emplace_back("seconds");
      break;
    case Op::Gesture:
    case Op::Attach:
    case Op::Release:
    case Op::Rest:
      keys.emplace_back("hand");
      break;
    default:
      break;
  }
  keys.emplace_back(op == Op::Comment ? "text" : "comment");
  return keys;
}

const char* opName(Op op) {
  return detail::opInfo(op).name;
}

std::optional<Op> parseOpName(std::string_view text) {
  for (const detail::OpInfo& info : kOps)
    if (text == info.name) return info.op;
  return std::nullopt;
}

bool isAgentOp(Op op) {
  return detail::opInfo(op).agent;
}

const char* setModeText(SetMode mode) {
  switch (mode) {
    case SetMode::Add:
      return "+=";
    case SetMode::Subtract:
      return "-=";
    case SetMode::Assign:
      return "=";
  }
  return "=";
}

std::optional<SetMode> parseSetMode(std::string_view text) {
  for (SetMode m : {SetMode::Assign, SetMode::Add, SetMode::Subtract})
    if (text == setModeText(m)) return m;
  return std::nullopt;
}

const char* compareOpText(CompareOp op) {
  switch (op) {
    case CompareOp::Eq:
      return "==";
    case CompareOp::Ne:
      return "!=";
    case CompareOp::Lt:
      return "<";
    case CompareOp::Le:
      return "<=";
    case CompareOp::Gt:
      return ">";
    case CompareOp::Ge:
      return ">=";
  }
  return "==";
}

std::optional<CompareOp> parseCompareOp(std::string_view text) {
  for (CompareOp op :
       {CompareOp::Eq, CompareOp::Ne, CompareOp::Lt, CompareOp::Le, CompareOp::Gt, CompareOp::Ge})
    if (text == compareOpText(op)) return op;
  return std::nullopt;
}

bool Condition::operator==(const Condition& o) const {
  if (kind != o.kind) return false;
  if (kind == Kind::Compare) return variable == o.variable && op == o.op && value == o.value;
  return operands == o.operands;
}

bool Instruction::operator==(const Instruction& o) const {
  return op == o.op && target == o.target && condition == o.condition && timeout == o.timeout &&
         mode == o.mode && value == o.value && arguments == o.arguments && wait == o.wait &&
         seconds == o.seconds && hand == o.hand && comment == o.comment && extra == o.extra;
}

bool Behaviour::operator==(const Behaviour& o) const {
  return name == o.name && description == o.description && capacity == o.capacity &&
         precondition == o.precondition && instructions == o.instructions && comment == o.comment &&
         extra == o.extra;
}

}  // namespace somod::formats
