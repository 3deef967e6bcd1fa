// The behaviour syntax tree: conditions and instructions of a smart object's interaction
// plans. The file stores it as structured JSON; the textual syntax (behaviour_text.h)
// parses to and prints from the same tree.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "somod/formats/common.h"
#include "somod/formats/export.h"

namespace somod::formats {

/// Where a syntax node came from in a text (0 when it came from JSON).
struct Span {
  int line = 0;    ///< 1-based
  int column = 0;  ///< 1-based
};

/// A comparison operator of a condition.
enum class CompareOp { Eq, Ne, Lt, Le, Gt, Ge };

/// "==", "!=", "<", "<=", ">" or ">=".
SOMOD_FORMATS_EXPORT const char* compareOpText(CompareOp op);
/// Parses a comparison operator.
SOMOD_FORMATS_EXPORT std::optional<CompareOp> parseCompareOp(std::string_view text);

/// A boolean condition over object variables.
struct Condition {
  enum class Kind { Compare, All, Any, Not };
  Kind kind = Kind::Compare;
  std::string variable;             ///< Compare: the variable on the left
  CompareOp op = CompareOp::Eq;     ///< Compare: the operator
  Value value = false;              ///< Compare: the literal on the right
  std::vector<Condition> operands;  ///< All / Any: two or more; Not: exactly one
  Span span;

  /// Structural equality (spans ignored).
  SOMOD_FORMATS_EXPORT bool operator==(const Condition& other) const;
  bool operator!=(const Condition& other) const { return !(*this == other); }
};

/// The instruction kinds. Object-side ones act on the object, agent-side ones on the agent
/// running the behaviour; both advance in one sequence (see docs/behaviour-language.md).
enum class Op {
  // object side
  Check,      ///< fail the behaviour unless the condition holds
  WaitUntil,  ///< wait until the condition holds (optionally with a timeout)
  Set,        ///< set a variable (=, += or -=)
  Play,       ///< play a command, by default waiting until it has finished
  Join,       ///< wait until every command started with nowait has finished
  Wait,       ///< wait a number of seconds
  Call,       ///< run another behaviour of the same object, then continue
  // agent side
  Goto,     ///< walk to a position, arriving along its approach direction
  Look,     ///< turn head and eyes toward a part or a position
  Gesture,  ///< reach the gesture's grasp site along its approach and take its posture
  Attach,   ///< attach a part to a hand: it follows the hand until released
  Release,  ///< release what a hand holds, where it is
  Rest,     ///< bring an arm back to its rest pose
  // neither
  Comment,  ///< a comment line kept for exact text round trips; does nothing
};

/// The keyword of an instruction kind ("check", "wait_until", ...), as in the JSON "op".
SOMOD_FORMATS_EXPORT const char* opName(Op op);
/// Parses the JSON "op" name of an instruction.
SOMOD_FORMATS_EXPORT std::optional<Op> parseOpName(std::string_view text);
/// True for instructions that act on the agent.
SOMOD_FORMATS_EXPORT bool isAgentOp(Op op);

/// How Set changes its variable.
enum class SetMode { Assign, Add, Subtract };

/// "=", "+=" or "-=".
SOMOD_FORMATS_EXPORT const char* setModeText(SetMode mode);
/// Parses "=", "+=" or "-=".
SOMOD_FORMATS_EXPORT std::optional<SetMode> parseSetMode(std::string_view text);

/// One argument of a Play instruction: a command parameter and its value.
struct Argument {
  std::string name;
  double value = 0.0;  ///< in the unit of the parameter (metres or radians)
  bool operator==(const Argument& o) const { return name == o.name && value == o.value; }
};

/// One instruction. Which fields matter depends on op (listed per field).
struct Instruction {
  Op op = Op::Comment;
  std::string target;                  ///< Set: variable; Play: command; Call: behaviour;
                                       ///< Goto: position; Look: part or position;
                                       ///< Gesture: gesture; Attach/Release: part (optional)
  std::optional<Condition> condition;  ///< Check, WaitUntil
  std::optional<double> timeout;       ///< WaitUntil: seconds
  SetMode mode = SetMode::Assign;      ///< Set
  Value value = false;                 ///< Set
  std::vector<Argument> arguments;     ///< Play
  bool wait = true;                    ///< Play: false for "nowait"
  double seconds = 0.0;                ///< Wait
  Hand hand = Hand::Any;               ///< Gesture, Attach, Release, Rest
  std::string comment;                 ///< Comment: its text (without '#'); others: a
                                       ///< trailing comment
  Json extra = Json::object();         ///< unknown members, kept through load/save
  Span span;

  /// Structural equality (spans ignored).
  SOMOD_FORMATS_EXPORT bool operator==(const Instruction& other) const;
  bool operator!=(const Instruction& other) const { return !(*this == other); }
};

/// An interaction plan of a smart object.
struct Behaviour {
  std::string name;
  std::string description;
  int capacity = 1;                       ///< agents that may run it at once, >= 1
  std::optional<Condition> precondition;  ///< when it is available at all
  std::vector<Instruction> instructions;
  std::string comment;  ///< trailing comment of the header line
  Json extra = Json::object();
  Span span;

  /// Structural equality (spans ignored).
  SOMOD_FORMATS_EXPORT bool operator==(const Behaviour& other) const;
  bool operator!=(const Behaviour& other) const { return !(*this == other); }
};

}  // namespace somod::formats
