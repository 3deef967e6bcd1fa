// Internal: the one table of instruction kinds shared by the JSON reader and writer and
// the text parser and printer.
#pragma once

#include <string>
#include <vector>

#include "somod/formats/behaviour.h"

namespace somod::formats::detail {

/// Static facts about one instruction kind.
struct OpInfo {
  Op op;
  const char* name;       ///< keyword in text and "op" value in JSON
  const char* targetKey;  ///< JSON member holding Instruction::target, or null
  bool agent;             ///< agent-side
};

/// The table entry of an op.
const OpInfo& opInfo(Op op);

/// Every JSON member an instruction of this kind may have, "op" first.
std::vector<std::string> opKeys(Op op);

}  // namespace somod::formats::detail
