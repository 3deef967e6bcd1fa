// The textual syntax of behaviours (docs/behaviour-language.md): one parser and one
// printer over the syntax tree of behaviour.h. parse(print(x)) == x for every tree, and
// print(parse(t)) == t for every canonically formatted text t.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "somod/formats/behaviour.h"
#include "somod/formats/diagnostics.h"
#include "somod/formats/export.h"

namespace somod::formats {

/// Behaviour blocks parsed from a text, with what the parser found.
struct BehavioursParse {
  std::vector<Behaviour> behaviours;
  Diagnostics diagnostics;
  bool ok() const { return !diagnostics.hasErrors(); }
};

/// Instruction lines (a behaviour body without header and "end").
struct InstructionsParse {
  std::vector<Instruction> instructions;
  Diagnostics diagnostics;
  bool ok() const { return !diagnostics.hasErrors(); }
};

/// A condition ("open == false and power == on").
struct ConditionParse {
  Condition condition;
  Diagnostics diagnostics;
  bool ok() const { return !diagnostics.hasErrors(); }
};

/// Parses "behaviour NAME ... end" blocks. Errors recover at the next line.
SOMOD_FORMATS_EXPORT BehavioursParse parseBehaviours(std::string_view text,
                                                     const std::string& file = "");
/// Parses instruction lines; firstLine offsets reported lines (for embedded text).
SOMOD_FORMATS_EXPORT InstructionsParse parseInstructions(std::string_view text,
                                                         const std::string& file = "",
                                                         int firstLine = 1);
/// Parses one condition.
SOMOD_FORMATS_EXPORT ConditionParse parseCondition(std::string_view text,
                                                   const std::string& file = "");

/// Prints one behaviour as a "behaviour ... end" block, ending with a newline.
SOMOD_FORMATS_EXPORT std::string printBehaviour(const Behaviour& behaviour);
/// Prints instructions one per line with the given indent (spaces).
SOMOD_FORMATS_EXPORT std::string printInstructions(const std::vector<Instruction>& instructions,
                                                   int indent = 0);
/// Prints one instruction without indent or newline.
SOMOD_FORMATS_EXPORT std::string printInstruction(const Instruction& instruction);
/// Prints a condition, with parentheses only where precedence needs them.
SOMOD_FORMATS_EXPORT std::string printCondition(const Condition& condition);

/// The structured JSON of a behaviour (as stored in object files).
SOMOD_FORMATS_EXPORT Json behaviourToJson(const Behaviour& behaviour);
/// The structured JSON of one instruction.
SOMOD_FORMATS_EXPORT Json instructionToJson(const Instruction& instruction);
/// The structured JSON of a condition.
SOMOD_FORMATS_EXPORT Json conditionToJson(const Condition& condition);

}  // namespace somod::formats
