// The canonical printer of the behaviour language.
#include "behaviour_ops.h"
#include "somod/formats/behaviour_text.h"
#include "text_lexer.h"

namespace somod::formats {

namespace {

std::string literalText(const Value& value) {
  if (const std::string* s = std::get_if<std::string>(&value)) {
    if (isIdentifier(*s) && !detail::isReservedLiteral(*s)) return *s;
  }
  return valueToText(value);
}

std::string conditionText(const Condition& c, bool nested) {
  switch (c.kind) {
    case Condition::Kind::Compare:
      return c.variable + " " + compareOpText(c.op) + " " + literalText(c.value);
    case Condition::Kind::Not: {
      if (c.operands.empty()) return "not ()";
      const Condition& inner = c.operands.front();
      const bool group = inner.kind == Condition::Kind::All || inner.kind == Condition::Kind::Any;
      return "not " + (group ? "(" + conditionText(inner, false) + ")" : conditionText(inner, true));
    }
    case Condition::Kind::All:
    case Condition::Kind::Any: {
      const bool all = c.kind == Condition::Kind::All;
      std::string out;
      for (std::size_t i = 0; i < c.operands.size(); ++i) {
        const Condition& sub = c.operands[i];
        if (i > 0) out += all ? " and " : " or ";
        // Parenthesise a group inside a group: "and" binds tighter, and a nested group of
        // the same kind must stay nested to print back to the same tree.
        const bool group = sub.kind == Condition::Kind::All || sub.kind == Condition::Kind::Any;
        out += group ? "(" + conditionText(sub, false) + ")" : conditionText(sub, true);
      }
      return nested ? "(" + out + ")" : out;
    }
  }
  return "";
}

std::string handSuffix(Hand hand) {
  return hand == Hand::Any ? std::string() : std::string(" hand ") + handName(hand);
}

}  // namespace

std::string printCondition(const Condition& condition) { return conditionText(condition, false); }

std::string printInstruction(const Instruction& in) {
  std::string out;
  switch (in.op) {
    case Op::Check: out = "check " + (in.condition ? printCondition(*in.condition) : ""); break;
    case Op::WaitUntil:
      out = "wait until " + (in.condition ? printCondition(*in.condition) : "");
      if (in.timeout) out += " timeout " + formatReal(*in.timeout);
      break;
    case Op::Set: {
      const char* mode = in.mode == SetMode::Assign ? " = " : in.mode == SetMode::Add ? " += " : " -= ";
      out = "set " + in.target + mode + literalText(in.value);
      break;
    }
    case Op::Play:
      out = "play " + in.target;
      if (!in.arguments.empty()) {
        out += "(";
        for (std::size_t i = 0; i < in.arguments.size(); ++i) {
          if (i > 0) out += ", ";
          out += in.arguments[i].name + "=" + formatReal(in.arguments[i].value);
        }
        out += ")";
      }
      if (!in.wait) out += " nowait";
      break;
    case Op::Join: out = "join"; break;
    case Op::Wait: out = "wait " + formatReal(in.seconds); break;
    case Op::Call: out = "call " + in.target; break;
    case Op::Goto: out = "goto " + in.target; break;
    case Op::Look: out = "look " + in.target; break;
    case Op::Gesture: out = "gesture " + in.target + handSuffix(in.hand); break;
    case Op::Attach: out = "attach " + in.target + handSuffix(in.hand); break;
    case Op::Release:
      out = "release";
      if (!in.target.empty()) out += " " + in.target;
      out += handSuffix(in.hand);
      break;
    case Op::Rest: out = "rest" + handSuffix(in.hand); break;
    case Op::Comment: return in.comment.empty() ? "#" : "# " + detail::oneLineComment(in.comment);
  }
  if (!in.comment.empty()) out += "  # " + detail::oneLineComment(in.comment);
  return out;
}

std::string printInstructions(const std::vector<Instruction>& instructions, int indent) {
  std::string out;
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (const Instruction& in : instructions) out += pad + printInstruction(in) + "\n";
  return out;
}

std::string printBehaviour(const Behaviour& b) {
  std::string out = "behaviour " + b.name;
  if (b.capacity != 1) out += " capacity " + std::to_string(b.capacity);
  if (!b.description.empty()) out += " description " + valueToText(Value(b.description));
  if (b.precondition) out += " when " + printCondition(*b.precondition);
  if (!b.comment.empty()) out += "  # " + detail::oneLineComment(b.comment);
  out += "\n";
  out += printInstructions(b.instructions, 2);
  out += "end\n";
  return out;
}

}  // namespace somod::formats
