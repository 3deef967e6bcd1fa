// Behaviours as structured JSON: the reader (with diagnostics) and the canonical writer.
#include "behaviour_json.h"

#include "behaviour_ops.h"
#include "somod/formats/behaviour_text.h"
#include "somod/formats/suggest.h"

namespace somod::formats::detail {

namespace {

std::vector<std::string> opNames() {
  std::vector<std::string> names;
  for (Op op : {Op::Check, Op::WaitUntil, Op::Set, Op::Play, Op::Join, Op::Wait, Op::Call,
                Op::Goto, Op::Look, Op::Gesture, Op::Attach, Op::Release, Op::Rest, Op::Comment})
    names.emplace_back(opName(op));
  return names;
}

Hand readHand(Fields& f) {
  const std::string text = f.string("hand", "any");
  const std::optional<Hand> hand = parseHand(text);
  if (!hand) {
    f.context().error(f.pointerOf("hand"), "bad-enum",
                      "hand must be \"left\", \"right\" or \"any\", not \"" + text + "\"",
                      didYouMean(text, {"left", "right", "any"}));
  }
  return hand.value_or(Hand::Any);
}

}  // namespace

std::optional<Condition> readCondition(const Json& json, const std::string& pointer,
                                       ReadContext& context) {
  if (!json.is_object()) {
    context.error(pointer, "wrong-type", "a condition must be an object, not " + jsonKindName(json));
    return std::nullopt;
  }
  Condition c;
  if (json.contains("all") || json.contains("any")) {
    const bool all = json.contains("all");
    const char* key = all ? "all" : "any";
    Fields f(json, pointer, context, {key});
    c.kind = all ? Condition::Kind::All : Condition::Kind::Any;
    const Json* operands = f.array(key);
    if (operands == nullptr) return std::nullopt;
    if (operands->size() < 2) {
      context.error(f.pointerOf(key), "bad-condition",
                    std::string("'") + key + "' needs at least two conditions");
    }
    for (std::size_t i = 0; i < operands->size(); ++i) {
      std::optional<Condition> sub =
          readCondition((*operands)[i], pointerJoin(f.pointerOf(key), i), context);
      if (!sub) return std::nullopt;
      c.operands.push_back(std::move(*sub));
    }
    f.extra();
    return c;
  }
  if (json.contains("not")) {
    Fields f(json, pointer, context, {"not"});
    c.kind = Condition::Kind::Not;
    std::optional<Condition> sub = readCondition(json["not"], f.pointerOf("not"), context);
    if (!sub) return std::nullopt;
    c.operands.push_back(std::move(*sub));
    f.extra();
    return c;
  }
  Fields f(json, pointer, context, {"variable", "op", "value"});
  c.kind = Condition::Kind::Compare;
  c.variable = f.string("variable", "", true);
  const std::string op = f.string("op", "==");
  const std::optional<CompareOp> parsed = parseCompareOp(op);
  if (!parsed) {
    context.error(f.pointerOf("op"), "bad-enum",
                  "comparison must be one of == != < <= > >=, not \"" + op + "\"");
    return std::nullopt;
  }
  c.op = *parsed;
  const Json* value = f.member("value");
  if (value == nullptr) {
    context.error(pointer, "missing-field", "missing required field 'value'");
    return std::nullopt;
  }
  const std::optional<Value> v = valueFromJson(*value);
  if (!v) {
    context.error(f.pointerOf("value"), "wrong-type",
                  "'value' must be a boolean, number or string, not " + jsonKindName(*value));
    return std::nullopt;
  }
  c.value = *v;
  f.extra();
  if (c.variable.empty()) return std::nullopt;
  return c;
}

std::optional<Instruction> readInstruction(const Json& json, const std::string& pointer,
                                           ReadContext& context) {
  if (!json.is_object()) {
    context.error(pointer, "wrong-type",
                  "an instruction must be an object, not " + jsonKindName(json));
    return std::nullopt;
  }
  const auto opIt = json.find("op");
  if (opIt == json.end() || !opIt->is_string()) {
    context.error(pointer, "missing-field", "an instruction needs a string 'op'");
    return std::nullopt;
  }
  const std::string opText = opIt->get<std::string>();
  const std::optional<Op> op = parseOpName(opText);
  if (!op) {
    context.error(pointerJoin(pointer, "op"), "unknown-op", "unknown instruction '" + opText + "'",
                  didYouMean(opText, opNames()));
    return std::nullopt;
  }
  const OpInfo& info = opInfo(*op);
  Instruction in;
  in.op = *op;
  Fields f(json, pointer, context, opKeys(*op));
  f.member("op");
  const bool targetRequired = info.targetKey != nullptr && *op != Op::Release;
  if (info.targetKey != nullptr) in.target = f.string(info.targetKey, "", targetRequired);
  switch (*op) {
    case Op::Check:
    case Op::WaitUntil: {
      const Json* cond = f.member("condition");
      if (cond == nullptr) {
        context.error(pointer, "missing-field", "missing required field 'condition'");
        return std::nullopt;
      }
      in.condition = readCondition(*cond, f.pointerOf("condition"), context);
      if (!in.condition) return std::nullopt;
      if (*op == Op::WaitUntil) in.timeout = f.optionalNumber("timeout");
      break;
    }
    case Op::Set: {
      const std::string mode = f.string("mode", "=");
      if (mode == "=") {
        in.mode = SetMode::Assign;
      } else if (mode == "+=") {
        in.mode = SetMode::Add;
      } else if (mode == "-=") {
        in.mode = SetMode::Subtract;
      } else {
        context.error(f.pointerOf("mode"), "bad-enum",
                      "'mode' must be \"=\", \"+=\" or \"-=\", not \"" + mode + "\"");
      }
      const Json* value = f.member("value");
      const std::optional<Value> v = value != nullptr ? valueFromJson(*value) : std::nullopt;
      if (!v) {
        context.error(value != nullptr ? f.pointerOf("value") : pointer, "wrong-type",
                      "'set' needs a boolean, number or string 'value'");
        return std::nullopt;
      }
      in.value = *v;
      break;
    }
    case Op::Play: {
      in.wait = f.boolean("wait", true);
      if (const Json* args = f.array("arguments")) {
        for (std::size_t i = 0; i < args->size(); ++i) {
          Fields a((*args)[i], pointerJoin(f.pointerOf("arguments"), i), context,
                   {"name", "value"});
          Argument arg;
          arg.name = a.string("name", "", true);
          arg.value = a.number("value", 0.0, true);
          a.extra();
          in.arguments.push_back(std::move(arg));
        }
      }
      break;
    }
    case Op::Wait: in.seconds = f.number("seconds", 0.0, true); break;
    case Op::Gesture:
    case Op::Attach:
    case Op::Release:
    case Op::Rest: in.hand = readHand(f); break;
    case Op::Comment: in.comment = f.string("text"); break;
    default: break;
  }
  if (*op != Op::Comment) in.comment = f.string("comment");
  in.extra = f.extra();
  return in;
}

std::optional<Behaviour> readBehaviour(const Json& json, const std::string& pointer,
                                       ReadContext& context) {
  Fields f(json, pointer, context,
           {"name", "description", "capacity", "precondition", "instructions", "comment"});
  if (!f.valid()) return std::nullopt;
  Behaviour b;
  b.name = f.string("name", "", true);
  b.description = f.string("description");
  b.comment = f.string("comment");
  b.capacity = f.integer("capacity", 1);
  if (const Json* pre = f.member("precondition"))
    b.precondition = readCondition(*pre, f.pointerOf("precondition"), context);
  if (const Json* list = f.array("instructions")) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      std::optional<Instruction> in =
          readInstruction((*list)[i], pointerJoin(f.pointerOf("instructions"), i), context);
      if (in) b.instructions.push_back(std::move(*in));
    }
  }
  b.extra = f.extra();
  return b;
}

