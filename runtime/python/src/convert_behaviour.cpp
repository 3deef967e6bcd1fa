// Conversions of behaviours: conditions, instructions, behaviours.
#include "convert.h"

namespace somod::python {

namespace f = somod::formats;

namespace {

const char* conditionKindName(f::Condition::Kind kind) {
  switch (kind) {
    case f::Condition::Kind::All:
      return "all";
    case f::Condition::Kind::Any:
      return "any";
    case f::Condition::Kind::Not:
      return "not";
    case f::Condition::Kind::Compare:
      return "compare";
  }
  return "compare";
}

}  // namespace

py::object conditionToPy(const f::Condition& c) {
  return pyClass("behaviours", "Condition")(conditionKindName(c.kind), c.variable,
                                            f::compareOpText(c.op), valueToPy(c.value),
                                            listToPy(c.operands, conditionToPy));
}

namespace {

// Conditions nest at most this deep, as in the textual syntax's parser (and far below what
// would exhaust the stack of the recursive printer and validator).
constexpr int kMaxConditionDepth = 32;

f::Condition conditionFromPy(py::handle value, const std::string& where, int depth) {
  if (depth > kMaxConditionDepth)
    throw py::value_error(where + ": conditions nest at most " +
                          std::to_string(kMaxConditionDepth) + " levels deep");
  const Fields in(value, where);
  f::Condition c;
  const std::string kind = in.as<std::string>("kind");
  if (kind == "compare") {
    c.kind = f::Condition::Kind::Compare;
  } else if (kind == "all") {
    c.kind = f::Condition::Kind::All;
  } else if (kind == "any") {
    c.kind = f::Condition::Kind::Any;
  } else if (kind == "not") {
    c.kind = f::Condition::Kind::Not;
  } else {
    throw py::value_error(in.at("kind") + ": '" + kind + "' is not compare, all, any or not");
  }
  c.variable = in.as<std::string>("variable");
  const std::string op = in.as<std::string>("op");
  const std::optional<f::CompareOp> parsed = f::parseCompareOp(op);
  if (!parsed) throw py::value_error(in.at("op") + ": '" + op + "' is not a comparison");
  c.op = *parsed;
  c.value = valueFromPy(in.get("value"), in.at("value"));
  c.operands = listFromPy<f::Condition>(
      in.get("operands"), in.at("operands"),
      [depth](py::handle v, const std::string& w) { return conditionFromPy(v, w, depth + 1); });
  return c;
}

}  // namespace

f::Condition conditionFromPy(py::handle value, const std::string& where) {
  return conditionFromPy(value, where, 1);
}

py::object instructionToPy(const f::Instruction& in) {
  py::list arguments;
  const py::object argument = pyClass("behaviours", "Argument");
  for (const f::Argument& a : in.arguments) arguments.append(argument(a.name, a.value));
  py::object condition = in.condition ? conditionToPy(*in.condition) : py::none();
  py::object timeout = in.timeout ? py::cast(*in.timeout) : py::none();
  return pyClass("behaviours", "Instruction")(
      f::opName(in.op), in.target, condition, timeout, f::setModeText(in.mode), valueToPy(in.value),
      arguments, in.wait, in.seconds, f::handName(in.hand), in.comment, jsonToPy(in.extra));
}

f::Instruction instructionFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Instruction out;
  const std::string op = in.as<std::string>("op");
  const std::optional<f::Op> parsed = f::parseOpName(op);
  if (!parsed) throw py::value_error(in.at("op") + ": '" + op + "' is not an instruction");
  out.op = *parsed;
  out.target = in.as<std::string>("target");
  if (!in.get("condition").is_none())
    out.condition = conditionFromPy(in.get("condition"), in.at("condition"));
  out.timeout = in.optionalNumber("timeout");
  const std::string mode = in.as<std::string>("mode");
  const std::optional<f::SetMode> setMode = f::parseSetMode(mode);
  if (!setMode) throw py::value_error(in.at("mode") + ": '" + mode + "' is not =, += or -=");
  out.mode = *setMode;
  out.value = valueFromPy(in.get("value"), in.at("value"));
  out.arguments = listFromPy<f::Argument>(
      in.get("arguments"), in.at("arguments"), [](py::handle a, const std::string& w) {
        const Fields arg(a, w);
        return f::Argument{arg.as<std::string>("name"), arg.as<double>("value")};
      });
  out.wait = in.as<bool>("wait");
  out.seconds = in.as<double>("seconds");
  out.hand = handFromPy(in, "hand");
  out.comment = in.as<std::string>("comment");
  out.extra = extraFromPy(in);
  return out;
}

py::object behaviourToPy(const f::Behaviour& b) {
  py::object precondition = b.precondition ? conditionToPy(*b.precondition) : py::none();
  return pyClass("behaviours", "Behaviour")(b.name, b.description, b.capacity, precondition,
                                            listToPy(b.instructions, instructionToPy), b.comment,
                                            jsonToPy(b.extra));
}

f::Behaviour behaviourFromPy(py::handle value, const std::string& where) {
  const Fields in(value, where);
  f::Behaviour b;
  b.name = in.as<std::string>("name");
  b.description = in.as<std::string>("description");
  b.capacity = in.as<int>("capacity");
  if (!in.get("precondition").is_none())
    b.precondition = conditionFromPy(in.get("precondition"), in.at("precondition"));
  b.instructions =
      listFromPy<f::Instruction>(in.get("instructions"), in.at("instructions"), instructionFromPy);
  b.comment = in.as<std::string>("comment");
  b.extra = extraFromPy(in);
  return b;
}

}  // namespace somod::python