void appendExtra(OJson& out, const Json& extra) {
  for (auto it = extra.begin(); it != extra.end(); ++it) out[it.key()] = OJson::parse(it->dump());
}

OJson conditionJson(const Condition& c) {
  OJson out = OJson::object();
  switch (c.kind) {
    case Condition::Kind::Compare:
      out["variable"] = c.variable;
      out["op"] = compareOpText(c.op);
      out["value"] = std::visit([](const auto& v) { return OJson(v); }, c.value);
      break;
    case Condition::Kind::All:
    case Condition::Kind::Any: {
      OJson list = OJson::array();
      for (const Condition& sub : c.operands) list.push_back(conditionJson(sub));
      out[c.kind == Condition::Kind::All ? "all" : "any"] = std::move(list);
      break;
    }
    case Condition::Kind::Not:
      out["not"] = c.operands.empty() ? OJson::object() : conditionJson(c.operands.front());
      break;
  }
  return out;
}

OJson instructionJson(const Instruction& in) {
  const OpInfo& info = opInfo(in.op);
  OJson out = OJson::object();
  out["op"] = info.name;
  if (info.targetKey != nullptr && !(in.op == Op::Release && in.target.empty()))
    out[info.targetKey] = in.target;
  switch (in.op) {
    case Op::Check:
    case Op::WaitUntil:
      if (in.condition) out["condition"] = conditionJson(*in.condition);
      if (in.op == Op::WaitUntil && in.timeout) out["timeout"] = *in.timeout;
      break;
    case Op::Set:
      if (in.mode != SetMode::Assign) out["mode"] = in.mode == SetMode::Add ? "+=" : "-=";
      out["value"] = std::visit([](const auto& v) { return OJson(v); }, in.value);
      break;
    case Op::Play:
      if (!in.arguments.empty()) {
        OJson args = OJson::array();
        for (const Argument& a : in.arguments) args.push_back({{"name", a.name}, {"value", a.value}});
        out["arguments"] = std::move(args);
      }
      if (!in.wait) out["wait"] = false;
      break;
    case Op::Wait: out["seconds"] = in.seconds; break;
    case Op::Gesture:
    case Op::Attach:
    case Op::Release:
    case Op::Rest:
      if (in.hand != Hand::Any) out["hand"] = handName(in.hand);
      break;
    case Op::Comment: out["text"] = in.comment; break;
    default: break;
  }
  if (in.op != Op::Comment && !in.comment.empty()) out["comment"] = in.comment;
  appendExtra(out, in.extra);
  return out;
}

OJson behaviourJson(const Behaviour& b) {
  OJson out = OJson::object();
  out["name"] = b.name;
  if (!b.description.empty()) out["description"] = b.description;
  out["capacity"] = b.capacity;
  if (b.precondition) out["precondition"] = conditionJson(*b.precondition);
  OJson list = OJson::array();
  for (const Instruction& in : b.instructions) list.push_back(instructionJson(in));
  out["instructions"] = std::move(list);
  if (!b.comment.empty()) out["comment"] = b.comment;
  appendExtra(out, b.extra);
  return out;
}

}  // namespace somod::formats::detail

namespace somod::formats {

Json behaviourToJson(const Behaviour& behaviour) {
  return Json::parse(detail::behaviourJson(behaviour).dump());
}
Json instructionToJson(const Instruction& instruction) {
  return Json::parse(detail::instructionJson(instruction).dump());
}
Json conditionToJson(const Condition& condition) {
  return Json::parse(detail::conditionJson(condition).dump());
}

}  // namespace somod::formats
